//! \file bimonotone/improve_partition_configuration.h
//! The partition configuration improvement (PCI) process (thesis 3.6.1 and 3.6.3,
//! Algorithm 2, read after its prose as doc/thesis_readings.md says): planar partitions are detected
//! and merged, then the partitions are grown, lowest energy E = F·A/N first, one
//! poly-chord at a time in their four directions, across partition boundaries (EMG
//! boundaries included) up to the feature curves, taking faces from their neighbours.
//!
//! 3.6.1, planar merge: a partition is planar when all its face normals differ from the
//! normal of a reference face by less than T_Γ0 (traits `is_planar`; the thesis picks the
//! face at random, the default traits take the smallest face). Two neighbouring planar
//! partitions whose normals (traits `partition_normal`) differ by less than T_Γ0 are
//! merged, in the order of their ids, until no pair merges, but only when no feature edge
//! separates them and their union is a bi-monotone region (`Bimonotone_region_checker`)
//! that is planar itself and, by default, meets the shape control (see below); otherwise
//! the pair stays apart (the thesis does not say what happens to a union that is not
//! bi-monotone: keeping both partitions keeps every check).
//!
//! 3.6.3, partition growing: the unprocessed partition R of lowest energy (traits
//! `partition_energy`; ties: smallest face) is grown. R's grid develops into Z² across the
//! partition boundaries. For each side s_k of R not processed yet, the side poly-chord ch_k
//! is R's outermost row (or column) there, one segment [a, b] since R is bi-monotone; the
//! general neighbour poly-chord nch_k is the line of faces across it, split where a face is
//! across a feature-curve edge, at the mesh boundary, processed, already in R or would make
//! R's development inconsistent, and between two faces that are not glued along their
//! common edge or are separated by a feature edge (at an extraordinary vertex on the seam
//! the faces across do not glue: this is the split of "mesh regularity", and it keeps every
//! extraordinary vertex out of R's inside). A piece starting at a = LB (R's lowest index
//! along the side) is extended below a, one that ends at b = UB above b (the LB/UB rule of
//! 3.5, which keeps R bi-monotone), while ζ allows it; the longest piece with ζ ≤ P_β is
//! nch_k. A side without such a piece is set processed. Of the remaining sides the one whose
//! nch_k has the lowest un-flatness S_k (mean F of its faces; ties: side order −j, +i, +j,
//! −i) is grown by nch_k, whose faces leave their partitions. When all four sides are
//! processed, R and its faces are processed and never change again. Each neighbour that
//! lost faces is split into bi-monotone partitions: its remaining faces into
//! edge-connected components, each kept whole when it is bi-monotone (and, by default,
//! respects P_β, see `Pci_neighbour_split`), otherwise cut by QRG (3.5) on its own grid.
//! The energies of the new partitions are computed and the next R is the lowest again
//! ("sort G by energy E").
//!
//! Shape control of a union (`Pci_merge_shape::shape_control`): 3.6.3 lists the constraints
//! "the PCI process takes into account" (bi-monotonicity, mesh regularity, and shape control
//! "as with the QRG process", where ζ ≤ P_β holds between successive poly-chords). A merged
//! region is read as grown poly-chord by poly-chord: its rows, or its columns, taken in
//! order, have successive lengths with ζ ≤ P_β (each pair read in one direction or the
//! other, as `Pci_neighbour_split::shape_control`). With P_β = 0 a union must have equal
//! rows or equal columns; the larger P_β, the more unions qualify and the fewer partitions
//! remain (3.7: smaller P_β gives more quad-like partitions, "but their number increases").
//!
//! Absorption (`Pci_absorption::whole_neighbours`, after the growing): two neighbouring
//! partitions are merged when no feature-curve (or screened) edge lies between them and
//! their union is a bi-monotone region (`Bimonotone_region_checker`: one grid, no slit, no
//! extraordinary vertex inside) that meets the shape control. Pairs are taken smallest
//! first (by the smaller, then the larger face count, then ids), until no pair merges.
//!
//! Deviations and choices:
//! - The shape control on the planar merge (default; a reading): 3.6.1 alone says two
//!   planar neighbours "are merged". Without it (`Pci_merge_shape::bimonotone_only`, the
//!   earlier behaviour) P_β barely changes the count on CAD-like meshes, whose partitions
//!   are mostly bounded by feature curves and merged by the P_β-independent planar merge
//!   (issue 7: fandisk_pmp 24/24/24/25 partitions at P_β = 0/0.2/0.4/0.6; with it and
//!   the absorption 33/30/26/23).
//! - Absorption (default; `Pci_absorption::off` is the thesis): 3.6.3 sets a grown
//!   partition "processed" and never changes it again, so a neighbour grown later (or a
//!   remnant a grown partition has shrunk to a few faces) cannot grow into it even when
//!   the two would make one admissible partition; the thesis' Fig. 3.8 shows such
//!   neighbours "disappear". Absorption completes that: it merges pairs whose union meets
//!   the constraints 3.6.3 names for a grown partition (bi-monotone, no extraordinary
//!   vertex and no feature-curve edge inside, shape control), so P_β decides how far it
//!   goes. When it ends, no two neighbours with such a union remain.
//! - By default (`Pci_neighbour_policy::keep_whole`) a poly-chord is added only when each
//!   neighbour it takes faces from loses all of them or keeps one partition that needs no
//!   split; otherwise the side is processed, as at a feature curve. The number of
//!   partitions then never rises; with the thesis' policy (`split`) it does on some inputs
//!   (a box without feature edges: 6 EMG patches become 10 partitions at P_β = 0.2,
//!   test_pci.cpp), which goes against the aim of 3.6 ("large partitions").
//! - R's own bi-monotonicity is never violated: an extension enters only rows (columns) R
//!   has not entered (LB/UB), so the thesis' "split its last-added poly-chord" never has to
//!   happen; faces that would break it are not added.
//! - Neighbours are split after R is complete, not after each poly-chord: R's growth does
//!   not depend on how the unprocessed faces are grouped, so the result is the same.
//! - Termination: every step adds faces to R or closes a side; the number of steps is
//!   bounded by 6·#faces + 16 and exceeding it throws `Error` (it cannot happen).
//!
//! \code
//!   quadpart::Bimonotone_layout pci =
//!       quadpart::improve_partition_configuration(m, qrg, face_nonflatness, face_normals);
//! \endcode
#ifndef QUADPART_BIMONOTONE_IMPROVE_PARTITION_CONFIGURATION_H
#define QUADPART_BIMONOTONE_IMPROVE_PARTITION_CONFIGURATION_H

#include <quadpart/bimonotone/bimonotone_layout.h>
#include <quadpart/bimonotone/bimonotone_region_traits.h>
#include <quadpart/bimonotone/internal/pci_state.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/quadrivial_region_growing.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! When a neighbour that lost faces to a grown partition is re-partitioned (3.6.3).
enum class Pci_neighbour_split {
  //! When its remaining faces are not one bi-monotone region, or when their shape breaks
  //! the shape control: no two successive rows and no two successive columns satisfy
  //! ζ ≤ P_β throughout (3.6.3 "Shape control ... as with the QRG process"). The default:
  //! with P_β = 0 every partition stays a rectangle of equal rows.
  shape_control,
  //! Only when its remaining faces are not one bi-monotone region (the thesis' words for
  //! "Bi-monotonicity" alone).
  bimonotone_only
};

//! What a growing step may do to the neighbours it takes faces from (3.6.3).
enum class Pci_neighbour_policy {
  //! A poly-chord is added only when every neighbour it takes faces from loses all of
  //! them or keeps the rest as one partition (one bi-monotone region that, per
  //! `Pci_neighbour_split`, needs no split); otherwise the side is processed. The number
  //! of partitions then never rises (the thesis only observes that it "is seen to
  //! decrease"). The default; a deviation.
  keep_whole,
  //! The thesis: any poly-chord is added, and neighbours made non-monotone are split
  //! into bi-monotone partitions (by QRG, 3.5); the number of partitions may rise.
  split
};

//! Whether a merge of two partitions in PCI (3.6.1 planar merge) needs the shape control.
enum class Pci_merge_shape {
  //! The union's rows or its columns, in order, have successive lengths with ζ ≤ P_β
  //! (3.6.3: the PCI process takes shape control into account "as with the QRG process").
  //! The default; a reading (3.6.1 itself names no shape condition).
  shape_control,
  //! A bi-monotone union suffices (3.6.1's words plus the bi-monotone check); P_β plays
  //! no part in the planar merge.
  bimonotone_only
};

//! Whether whole neighbouring partitions are merged after the growing of 3.6.3.
enum class Pci_absorption {
  //! The thesis: a processed partition never changes again, so it keeps a neighbour beside
  //! it even when the two would make one admissible partition.
  off,
  //! After the growing, two neighbours with no feature-curve edge between them merge when
  //! their union is bi-monotone (one grid, no slit, no extraordinary vertex inside) and
  //! meets the shape control ζ ≤ P_β (as `Pci_merge_shape::shape_control`); smallest pairs
  //! first. Thesis Fig. 3.8: grown-over neighbours "disappear". The default; a deviation.
  whole_neighbours
};

//! Parameters of PCI (doc/decisions.md keys `shape` = P_β, `planarity` = T_Γ0).
struct Partition_configuration_options {
  double shape = 0.2;        //!< P_β ≥ 0 (3.5, 3.6.3; ζ ≤ P_β)
  double planarity = 0.001;  //!< T_Γ0 ≥ 0 (3.6.1)
  bool merge_planar = true;  //!< 3.6.1 merging (off: only `planar` flags are set)
  bool grow = true;          //!< 3.6.3 partition growing (off: only 3.6.1)
  Pci_neighbour_policy neighbour_policy = Pci_neighbour_policy::keep_whole;
  Pci_neighbour_split neighbour_split = Pci_neighbour_split::shape_control;
  Pci_merge_shape planar_merge_shape = Pci_merge_shape::shape_control;  //!< 3.6.1 merge condition
  Pci_absorption absorption = Pci_absorption::whole_neighbours;         //!< after 3.6.3 (needs `grow`)
};

namespace internal {

template <class Traits>
class Pci_improver {
public:
  Pci_improver(const Quad_mesh& m, const Bimonotone_layout& in, const std::vector<double>& nonflatness,
               const std::vector<Vec3>& normals, const Partition_configuration_options& o, const Traits& traits)
      : t_(m.topology), in_(in), F_(nonflatness), n_(normals), o_(o), traits_(traits), checker_(m.topology),
        grid_(m.topology) {}

  //! Runs 3.6.1 and 3.6.3 (with the absorption); returns a partition label per face.
  std::vector<index_t> run() {
    load();
    if (o_.merge_planar) merge_planar();
    if (o_.grow) {
      grow_all();
      if (o_.absorption == Pci_absorption::whole_neighbours) absorb();
    }
    return part_;
  }

private:
  struct Part {
    std::vector<index_t> faces;  // exact except for a neighbour while R grows (see part_)
    bool alive = true, processed = false;
    double energy = 0;
    index_t min_face = 0;
  };

  // --- input ---------------------------------------------------------------------------
  void load() {
    const index_t nf = t_.num_faces();
    part_.assign(nf, null_index);
    fi_.assign(nf, 0);
    fj_.assign(nf, 0);
    fk_.assign(nf, 0);
    for (std::size_t p = 0; p < in_.partitions.size(); ++p) {
      const Bimonotone_partition& bp = in_.partitions[p];
      if (bp.faces.empty())
        throw Invalid_input("improve_partition_configuration: partition " + std::to_string(p) + " has no face");
      if (bp.face_i.size() != bp.faces.size() || bp.face_j.size() != bp.faces.size() ||
          bp.face_frame.size() != bp.faces.size())
        throw Invalid_input("improve_partition_configuration: partition " + std::to_string(p) + " (face " +
                            std::to_string(bp.faces.front()) + ") has grid arrays of the wrong size");
      Part q;
      for (std::size_t k = 0; k < bp.faces.size(); ++k) {
        const index_t f = bp.faces[k];
        if (f < 0 || f >= nf || part_[f] != null_index)
          throw Invalid_input("improve_partition_configuration: face " + std::to_string(f) + " of partition " +
                              std::to_string(p) + " is not a face of the mesh or lies in two partitions");
        if (bp.face_i[k] == null_index || bp.face_j[k] == null_index)
          throw Invalid_input("improve_partition_configuration: partition " + std::to_string(p) + " (face " +
                              std::to_string(f) + ") has no grid: it is not a bi-monotone region");
        part_[f] = static_cast<index_t>(p);
        fi_[f] = bp.face_i[k];
        fj_[f] = bp.face_j[k];
        fk_[f] = bp.face_frame[k];
        q.faces.push_back(f);
      }
      parts_.push_back(std::move(q));
    }
    for (index_t f = 0; f < nf; ++f)
      if (part_[f] == null_index)
        throw Invalid_input("improve_partition_configuration: face " + std::to_string(f) + " is in no partition");
    for (Part& q : parts_) finish(q);
  }

  void finish(Part& q) {
    std::sort(q.faces.begin(), q.faces.end());
    q.min_face = q.faces.front();
    index_t imin = fi_[q.min_face], imax = imin, jmin = fj_[q.min_face], jmax = jmin;
    double sum = 0;
    for (index_t f : q.faces) {
      imin = std::min(imin, fi_[f]); imax = std::max(imax, fi_[f]);
      jmin = std::min(jmin, fj_[f]); jmax = std::max(jmax, fj_[f]);
      sum += F_[f];
    }
    const std::size_t w = std::size_t(imax - imin + 1), h = std::size_t(jmax - jmin + 1);
    q.energy = traits_.partition_energy(sum / double(q.faces.size()), std::max(w, h), std::min(w, h), q.faces.size());
  }

  index_t new_part(std::vector<index_t> faces) {
    Part q;
    q.faces = std::move(faces);
    const index_t id = static_cast<index_t>(parts_.size());
    for (index_t f : q.faces) part_[f] = id;
    finish(q);
    parts_.push_back(std::move(q));
    return id;
  }

  //! Adopts the development of the faces last checked by `checker_` as their grid.
  void adopt_development(const std::vector<index_t>& faces) {
    for (index_t f : faces) {
      fi_[f] = checker_.face_i(f);
      fj_[f] = checker_.face_j(f);
      fk_[f] = static_cast<std::uint8_t>(checker_.face_frame(f));
    }
  }

  bool is_feature(index_t h) const { return in_.edge_is_feature[t_.edge(h)] != 0; }

  // --- 3.6.1 -----------------------------------------------------------------------------
  void merge_planar() {
    std::vector<char> planar(parts_.size());
    std::vector<Vec3> normal(parts_.size());
    for (std::size_t p = 0; p < parts_.size(); ++p) {
      planar[p] = traits_.is_planar(n_, parts_[p].faces, o_.planarity);
      normal[p] = traits_.partition_normal(n_, parts_[p].faces);
    }
    std::set<std::pair<index_t, index_t>> tried;  // ids are never reused, so a pair once refused stays refused
    for (bool changed = true; changed;) {
      changed = false;
      std::vector<std::pair<index_t, index_t>> pairs;
      std::set<std::pair<index_t, index_t>> separated;  // by a feature edge
      for (index_t e = 0; e < t_.num_edges(); ++e) {
        if (t_.is_boundary_edge(e)) continue;
        const index_t h = t_.edge_halfedge(e);
        index_t a = part_[t_.face(h)], b = part_[t_.face(t_.twin(h))];
        if (a == b || !planar[a] || !planar[b]) continue;
        if (a > b) std::swap(a, b);
        if (in_.edge_is_feature[e]) separated.emplace(a, b);
        pairs.emplace_back(a, b);
      }
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      for (const auto& ab : pairs) {
        const index_t a = ab.first, b = ab.second;
        if (!parts_[a].alive || !parts_[b].alive || separated.count(ab) || tried.count(ab)) continue;
        if (!(traits_.normal_difference(normal[a], normal[b]) < o_.planarity)) {
          tried.insert(ab);
          continue;
        }
        std::vector<index_t> u = parts_[a].faces;
        u.insert(u.end(), parts_[b].faces.begin(), parts_[b].faces.end());
        if (checker_.check(u) != Bimonotone_region_defect::none ||
            (o_.planar_merge_shape == Pci_merge_shape::shape_control && !union_shape_ok(u)) ||
            !traits_.is_planar(n_, u, o_.planarity)) {
          tried.insert(ab);
          continue;
        }
        adopt_development(u);
        parts_[a].alive = parts_[b].alive = false;
        const index_t c = new_part(std::move(u));
        planar.push_back(1);
        normal.push_back(traits_.partition_normal(n_, parts_[c].faces));
        changed = true;
      }
    }
  }

  // --- 3.6.3 -----------------------------------------------------------------------------
  void grow_all() {
    // Per grown R: one step per poly-chord added (≥ 1 face each, and a face joins a grown R
    // once), at most four sides closed by the neighbour policy, and the final step; at most
    // one R per face.
    const std::int64_t bound = 6 * std::int64_t(t_.num_faces()) + 16;
    std::int64_t steps = 0;
    touched_mark_.assign(parts_.size(), 0);
    for (;;) {
      index_t R = null_index;
      for (std::size_t p = 0; p < parts_.size(); ++p) {
        const Part& q = parts_[p];
        if (!q.alive || q.processed) continue;
        if (R == null_index || q.energy < parts_[R].energy ||
            (q.energy == parts_[R].energy && q.min_face < parts_[R].min_face))
          R = static_cast<index_t>(p);
      }
      if (R == null_index) break;
      grow(R, steps, bound);
      parts_[R].processed = true;
      split_touched();
    }
  }

  bool takeable(index_t f, index_t R) const {
    const index_t p = part_[f];
    return p != R && !parts_[p].processed;
  }

  void grow(index_t R, std::int64_t& steps, std::int64_t bound) {
    grid_.clear();
    for (index_t f : parts_[R].faces) grid_.add(Pci_cell{f, fi_[f], fj_[f], fk_[f]});
    bool closed[4] = {false, false, false, false};
    std::vector<Pci_cell> chord[4];
    for (;;) {
      if (++steps > bound)
        throw Error("improve_partition_configuration: more than " + std::to_string(bound) +
                    " growing steps (growing partition of face " + std::to_string(parts_[R].min_face) +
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
        for (const Pci_cell& c : chord[s]) S += F_[c.f];
        S /= double(chord[s].size());
        if (best < 0 || S < best_S) {
          best = s;
          best_S = S;
        }
      }
      if (best < 0) break;
      if (o_.neighbour_policy == Pci_neighbour_policy::keep_whole && !neighbours_stay_whole(R, chord[best])) {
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
      from.push_back(part_[c.f]);
      part_[c.f] = R;  // provisionally, restored below
    }
    bool inside = false;
    for (std::size_t k = 0; k < chord.size() && !inside; ++k)
      for (int corner = 0; corner < 4 && !inside; ++corner) {
        const index_t v = t_.face_vertex(chord[k].f, corner);
        if (!t_.is_extraordinary(v)) continue;
        bool all = true;
        const index_t start = t_.vertex_halfedge(v);
        index_t o = start;
        do {
          const index_t g = t_.face(o);
          if (g != null_index && part_[g] != R) all = false;
          o = t_.rotate_ccw(o);
        } while (all && o != start);
        inside = all;
      }
    for (std::size_t k = 0; k < chord.size(); ++k) part_[chord[k].f] = from[k];
    return inside;
  }

  //! `Pci_neighbour_policy::keep_whole`: every partition that `chord` takes faces from
  //! loses all of them or keeps one region that `place_component` would not split.
  bool neighbours_stay_whole(index_t R, const std::vector<Pci_cell>& chord) {
    std::vector<index_t> from;
    for (const Pci_cell& c : chord) {
      from.push_back(part_[c.f]);
      part_[c.f] = R;  // provisionally, restored below
    }
    std::vector<index_t> owners = from;
    std::sort(owners.begin(), owners.end());
    owners.erase(std::unique(owners.begin(), owners.end()), owners.end());
    bool ok = true;
    for (index_t N : owners) {
      rest_.clear();
      for (index_t f : parts_[N].faces)
        if (part_[f] == N) rest_.push_back(f);
      if (!rest_.empty() && !stays_whole(rest_)) {
        ok = false;
        break;
      }
    }
    for (std::size_t k = 0; k < chord.size(); ++k) part_[chord[k].f] = from[k];
    return ok;
  }

  //! Whether the remaining faces of a partition, in its own grid (fi_, fj_), are one
  //! region that needs no split: every row and every column one segment, the rows
  //! contiguous and successive rows overlapping (so edge-connected), and, with
  //! `Pci_neighbour_split::shape_control`, the shape control. A subset of a partition's
  //! grid develops consistently and has no slit and no extraordinary vertex inside, so
  //! this is the bi-monotone check of make_bimonotone_layout.h for such a subset, in
  //! O(#faces + width + height).
  bool stays_whole(const std::vector<index_t>& faces) {
    index_t imin = fi_[faces.front()], imax = imin, jmin = fj_[faces.front()], jmax = jmin;
    for (index_t f : faces) {
      imin = std::min(imin, fi_[f]); imax = std::max(imax, fi_[f]);
      jmin = std::min(jmin, fj_[f]); jmax = std::max(jmax, fj_[f]);
    }
    const std::size_t W = std::size_t(imax - imin + 1), H = std::size_t(jmax - jmin + 1);
    const index_t big = std::numeric_limits<index_t>::max();
    row_lo_.assign(H, big); row_hi_.assign(H, -1); row_n_.assign(H, 0);
    col_lo_.assign(W, big); col_hi_.assign(W, -1); col_n_.assign(W, 0);
    for (index_t f : faces) {
      const index_t i = fi_[f] - imin, j = fj_[f] - jmin;
      row_lo_[j] = std::min(row_lo_[j], i); row_hi_[j] = std::max(row_hi_[j], i); ++row_n_[j];
      col_lo_[i] = std::min(col_lo_[i], j); col_hi_[i] = std::max(col_hi_[i], j); ++col_n_[i];
    }
    for (std::size_t j = 0; j < H; ++j) {
      if (row_n_[j] == 0 || row_hi_[j] - row_lo_[j] + 1 != row_n_[j]) return false;
      if (j > 0 && (row_lo_[j] > row_hi_[j - 1] || row_lo_[j - 1] > row_hi_[j])) return false;
    }
    for (std::size_t i = 0; i < W; ++i)
      if (col_n_[i] == 0 || col_hi_[i] - col_lo_[i] + 1 != col_n_[i]) return false;
    return o_.neighbour_split != Pci_neighbour_split::shape_control || lines_ok(row_n_) || lines_ok(col_n_);
  }

  //! Successive line lengths all satisfy ζ ≤ P_β, read in one direction or the other.
  bool lines_ok(const std::vector<index_t>& len) const {
    for (std::size_t k = 1; k < len.size(); ++k) {
      const index_t p = len[k - 1], q = len[k];
      if (!(traits_.shape_value(0, p - 1, 0, q - 1) <= o_.shape) && !(traits_.shape_value(0, q - 1, 0, p - 1) <= o_.shape))
        return false;
    }
    return true;
  }

  void take(index_t R, const Pci_cell& c) {
    const index_t old = part_[c.f];
    if (static_cast<std::size_t>(old) >= touched_mark_.size()) touched_mark_.resize(parts_.size(), 0);
    if (!touched_mark_[old]) {
      touched_mark_[old] = 1;
      touched_.push_back(old);
    }
    part_[c.f] = R;
    fi_[c.f] = c.i;
    fj_[c.f] = c.j;
    fk_[c.f] = static_cast<std::uint8_t>(c.k);
    parts_[R].faces.push_back(c.f);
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
      const Pci_cell base{f, i, j, fk_[f]};
      if (is_feature(4 * f + ((base.k + s) & 3))) continue;
      const Pci_cell c = pci_across(t_, base, s);
      if (c.f == null_index || !takeable(c.f, R)) continue;
      across_[std::size_t(x - a)] = c;
    }
    auto glued = [&](const Pci_cell& from, const Pci_cell& to, int side) {
      if (is_feature(4 * from.f + ((from.k + side) & 3))) return false;
      const Pci_cell n = pci_across(t_, from, side);
      return n.f == to.f && n.k == to.k;
    };
    // An extension face next to `from` on `side`, or f == null_index.
    auto extension = [&](const Pci_cell& from, int side) {
      Pci_cell c;
      if (is_feature(4 * from.f + ((from.k + side) & 3))) return c;
      c = pci_across(t_, from, side);
      if (c.f != null_index && (!takeable(c.f, R) || !grid_.consistent(c))) c.f = null_index;
      return c;
    };
    auto allowed = [&](index_t c0, index_t d0) {
      return d0 - c0 + 1 <= len || traits_.shape_value(a, b, c0, d0) <= o_.shape;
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
      if (!(traits_.shape_value(a, b, c0, d0) <= o_.shape)) continue;
      if (d0 - c0 + 1 > best_len) {
        best_len = d0 - c0 + 1;
        out.assign(low_.rbegin(), low_.rend());
        out.insert(out.end(), run_.begin(), run_.end());
      }
    }
  }

  //! The shape control of a union just checked (bi-monotone) by `checker_`: its rows, or
  //! its columns, in order, satisfy ζ ≤ P_β between successive lengths (`lines_ok`).
  bool union_shape_ok(const std::vector<index_t>& u) {
    row_n_.assign(std::size_t(checker_.height()), 0);
    col_n_.assign(std::size_t(checker_.width()), 0);
    for (index_t f : u) {
      ++row_n_[std::size_t(checker_.face_j(f))];
      ++col_n_[std::size_t(checker_.face_i(f))];
    }
    return lines_ok(row_n_) || lines_ok(col_n_);
  }

  // --- absorption (after 3.6.3; `Pci_absorption::whole_neighbours`) ----------------------
  void absorb() {
    // The edges between two partitions: merges only remove such edges, never add any.
    std::vector<index_t> seams;
    for (index_t e = 0; e < t_.num_edges(); ++e) {
      if (t_.is_boundary_edge(e)) continue;
      const index_t h = t_.edge_halfedge(e);
      if (part_[t_.face(h)] != part_[t_.face(t_.twin(h))]) seams.push_back(e);
    }
    std::set<std::pair<index_t, index_t>> tried;  // ids are never reused
    std::vector<std::pair<index_t, index_t>> pairs, separated;
    for (bool changed = true; changed;) {
      changed = false;
      pairs.clear();
      separated.clear();
      std::size_t kept = 0;
      for (index_t e : seams) {
        const index_t h = t_.edge_halfedge(e);
        index_t a = part_[t_.face(h)], b = part_[t_.face(t_.twin(h))];
        if (a == b) continue;
        seams[kept++] = e;
        if (a > b) std::swap(a, b);
        (in_.edge_is_feature[e] ? separated : pairs).emplace_back(a, b);
      }
      seams.resize(kept);
      std::sort(separated.begin(), separated.end());
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      // Smallest pairs first: remnants go before large partitions meet.
      auto key = [&](const std::pair<index_t, index_t>& p) {
        const std::size_t x = parts_[p.first].faces.size(), y = parts_[p.second].faces.size();
        return std::make_pair(std::min(x, y), std::max(x, y));
      };
      std::stable_sort(pairs.begin(), pairs.end(), [&](const auto& x, const auto& y) { return key(x) < key(y); });
      for (const auto& ab : pairs) {
        const index_t a = ab.first, b = ab.second;
        if (!parts_[a].alive || !parts_[b].alive || tried.count(ab)) continue;
        tried.insert(ab);
        if (std::binary_search(separated.begin(), separated.end(), ab)) continue;  // a feature edge between
        std::vector<index_t> u = parts_[a].faces;
        u.insert(u.end(), parts_[b].faces.begin(), parts_[b].faces.end());
        if (checker_.check(u) != Bimonotone_region_defect::none || !union_shape_ok(u)) continue;
        adopt_development(u);
        parts_[a].alive = parts_[b].alive = false;
        const index_t c = new_part(std::move(u));
        parts_[c].processed = true;
        changed = true;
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
      for (index_t f : parts_[N].faces)
        if (part_[f] == N) rest.push_back(f);
      parts_[N].alive = false;
      parts_[N].faces.clear();
      if (rest.empty()) continue;
      if (stays_whole(rest)) {  // always so with Pci_neighbour_policy::keep_whole
        new_part(std::move(rest));
        continue;
      }
      while (!rest.empty()) {
        Bimonotone_region_defect d = checker_.check(rest);
        std::vector<index_t> comp;
        if (checker_.reached_faces().size() == rest.size()) {
          comp.swap(rest);
        } else {
          comp = checker_.reached_faces();
          std::sort(comp.begin(), comp.end());
          std::vector<index_t> left;
          std::set_difference(rest.begin(), rest.end(), comp.begin(), comp.end(), std::back_inserter(left));
          rest.swap(left);
          d = checker_.check(comp);
        }
        std::sort(comp.begin(), comp.end());
        place_component(comp, d);
      }
    }
    if (touched_mark_.size() < parts_.size()) touched_mark_.resize(parts_.size(), 0);
  }

  //! One edge-connected component of a neighbour's remaining faces, just checked.
  void place_component(const std::vector<index_t>& comp, Bimonotone_region_defect d) {
    const bool monotone = d == Bimonotone_region_defect::none;
    if (!monotone && d != Bimonotone_region_defect::row_not_one_segment &&
        d != Bimonotone_region_defect::column_not_one_segment)
      throw Error("improve_partition_configuration: the remaining faces of a partition (face " +
                  std::to_string(comp.front()) + ") do not develop into a grid: " + to_string(d));
    adopt_development(comp);
    if (monotone && stays_whole(comp)) {
      new_part(comp);
      return;
    }
    // QRG (3.5) on the component's own grid: its faces are glued along every grid
    // adjacency (it is part of a partition), the other cells of the box are barriers.
    const index_t W = checker_.width(), H = checker_.height();
    const bool along_i = W >= H;
    const index_t nu = along_i ? W : H, nw = along_i ? H : W;
    const std::size_t n = std::size_t(nu) * std::size_t(nw);
    std::vector<index_t> face(n, null_index), label;
    for (index_t f : comp) {
      const index_t u = along_i ? fi_[f] : fj_[f], w = along_i ? fj_[f] : fi_[f];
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
    for (std::size_t c = 0; c < n; ++c) order_face[c] = face[c] != null_index ? face[c] : t_.num_faces() + index_t(c);
    Qrg_options qo;
    qo.shape = o_.shape;
    std::mt19937 rng(1);  // unused: the seed choice is the smallest face
    Qrg_patch_grower<Traits> grower(qo, traits_, rng);
    grower.grow(nu, nw, order_face, free_u, free_w, 0, label);
    std::vector<std::pair<index_t, index_t>> by_label;
    for (std::size_t c = 0; c < n; ++c)
      if (face[c] != null_index) by_label.emplace_back(label[c], face[c]);
    std::sort(by_label.begin(), by_label.end());
    for (std::size_t k = 0; k < by_label.size();) {
      std::vector<index_t> piece;
      const index_t l = by_label[k].first;
      for (; k < by_label.size() && by_label[k].first == l; ++k) piece.push_back(by_label[k].second);
      new_part(std::move(piece));
    }
  }

  const Quad_topology& t_;
  const Bimonotone_layout& in_;
  const std::vector<double>& F_;
  const std::vector<Vec3>& n_;
  const Partition_configuration_options& o_;
  const Traits& traits_;
  Bimonotone_region_checker checker_;
  Pci_region_grid grid_;
  std::vector<Part> parts_;
  std::vector<index_t> part_, fi_, fj_;
  std::vector<std::uint8_t> fk_;
  std::vector<index_t> touched_;
  std::vector<char> touched_mark_;
  std::vector<Pci_cell> across_, run_, low_;
  std::vector<index_t> rest_, row_lo_, row_hi_, row_n_, col_lo_, col_hi_, col_n_;
};

}  // namespace internal

//! PCI (thesis 3.6.1, 3.6.3; see the file comment) on the layout `qrg` (QRG's partitions
//! after the screening of 3.6.2): `qrg.edge_is_feature` holds the feature-curve edges,
//! which no partition may contain. Returns the improved layout (`make_bimonotone_layout`,
//! partitions numbered by their smallest face, the same `edge_is_feature`), with
//! `Bimonotone_partition::planar` set by the traits' `is_planar` with T_Γ0. When
//! `qrg.checks.all()` holds, so does the result's; the number of partitions usually falls.
//! \param face_nonflatness F_i per face (traits `face_nonflatness`)
//! \param face_normals unit normal per face (traits `face_normals`; zero where undefined)
//! \tparam Traits a model of `BimonotoneRegionTraits`
//! \throws Invalid_parameter for arrays of the wrong size or P_β, T_Γ0 negative or NaN;
//!         Invalid_input when a partition of `qrg` has no grid (not a bi-monotone region)
//!         or a face is in no partition
template <class Traits = Bimonotone_region_traits>
Bimonotone_layout improve_partition_configuration(const Quad_mesh& m, const Bimonotone_layout& qrg,
                                                  const std::vector<double>& face_nonflatness,
                                                  const std::vector<Vec3>& face_normals,
                                                  const Partition_configuration_options& o = {},
                                                  const Traits& traits = Traits()) {
  static_assert(check_bimonotone_region_traits<Traits>(), "Traits must model BimonotoneRegionTraits");
  const Quad_topology& t = m.topology;
  const std::size_t nf = std::size_t(t.num_faces()), ne = std::size_t(t.num_edges());
  if (qrg.face_partition.size() != nf)
    throw Invalid_parameter("improve_partition_configuration: the layout has " +
                            std::to_string(qrg.face_partition.size()) + " faces, the mesh " + std::to_string(nf));
  if (qrg.edge_is_feature.size() != ne)
    throw Invalid_parameter("improve_partition_configuration: edge_is_feature has " +
                            std::to_string(qrg.edge_is_feature.size()) + " entries for " + std::to_string(ne) + " edges");
  if (face_nonflatness.size() != nf || face_normals.size() != nf)
    throw Invalid_parameter("improve_partition_configuration: face_nonflatness and face_normals need " +
                            std::to_string(nf) + " entries, got " + std::to_string(face_nonflatness.size()) + " and " +
                            std::to_string(face_normals.size()));
  if (!(o.shape >= 0.0))
    throw Invalid_parameter("shape (P_beta) must be non-negative, got " + std::to_string(o.shape));
  if (!(o.planarity >= 0.0) || !std::isfinite(o.planarity))
    throw Invalid_parameter("planarity (T_Gamma0) must be a non-negative number, got " + std::to_string(o.planarity));
  internal::Pci_improver<Traits> improver(m, qrg, face_nonflatness, face_normals, o, traits);
  Bimonotone_layout L = make_bimonotone_layout(m, improver.run(), qrg.edge_is_feature);
  for (Bimonotone_partition& p : L.partitions) p.planar = traits.is_planar(face_normals, p.faces, o.planarity);
  return L;
}

}  // namespace quadpart

#endif
