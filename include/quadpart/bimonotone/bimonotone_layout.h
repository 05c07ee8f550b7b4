//! \file bimonotone/bimonotone_layout.h
//! The result of the bi-monotone pipeline (thesis ch. 3): partitions of a quad mesh,
//! each a set of faces developed into its own integer grid, with one segment per row
//! and per column (thesis 3.1, "bi-monotone"), and the feature-curve edges that the
//! partitions must keep on their boundaries (3.4.2, 3.6.2).
//!
//! Grid convention (the same as `Patch_layout`, layout/patch_layout.h): face f at cell
//! (i, j) with frame k0 has its corner k0 at grid point (i, j), k0+1 at (i+1, j), k0+2 at
//! (i+1, j+1), k0+3 at (i, j+1); the halfedge 4f+k0 runs along +i. Rows are the cells of
//! one j, columns the cells of one i. A partition contains no extraordinary vertex in its
//! interior (thesis 3.6.3 "Mesh regularity"), so its grid is well defined on a disk.
#ifndef QUADPART_BIMONOTONE_BIMONOTONE_LAYOUT_H
#define QUADPART_BIMONOTONE_BIMONOTONE_LAYOUT_H

#include <quadpart/mesh/quad_topology.h>

#include <cstdint>
#include <vector>

namespace quadpart {

//! One bi-monotone partition. `faces[k]` sits at cell (`face_i[k]`, `face_j[k]`) with
//! frame `face_frame[k]`; cells lie in [0, width) × [0, height) and each of the `width`
//! columns and `height` rows holds at least one face.
struct Bimonotone_partition {
  index_t component = null_index;     //!< connected component of the mesh
  std::vector<index_t> faces;         //!< sorted by (j, i)
  std::vector<index_t> face_i, face_j;  //!< parallel to `faces`
  std::vector<std::uint8_t> face_frame; //!< parallel to `faces`
  index_t width = 0, height = 0;      //!< extent of the grid along i and j
  bool planar = false;                //!< thesis 3.6.1 (all normals within T_Γ0)
};

//! The checks of report.json for the bi-monotone pipeline (doc/decisions.md `checks`).
struct Bimonotone_layout_checks {
  //! Every partition is an edge-connected disk whose faces develop consistently into
  //! distinct grid cells, every row and every column one segment (`checks.bimonotone`).
  bool bimonotone = true;
  //! No extraordinary vertex has all its faces in one partition
  //! (`checks.no_interior_extraordinary_vertex`).
  bool no_interior_extraordinary_vertex = true;
  //! No feature-curve edge has the same partition on both sides.
  bool no_feature_edge_inside = true;
  bool all() const { return bimonotone && no_interior_extraordinary_vertex && no_feature_edge_inside; }
};

//! Per-face arrays are indexed by face id, per-edge arrays by edge id of `Quad_topology`.
struct Bimonotone_layout {
  std::vector<index_t> face_partition;            //!< partition id of each face
  std::vector<Bimonotone_partition> partitions;
  //! Edges with different partitions on their two sides, and mesh-boundary edges.
  std::vector<std::uint8_t> edge_is_partition_boundary;
  //! Feature-curve edges: detected curves (3.4.2) and screened EMG boundaries (3.6.2).
  std::vector<std::uint8_t> edge_is_feature;
  Bimonotone_layout_checks checks;
  std::size_t num_partitions() const { return partitions.size(); }
};

}  // namespace quadpart

#endif
