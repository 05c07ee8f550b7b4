//! \file cut/internal/whole_tracks.h
//! Tracks of the whole mesh during cut-and-merge (cut/merge_motorcycle_graphs.h): one
//! length per particle, in mesh edges along its separatrix of the whole mesh's base
//! complex with the same particles (`compute_sub_mesh_base_complex` on all vertices).
//! Tracks never overlap (A1), so G_W is the sum of the prefix costs (thesis 4.1, F(W) is
//! a sum over edges), held in fixed point as in enumeration/internal/track_costs.h.
#ifndef QUADPART_CUT_INTERNAL_WHOLE_TRACKS_H
#define QUADPART_CUT_INTERNAL_WHOLE_TRACKS_H

#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/internal/track_costs.h>
#include <quadpart/enumeration/motorcycle_graph_validity.h>
#include <quadpart/enumeration/separatrix_coordinates.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace quadpart {
namespace internal {

//! G_W of the tracks `length` (fixed point, 2^-32 units).
inline std::int64_t whole_tracks_cost(const Quad_topology& t, const Base_complex& whole, const std::vector<index_t>& length,
                                      const std::vector<double>& theta, const Path_cost_parameters& cost) {
  std::int64_t sum = 0;
  for (std::size_t s = 0; s < length.size(); ++s)
    for (index_t q = 0; q < length[s]; ++q)
      sum += quantize_cost(edge_cost(theta[t.edge(whole.separatrices[s].halfedges[q])], cost));
  return sum;
}

//! A1–A4 of the tracks `length` on the whole base complex, every track end a candidate
//! position (a crack on a cut, or where a seed graph's tracks met head-on). `x` receives
//! the coordinates (empty when a length is out of range).
inline Track_validity check_whole_tracks(const Quad_mesh& m, const Base_complex& whole, const std::vector<index_t>& length,
                                         std::vector<index_t>& x) {
  const Quad_topology& t = m.topology;
  x.clear();
  std::vector<char> end(t.num_vertices(), 0);
  for (std::size_t s = 0; s < length.size(); ++s) {
    if (length[s] < 0 || length[s] > whole.separatrices[s].length()) return {Track_rule::out_of_range, index_t(s), length[s]};
    if (length[s] > 0) end[t.target(whole.separatrices[s].halfedges[length[s] - 1])] = 1;
  }
  const Separatrix_coordinates c = compute_separatrix_coordinates(m, whole, &end);
  x.assign(length.size(), 0);
  for (std::size_t s = 0; s < length.size(); ++s) {
    const index_t i = static_cast<index_t>(s);
    index_t j = 0;
    while (j < c.length(i) && c.position(i, j) < length[s]) ++j;
    if (c.position(i, j) != length[s]) return {Track_rule::out_of_range, i, j};
    x[s] = j;
  }
  return check_motorcycle_tracks(c, x);
}

//! The motorcycle graph of the tracks `length`: one path per particle that moves, with
//! its end (extraordinary vertex, boundary, traced vertex) and the path it ran into.
inline Motorcycle_graph whole_tracks_graph(const Quad_mesh& m, const Particle_set& particles, const Base_complex& whole,
                                           const std::vector<index_t>& length) {
  const Quad_topology& t = m.topology;
  Motorcycle_graph g;
  g.edge_on_graph.assign(t.num_edges(), 0);
  g.edge_path.assign(t.num_edges(), null_index);
  for (index_t e = 0; e < t.num_edges(); ++e) g.edge_on_graph[e] = t.is_boundary_edge(e) ? 1 : 0;
  for (std::size_t s = 0; s < particles.seeds.size(); ++s) {
    if (length[s] == 0) continue;
    Motorcycle_path w;
    w.kind = particles.feature[s] ? Seed_kind::extra_seed : Seed_kind::extraordinary_vertex;
    w.seed_halfedge = particles.seeds[s];
    w.seed_vertex = t.origin(w.seed_halfedge);
    w.halfedges.assign(whole.separatrices[s].halfedges.begin(), whole.separatrices[s].halfedges.begin() + length[s]);
    w.vertices.push_back(w.seed_vertex);
    for (index_t h : w.halfedges) w.vertices.push_back(t.target(h));
    const index_t v = w.vertices.back();
    w.end = particles.stop_vertex[v] ? Path_end::extraordinary_vertex
            : t.is_boundary_vertex(v) ? Path_end::boundary : Path_end::traced_vertex;
    w.end_time = static_cast<std::int64_t>(w.halfedges.size());
    const index_t id = static_cast<index_t>(g.paths.size());
    for (index_t h : w.halfedges) {
      g.edge_on_graph[t.edge(h)] = 1;
      if (g.edge_path[t.edge(h)] == null_index) g.edge_path[t.edge(h)] = id;
    }
    g.paths.push_back(std::move(w));
  }
  // Blocking paths: the path through the end vertex (for the editors of 4.2.3).
  std::vector<index_t> through(t.num_vertices(), null_index);
  for (index_t p = 0; p < static_cast<index_t>(g.paths.size()); ++p)
    for (std::size_t q = 0; q + 1 < g.paths[p].vertices.size(); ++q)
      if (through[g.paths[p].vertices[q]] == null_index) through[g.paths[p].vertices[q]] = p;
  for (Motorcycle_path& w : g.paths)
    if (w.end == Path_end::traced_vertex) w.blocking_path = through[w.vertices.back()];
  return g;
}

//! The tracks of the particles that give the edges of `g` (a seed graph, e.g. pf's):
//! every path of `g` runs along the separatrix of the particle of its first halfedge,
//! and on from where that separatrix ends (at a particle's seed vertex) along the
//! separatrix of the particle leaving there, and so on; a head-on meeting in the middle
//! of an edge gives the edge to the first of the two paths. False when `g` has a path
//! that is no such chain (a seed that is no particle) or two paths share a particle.
inline bool whole_tracks_of_graph(const Quad_topology& t, const Particle_set& particles, const Base_complex& whole,
                                  const Motorcycle_graph& g, std::vector<index_t>& length) {
  length.assign(particles.seeds.size(), 0);
  std::vector<index_t> particle_of(t.num_halfedges(), null_index);
  for (std::size_t s = 0; s < particles.seeds.size(); ++s) particle_of[particles.seeds[s]] = static_cast<index_t>(s);
  std::vector<char> seen(particles.seeds.size(), 0), mid_edge_taken(t.num_edges(), 0);
  for (const Motorcycle_path& w : g.paths) {
    std::vector<index_t> hs = w.halfedges;
    if (w.mid_edge_halfedge != null_index && !mid_edge_taken[t.edge(w.mid_edge_halfedge)]) {
      mid_edge_taken[t.edge(w.mid_edge_halfedge)] = 1;
      hs.push_back(w.mid_edge_halfedge);
    }
    for (std::size_t q = 0; q < hs.size();) {
      const index_t s = particle_of[hs[q]];
      if (s == null_index || seen[s]) return false;
      seen[s] = 1;
      const Separatrix& sep = whole.separatrices[s];
      index_t n = 0;
      while (n < sep.length() && q + n < hs.size() && sep.halfedges[n] == hs[q + n]) ++n;
      // The chain goes on only where this separatrix ends (at the next particle's seed).
      if (q + n < hs.size() && n < sep.length()) return false;
      length[s] = n;
      q += n;
    }
  }
  return true;
}

} // namespace internal
} // namespace quadpart

#endif
