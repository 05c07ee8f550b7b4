//! \file bimonotone/make_bimonotone_layout.h
//! The bi-monotone check of a face set (thesis 3.1: "monotone in both the column and the
//! row directions"; 3.6.3 "Mesh regularity") and the builder of a `Bimonotone_layout` from
//! a face labelling.
//!
//! A face set R is *bi-monotone* here when
//! 1. it is edge-connected (through edges with a face of R on both sides);
//! 2. it develops consistently into Z²: a breadth-first development from its smallest face,
//!    with frame 0 at cell (0, 0), across the edges inside R (the same rule as
//!    layout/internal/develop_patch.h uses for patches) reaches no face with two different
//!    cells or frames, puts no two faces into one cell, and maps distinct grid points to
//!    distinct vertices and each grid point to one vertex;
//! 3. it has no slit: faces in grid-adjacent cells share their mesh edge (e.g. 4 of the
//!    5 faces around a valence-5 vertex develop into a 2×2 square whose last two faces do
//!    not share an edge);
//! 4. no extraordinary vertex has all its faces in R (3.6.3, "Mesh regularity");
//! 5. every row (cells of one j) and every column (cells of one i) is one segment (3.1).
//! Such a set is a disk (an hv-convex polyomino glued along all its inner edges).
//!
//! \code
//!   quadpart::Bimonotone_layout L = quadpart::make_bimonotone_layout(m, labels, feature_edges);
//!   if (!L.checks.all()) { ... }
//!   bool ok = quadpart::is_bimonotone_region(m, faces);   // inside growing algorithms
//! \endcode
#ifndef QUADPART_BIMONOTONE_MAKE_BIMONOTONE_LAYOUT_H
#define QUADPART_BIMONOTONE_MAKE_BIMONOTONE_LAYOUT_H

#include <quadpart/exceptions.h>
#include <quadpart/layout/region_layout.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace quadpart {

//! The first condition a face set fails (in the order of the file comment), or `none`.
enum class Bimonotone_region_defect {
  none,
  empty,                          //!< no face
  disconnected,                   //!< 1. not edge-connected
  inconsistent_development,       //!< 2. a face reached with two different cells or frames
  shared_cell,                    //!< 2. two faces in one cell
  row_not_one_segment,            //!< 5. some row has two or more segments
  column_not_one_segment,         //!< 5. some column has two or more segments
  slit,                           //!< 3. grid-adjacent faces that do not share their edge
  pinched_vertex,                 //!< 2. one vertex at two grid points, or two at one
  interior_extraordinary_vertex   //!< 4. an extraordinary vertex with all its faces inside
};

//! A short English name of a defect, for messages.
inline const char* to_string(Bimonotone_region_defect d) {
  switch (d) {
    case Bimonotone_region_defect::none: return "none";
    case Bimonotone_region_defect::empty: return "empty";
    case Bimonotone_region_defect::disconnected: return "not edge-connected";
    case Bimonotone_region_defect::inconsistent_development: return "inconsistent grid development";
    case Bimonotone_region_defect::shared_cell: return "two faces in one grid cell";
    case Bimonotone_region_defect::row_not_one_segment: return "a row with more than one segment";
    case Bimonotone_region_defect::column_not_one_segment: return "a column with more than one segment";
    case Bimonotone_region_defect::slit: return "grid neighbours not sharing their edge (slit)";
    case Bimonotone_region_defect::pinched_vertex: return "a vertex at two grid points";
    case Bimonotone_region_defect::interior_extraordinary_vertex: return "an extraordinary vertex inside";
  }
  return "?";
}

//! The bi-monotone check with reusable scratch arrays: each call costs O(n log n) for
//! n faces, independent of the mesh size (after the O(#faces + #vertices) construction).
//! Use one per thread inside growing algorithms (QRG, PCI).
class Bimonotone_region_checker {
public:
  explicit Bimonotone_region_checker(const Quad_topology& t)
      : t_(&t), member_(t.num_faces(), 0), reached_(t.num_faces(), 0), cell_(t.num_faces()),
        vstamp_(t.num_vertices(), 0), vpos_(t.num_vertices(), 0) {}

  //! Checks the face set `faces` (ids in [0, #faces); repeated ids count once).
  //! After the call, `face_i(f)`, `face_j(f)`, `face_frame(f)` hold the development of
  //! every face reached from the smallest one (shifted so that i and j start at 0), and
  //! `width()`, `height()` its extent; `reached(f)` tells which faces were reached.
  //! \throws Invalid_parameter for a face id out of range
  Bimonotone_region_defect check(const index_t* faces, std::size_t n) {
    const index_t nf = t_->num_faces();
    next_round();
    order_.clear();
    width_ = height_ = 0;
    if (n == 0) return Bimonotone_region_defect::empty;
    index_t seed = nf;
    std::size_t distinct = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const index_t f = faces[k];
      if (f < 0 || f >= nf)
        throw Invalid_parameter("bi-monotone check: face " + std::to_string(f) + " is not a face of the mesh (" +
                                std::to_string(nf) + " faces)");
      if (member_[f] == round_) continue;
      member_[f] = round_;
      ++distinct;
      seed = std::min(seed, f);
    }
    // 1.-2. Breadth-first development (layout/internal/develop_patch.h's rule).
    static constexpr int di[4] = {0, 1, 0, -1}, dj[4] = {-1, 0, 1, 0};
    bool consistent = true;
    std::int64_t crossings = 0;
    cell_[seed] = {0, 0, 0};
    reached_[seed] = round_;
    order_.push_back(seed);
    index_t imin = 0, jmin = 0, imax = 0, jmax = 0;
    for (std::size_t q = 0; q < order_.size(); ++q) {
      const index_t f = order_[q];
      const Cell c = cell_[f];
      for (int side = 0; side < 4; ++side) {
        const index_t tw = t_->twin(4 * f + ((c.k + side) & 3));
        if (t_->is_boundary_halfedge(tw)) continue;
        const index_t g = tw >> 2;
        if (member_[g] != round_) continue;
        ++crossings;
        const int k0 = static_cast<int>((tw - ((side + 2) & 3)) & 3);
        const index_t gi = c.i + di[side], gj = c.j + dj[side];
        if (reached_[g] != round_) {
          reached_[g] = round_;
          cell_[g] = {gi, gj, k0};
          order_.push_back(g);
          imin = std::min(imin, gi); imax = std::max(imax, gi);
          jmin = std::min(jmin, gj); jmax = std::max(jmax, gj);
        } else if (cell_[g].i != gi || cell_[g].j != gj || cell_[g].k != k0) {
          consistent = false;
        }
      }
    }
    for (index_t f : order_) {
      cell_[f].i -= imin;
      cell_[f].j -= jmin;
    }
    width_ = imax - imin + 1;
    height_ = jmax - jmin + 1;
    if (order_.size() != distinct) return Bimonotone_region_defect::disconnected;
    if (!consistent) return Bimonotone_region_defect::inconsistent_development;

    // 2., 5. Cells sorted by rows, then by columns.
    const std::size_t m = order_.size();
    keys_.resize(m);
    for (std::size_t k = 0; k < m; ++k) keys_[k] = {cell_[order_[k]].j, cell_[order_[k]].i};
    std::sort(keys_.begin(), keys_.end());
    std::int64_t grid_pairs = 0;
    for (std::size_t k = 1; k < m; ++k) {
      if (keys_[k] == keys_[k - 1]) return Bimonotone_region_defect::shared_cell;
      if (keys_[k].first == keys_[k - 1].first) {
        if (keys_[k].second != keys_[k - 1].second + 1) return Bimonotone_region_defect::row_not_one_segment;
        ++grid_pairs;
      }
    }
    for (std::size_t k = 0; k < m; ++k) std::swap(keys_[k].first, keys_[k].second);
    std::sort(keys_.begin(), keys_.end());
    for (std::size_t k = 1; k < m; ++k)
      if (keys_[k].first == keys_[k - 1].first) {
        if (keys_[k].second != keys_[k - 1].second + 1) return Bimonotone_region_defect::column_not_one_segment;
        ++grid_pairs;
      }
    // 3. Every crossing joins grid neighbours (consistency) and each (face, side) pair
    // is one crossing at most: all grid neighbours are glued exactly when there are
    // twice as many crossings as grid-adjacent pairs.
    if (crossings != 2 * grid_pairs) return Bimonotone_region_defect::slit;

    // 2. Grid points <-> vertices, one to one.
    static constexpr int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
    const std::int64_t row = std::int64_t(width_) + 1;
    points_.clear();
    for (index_t f : order_) {
      const Cell& c = cell_[f];
      for (int corner = 0; corner < 4; ++corner) {
        const index_t v = t_->face_vertex(f, (c.k + corner) & 3);
        const std::int64_t pos = (std::int64_t(c.j) + cj[corner]) * row + c.i + ci[corner];
        if (vstamp_[v] == round_) {
          if (vpos_[v] != pos) return Bimonotone_region_defect::pinched_vertex;
          continue;
        }
        vstamp_[v] = round_;
        vpos_[v] = pos;
        points_.emplace_back(pos, v);
      }
    }
    std::sort(points_.begin(), points_.end());
    for (std::size_t k = 1; k < points_.size(); ++k)
      if (points_[k].first == points_[k - 1].first) return Bimonotone_region_defect::pinched_vertex;

    // 4. Extraordinary vertices with all their faces inside.
    for (const auto& pv : points_) {
      const index_t v = pv.second;
      if (!t_->is_extraordinary(v)) continue;
      const index_t start = t_->vertex_halfedge(v);
      bool all_inside = true;
      index_t o = start;
      do {
        const index_t g = t_->face(o);
        if (g != null_index && member_[g] != round_) {
          all_inside = false;
          break;
        }
        o = t_->rotate_ccw(o);
      } while (o != start);
      if (all_inside) return Bimonotone_region_defect::interior_extraordinary_vertex;
    }
    return Bimonotone_region_defect::none;
  }

  Bimonotone_region_defect check(const std::vector<index_t>& faces) { return check(faces.data(), faces.size()); }
  bool operator()(const std::vector<index_t>& faces) { return check(faces) == Bimonotone_region_defect::none; }

  //! Development of the last checked set (valid for faces with `reached(f)`).
  bool reached(index_t f) const { return reached_[f] == round_; }
  index_t face_i(index_t f) const { return cell_[f].i; }
  index_t face_j(index_t f) const { return cell_[f].j; }
  int face_frame(index_t f) const { return cell_[f].k; }
  index_t width() const { return width_; }
  index_t height() const { return height_; }
  //! The faces reached, in breadth-first order from the smallest.
  const std::vector<index_t>& reached_faces() const { return order_; }

private:
  void next_round() {
    if (++round_ == 0) {  // wrapped: forget every old stamp
      std::fill(member_.begin(), member_.end(), 0u);
      std::fill(reached_.begin(), reached_.end(), 0u);
      std::fill(vstamp_.begin(), vstamp_.end(), 0u);
      round_ = 1;
    }
  }

  struct Cell {
    index_t i, j;
    int k;
  };
  const Quad_topology* t_;
  std::uint32_t round_ = 0;
  std::vector<std::uint32_t> member_, reached_;
  std::vector<Cell> cell_;
  std::vector<std::uint32_t> vstamp_;
  std::vector<std::int64_t> vpos_;
  std::vector<index_t> order_;
  std::vector<std::pair<index_t, index_t>> keys_;
  std::vector<std::pair<std::int64_t, index_t>> points_;
  index_t width_ = 0, height_ = 0;
};

//! The first condition of the file comment that `faces` fails (`none` when bi-monotone).
//! Allocates O(#faces + #vertices) scratch; inside loops use `Bimonotone_region_checker`.
inline Bimonotone_region_defect check_bimonotone_region(const Quad_mesh& m, const std::vector<index_t>& faces) {
  Bimonotone_region_checker c(m.topology);
  return c.check(faces);
}

//! The check of one face set, for use inside growing algorithms (QRG, PCI): true when the
//! faces are edge-connected, develop consistently (no face reached with two different
//! cells/frames, no two faces in one cell), grid-adjacent faces share their mesh edge (no
//! slits), no extraordinary vertex has all its faces in the set, and every row and every
//! column is one segment. An empty set is not a region (false).
//! \throws Invalid_parameter for a face id out of range
inline bool is_bimonotone_region(const Quad_mesh& m, const std::vector<index_t>& faces) {
  return check_bimonotone_region(m, faces) == Bimonotone_region_defect::none;
}

namespace internal {

//! Corner vertices of a developed partition: the grid points where its boundary turns,
//! i.e. where one or three of the four surrounding cells belong to it, or two diagonal
//! ones; sorted by grid point (j, then i). Faces not developed (i = null_index) are
//! skipped.
inline std::vector<index_t> partition_corners(const Quad_topology& t, const Patch_layout& L, const Patch& P) {
  static constexpr int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
  const std::int64_t row = std::int64_t(P.a) + 2;  // grid points (−1 … a) × (−1 … b), shifted by one
  auto cell_key = [&](std::int64_t i, std::int64_t j) { return (j + 1) * row + (i + 1); };
  std::vector<std::int64_t> cells;
  std::vector<std::pair<std::int64_t, index_t>> points;  // (key of the grid point, vertex)
  for (index_t f : P.faces) {
    if (L.face_i[f] == null_index) continue;
    const std::int64_t i = L.face_i[f], j = L.face_j[f];
    cells.push_back(cell_key(i, j));
    for (int c = 0; c < 4; ++c)
      points.emplace_back(cell_key(i + ci[c], j + cj[c]), t.origin(t.face_halfedge(f, (L.face_frame[f] + c) % 4)));
  }
  std::sort(cells.begin(), cells.end());
  // The vertex a grid point gets is that of the last face listed there (all agree in a
  // bi-monotone partition).
  std::stable_sort(points.begin(), points.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  auto in = [&](std::int64_t key) { return std::binary_search(cells.begin(), cells.end(), key); };
  std::vector<index_t> corners;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k + 1 < points.size() && points[k + 1].first == points[k].first) continue;
    const std::int64_t key = points[k].first;  // grid point (i, j): cells (i−1, j−1), (i, j−1), (i−1, j), (i, j)
    const bool a = in(key - row - 1), b = in(key - row), c = in(key - 1), d = in(key);
    const int n = a + b + c + d;
    if (n == 1 || n == 3 || (n == 2 && a == d)) corners.push_back(points[k].second);
  }
  return corners;
}

} // namespace internal

//! Develops each partition of a face labelling into its own grid (breadth-first from its
//! smallest face with frame 0 across edges whose two faces have the same label, as
//! layout/internal/develop_patch.h does for patches), fills `edge_is_patch_boundary`,
//! copies `edge_is_feature`, and evaluates the checks.
//!
//! Partitions are renumbered by their smallest face (the label values only group faces);
//! `Bimonotone_partition::planar` is left false (thesis 3.6.1 sets it, in PCI).
//! `checks.bimonotone` holds when every partition passes conditions 1., 2., 3. and 5. of
//! the file comment; `checks.no_interior_extraordinary_vertex` when no extraordinary
//! vertex has all its faces in one partition; `checks.no_feature_edge_inside` when no
//! feature edge has the same partition on both sides. A partition that fails keeps the
//! development its breadth-first pass gave (faces not reached from its smallest face get
//! `null_index` as i and j, and come last in `faces`).
//! Never throws for a labelling that fails a check: the checks say so.
//! \param face_patch one label ≥ 0 per face
//! \param edge_is_feature one flag per edge (Quad_topology edge ids)
//! \throws Invalid_parameter for wrong array sizes or a negative label (naming the face)
inline Bimonotone_layout make_bimonotone_layout(const Quad_mesh& m, std::vector<index_t> face_patch,
                                                std::vector<std::uint8_t> edge_is_feature) {
  const Quad_topology& t = m.topology;
  const index_t nf = t.num_faces(), ne = t.num_edges();
  if (face_patch.size() != std::size_t(nf))
    throw Invalid_parameter("make_bimonotone_layout: face_patch has " + std::to_string(face_patch.size()) +
                            " entries for " + std::to_string(nf) + " faces");
  if (edge_is_feature.size() != std::size_t(ne))
    throw Invalid_parameter("make_bimonotone_layout: edge_is_feature has " + std::to_string(edge_is_feature.size()) +
                            " entries for " + std::to_string(ne) + " edges");
  std::vector<std::pair<index_t, index_t>> by_label(nf);
  for (index_t f = 0; f < nf; ++f) {
    if (face_patch[f] < 0)
      throw Invalid_parameter("make_bimonotone_layout: face " + std::to_string(f) + " has the negative label " +
                              std::to_string(face_patch[f]));
    by_label[f] = {face_patch[f], f};
  }
  std::sort(by_label.begin(), by_label.end());
  // Groups in label order, each with its faces ascending; then ordered by smallest face.
  std::vector<std::size_t> begin;
  for (std::size_t k = 0; k < by_label.size(); ++k)
    if (k == 0 || by_label[k].first != by_label[k - 1].first) begin.push_back(k);
  begin.push_back(by_label.size());
  std::vector<std::size_t> groups(begin.size() - 1);
  for (std::size_t g = 0; g < groups.size(); ++g) groups[g] = g;
  std::sort(groups.begin(), groups.end(),
            [&](std::size_t a, std::size_t b) { return by_label[begin[a]].second < by_label[begin[b]].second; });

  Bimonotone_layout L;
  L.kind = Layout_kind::bimonotone_partitions;
  L.face_patch.assign(nf, null_index);
  L.face_i.assign(nf, null_index);
  L.face_j.assign(nf, null_index);
  L.face_frame.assign(nf, 0);
  L.patches.resize(groups.size());
  Bimonotone_region_checker checker(t);
  std::vector<index_t> faces;
  std::vector<std::tuple<index_t, index_t, index_t>> sorted;  // (j, i, face)
  for (std::size_t p = 0; p < groups.size(); ++p) {
    const std::size_t g = groups[p];
    faces.clear();
    for (std::size_t k = begin[g]; k < begin[g + 1]; ++k) faces.push_back(by_label[k].second);
    const Bimonotone_region_defect d = checker.check(faces);
    if (d != Bimonotone_region_defect::none && d != Bimonotone_region_defect::interior_extraordinary_vertex)
      L.checks.bimonotone = false;
    Bimonotone_partition& part = L.patches[p];
    part.component = t.face_component(faces.front());
    part.a = checker.width();
    part.b = checker.height();
    sorted.clear();
    const index_t big = std::numeric_limits<index_t>::max();
    for (index_t f : faces) {
      L.face_patch[f] = static_cast<index_t>(p);
      if (checker.reached(f)) sorted.emplace_back(checker.face_j(f), checker.face_i(f), f);
      else sorted.emplace_back(big, big, f);
    }
    std::sort(sorted.begin(), sorted.end());
    part.faces.reserve(sorted.size());
    for (const auto& s : sorted) {
      const index_t f = std::get<2>(s);
      part.faces.push_back(f);
      if (!checker.reached(f)) continue;
      L.face_i[f] = checker.face_i(f);
      L.face_j[f] = checker.face_j(f);
      L.face_frame[f] = static_cast<std::uint8_t>(checker.face_frame(f));
    }
    part.corners = internal::partition_corners(t, L, part);
  }

  L.edge_is_patch_boundary.assign(ne, 0);
  for (index_t e = 0; e < ne; ++e) {
    if (t.is_boundary_edge(e)) {
      L.edge_is_patch_boundary[e] = 1;
      continue;
    }
    const index_t h = t.edge_halfedge(e);
    const bool cut = L.face_patch[t.face(h)] != L.face_patch[t.face(t.twin(h))];
    L.edge_is_patch_boundary[e] = cut ? 1 : 0;
    if (!cut && edge_is_feature[e]) L.checks.no_feature_edge_inside = false;
  }
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (!t.is_extraordinary(v)) continue;
    const index_t start = t.vertex_halfedge(v);
    index_t part = null_index;
    bool one = true;
    index_t o = start;
    do {
      const index_t g = t.face(o);
      if (g != null_index) {
        if (part == null_index) part = L.face_patch[g];
        else if (L.face_patch[g] != part) one = false;
      }
      o = t.rotate_ccw(o);
    } while (one && o != start);
    if (one) L.checks.no_interior_extraordinary_vertex = false;
  }
  L.edge_is_feature = std::move(edge_is_feature);
  count_t_junctions(t, L);
  return L;
}

}  // namespace quadpart

#endif
