//! \file layout/internal/develop_patch.h
//! Machinery of `compute_patch_layout`: flood fill, grid development of one patch,
//! annulus splitting. Plain arrays, reused from patch to patch.
#ifndef QUADPART_LAYOUT_INTERNAL_DEVELOP_PATCH_H
#define QUADPART_LAYOUT_INTERNAL_DEVELOP_PATCH_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace quadpart {
struct Patch;

namespace internal {

class Patch_developer {
public:
  Patch_developer(const Quad_mesh& m, const std::vector<std::uint8_t>& patch_boundary)
      : t_(m.topology), pb_(patch_boundary), cell_(t_.num_faces()), mark_(t_.num_vertices()) {}

  //! Flood fill across non-boundary edges, laying each group out on the grid while it
  //! grows: group g is `faces(g)`, groups numbered by their smallest face, which comes
  //! first. One breadth-first pass over the faces, no allocation per group.
  void flood_fill() {
    static constexpr int di[4] = {0, 1, 0, -1}, dj[4] = {-1, 0, 1, 0};
    const index_t nf = t_.num_faces();
    ++stamp_;
    order_.clear();
    begin_.assign(1, 0);
    box_.clear();
    consistent_.clear();
    crossings_.clear();
    for (index_t s = 0; s < nf; ++s) {
      if (cell_[s].stamp == stamp_) continue;
      cell_[s] = {0, 0, stamp_, 0};
      const std::size_t first = order_.size();
      order_.push_back(s);
      std::array<index_t, 4> box{{0, 0, 0, 0}}; // imin, imax, jmin, jmax
      bool ok = true;
      std::int64_t crossings = 0;
      for (std::size_t q = first; q < order_.size(); ++q) {
        const index_t f = order_[q];
        const Face_cell c = cell_[f];
        for (int side = 0; side < 4; ++side) {
          const index_t h = 4 * f + ((c.k + side) & 3);
          if (pb_[t_.edge(h)]) continue;
          ++crossings;
          const index_t tw = t_.twin(h), g = tw >> 2;
          // The neighbour sees this face on its opposite side (side + 2).
          const int k0 = static_cast<int>((tw - ((side + 2) & 3)) & 3);
          const index_t gi = c.i + di[side], gj = c.j + dj[side];
          Face_cell& n = cell_[g];
          if (n.stamp != stamp_) {
            n = {gi, gj, stamp_, k0};
            order_.push_back(g);
            box[0] = std::min(box[0], gi); box[1] = std::max(box[1], gi);
            box[2] = std::min(box[2], gj); box[3] = std::max(box[3], gj);
          } else if (n.i != gi || n.j != gj || n.k != k0) {
            ok = false; // wraps around: an annulus, or worse
          }
        }
      }
      begin_.push_back(static_cast<index_t>(order_.size()));
      box_.push_back(box);
      consistent_.push_back(ok);
      crossings_.push_back(crossings);
    }
  }

  std::size_t num_groups() const { return box_.size(); }
  //! The faces of group g, its smallest face first.
  std::vector<index_t> faces(std::size_t g) const {
    return std::vector<index_t>(order_.begin() + begin_[g], order_.begin() + begin_[g + 1]);
  }
  index_t first_face(std::size_t g) const { return order_[begin_[g]]; }

  //! Whether group g is a structured disk (Patch_layout_checks::structured_disks);
  //! when it is, its grid is kept for `fill_patch`.
  bool develop(std::size_t g) {
    group_ = g;
    if (!consistent_[g]) return false;
    const index_t* fb = order_.data() + begin_[g];
    const index_t* fe = order_.data() + begin_[g + 1];
    imin_ = box_[g][0];
    jmin_ = box_[g][2];
    a_ = box_[g][1] - imin_ + 1;
    b_ = box_[g][3] - jmin_ + 1;
    const std::int64_t a = a_, b = b_;
    if (a * b != fe - fb) return false;
    // Every crossing of a non-boundary edge joins grid neighbours (checked while
    // filling), and a face has one side towards each neighbour: so all grid neighbours
    // share a non-boundary edge (no slit) exactly when there are as many crossings as
    // ordered neighbour pairs.
    if (crossings_[g] != 2 * ((a - 1) * b + a * (b - 1))) return false;
    if ((a + 1) * (b + 1) > std::int64_t(std::numeric_limits<std::uint32_t>::max())) return false;
    grid_f_.assign(static_cast<std::size_t>(a * b), null_index);
    grid_v_.assign(static_cast<std::size_t>((a + 1) * (b + 1)), null_index);
    ++vround_;
    static constexpr int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
    for (const index_t* it = fb; it != fe; ++it) {
      const index_t f = *it;
      const Face_cell& c = cell_[f];
      const index_t i = c.i - imin_, j = c.j - jmin_;
      index_t& slot = grid_f_[static_cast<std::size_t>(j) * a_ + i];
      if (slot != null_index) return false;
      slot = f;
      for (int corner = 0; corner < 4; ++corner) {
        const index_t v = t_.face_vertex(f, (c.k + corner) & 3);
        const auto pos = static_cast<std::uint32_t>((j + cj[corner]) * (a_ + 1) + i + ci[corner]);
        if (grid_v_[pos] == null_index) {
          // Distinct grid points must be distinct vertices (else the patch is no disk).
          if (mark_[v].stamp == vround_ && mark_[v].pos != pos) return false;
          mark_[v] = {vround_, pos};
          grid_v_[pos] = v;
        } else if (grid_v_[pos] != v) {
          return false;
        }
      }
    }
    for (index_t j = 1; j < b_; ++j)
      for (index_t i = 1; i < a_; ++i) {
        const index_t v = grid_v_[static_cast<std::size_t>(j) * (a_ + 1) + i];
        if (t_.is_boundary_vertex(v) || t_.valence(v) != 4) return false;
      }
    return true;
  }

  //! After a successful `develop`: the patch's grid and the per-face indices.
  template <typename PatchT>
  void fill_patch(PatchT& p, std::vector<index_t>& face_i, std::vector<index_t>& face_j,
                  std::vector<std::uint8_t>& face_frame) const {
    p.structured = true;
    p.a = a_;
    p.b = b_;
    p.faces = grid_f_;
    p.vertices = grid_v_;
    const index_t w = a_ + 1;
    p.corners = {grid_v_[0], grid_v_[a_], grid_v_[static_cast<std::size_t>(b_) * w + a_],
                 grid_v_[static_cast<std::size_t>(b_) * w]};
    for (index_t k = begin_[group_]; k < begin_[group_ + 1]; ++k) {
      const index_t f = order_[k];
      face_i[f] = cell_[f].i - imin_;
      face_j[f] = cell_[f].j - jmin_;
      face_frame[f] = static_cast<std::uint8_t>(cell_[f].k);
    }
  }

  //! Thesis 3.3: an annulus patch (two boundary loops, Euler characteristic 0, interior
  //! vertices regular) is cut into two disks by two straight lines of interior edges
  //! across it, starting from vertices half the first loop apart. Marks the cut edges
  //! in `pb` (the same array the developer reads) and returns true on success.
  bool split_annulus(std::size_t group, std::vector<std::uint8_t>& pb) {
    const std::vector<index_t> faces = this->faces(group);
    // Boundary halfedges of the patch (inside its faces), their loops, interior vertices.
    std::vector<index_t> bh;
    for (index_t f : faces)
      for (int k = 0; k < 4; ++k)
        if (pb_[t_.edge(4 * f + k)]) bh.push_back(4 * f + k);
    std::sort(bh.begin(), bh.end());
    std::vector<std::vector<index_t>> loops;
    std::vector<int> loop_of(bh.size(), -1);
    auto index_of = [&](index_t h) { return static_cast<std::size_t>(std::lower_bound(bh.begin(), bh.end(), h) - bh.begin()); };
    for (std::size_t s = 0; s < bh.size(); ++s) {
      if (loop_of[s] >= 0) continue;
      std::vector<index_t> loop;
      for (std::size_t c = s; loop_of[c] < 0; c = index_of(next_boundary(bh[c]))) {
        loop_of[c] = static_cast<int>(loops.size());
        loop.push_back(bh[c]);
      }
      loops.push_back(std::move(loop));
    }
    if (loops.size() != 2) return false;
    // Vertices on the patch boundary: marked with their loop (1 or 2).
    ++vround_;
    const unsigned mark = vround_;
    for (int l = 0; l < 2; ++l)
      for (index_t h : loops[l]) {
        index_t v = t_.target(h);
        if (mark_[v].stamp == mark && mark_[v].pos != std::uint32_t(l + 1)) return false; // loops touch
        mark_[v] = {mark, std::uint32_t(l + 1)};
      }
    std::int64_t interior = 0;
    for (index_t f : faces)
      for (int k = 0; k < 4; ++k) {
        index_t v = t_.face_vertex(f, k);
        if (mark_[v].stamp != mark) {
          if (t_.is_boundary_vertex(v) || t_.valence(v) != 4) return false;
          mark_[v] = {mark, 0};
          ++interior;
        }
      }
    // Euler characteristic of the patch cut along its boundary: V - E + F = 0.
    const std::int64_t B = static_cast<std::int64_t>(bh.size()), F = static_cast<std::int64_t>(faces.size());
    if (2 * interior + B - 2 * F != 0) return false;

    const std::vector<index_t>& l1 = loops[0];
    const std::size_t n1 = l1.size();
    std::vector<index_t> cut1, cut2;
    for (std::size_t p1 = 0; p1 < n1; ++p1) {
      if (!cut_line(l1[p1], cut1)) continue;
      for (std::size_t off = 0; off < n1; ++off) {
        // Try n1/2, then n1/2 + 1, n1/2 - 1, ... away from the first cut.
        std::size_t d = n1 / 2 + ((off & 1) ? (off + 1) / 2 : n1 - off / 2);
        std::size_t p2 = (p1 + d) % n1;
        if (p2 == p1 || !cut_line(l1[p2], cut2)) continue;
        bool disjoint = true;
        for (index_t e : cut2)
          if (std::find(cut1.begin(), cut1.end(), e) != cut1.end()) disjoint = false;
        if (!disjoint || !cuts_apart(cut1, cut2)) continue;
        for (index_t e : cut1) pb[e] = 1;
        for (index_t e : cut2) pb[e] = 1;
        return true;
      }
      return false;
    }
    return false;
  }

private:
  //! The boundary halfedge of the same patch that follows h (inside-patch halfedges).
  index_t next_boundary(index_t h) const {
    index_t g = t_.next(h);
    while (!pb_[t_.edge(g)]) g = t_.next(t_.twin(g));
    return g;
  }

  //! A straight line of interior edges from target(h) (a boundary vertex of loop 1 with
  //! two patch faces) to a vertex of loop 2. Vertex marks: pos 0 interior, 1, 2 loop.
  bool cut_line(index_t h, std::vector<index_t>& edges) const {
    edges.clear();
    index_t cur = t_.next(h);
    if (pb_[t_.edge(cur)] || !pb_[t_.edge(t_.next(t_.twin(cur)))]) return false; // not a side vertex
    for (std::size_t steps = 0; steps <= cell_.size(); ++steps) {
      edges.push_back(t_.edge(cur));
      const index_t w = t_.target(cur);
      if (mark_[w].pos == 2) return true;
      if (mark_[w].pos == 1) return false;
      cur = t_.straight(cur);
      if (cur == null_index) return false;
    }
    return false;
  }

  //! The two cuts share no vertex.
  bool cuts_apart(const std::vector<index_t>& c1, const std::vector<index_t>& c2) const {
    for (index_t e1 : c1)
      for (int a = 0; a < 2; ++a)
        for (index_t e2 : c2)
          for (int b = 0; b < 2; ++b)
            if (t_.edge_vertex(e1, a) == t_.edge_vertex(e2, b)) return false;
    return true;
  }

  const Quad_topology& t_;
  const std::vector<std::uint8_t>& pb_;
  struct Face_cell {
    index_t i, j;        // grid index, before the shift by (imin_, jmin_)
    std::uint32_t stamp; // == stamp_ once reached by the current flood fill
    int k;               // frame k0
  };
  struct Vertex_mark {
    std::uint32_t stamp; // == vround_ for the patch being developed
    std::uint32_t pos;   // grid point; in split_annulus: 0 interior, 1 or 2 loop
  };
  std::vector<Face_cell> cell_;
  std::vector<Vertex_mark> mark_;
  std::vector<std::int64_t> crossings_;
  std::uint32_t stamp_ = 0, vround_ = 0;
  index_t imin_ = 0, jmin_ = 0;
  std::vector<index_t> order_, begin_;
  std::vector<std::array<index_t, 4>> box_;
  std::vector<char> consistent_;
  std::size_t group_ = 0;
  index_t a_ = 0, b_ = 0;
  std::vector<index_t> grid_f_, grid_v_;
};

} // namespace internal
} // namespace quadpart

#endif
