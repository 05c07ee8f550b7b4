//! \file layout/patch_layout.h
//! Patches from traced edges (thesis 3.3, 4.1): faces are flood-filled across the
//! edges that are not on the graph (boundary edges are graph edges); each patch gets
//! its 4 corners, its size a×b and the (i, j) of every face and vertex; annulus patches
//! are split into two disks (thesis 3.3, last paragraph of the proof); T-junctions are
//! counted and the layout is checked (structured disks, no extraordinary vertex inside
//! a patch, no dangling track). Regions that stay no structured disk are completed by
//! layout/complete_layout.h.
//!
//! The result is a `Patch_layout` of kind `Layout_kind::quad_patches`
//! (layout/region_layout.h, which states the grid convention). Patches are numbered by
//! their smallest face and each grid starts at its smallest face, so the layout depends
//! on the input's numbering only through that choice.
#ifndef QUADPART_LAYOUT_PATCH_LAYOUT_H
#define QUADPART_LAYOUT_PATCH_LAYOUT_H

#include <quadpart/exceptions.h>
#include <quadpart/layout/region_layout.h>
#include <quadpart/layout/internal/develop_patch.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace quadpart {

namespace internal {

//! One fill of `L` from the developer's groups (`dev.flood_fill()` done): patches, per-face
//! grid indices. With `split`, annuli are cut into two disks (thesis 3.3) and true is
//! returned when one was; `from_annulus` flags the faces of split annuli.
inline bool fill_layout(const Quad_topology& t, Patch_developer& dev, Patch_layout& L, std::vector<char>& from_annulus,
                        bool split) {
  const index_t nf = t.num_faces();
  L.patches.clear();
  L.checks.structured_disks = true;
  L.face_patch.assign(nf, null_index);
  L.face_i.assign(nf, null_index);
  L.face_j.assign(nf, null_index);
  L.face_frame.assign(nf, 0);
  bool did_split = false;
  for (std::size_t p = 0; p < dev.num_groups(); ++p) {
    Patch patch;
    const index_t first = dev.first_face(p);
    patch.component = t.face_component(first);
    patch.from_annulus = from_annulus[first] != 0;
    if (dev.develop(p)) {
      dev.fill_patch(patch, L.face_i, L.face_j, L.face_frame);
    } else {
      patch.faces = dev.faces(p);
      if (split && dev.split_annulus(p, L.edge_is_patch_boundary)) {
        ++L.annuli_split;
        did_split = true;
        for (index_t f : patch.faces) from_annulus[f] = 1;
      } else {
        L.checks.structured_disks = false;
      }
    }
    for (index_t f : patch.faces) L.face_patch[f] = static_cast<index_t>(p);
    L.patches.push_back(std::move(patch));
  }
  return did_split;
}

//! Vertex checks and T-junctions, from the number of patch-boundary edges at each vertex.
inline void count_layout_vertices(const Quad_topology& t, Patch_layout& L) {
  L.checks.no_interior_extraordinary_vertex = true;
  L.checks.no_dangling_track = true;
  const std::vector<int> degree = count_t_junctions(t, L);
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (t.is_isolated(v)) continue;
    if (degree[v] == 0 && t.is_extraordinary(v)) L.checks.no_interior_extraordinary_vertex = false;
    if (degree[v] == 1) L.checks.no_dangling_track = false;
  }
}

} // namespace internal

//! The layout of `m` cut along the edges flagged in `edge_on_graph` (per edge id; mesh
//! boundary edges count as graph edges whatever their flag). Regions that are no
//! structured disk even after the annulus split (a structured torus, the band around a
//! handle, ...) are reported by `checks.structured_disks`; layout/complete_layout.h cuts
//! them with extra paths.
inline Patch_layout compute_patch_layout(const Quad_mesh& m, const std::vector<std::uint8_t>& edge_on_graph) {
  const Quad_topology& t = m.topology;
  const index_t nf = t.num_faces(), ne = t.num_edges();
  if (static_cast<index_t>(edge_on_graph.size()) != ne)
    throw Invalid_parameter("edge_on_graph has " + std::to_string(edge_on_graph.size()) + " entries for " +
                            std::to_string(ne) + " edges");

  Patch_layout L;
  L.edge_is_patch_boundary.resize(ne);
  for (index_t e = 0; e < ne; ++e) L.edge_is_patch_boundary[e] = (edge_on_graph[e] || t.is_boundary_edge(e)) ? 1 : 0;

  internal::Patch_developer dev(m, L.edge_is_patch_boundary);
  dev.flood_fill();
  std::vector<char> from_annulus(nf, 0);
  // Two passes at most: annuli (thesis 3.3) are cut into two disks in the first, and
  // only then is the fill done again.
  if (internal::fill_layout(t, dev, L, from_annulus, true)) {
    dev.flood_fill();
    internal::fill_layout(t, dev, L, from_annulus, false);
  }
  internal::count_layout_vertices(t, L);
  return L;
}

inline Patch_layout compute_patch_layout(const Quad_mesh& m, const Motorcycle_graph& g) {
  return compute_patch_layout(m, g.edge_on_graph);
}

//! Patch layout of any FaceGraph cut along the edges flagged in `edge_on_graph_map`
//! (read first; key `edge_descriptor`, value convertible to bool). Writes the patch id
//! of every face into `face_patch_map` and whether every edge is a patch boundary
//! (graph, mesh boundary, annulus cut) into `edge_is_patch_boundary_map`; the two edge
//! maps may be the same map. Returns the number of patches (like CGAL's
//! `sharp_edges_segmentation`).
//! \param np optional `vertex_point_map`
template <typename FaceGraph, typename EdgeOnGraphMap, typename FacePatchMap, typename EdgeIsPatchBoundaryMap,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!std::is_same<FaceGraph, Quad_mesh>::value>>
std::size_t compute_patch_layout(const FaceGraph& g, EdgeOnGraphMap edge_on_graph_map, FacePatchMap face_patch_map,
                                 EdgeIsPatchBoundaryMap edge_is_patch_boundary_map,
                                 const NamedParameters& np = parameters::default_values()) {
  auto im = make_quad_mesh(g, np);
  const index_t ne = im.mesh.topology.num_edges();
  std::vector<std::uint8_t> on_graph(ne);
  for (index_t e = 0; e < ne; ++e) on_graph[e] = get(edge_on_graph_map, im.edge(e, g)) ? 1 : 0;
  Patch_layout L = compute_patch_layout(im.mesh, on_graph);
  put_face_ids(im, face_patch_map, L.face_patch);
  put_edge_flags(im, g, edge_is_patch_boundary_map, L.edge_is_patch_boundary);
  return L.num_patches();
}

} // namespace quadpart

#endif
