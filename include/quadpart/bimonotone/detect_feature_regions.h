//! \file bimonotone/detect_feature_regions.h
//! Feature-region detection inside the partitions of the extended motorcycle graph
//! (thesis 3.4.1, Fig. 3.5 (b)–(e)).
//!
//! In each EMG partition Q (a structured patch of `Patch_layout`, with its a×b grid):
//! 1. non-flat faces, F_i > T_Γ, are grouped into 8-connected non-flat regions by
//!    depth-first search over the grid of Q (8-neighbours are the grid cells around);
//! 2. each region's length and width are its numbers of faces along i and along j (see
//!    `Feature_extent`); the larger is the length, its direction the feature elongation
//!    direction (ties: along i);
//! 3. non-flat faces with no non-flat edge "in the feature elongation direction" are
//!    discarded. Our reading (Fig. 3.5 (b), green edges): a non-flat edge is an edge
//!    inside Q (not on its boundary) with ‖n_a − n_b‖ > T_Γ; it is "in the elongation
//!    direction" when it runs parallel to it, i.e. for a region elongated along i, one of
//!    the face's two i-edges (its sides at j and j+1). A crease along the elongation is
//!    made of such edges, so the faces along it stay and the faces that are non-flat only
//!    through their 8-neighbourhood go (the blue dots of Fig. 3.5 (b));
//! 4. what is left is split again into 8-connected regions, whose length, width and
//!    elongation are measured anew; those whose length exceeds T_φ are feature regions;
//! 5. holes are filled with the bi-monotone quasi-hull: every row's and every column's
//!    gap between its first and last face is filled, repeatedly until nothing changes.
//!    The fixpoint is the orthogonal-convex hull of the region inside Q (Q is a full
//!    grid, so it stays inside Q): the smallest superset with one segment per row and
//!    per column, hence of smallest area and perimeter among the bi-monotone regions
//!    enclosing it.
//!
//! The thesis computes F_i over N(q), "ignoring faces on the boundary of Q";
//! `face_nonflatness_in_patches` gives that reading (N(q) ∩ Q), geometry/face_nonflatness.h
//! the mesh-wide one (N(q) across partition boundaries). Either may be passed.
#ifndef QUADPART_BIMONOTONE_DETECT_FEATURE_REGIONS_H
#define QUADPART_BIMONOTONE_DETECT_FEATURE_REGIONS_H

#include <quadpart/bimonotone/internal/patch_grid.h>
#include <quadpart/exceptions.h>
#include <quadpart/geometry/edge_normal_differences.h>
#include <quadpart/geometry/face_nonflatness.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace quadpart {

//! How the length and width of a non-flat region are counted (thesis 3.4.1: "the
//! maximum number of non-flat faces in each u, v direction of the rectangular grid").
enum class Feature_extent {
  //! Number of grid columns (resp. rows) the region occupies: its extent along i (j).
  //! A region along a diagonal is long in both directions. The default.
  projection,
  //! Largest number of region faces in one row (resp. column).
  longest_run
};

//! How a feature curve that the search of thesis 3.4.2 cannot make bi-monotone is treated.
enum class Curve_monotonicity {
  //! The curve is dropped (the region yields no curve in that run): partitions split
  //! along it could not be bi-monotone (3.1). The default.
  reject,
  //! The curve is kept (the thesis' literal behaviour: the cost only penalises).
  keep
};

//! Thresholds of the feature detection (thesis 3.4; the parameter table (doc/manual.md)).
struct Feature_detection_options {
  double nonflatness = 0.2;            //!< T_Γ, 3.4.1 (key `nonflatness`)
  std::size_t feature_length = 6;      //!< T_φ, 3.4.1, faces (key `feature_length`)
  std::size_t feature_neighbours = 2;  //!< T_ρ, 3.4.2, edges (key `feature_neighbours`)
  //! How length and width are counted (3.4.1; the thesis' wording allows both readings).
  Feature_extent extent = Feature_extent::projection;
  //! What happens to a curve the search of 3.4.2 cannot make bi-monotone (the thesis
  //! keeps it: `Curve_monotonicity::keep`).
  Curve_monotonicity non_bimonotone_curves = Curve_monotonicity::reject;
};

//! A feature region (thesis 3.4.1).
struct Feature_region {
  index_t patch = null_index;         //!< EMG patch (Patch_layout patch id) it lies in
  std::vector<index_t> faces;         //!< sorted; the bi-monotone quasi-hull
  bool elongated_along_i = true;      //!< feature elongation direction in the patch grid
  //! Faces along / across the elongation (`Feature_extent`), measured before the hull.
  std::size_t length = 0, width = 0;
};

// ‖n_a − n_b‖ per edge: `edge_normal_differences` (geometry/edge_normal_differences.h).

//! F_i = max over N(q_i) ∩ Q of ‖n_i − n_j‖ (thesis 3.4.1 with N(q) taken inside the
//! EMG partition Q of q_i; faces of unstructured patches use the faces of their patch
//! sharing a vertex). Faces with undefined normal get and give 0, as in
//! geometry/face_nonflatness.h.
inline std::vector<double> face_nonflatness_in_patches(const Quad_mesh& m, const Patch_layout& emg,
                                                       const std::vector<Vec3>& normals) {
  const Quad_topology& t = m.topology;
  if (static_cast<index_t>(normals.size()) != t.num_faces() ||
      static_cast<index_t>(emg.face_patch.size()) != t.num_faces())
    throw Invalid_parameter("face_nonflatness_in_patches: per-face arrays do not match the mesh's " +
                            std::to_string(t.num_faces()) + " faces");
  return face_nonflatness_within(t, normals, [&emg](index_t f, index_t g) { return emg.face_patch[g] == emg.face_patch[f]; });
}

namespace internal {

inline void require_feature_inputs(const Quad_mesh& m, const Patch_layout& emg, const char* what,
                                   const std::vector<double>* per_face, const std::vector<const std::vector<double>*>& per_edge,
                                   const Feature_detection_options& o) {
  const Quad_topology& t = m.topology;
  if (static_cast<index_t>(emg.face_patch.size()) != t.num_faces() ||
      static_cast<index_t>(emg.edge_is_patch_boundary.size()) != t.num_edges())
    throw Invalid_parameter(std::string(what) + ": the EMG layout does not belong to this mesh");
  if (per_face && static_cast<index_t>(per_face->size()) != t.num_faces())
    throw Invalid_parameter(std::string(what) + ": " + std::to_string(per_face->size()) + " face values for " +
                            std::to_string(t.num_faces()) + " faces");
  for (const std::vector<double>* v : per_edge)
    if (static_cast<index_t>(v->size()) != t.num_edges())
      throw Invalid_parameter(std::string(what) + ": " + std::to_string(v->size()) + " edge values for " +
                              std::to_string(t.num_edges()) + " edges");
  if (!(o.nonflatness >= 0) || !std::isfinite(o.nonflatness))
    throw Invalid_parameter(std::string(what) + ": nonflatness (T_Γ) must be finite and >= 0, got " +
                            std::to_string(o.nonflatness));
}

//! 8-connected components (thesis 3.4.1, "δ-connectivity") of the cells with
//! `in[c] == 1` of an a×b grid, by depth-first search from the cells in (j, i) order.
//! Returns the components as lists of cell indices j·a + i, each sorted.
inline std::vector<std::vector<index_t>> eight_connected_regions(const std::vector<std::uint8_t>& in, index_t a,
                                                                 index_t b, std::vector<index_t>& stack,
                                                                 std::vector<std::uint8_t>& seen) {
  std::vector<std::vector<index_t>> out;
  seen.assign(in.size(), 0);
  for (index_t c0 = 0; c0 < a * b; ++c0) {
    if (!in[c0] || seen[c0]) continue;
    std::vector<index_t> comp;
    stack.assign(1, c0);
    seen[c0] = 1;
    while (!stack.empty()) {
      const index_t c = stack.back();
      stack.pop_back();
      comp.push_back(c);
      const index_t ci = c % a, cj = c / a;
      for (index_t dj = -1; dj <= 1; ++dj)
        for (index_t di = -1; di <= 1; ++di) {
          const index_t ni = ci + di, nj = cj + dj;
          if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= a || nj >= b) continue;
          const index_t n = nj * a + ni;
          if (in[n] && !seen[n]) { seen[n] = 1; stack.push_back(n); }
        }
    }
    std::sort(comp.begin(), comp.end());
    out.push_back(std::move(comp));
  }
  return out;
}

//! Faces along i and along j of a region (cells j·a + i), measured as `mode` says.
inline std::pair<std::size_t, std::size_t> region_extent(const std::vector<index_t>& cells, index_t a,
                                                         Feature_extent mode) {
  if (cells.empty()) return {0, 0};
  index_t imin = a, imax = -1, jmin = cells.front() / a, jmax = cells.back() / a;  // cells are sorted
  for (index_t c : cells) {
    imin = std::min(imin, c % a);
    imax = std::max(imax, c % a);
  }
  if (mode == Feature_extent::projection)
    return {std::size_t(imax - imin + 1), std::size_t(jmax - jmin + 1)};
  std::vector<std::size_t> per_row(jmax - jmin + 1, 0), per_col(imax - imin + 1, 0);
  for (index_t c : cells) { ++per_row[c / a - jmin]; ++per_col[c % a - imin]; }
  return {*std::max_element(per_row.begin(), per_row.end()), *std::max_element(per_col.begin(), per_col.end())};
}

//! Fills `mask` (cells j·a + i of an a×b grid) to its orthogonal-convex hull: every
//! row's and column's gap between its first and last cell, until a fixpoint.
inline void bimonotone_quasi_hull(std::vector<std::uint8_t>& mask, index_t a, index_t b) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (index_t j = 0; j < b; ++j) {
      index_t lo = -1, hi = -1;
      for (index_t i = 0; i < a; ++i)
        if (mask[j * a + i]) { if (lo < 0) lo = i; hi = i; }
      for (index_t i = lo + 1; lo >= 0 && i < hi; ++i)
        if (!mask[j * a + i]) { mask[j * a + i] = 1; changed = true; }
    }
    for (index_t i = 0; i < a; ++i) {
      index_t lo = -1, hi = -1;
      for (index_t j = 0; j < b; ++j)
        if (mask[j * a + i]) { if (lo < 0) lo = j; hi = j; }
      for (index_t j = lo + 1; lo >= 0 && j < hi; ++j)
        if (!mask[j * a + i]) { mask[j * a + i] = 1; changed = true; }
    }
  }
}

}  // namespace internal

//! The feature regions of every EMG partition (thesis 3.4.1; steps in the file comment),
//! ordered by patch, then by their first face in the patch's (j, i) order.
//! \param face_nonflatness F_i per face (`face_nonflatness_in_patches` or
//!        geometry/face_nonflatness.h)
//! \param edge_normal_difference ‖n_a − n_b‖ per edge (`edge_normal_differences`)
//! \throws Invalid_parameter for arrays of the wrong size or a bad T_Γ;
//!         Error when an EMG patch is not a structured disk (a bug of the caller)
inline std::vector<Feature_region> detect_feature_regions(const Quad_mesh& m, const Patch_layout& emg,
                                                          const std::vector<double>& face_nonflatness,
                                                          const std::vector<double>& edge_normal_difference,
                                                          const Feature_detection_options& o = {}) {
  const Quad_topology& t = m.topology;
  internal::require_feature_inputs(m, emg, "detect_feature_regions", &face_nonflatness, {&edge_normal_difference}, o);
  std::vector<Feature_region> regions;
  std::vector<index_t> stack;
  std::vector<std::uint8_t> seen, nonflat, kept, hull;
  for (index_t p = 0; p < static_cast<index_t>(emg.patches.size()); ++p) {
    const internal::Patch_grid g = internal::make_patch_grid(t, emg, p);
    const index_t a = g.a, b = g.b;
    auto nonflat_edge = [&](index_t e) {
      return !emg.edge_is_patch_boundary[e] && edge_normal_difference[e] > o.nonflatness;
    };
    // 1. non-flat faces and their 8-connected regions.
    nonflat.assign(std::size_t(a) * b, 0);
    for (index_t j = 0; j < b; ++j)
      for (index_t i = 0; i < a; ++i) nonflat[j * a + i] = face_nonflatness[g.face(i, j)] > o.nonflatness;
    kept.assign(nonflat.size(), 0);
    for (const std::vector<index_t>& region : internal::eight_connected_regions(nonflat, a, b, stack, seen)) {
      // 2. elongation, 3. discard faces without a non-flat edge parallel to it.
      const auto ext = internal::region_extent(region, a, o.extent);
      const bool along_i = ext.first >= ext.second;
      for (index_t c : region) {
        const index_t i = c % a, j = c / a;
        kept[c] = along_i ? (nonflat_edge(g.edge_along_i(i, j)) || nonflat_edge(g.edge_along_i(i, j + 1)))
                          : (nonflat_edge(g.edge_along_j(i, j)) || nonflat_edge(g.edge_along_j(i + 1, j)));
      }
    }
    // 4. split again (faces kept from different regions are never 8-adjacent: they were
    // in different 8-connected regions), keep the long ones.
    for (const std::vector<index_t>& sub : internal::eight_connected_regions(kept, a, b, stack, seen)) {
      const auto ext = internal::region_extent(sub, a, o.extent);
      const bool along_i = ext.first >= ext.second;
      const std::size_t length = along_i ? ext.first : ext.second, width = along_i ? ext.second : ext.first;
      if (length <= o.feature_length) continue;
      // 5. bi-monotone quasi-hull.
      hull.assign(nonflat.size(), 0);
      for (index_t c : sub) hull[c] = 1;
      internal::bimonotone_quasi_hull(hull, a, b);
      Feature_region r;
      r.patch = p;
      r.elongated_along_i = along_i;
      r.length = length;
      r.width = width;
      for (index_t c = 0; c < a * b; ++c)
        if (hull[c]) r.faces.push_back(g.face(c % a, c / a));
      std::sort(r.faces.begin(), r.faces.end());
      regions.push_back(std::move(r));
    }
  }
  return regions;
}

}  // namespace quadpart

#endif
