//! \file layout/patch_layout.h
//! Patches from traced edges (thesis 3.3, 4.1): faces are flood-filled across the
//! edges that are not on the graph (boundary edges are graph edges); each patch gets
//! its 4 corners, its size a×b and the (i, j) of every face and vertex; annulus patches
//! are split into two disks (thesis 3.3, last paragraph of the proof); T-junctions are
//! counted and the layout is checked (structured disks, no extraordinary vertex inside
//! a patch, no dangling track). Regions that stay no structured disk are completed by
//! layout/complete_layout.h.
//!
//! Grid convention: face f at (i, j) with frame k0 has corner k0 at grid point (i, j),
//! k0+1 at (i+1, j), k0+2 at (i+1, j+1), k0+3 at (i, j+1); halfedge 4f+k0 runs along +i.
//! Patches are numbered by their smallest face; a patch's grid starts at its smallest
//! face with frame 0, shifted so that i and j start at 0, so the layout depends on the
//! input's numbering only through that choice.
#ifndef QUADPART_LAYOUT_PATCH_LAYOUT_H
#define QUADPART_LAYOUT_PATCH_LAYOUT_H

#include <quadpart/exceptions.h>
#include <quadpart/layout/internal/develop_patch.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace quadpart {

//! One patch. For a structured patch, `faces[j * a + i]` is the face at (i, j) and
//! `vertices[j * (a + 1) + i]` the vertex at grid point (i, j), 0 ≤ i ≤ a, 0 ≤ j ≤ b.
struct Patch {
  index_t component = null_index;  //!< connected component of the mesh
  bool structured = false;         //!< an a×b grid (checked, see `Patch_layout_checks`)
  bool from_annulus = false;       //!< one of the two disks an annulus was split into
  index_t a = 0, b = 0;            //!< faces along i and along j (0 when not structured)
  //! Grid points (0,0), (a,0), (a,b), (0,b) (null_index when not structured).
  std::array<index_t, 4> corners{{null_index, null_index, null_index, null_index}};
  std::vector<index_t> faces;      //!< grid order when structured, flood-fill order otherwise
  std::vector<index_t> vertices;   //!< grid order; empty when not structured
};

//! The checks of report.json (`checks.structured_disks`,
//! `checks.no_interior_extraordinary_vertex`) and the dangling-track check.
struct Patch_layout_checks {
  //! Every patch is a structured a×b disk: its faces have distinct (i, j) filling
  //! [0,a)×[0,b), grid neighbours share their edge (not a patch boundary), distinct grid
  //! points are distinct vertices, and every interior grid point is a regular valence-4
  //! interior vertex.
  bool structured_disks = true;
  //! No extraordinary vertex has all its edges inside one patch.
  bool no_interior_extraordinary_vertex = true;
  //! No vertex has exactly one patch-boundary edge.
  bool no_dangling_track = true;
  bool all() const { return structured_disks && no_interior_extraordinary_vertex && no_dangling_track; }
};

//! What layout completion (layout/complete_layout.h) did: the regions it found that were
//! no structured disk after the annulus split, by kind (each counted once, as first
//! found), and the paths it added. All zero when every region was a structured disk.
struct Layout_completion {
  std::size_t annuli = 0;             //!< χ = 0, two boundary loops, at least one on a track
  std::size_t cylinders = 0;          //!< χ = 0, both boundary loops on the mesh boundary
  std::size_t multiply_connected = 0; //!< three or more boundary loops, or two with a handle
  std::size_t handles = 0;            //!< one boundary loop, genus > 0
  std::size_t closed = 0;             //!< no boundary at all (a structured torus, ...)
  std::size_t other = 0;              //!< topological disks that are no a×b grid (seams, pinches, concave corners)
  std::size_t failed = 0;             //!< regions left unstructured (no cut found)
  std::size_t paths_added = 0;        //!< completion paths (fixed paths of the graph)
  std::size_t edges_added = 0;        //!< edges on those paths
  std::size_t regions_cut() const { return annuli + cylinders + multiply_connected + handles + closed + other; }
  Layout_completion& operator+=(const Layout_completion& o) {
    annuli += o.annuli, cylinders += o.cylinders, multiply_connected += o.multiply_connected, handles += o.handles;
    closed += o.closed, other += o.other, failed += o.failed, paths_added += o.paths_added, edges_added += o.edges_added;
    return *this;
  }
};

//! The patch layout of a quad mesh. Per-face arrays are indexed by face, per-edge by edge.
struct Patch_layout {
  std::vector<index_t> face_patch;             //!< patch id of each face
  std::vector<index_t> face_i, face_j;         //!< grid index (null_index in unstructured patches)
  std::vector<std::uint8_t> face_frame;        //!< k0 of the grid convention
  //! Graph edges, mesh-boundary edges and the cuts that split annuli.
  std::vector<std::uint8_t> edge_is_patch_boundary;
  std::vector<Patch> patches;
  //! Interior regular vertices with three patch-boundary edges: a track ending on the
  //! inside of another (doc/decisions.md, `t_junctions`).
  std::size_t t_junctions = 0;
  //! Regular boundary vertices (valence 3) whose interior edge is a patch boundary: a
  //! track ending on the mesh boundary. Not T-junctions in the sense of doc/decisions.md (the mesh
  //! boundary is not a track); counted apart.
  std::size_t boundary_t_junctions = 0;
  //! Patches that were annuli before splitting (the flood fill gives
  //! `patches.size() - annuli_split` patches).
  std::size_t annuli_split = 0;
  Patch_layout_checks checks;
  //! What layout completion (layout/complete_layout.h) added to reach this layout.
  Layout_completion completion;
  std::size_t num_patches() const { return patches.size(); }
};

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
//! Every edge is left once from each end, by an interior or a boundary halfedge.
inline void count_layout_vertices(const Quad_topology& t, Patch_layout& L) {
  const index_t nv = t.num_vertices();
  L.checks.no_interior_extraordinary_vertex = true;
  L.checks.no_dangling_track = true;
  L.t_junctions = L.boundary_t_junctions = 0;
  std::vector<int> degree(nv, 0);
  for (index_t h = 0; h < t.num_halfedges(); ++h) degree[t.origin(h)] += L.edge_is_patch_boundary[t.edge(h)];
  for (index_t v = 0; v < nv; ++v) {
    if (t.is_isolated(v)) continue;
    if (degree[v] == 0 && t.is_extraordinary(v)) L.checks.no_interior_extraordinary_vertex = false;
    if (degree[v] == 1) L.checks.no_dangling_track = false;
    if (degree[v] == 3 && !t.is_extraordinary(v)) {
      if (t.is_boundary_vertex(v)) ++L.boundary_t_junctions;
      else ++L.t_junctions;
    }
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
