//! \file cut/sub_mesh_base_complex.h
//! The base complex of a sub-mesh B_k (thesis 4.3.2, "Extended Enumeration Algorithm",
//! l. 1092–1096), computed on the *input mesh restricted to the vertex set V_k*, not on
//! the sub-mesh as a mesh of its own: "separatrices are formed that start from
//! extraordinary vertices and can end at extraordinary vertices, Mesh boundary vertices
//! or neighboring vertices". Only the input mesh's particles start separatrices: one
//! per interior edge of every extraordinary vertex of the input (thesis 4.3.1) and the
//! feature-curve particles (4.3.3). Corners of a cut boundary are ordinary vertices of
//! the input and start nothing; a separatrix that leaves V_k stops at the first vertex
//! outside it (a *neighbouring vertex*, another sub-mesh's), edge included.
//!
//! A *free particle* (PMG, Fig. 4.25) that entered V_k along halfedge w → u (w outside,
//! u inside) is continued by a separatrix that starts with that halfedge, so that u is
//! one of its internal vertices and the crossings there are junctions; its track must
//! reach at least its first junction (it has already left w), see
//! cut/merge_motorcycle_graphs.h.
//!
//! Stops, in this order at each vertex reached: a vertex outside V_k (end `boundary`,
//! as a cut boundary); a *stop vertex* (the extraordinary vertices and the feature-curve
//! particles' seed vertices, traced from the start as in the tracer: end
//! `extraordinary_vertex`); the mesh boundary; a self-crossing (truncated, thesis 4.3.1).
//!
//! `opposite` pairs two separatrices that are each other's exact reverse (same edges,
//! opposite directions): on the whole closed mesh these are the pairs of
//! `compute_base_complex`; across a cut, a separatrix leaving V_k and the continuation
//! of a free particle coming back along it. `face_patch` is not computed (the
//! enumeration does not use it): it is left empty with `num_patches == 0`.
#ifndef QUADPART_CUT_SUB_MESH_BASE_COMPLEX_H
#define QUADPART_CUT_SUB_MESH_BASE_COMPLEX_H

#include <quadpart/enumeration/separatrix_coordinates.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/structure/base_complex.h>
#include <quadpart/structure/trace_separatrix.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace quadpart {

//! The particles of the input mesh: their seed halfedges and the stop vertices.
struct Particle_set {
  //! Seed halfedges: per extraordinary vertex (ascending), its interior edges counter-
  //! clockwise from `vertex_halfedge` (the order of `compute_base_complex`), then the
  //! feature-curve particles in the order given.
  std::vector<index_t> seeds;
  //! Per seed: true for a feature-curve particle (thesis 4.3.3).
  std::vector<char> feature;
  //! Per vertex: extraordinary, or the seed vertex of a feature-curve particle.
  std::vector<char> stop_vertex;
};

//! The particle set of `m` with the extra (feature-curve) seeds `feature_seeds`.
//! \throws Invalid_parameter for a feature seed that is not an interior halfedge
//!         leaving a regular vertex (interior, or on the boundary as pf's seeds of layout
//!         completion may be), or a repeated one
inline Particle_set make_particle_set(const Quad_mesh& m, const std::vector<index_t>& feature_seeds = {}) {
  const Quad_topology& t = m.topology;
  Particle_set p;
  p.stop_vertex.assign(t.num_vertices(), 0);
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (!t.is_extraordinary(v)) continue;
    p.stop_vertex[v] = 1;
    const index_t o0 = t.vertex_halfedge(v);
    index_t o = o0;
    do {
      if (!t.is_boundary_edge(t.edge(o))) p.seeds.push_back(o), p.feature.push_back(0);
      o = t.rotate_ccw(o);
    } while (o != o0);
  }
  for (index_t h : feature_seeds) {
    if (h < 0 || h >= t.num_halfedges() || t.is_boundary_edge(t.edge(h)) || t.is_extraordinary(t.origin(h)))
      throw Invalid_parameter("feature-curve particle: halfedge " + std::to_string(h) +
                              " does not leave a regular vertex along an interior edge");
    if (std::find(p.seeds.begin(), p.seeds.end(), h) != p.seeds.end())
      throw Invalid_parameter("feature-curve particle: halfedge " + std::to_string(h) + " given twice");
    p.seeds.push_back(h);
    p.feature.push_back(1);
  }
  for (index_t h : feature_seeds) p.stop_vertex[t.origin(h)] = 1;
  return p;
}

//! The base complex of the vertex set {v : vertex_part[v] == part} (all vertices when
//! `vertex_part` is empty) with separatrices starting at `starts`, in that order.
//! \param starts halfedges; each leaves a vertex of the set (a particle seed) or enters
//!        it from outside (a free particle's continuation)
//! \param stop_vertex per vertex, as `Particle_set::stop_vertex`
//! \throws Invalid_parameter for a start that neither leaves nor enters the set, or a
//!         repeated start
inline Base_complex compute_sub_mesh_base_complex(const Quad_mesh& m, const std::vector<index_t>& vertex_part,
                                                  index_t part, const std::vector<index_t>& starts,
                                                  const std::vector<char>& stop_vertex) {
  const Quad_topology& t = m.topology;
  auto inside = [&](index_t v) { return vertex_part.empty() || vertex_part[v] == part; };
  Base_complex bc;
  std::vector<index_t> mark(t.num_vertices(), null_index);
  std::vector<index_t> start_of(t.num_halfedges(), null_index);
  for (index_t h0 : starts) {
    if (h0 < 0 || h0 >= t.num_halfedges() || !(inside(t.origin(h0)) || inside(t.target(h0))))
      throw Invalid_parameter("sub-mesh base complex: start halfedge " + std::to_string(h0) +
                              " neither leaves nor enters sub-mesh " + std::to_string(part));
    const index_t id = static_cast<index_t>(bc.separatrices.size());
    if (start_of[h0] != null_index)
      throw Invalid_parameter("sub-mesh base complex: start halfedge " + std::to_string(h0) + " given twice");
    start_of[h0] = id;
    bc.separatrices.push_back(trace_separatrix(t, h0, mark, id, [&](index_t v, Separatrix_end& end) {
      if (!inside(v)) end = Separatrix_end::boundary;  // neighbouring vertex
      else if (stop_vertex[v]) end = Separatrix_end::extraordinary_vertex;
      else if (t.is_boundary_vertex(v)) end = Separatrix_end::boundary;
      else return false;
      return true;
    }));
  }
  // Opposites: exact reverses.
  for (Separatrix& s : bc.separatrices) {
    const index_t j = start_of[t.twin(s.halfedges.back())];
    if (j == null_index || s.end == Separatrix_end::self_crossing) continue;
    const Separatrix& r = bc.separatrices[j];
    if (r.length() != s.length() || r.end == Separatrix_end::self_crossing) continue;
    bool reverse = true;
    for (index_t q = 0; q < s.length() && reverse; ++q) reverse = r.halfedges[q] == t.twin(s.halfedges[s.length() - 1 - q]);
    if (reverse) s.opposite = j;
  }
  // Edges on the complex and ordinary junctions (vertices of the set crossed by both lines).
  bc.junctions = mark_complex_edges_and_junctions(t, bc.separatrices, bc.edge_on_complex, inside);
  return bc;
}

//! The quasi-complexity U = Σ log2 c_i of thesis 4.3.2 ("Number of Cuts") of a base
//! complex: c_i = length(S_i) in junctions (its candidate positions 1 … length), or
//! length + 1 with `count_start_position` (see cut/cut_mesh_recursively.h).
inline double quasi_complexity(const Quad_mesh& m, const Base_complex& bc, bool count_start_position = false) {
  const Separatrix_coordinates c = compute_separatrix_coordinates(m, bc);
  double u = 0;
  for (index_t i = 0; i < c.size(); ++i) u += std::log2(double(c.length(i) + (count_start_position ? 1 : 0)));
  return u;
}

//! The particle seeds of `p` that leave a vertex of the set {v : vertex_part[v] == part}.
inline std::vector<index_t> seeds_in_part(const Quad_topology& t, const Particle_set& p,
                                          const std::vector<index_t>& vertex_part, index_t part) {
  std::vector<index_t> out;
  for (index_t h : p.seeds)
    if (vertex_part.empty() || vertex_part[t.origin(h)] == part) out.push_back(h);
  return out;
}

} // namespace quadpart

#endif
