//! \file optimisation/internal/feature_curve_culprits.h
//! Where a layout traced with feature curves fails its checks, and which curves are next
//! to the failure (machinery of optimisation/trace_with_feature_curves.h).
//!
//! A failing region is a patch that is no structured disk, or the patches around a
//! vertex that fails a vertex check (an extraordinary vertex inside a patch, a vertex
//! with exactly one patch-boundary edge). The curves next to a region are those with an
//! edge on a face of it: on its boundary, or inside it (both sides in the region, a slit).
#ifndef QUADPART_OPTIMISATION_INTERNAL_FEATURE_CURVE_CULPRITS_H
#define QUADPART_OPTIMISATION_INTERNAL_FEATURE_CURVE_CULPRITS_H

#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace quadpart {
namespace internal {

//! Per failing region of `L`, the curve of largest index among those next to it
//! (`curve_of_edge[e]`: the curve that edge e lies on, or `null_index`); ascending, each
//! index once. Empty when `L` is valid or no failing region has a curve next to it.
//! Work proportional to the size of the failing patches plus O(V + H) for the vertex checks.
inline std::vector<index_t> failing_region_culprits(const Quad_topology& t, const Patch_layout& L,
                                                    const std::vector<index_t>& curve_of_edge) {
  std::vector<index_t> out;
  if (L.checks.all()) return out;
  std::vector<char> failing(L.patches.size(), 0);
  for (std::size_t p = 0; p < L.patches.size(); ++p)
    if (!L.patches[p].structured) failing[p] = 1;
  if (!L.checks.no_interior_extraordinary_vertex || !L.checks.no_dangling_track) {
    // The vertex checks of compute_patch_layout, with the patches around each failing vertex.
    std::vector<int> degree(t.num_vertices(), 0);
    for (index_t h = 0; h < t.num_halfedges(); ++h) degree[t.origin(h)] += L.edge_is_patch_boundary[t.edge(h)];
    for (index_t v = 0; v < t.num_vertices(); ++v) {
      if (t.is_isolated(v)) continue;
      if (!(degree[v] == 1 || (degree[v] == 0 && t.is_extraordinary(v)))) continue;
      index_t o = t.vertex_halfedge(v);
      for (int k = 0; k < t.valence(v); ++k, o = t.rotate_ccw(o))
        if (!t.is_boundary_halfedge(o)) failing[L.face_patch[t.face(o)]] = 1;
    }
  }
  for (std::size_t p = 0; p < L.patches.size(); ++p) {
    if (!failing[p]) continue;
    index_t last = null_index;
    for (index_t f : L.patches[p].faces)
      for (int k = 0; k < 4; ++k) {
        const index_t c = curve_of_edge[t.edge(4 * f + k)];
        if (c != null_index && (last == null_index || c > last)) last = c;
      }
    if (last != null_index) out.push_back(last);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace internal
} // namespace quadpart

#endif
