//! \file bimonotone/internal/pci_growth.h
//! The partition growth of PCI (`improve_partition_configuration`, thesis 3.6.3): the
//! partitions are grown, lowest energy first, one poly-chord at a time, and the neighbours
//! they took faces from are split into bi-monotone partitions.
//! The rules (side poly-chords, the LB/UB extension, the un-flatness order, the neighbour
//! policy and split) and the deviations from the thesis are documented in
//! bimonotone/improve_partition_configuration.h (paragraph "3.6.3, partition growing").
#ifndef QUADPART_BIMONOTONE_INTERNAL_PCI_GROWTH_H
#define QUADPART_BIMONOTONE_INTERNAL_PCI_GROWTH_H

#include <quadpart/bimonotone/internal/pci_partitions.h>
#include <quadpart/bimonotone/internal/pci_state.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/partition_configuration_options.h>
#include <quadpart/bimonotone/quadrivial_region_growing.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

//! The growth (3.6.3) of the partitions `s`.
template <class Traits>
class Pci_grower {
  using Part = typename Pci_partitions<Traits>::Part;

public:
  explicit Pci_grower(Pci_partitions<Traits>& s) : s_(s), grid_(s.t) {}

  void grow_all() {
    // Per grown R: one step per poly-chord added (≥ 1 face each, and a face joins a grown R
    // once), at most four sides closed by the neighbour policy, and the final step; at most
    // one R per face.
    const std::int64_t bound = 6 * std::int64_t(s_.t.num_faces()) + 16;
    std::int64_t steps = 0;
    touched_mark_.assign(s_.parts.size(), 0);
    for (;;) {
      index_t R = null_index;
      for (std::size_t p = 0; p < s_.parts.size(); ++p) {
        const Part& q = s_.parts[p];
        if (!q.alive || q.processed) continue;
        if (R == null_index || q.energy < s_.parts[R].energy ||
            (q.energy == s_.parts[R].energy && q.min_face < s_.parts[R].min_face))
          R = static_cast<index_t>(p);
      }
      if (R == null_index) break;
      grow(R, steps, bound);
      s_.parts[R].processed = true;
      split_touched();
    }
  }

private:
  bool takeable(index_t f, index_t R) const {
    const index_t p = s_.part[f];
    return p != R && !s_.parts[p].processed;
  }

  void grow(index_t R, std::int64_t& steps, std::int64_t bound) {
    grid_.clear();
    for (index_t f : s_.parts[R].faces) grid_.add(Pci_cell{f, s_.fi[f], s_.fj[f], s_.fk[f]});
    bool closed[4] = {false, false, false, false};
    std::vector<Pci_cell> chord[4];
    for (;;) {
      if (++steps > bound)
        throw Error("improve_partition_configuration: more than " + std::to_string(bound) +
                    " growing steps (growing partition of face " + std::to_string(s_.parts[R].min_face) +
                    "); the termination bound of 3.6.3 was exceeded");
      int best = -1;
      double best_S = 0;
      for (int s = 0; s < 4; ++s) {
        if (closed[s]) continue;
        neighbour_poly_chord(R, s, chord[s]);
        if (chord[s].empty()) {
          closed[s] = true;  // "set side s_k of R as processed"
          continue;
        }
        double S = 0;  // un-flatness S_k of nch_k
        for (const Pci_cell& c : chord[s]) S += s_.F[c.f];
        S /= double(chord[s].size());
        if (best < 0 || S < best_S) {
          best = s;
          best_S = S;
        }
      }
      if (best < 0) break;
      if (s_.o.neighbour_policy == Pci_neighbour_policy::keep_whole && !neighbours_stay_whole(R, chord[best])) {
        closed[best] = true;
        continue;
      }
      if (encloses_extraordinary_vertex(R, chord[best])) {
        closed[best] = true;  // R would not be bi-monotone (condition 4)
        continue;
      }
      for (const Pci_cell& c : chord[best]) take(R, c);
    }
  }

  //! Whether R with `chord` would hold all the faces of an extraordinary vertex (a corner
  //! of the chord's faces). The grid development cannot see this at a boundary vertex of
  //! valence 4 (the corner of a hole: three faces in an L), so it is checked here.
  bool encloses_extraordinary_vertex(index_t R, const std::vector<Pci_cell>& chord) {
    std::vector<index_t> from;
    for (const Pci_cell& c : chord) {
      from.push_back(s_.part[c.f]);
      s_.part[c.f] = R;  // provisionally, restored below
    }
    bool inside = false;
    for (std::size_t k = 0; k < chord.size() && !inside; ++k)
      for (int corner = 0; corner < 4 && !inside; ++corner) {
        const index_t v = s_.t.face_vertex(chord[k].f, corner);
        if (!s_.t.is_extraordinary(v)) continue;
        bool all = true;
        const index_t start = s_.t.vertex_halfedge(v);
        index_t o = start;
        do {
          const index_t g = s_.t.face(o);
          if (g != null_index && s_.part[g] != R) all = false;
          o = s_.t.rotate_ccw(o);
        } while (all && o != start);
        inside = all;
      }
    for (std::size_t k = 0; k < chord.size(); ++k) s_.part[chord[k].f] = from[k];
    return inside;
  }

  //! `Pci_neighbour_policy::keep_whole`: every partition that `chord` takes faces from
  //! loses all of them or keeps one region that `place_component` would not split.
  bool neighbours_stay_whole(index_t R, const std::vector<Pci_cell>& chord) {
    std::vector<index_t> from;
    for (const Pci_cell& c : chord) {
      from.push_back(s_.part[c.f]);
      s_.part[c.f] = R;  // provisionally, restored below
    }
    std::vector<index_t> owners = from;
    std::sort(owners.begin(), owners.end());
    owners.erase(std::unique(owners.begin(), owners.end()), owners.end());
    bool ok = true;
    for (index_t N : owners) {
      rest_.clear();
      for (index_t f : s_.parts[N].faces)
        if (s_.part[f] == N) rest_.push_back(f);
      if (!rest_.empty() && !stays_whole(rest_)) {
        ok = false;
        break;
      }
    }
    for (std::size_t k = 0; k < chord.size(); ++k) s_.part[chord[k].f] = from[k];
    return ok;
  }

  //! Whether the remaining faces of a partition, in its own grid (fi, fj), are one
  //! region that needs no split: every row and every column one segment, the rows
  //! contiguous and successive rows overlapping (so edge-connected), and, with
  //! `Pci_neighbour_split::shape_control`, the shape control. A subset of a partition's
  //! grid develops consistently and has no slit and no extraordinary vertex inside, so
  //! this is the bi-monotone check of make_bimonotone_layout.h for such a subset, in
  //! O(#faces + width + height).
  bool stays_whole(const std::vector<index_t>& faces) {
    index_t imin = s_.fi[faces.front()], imax = imin, jmin = s_.fj[faces.front()], jmax = jmin;
    for (index_t f : faces) {
      imin = std::min(imin, s_.fi[f]); imax = std::max(imax, s_.fi[f]);
      jmin = std::min(jmin, s_.fj[f]); jmax = std::max(jmax, s_.fj[f]);
    }
    const std::size_t W = std::size_t(imax - imin + 1), H = std::size_t(jmax - jmin + 1);
    const index_t big = std::numeric_limits<index_t>::max();
    row_lo_.assign(H, big); row_hi_.assign(H, -1); row_n_.assign(H, 0);
    col_lo_.assign(W, big); col_hi_.assign(W, -1); col_n_.assign(W, 0);
    for (index_t f : faces) {
      const index_t i = s_.fi[f] - imin, j = s_.fj[f] - jmin;
      row_lo_[j] = std::min(row_lo_[j], i); row_hi_[j] = std::max(row_hi_[j], i); ++row_n_[j];
      col_lo_[i] = std::min(col_lo_[i], j); col_hi_[i] = std::max(col_hi_[i], j); ++col_n_[i];
    }
    for (std::size_t j = 0; j < H; ++j) {
      if (row_n_[j] == 0 || row_hi_[j] - row_lo_[j] + 1 != row_n_[j]) return false;
      if (j > 0 && (row_lo_[j] > row_hi_[j - 1] || row_lo_[j - 1] > row_hi_[j])) return false;
    }
    for (std::size_t i = 0; i < W; ++i)
      if (col_n_[i] == 0 || col_hi_[i] - col_lo_[i] + 1 != col_n_[i]) return false;
    return s_.o.neighbour_split != Pci_neighbour_split::shape_control || s_.lines_ok(row_n_) || s_.lines_ok(col_n_);
  }

  void take(index_t R, const Pci_cell& c) {
    const index_t old = s_.part[c.f];
    if (static_cast<std::size_t>(old) >= touched_mark_.size()) touched_mark_.resize(s_.parts.size(), 0);
    if (!touched_mark_[old]) {
      touched_mark_[old] = 1;
      touched_.push_back(old);
    }
    s_.part[c.f] = R;
    s_.fi[c.f] = c.i;
    s_.fj[c.f] = c.j;
    s_.fk[c.f] = static_cast<std::uint8_t>(c.k);
    s_.parts[R].faces.push_back(c.f);
    grid_.add(c);
  }

  //! nch_k of side s of R (empty when the side is to be processed), see the file comment.
  void neighbour_poly_chord(index_t R, int s, std::vector<Pci_cell>& out) {
    out.clear();
    const bool along_j = (s == 0 || s == 2);  // growth along j: the side poly-chord is a row
    const bool outward_plus = (s == 1 || s == 2);
    const index_t ytop = along_j ? (outward_plus ? grid_.jmax() : grid_.jmin())
                                 : (outward_plus ? grid_.imax() : grid_.imin());
    const std::pair<index_t, index_t> ab = along_j ? grid_.row(ytop) : grid_.column(ytop);
    const index_t a = ab.first, b = ab.second;
    const index_t LB = along_j ? grid_.imin() : grid_.jmin(), UB = along_j ? grid_.imax() : grid_.jmax();
    const int px = along_j ? 1 : 2, mx = (px + 2) & 3;  // sides towards +x and −x along the chord
    const index_t len = b - a + 1;

    // The faces across the side poly-chord ch[a, b].
    across_.assign(std::size_t(len), Pci_cell{});
    for (index_t x = a; x <= b; ++x) {
      const index_t i = along_j ? x : ytop, j = along_j ? ytop : x;
      const index_t f = grid_.face_at(i, j);
      const Pci_cell base{f, i, j, s_.fk[f]};
      if (s_.is_feature(4 * f + ((base.k + s) & 3))) continue;
      const Pci_cell c = pci_across(s_.t, base, s);
      if (c.f == null_index || !takeable(c.f, R)) continue;
      across_[std::size_t(x - a)] = c;
    }
    auto glued = [&](const Pci_cell& from, const Pci_cell& to, int side) {
      if (s_.is_feature(4 * from.f + ((from.k + side) & 3))) return false;
      const Pci_cell n = pci_across(s_.t, from, side);
      return n.f == to.f && n.k == to.k;
    };
    // An extension face next to `from` on `side`, or f == null_index.
    auto extension = [&](const Pci_cell& from, int side) {
      Pci_cell c;
      if (s_.is_feature(4 * from.f + ((from.k + side) & 3))) return c;
      c = pci_across(s_.t, from, side);
      if (c.f != null_index && (!takeable(c.f, R) || !grid_.consistent(c))) c.f = null_index;
      return c;
    };
    auto allowed = [&](index_t c0, index_t d0) {
      return d0 - c0 + 1 <= len || s_.traits.shape_value(a, b, c0, d0) <= s_.o.shape;
    };

    index_t best_len = 0;
    for (index_t x = a; x <= b;) {
      const Pci_cell& first = across_[std::size_t(x - a)];
      grid_.begin_tentative();
      if (first.f == null_index || !grid_.consistent(first)) {
        ++x;
        continue;
      }
      run_.assign(1, first);
      grid_.add_tentative(first);
      index_t c0 = x, d0 = x;
      while (d0 + 1 <= b) {
        const Pci_cell& nx = across_[std::size_t(d0 + 1 - a)];
        if (nx.f == null_index || !glued(run_.back(), nx, px) || !grid_.consistent(nx)) break;
        run_.push_back(nx);
        grid_.add_tentative(nx);
        ++d0;
      }
      x = d0 + 1;
      // Step 3 of 3.5: extension below LB and above UB, one face at a time, alternately.
      low_.clear();
      bool down = c0 == a && a == LB, up = d0 == b && b == UB;
      Pci_cell lo = run_.front(), hi = run_.back();
      while (down || up) {
        if (down) {
          const Pci_cell c = extension(lo, mx);
          if (c.f != null_index && allowed(c0 - 1, d0)) {
            grid_.add_tentative(c);
            low_.push_back(c);
            lo = c;
            --c0;
          } else {
            down = false;
          }
        }
        if (up) {
          const Pci_cell c = extension(hi, px);
          if (c.f != null_index && allowed(c0, d0 + 1)) {
            grid_.add_tentative(c);
            run_.push_back(c);
            hi = c;
            ++d0;
          } else {
            up = false;
          }
        }
      }
      // Step 4 with shape control: the longest piece with ζ ≤ P_β (ties: the first).
      if (!(s_.traits.shape_value(a, b, c0, d0) <= s_.o.shape)) continue;
      if (d0 - c0 + 1 > best_len) {
        best_len = d0 - c0 + 1;
        out.assign(low_.rbegin(), low_.rend());
        out.insert(out.end(), run_.begin(), run_.end());
      }
    }
  }

  // --- splitting the neighbours --------------------------------------------------------
  void split_touched() {
    std::vector<index_t> touched = touched_;
    std::sort(touched.begin(), touched.end());
    for (index_t p : touched) touched_mark_[p] = 0;
    touched_.clear();
    for (index_t N : touched) {
      std::vector<index_t> rest;
      for (index_t f : s_.parts[N].faces)
        if (s_.part[f] == N) rest.push_back(f);
      s_.parts[N].alive = false;
      s_.parts[N].faces.clear();
      if (rest.empty()) continue;
      if (stays_whole(rest)) {  // always so with Pci_neighbour_policy::keep_whole
        s_.new_part(std::move(rest));
        continue;
      }
      while (!rest.empty()) {
        Bimonotone_region_defect d = s_.checker.check(rest);
        std::vector<index_t> comp;
        if (s_.checker.reached_faces().size() == rest.size()) {
          comp.swap(rest);
        } else {
          comp = s_.checker.reached_faces();
          std::sort(comp.begin(), comp.end());
          std::vector<index_t> left;
          std::set_difference(rest.begin(), rest.end(), comp.begin(), comp.end(), std::back_inserter(left));
          rest.swap(left);
          d = s_.checker.check(comp);
        }
        std::sort(comp.begin(), comp.end());
        place_component(comp, d);
      }
    }
    if (touched_mark_.size() < s_.parts.size()) touched_mark_.resize(s_.parts.size(), 0);
  }

  //! One edge-connected component of a neighbour's remaining faces, just checked.
  void place_component(const std::vector<index_t>& comp, Bimonotone_region_defect d) {
    const bool monotone = d == Bimonotone_region_defect::none;
    if (!monotone && d != Bimonotone_region_defect::row_not_one_segment &&
        d != Bimonotone_region_defect::column_not_one_segment)
      throw Error("improve_partition_configuration: the remaining faces of a partition (face " +
                  std::to_string(comp.front()) + ") do not develop into a grid: " + to_string(d));
    s_.adopt_development(comp);
    if (monotone && stays_whole(comp)) {
      s_.new_part(comp);
      return;
    }
    // QRG (3.5) on the component's own grid: its faces are glued along every grid
    // adjacency (it is part of a partition), the other cells of the box are barriers.
    const index_t W = s_.checker.width(), H = s_.checker.height();
    const bool along_i = W >= H;
    const index_t nu = along_i ? W : H, nw = along_i ? H : W;
    const std::size_t n = std::size_t(nu) * std::size_t(nw);
    std::vector<index_t> face(n, null_index), label;
    for (index_t f : comp) {
      const index_t u = along_i ? s_.fi[f] : s_.fj[f], w = along_i ? s_.fj[f] : s_.fi[f];
      face[std::size_t(w) * nu + u] = f;
    }
    std::vector<char> free_u(n, 0), free_w(n, 0);
    for (index_t w = 0; w < nw; ++w)
      for (index_t u = 0; u < nu; ++u) {
        const std::size_t c = std::size_t(w) * nu + u;
        if (face[c] == null_index) continue;
        free_u[c] = u + 1 < nu && face[c + 1] != null_index;
        free_w[c] = w + 1 < nw && face[c + nu] != null_index;
      }
    std::vector<index_t> order_face(n);
    for (std::size_t c = 0; c < n; ++c) order_face[c] = face[c] != null_index ? face[c] : s_.t.num_faces() + index_t(c);
    Qrg_options qo;
    qo.shape = s_.o.shape;
    std::mt19937 rng(1);  // unused: the seed choice is the smallest face
    Qrg_patch_grower<Traits> grower(qo, s_.traits, rng);
    grower.grow(nu, nw, order_face, free_u, free_w, 0, label);
    std::vector<std::pair<index_t, index_t>> by_label;
    for (std::size_t c = 0; c < n; ++c)
      if (face[c] != null_index) by_label.emplace_back(label[c], face[c]);
    std::sort(by_label.begin(), by_label.end());
    for (std::size_t k = 0; k < by_label.size();) {
      std::vector<index_t> piece;
      const index_t l = by_label[k].first;
      for (; k < by_label.size() && by_label[k].first == l; ++k) piece.push_back(by_label[k].second);
      s_.new_part(std::move(piece));
    }
  }

  Pci_partitions<Traits>& s_;
  Pci_region_grid grid_;
  std::vector<index_t> touched_;
  std::vector<char> touched_mark_;
  std::vector<Pci_cell> across_, run_, low_;
  std::vector<index_t> rest_, row_lo_, row_hi_, row_n_, col_lo_, col_hi_, col_n_;
};

}  // namespace internal
}  // namespace quadpart

#endif
