//! \file layout/patch_layout.h
//! Patches from traced edges (thesis 3.3, 4.1): faces are flood-filled across the
//! edges that are not on the graph (boundary edges are graph edges); each patch gets
//! its 4 corners, its size a×b and the (i, j) of every face and vertex; annulus patches
//! are split into two disks (thesis 3.3, last paragraph of the proof); T-junctions are
//! counted and the layout is checked (structured disks, no extraordinary vertex inside
//! a patch, no dangling track).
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
#include <quadpart/mesh/check_quad_mesh.h>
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

//! The patch layout of a quad mesh. Per-face arrays are indexed by face, per-edge by edge.
struct Patch_layout {
  std::vector<index_t> face_patch;             //!< patch id of each face
  std::vector<index_t> face_i, face_j;         //!< grid index (null_index in unstructured patches)
  std::vector<std::uint8_t> face_frame;        //!< k0 of the grid convention
  //! Graph edges, mesh-boundary edges and the cuts that split annuli.
  std::vector<std::uint8_t> edge_is_patch_boundary;
  std::vector<Patch> patches;
  //! Interior regular vertices with three patch-boundary edges: a track ending on the
  //! inside of another (DESIGN.md, `t_junctions`).
  std::size_t t_junctions = 0;
  //! Regular boundary vertices (valence 3) whose interior edge is a patch boundary: a
  //! track ending on the mesh boundary. Not T-junctions in DESIGN.md's sense (the mesh
  //! boundary is not a track); counted apart.
  std::size_t boundary_t_junctions = 0;
  //! Patches that were annuli before splitting (the flood fill gives
  //! `patches.size() - annuli_split` patches).
  std::size_t annuli_split = 0;
  Patch_layout_checks checks;
  std::size_t num_patches() const { return patches.size(); }
};

//! The layout of `m` cut along the edges flagged in `edge_on_graph` (per edge id; mesh
//! boundary edges count as graph edges whatever their flag).
//! \throws Invalid_input when a component is a structured torus (no extraordinary
//! vertex, no boundary): a motorcycle graph cannot cut it into disks (DESIGN.md).
inline Patch_layout compute_patch_layout(const Quad_mesh& m, const std::vector<std::uint8_t>& edge_on_graph) {
  const Quad_topology& t = m.topology;
  const index_t nf = t.num_faces(), ne = t.num_edges(), nv = t.num_vertices();
  if (static_cast<index_t>(edge_on_graph.size()) != ne)
    throw Invalid_parameter("edge_on_graph has " + std::to_string(edge_on_graph.size()) + " entries for " +
                            std::to_string(ne) + " edges");
  internal::require_no_structured_torus(t);

  Patch_layout L;
  L.edge_is_patch_boundary.resize(ne);
  for (index_t e = 0; e < ne; ++e) L.edge_is_patch_boundary[e] = (edge_on_graph[e] || t.is_boundary_edge(e)) ? 1 : 0;

  internal::Patch_developer dev(m, L.edge_is_patch_boundary);
  dev.flood_fill();
  std::vector<char> from_annulus(nf, 0);
  // Two passes at most: annuli (thesis 3.3) are cut into two disks in the first, and
  // only then is the fill done again.
  for (int pass = 0; pass < 2; ++pass) {
    L.patches.clear();
    L.checks.structured_disks = true;
    L.face_patch.assign(nf, null_index);
    L.face_i.assign(nf, null_index);
    L.face_j.assign(nf, null_index);
    L.face_frame.assign(nf, 0);
    bool split = false;
    for (std::size_t p = 0; p < dev.num_groups(); ++p) {
      Patch patch;
      const index_t first = dev.first_face(p);
      patch.component = t.face_component(first);
      patch.from_annulus = from_annulus[first] != 0;
      if (dev.develop(p)) {
        dev.fill_patch(patch, L.face_i, L.face_j, L.face_frame);
      } else {
        patch.faces = dev.faces(p);
        if (pass == 0 && dev.split_annulus(p, L.edge_is_patch_boundary)) {
          ++L.annuli_split;
          split = true;
          for (index_t f : patch.faces) from_annulus[f] = 1;
        } else {
          L.checks.structured_disks = false;
        }
      }
      for (index_t f : patch.faces) L.face_patch[f] = static_cast<index_t>(p);
      L.patches.push_back(std::move(patch));
    }
    if (!split) break;
    dev.flood_fill();
  }

  // Vertex checks and T-junctions, from the number of patch-boundary edges at each vertex.
  // Every edge is left once from each end, by an interior or a boundary halfedge.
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
  using Id = typename boost::property_traits<FacePatchMap>::value_type;
  for (index_t f = 0; f < im.mesh.topology.num_faces(); ++f) put(face_patch_map, im.faces[f], static_cast<Id>(L.face_patch[f]));
  for (index_t e = 0; e < ne; ++e) put(edge_is_patch_boundary_map, im.edge(e, g), L.edge_is_patch_boundary[e] != 0);
  return L.num_patches();
}

} // namespace quadpart

#endif
