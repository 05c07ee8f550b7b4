//! \file mesh/quad_topology.h
//! The compact, index-based quad topology that every quadpart algorithm runs on
//! ("generic at the edges, flat in the core").
//!
//! Numbering (all 0-based, all deterministic from the input's face order):
//! - vertex v and face f are the input's vertex and face indices;
//! - the halfedge `4 f + k` runs inside face f from its corner k to corner k+1
//!   (the face's own orientation); boundary halfedges (no face) follow, from `4 F`
//!   on, one per boundary edge, in the order of the interior halfedges they pair with;
//! - edge ids are given in order of the smallest halfedge of each edge, so edges are
//!   numbered by first appearance in face order.
//!
//! Around a vertex, `rotate_ccw(o)` turns an outgoing halfedge to the next outgoing
//! halfedge counter-clockwise (looking against the face normals, i.e. the faces' own
//! orientation): rotate_ccw(o) = twin(prev(o)).
#ifndef QUADPART_MESH_QUAD_TOPOLOGY_H
#define QUADPART_MESH_QUAD_TOPOLOGY_H

#include <quadpart/mesh/vec3.h>

#include <array>
#include <cstdint>
#include <vector>

namespace quadpart {

using index_t = std::int32_t;
constexpr index_t null_index = -1;

//! Topology of a validated pure-quad, edge- and vertex-manifold, consistently
//! oriented mesh. Built by `make_quad_mesh` (mesh/quad_mesh.h); plain arrays only.
class Quad_topology {
public:
  index_t num_vertices() const { return nv_; }
  index_t num_faces() const { return nf_; }
  index_t num_edges() const { return static_cast<index_t>(edge_halfedge_.size()); }
  index_t num_halfedges() const { return static_cast<index_t>(origin_.size()); }

  // --- halfedges -----------------------------------------------------------------
  bool is_boundary_halfedge(index_t h) const { return h >= 4 * nf_; }
  index_t face(index_t h) const { return h < 4 * nf_ ? h / 4 : null_index; }
  index_t origin(index_t h) const { return origin_[h]; }
  index_t target(index_t h) const { return origin_[twin_[h]]; }
  index_t twin(index_t h) const { return twin_[h]; }
  index_t next(index_t h) const {
    return h < 4 * nf_ ? (h & ~index_t(3)) | ((h + 1) & 3) : bnext_[h - 4 * nf_];
  }
  index_t prev(index_t h) const {
    return h < 4 * nf_ ? (h & ~index_t(3)) | ((h + 3) & 3) : bprev_[h - 4 * nf_];
  }
  index_t edge(index_t h) const { return edge_of_[h]; }
  //! Next outgoing halfedge counter-clockwise around origin(o).
  index_t rotate_ccw(index_t o) const { return twin_[prev(o)]; }
  //! Next outgoing halfedge clockwise around origin(o).
  index_t rotate_cw(index_t o) const { return next(twin_[o]); }

  // --- faces -----------------------------------------------------------------------
  index_t face_halfedge(index_t f, int k = 0) const { return 4 * f + k; }
  index_t face_vertex(index_t f, int k) const { return origin_[4 * f + k]; }

  // --- edges -----------------------------------------------------------------------
  //! The smaller halfedge of e (interior whenever e has a face on that side).
  index_t edge_halfedge(index_t e) const { return edge_halfedge_[e]; }
  index_t edge_vertex(index_t e, int k) const {
    return k == 0 ? origin_[edge_halfedge_[e]] : target(edge_halfedge_[e]);
  }
  bool is_boundary_edge(index_t e) const {
    index_t h = edge_halfedge_[e];
    return is_boundary_halfedge(h) || is_boundary_halfedge(twin_[h]);
  }

  // --- vertices --------------------------------------------------------------------
  //! One outgoing halfedge of v: the boundary one for a boundary vertex, otherwise
  //! the smallest; null_index for an isolated vertex.
  index_t vertex_halfedge(index_t v) const { return vertex_out_[v]; }
  bool is_isolated(index_t v) const { return vertex_out_[v] == null_index; }
  bool is_boundary_vertex(index_t v) const {
    return vertex_out_[v] != null_index && is_boundary_halfedge(vertex_out_[v]);
  }
  //! Number of incident edges.
  int valence(index_t v) const { return valence_[v]; }
  //! Interior valence != 4, boundary valence not 2 or 3 (doc/decisions.md); isolated: false.
  bool is_extraordinary(index_t v) const {
    if (is_isolated(v)) return false;
    int d = valence_[v];
    return is_boundary_vertex(v) ? (d != 2 && d != 3) : d != 4;
  }

  //! The "straight on" continuation of a walk that arrived at target(h) along h:
  //! the outgoing halfedge opposite h at an interior valence-4 vertex, the other
  //! boundary edge at a boundary valence-3 vertex reached along the boundary;
  //! null_index everywhere else (extraordinary vertex, boundary reached from inside).
  index_t straight(index_t h) const { return straight_[h]; }
  //! At an interior valence-4 vertex reached along h: the outgoing halfedge to the
  //! right (resp. left) of the direction of travel, with respect to the faces'
  //! orientation. null_index where straight(h) is null or on the boundary.
  index_t turn_right(index_t h) const {
    return interior_regular(target(h)) ? rotate_ccw(twin_[h]) : null_index;
  }
  index_t turn_left(index_t h) const {
    return interior_regular(target(h)) ? rotate_cw(twin_[h]) : null_index;
  }

  //! Connected component of a face (0..num_components-1, numbered by smallest face).
  index_t face_component(index_t f) const { return face_component_[f]; }
  index_t num_components() const { return num_components_; }

private:
  bool interior_regular(index_t v) const { return !is_boundary_vertex(v) && valence_[v] == 4; }

  index_t nv_ = 0, nf_ = 0;
  std::vector<index_t> origin_, twin_, edge_of_, bnext_, bprev_, straight_;
  std::vector<index_t> edge_halfedge_, vertex_out_;
  std::vector<int> valence_;
  std::vector<index_t> face_component_;
  index_t num_components_ = 0;

  friend struct Quad_topology_access;
};

//! Internal write access for the builder (mesh/internal/soup_analysis.h).
struct Quad_topology_access {
  static std::vector<index_t>& origin(Quad_topology& t) { return t.origin_; }
  static std::vector<index_t>& twin(Quad_topology& t) { return t.twin_; }
  static std::vector<index_t>& edge_of(Quad_topology& t) { return t.edge_of_; }
  static std::vector<index_t>& bnext(Quad_topology& t) { return t.bnext_; }
  static std::vector<index_t>& bprev(Quad_topology& t) { return t.bprev_; }
  static std::vector<index_t>& straight(Quad_topology& t) { return t.straight_; }
  static std::vector<index_t>& edge_halfedge(Quad_topology& t) { return t.edge_halfedge_; }
  static std::vector<index_t>& vertex_out(Quad_topology& t) { return t.vertex_out_; }
  static std::vector<int>& valence(Quad_topology& t) { return t.valence_; }
  static std::vector<index_t>& face_component(Quad_topology& t) { return t.face_component_; }
  static void set_sizes(Quad_topology& t, index_t nv, index_t nf, index_t nc) {
    t.nv_ = nv; t.nf_ = nf; t.num_components_ = nc;
  }
};

//! A validated quad mesh: topology plus double-precision points, indexed as the input.
struct Quad_mesh {
  Quad_topology topology;
  std::vector<Vec3> points;
  const Vec3& point(index_t v) const { return points[v]; }
};

} // namespace quadpart

#endif
