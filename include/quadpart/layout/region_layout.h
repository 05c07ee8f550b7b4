//! \file layout/region_layout.h
//! The one region layout of quadpart: a quad mesh cut into regions, each developed into
//! its own integer grid. Its two cases are
//! - **quad patches** (`Layout_kind::quad_patches`; thesis 3.3, 4.1): the regions of a
//!   motorcycle graph, each a structured a×b disk (layout/patch_layout.h builds them);
//! - **bi-monotone partitions** (`Layout_kind::bimonotone_partitions`; thesis ch. 3): face
//!   sets whose grid has one segment per row and per column (3.1) and no extraordinary
//!   vertex inside (3.6.3), fitted as trimmed surfaces (3.7)
//!   (bimonotone/make_bimonotone_layout.h builds them).
//! Both give every face its region, its cell (i, j) and its frame, every edge a boundary
//! flag, every region its corners, its extent a×b and its faces. The sides of the regions,
//! as chains of boundary edges between nodes (corners and T-junctions), are the public
//! node/chain graph of layout/layout_graph.h, computed from any such layout.
//!
//! Grid convention (both cases): face f at cell (i, j) with frame k0 has its corner k0 at
//! grid point (i, j), k0+1 at (i+1, j), k0+2 at (i+1, j+1), k0+3 at (i, j+1); the halfedge
//! 4f+k0 runs along +i. Rows are the cells of one j, columns the cells of one i. Regions
//! are numbered by their smallest face; a region's grid starts at its smallest face with
//! frame 0, shifted so that i and j start at 0.
#ifndef QUADPART_LAYOUT_REGION_LAYOUT_H
#define QUADPART_LAYOUT_REGION_LAYOUT_H

#include <quadpart/mesh/quad_topology.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace quadpart {

//! Which of its two cases a layout is (see the file comment).
enum class Layout_kind : std::uint8_t {
  quad_patches,          //!< structured a×b disks bounded by motorcycle tracks
  bimonotone_partitions  //!< bi-monotone face sets (thesis ch. 3), fitted trimmed
};

//! One region of a layout (a patch, or a bi-monotone partition).
//! - Quad patches: for a structured patch, `faces[j * a + i]` is the face at (i, j) and
//!   `vertices[j * (a + 1) + i]` the vertex at grid point (i, j), 0 ≤ i ≤ a, 0 ≤ j ≤ b;
//!   `corners` are its four grid corners.
//! - Bi-monotone partitions: `faces` sorted by (j, i), each row and column of [0, a) ×
//!   [0, b) holding at least one face; `corners` are the grid points where the boundary
//!   turns (one or three of the four surrounding cells inside, or two diagonal ones),
//!   sorted by (j, i); `structured` is false and `vertices` empty (a partition need not
//!   fill its grid rectangle).
struct Patch {
  index_t component = null_index;  //!< connected component of the mesh
  bool structured = false;         //!< quad patches: an a×b grid (checked, see `Patch_layout_checks`)
  bool from_annulus = false;       //!< quad patches: one of the two disks an annulus was split into
  bool planar = false;             //!< bi-monotone partitions: thesis 3.6.1 (all normals within T_Γ0)
  index_t a = 0, b = 0;            //!< extent of the grid along i and along j (0 for an unstructured patch)
  //! Quad patches: grid points (0,0), (a,0), (a,b), (0,b) (null_index when not structured).
  //! Bi-monotone partitions: the turning grid points (see above).
  std::vector<index_t> corners = std::vector<index_t>(4, null_index);
  std::vector<index_t> faces;      //!< grid order (see above); flood-fill order in an unstructured patch
  std::vector<index_t> vertices;   //!< quad patches: grid order; empty when not structured
};

//! The checks of a layout (report.json `checks`). Each case evaluates its own; the checks
//! of the other case stay true (they do not apply), so `all()` is the validity of either.
struct Patch_layout_checks {
  //! Quad patches: every patch is a structured a×b disk: its faces have distinct (i, j)
  //! filling [0,a)×[0,b), grid neighbours share their edge (not a patch boundary), distinct
  //! grid points are distinct vertices, and every interior grid point is a regular
  //! valence-4 interior vertex (`checks.structured_disks`).
  bool structured_disks = true;
  //! No extraordinary vertex has all its edges inside one patch (quad patches), all its
  //! faces in one partition (bi-monotone partitions) (`checks.no_interior_extraordinary_vertex`).
  bool no_interior_extraordinary_vertex = true;
  //! Quad patches: no vertex has exactly one patch-boundary edge.
  bool no_dangling_track = true;
  //! Bi-monotone partitions: every partition is an edge-connected disk whose faces develop
  //! consistently into distinct grid cells, every row and every column one segment
  //! (`checks.bimonotone`).
  bool bimonotone = true;
  //! Bi-monotone partitions: no feature-curve edge has the same partition on both sides
  //! (`checks.no_feature_edge_inside`).
  bool no_feature_edge_inside = true;
  bool all() const {
    return structured_disks && no_interior_extraordinary_vertex && no_dangling_track && bimonotone &&
           no_feature_edge_inside;
  }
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

//! A region layout of a quad mesh (see the file comment). Per-face arrays are indexed by
//! face id, per-edge arrays by edge id of `Quad_topology`.
struct Patch_layout {
  Layout_kind kind = Layout_kind::quad_patches;
  std::vector<index_t> face_patch;             //!< region id of each face
  std::vector<index_t> face_i, face_j;         //!< grid cell (null_index where undeveloped)
  std::vector<std::uint8_t> face_frame;        //!< k0 of the grid convention
  //! Edges with different regions on their two sides, mesh-boundary edges, and (quad
  //! patches) the graph edges and the cuts that split annuli.
  std::vector<std::uint8_t> edge_is_patch_boundary;
  //! Bi-monotone partitions: the feature-curve edges the partitions keep on their
  //! boundaries (detected curves, 3.4.2, and screened EMG boundaries, 3.6.2). Empty for
  //! quad patches.
  std::vector<std::uint8_t> edge_is_feature;
  std::vector<Patch> patches;
  //! Interior regular vertices with three region-boundary edges: a track ending on the
  //! inside of another (doc/decisions.md, `t_junctions`).
  std::size_t t_junctions = 0;
  //! Regular boundary vertices (valence 3) whose interior edge is a region boundary: a
  //! track ending on the mesh boundary. Not T-junctions in the sense of doc/decisions.md
  //! (the mesh boundary is not a track); counted apart.
  std::size_t boundary_t_junctions = 0;
  //! Quad patches: patches that were annuli before splitting (the flood fill gives
  //! `patches.size() - annuli_split` patches).
  std::size_t annuli_split = 0;
  Patch_layout_checks checks;
  //! Quad patches: what layout completion (layout/complete_layout.h) added to reach this layout.
  Layout_completion completion;
  std::size_t num_patches() const { return patches.size(); }
};

//! The bi-monotone pipeline's names for the same types (`kind` is
//! `Layout_kind::bimonotone_partitions`).
using Bimonotone_layout = Patch_layout;
using Bimonotone_partition = Patch;
using Bimonotone_layout_checks = Patch_layout_checks;

//! T-junctions of any layout: regular vertices with three boundary edges, counted into
//! `t_junctions` (interior) and `boundary_t_junctions` (on the mesh boundary). Every edge
//! is left once from each end, by an interior or a boundary halfedge. Returns the number
//! of region-boundary edges at each vertex.
inline std::vector<int> count_t_junctions(const Quad_topology& t, Patch_layout& L) {
  std::vector<int> degree(t.num_vertices(), 0);
  for (index_t h = 0; h < t.num_halfedges(); ++h) degree[t.origin(h)] += L.edge_is_patch_boundary[t.edge(h)];
  L.t_junctions = L.boundary_t_junctions = 0;
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (t.is_isolated(v) || degree[v] != 3 || t.is_extraordinary(v)) continue;
    if (t.is_boundary_vertex(v)) ++L.boundary_t_junctions;
    else ++L.t_junctions;
  }
  return degree;
}

}  // namespace quadpart

#endif
