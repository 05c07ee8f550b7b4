//! \file cut/merge_motorcycle_graphs.h
//! Merging the motorcycle graphs of the sub-meshes into one of the whole mesh (thesis
//! 4.3.2, "Merging Motorcycle Graphs", Fig. 4.25, 4.26): the Partial MC Generator (PMG)
//! and the Complete MC Generator (CMG).
//!
//! The sub-meshes B_k are vertex sets V_k of the input mesh (cut/cut_mesh_recursively.h).
//! The base complex of B_k (cut/sub_mesh_base_complex.h) has a separatrix for every
//! particle of the input whose seed vertex lies in V_k and one for every *free particle*
//! entering V_k: a track of another sub-mesh that ended at its end vertex, a
//! neighbouring vertex u ∈ V_k, i.e. "went beyond the cut". Its continuation starts with
//! the halfedge w → u it arrived along and may not stop before its first junction
//! (initial lower bound 1: the particle has already left w; stopping at u itself is
//! allowed when u is a junction, a T-junction on a track of B_k). The extended rules
//! B1–B4′ of 4.3.2 (no opp, left or right) are those of enumeration/internal/
//! bounds_enumerator.h.
//!
//! PMG (iteration 1): the sub-meshes are enumerated in order, each with the free
//! particles the sub-meshes before it sent into it; its optimum (G_W, thesis 4.1, ties
//! by the smallest coordinate vector) is kept, and its tracks that end at a neighbouring
//! vertex become free particles of that vertex's sub-mesh.
//! CMG (iterations 2, 3, …): every sub-mesh whose set of entering free particles has
//! changed since its last enumeration is enumerated again, in order, until a whole
//! sweep changes nothing. Then every track that went beyond a cut is continued by the
//! enumeration of the sub-mesh it entered, and every track that ends inside a sub-mesh
//! was placed by that sub-mesh's enumeration with all the tracks through its vertices
//! in view, so the union is a motorcycle graph of the whole mesh; this is checked (A1–A4
//! on the whole mesh's separatrix coordinates, and the patch layout).
//!
//! Deviation (documented): the thesis' CMG enumerates "only ... free particles and
//! linked particles" and keeps the other tracks of the sub-mesh; here every particle of
//! a sub-mesh whose free particles changed is enumerated again, i.e. all of them count
//! as linked. This finds at least as good a graph per step (a superset of the thesis'
//! search space) and needs no rule for which particles are linked; it costs the
//! enumeration of the whole sub-mesh with its free particles. The number of CMG
//! iterations is bounded (`max_iterations`); the thesis notes that CMG "may not always
//! converge" and proposes no rule, so a non-converged merge is reported as such
//! (`Merge_status`) and the caller falls back (partition_cut_and_merge.h).
#ifndef QUADPART_CUT_MERGE_MOTORCYCLE_GRAPHS_H
#define QUADPART_CUT_MERGE_MOTORCYCLE_GRAPHS_H

#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/enumeration/motorcycle_graph_validity.h>
#include <quadpart/exceptions.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/progress.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace quadpart {

//! Options of `merge_motorcycle_graphs`.
struct Merge_options {
  //! Rule (B4′), cost (α, ε), threads and branch-and-bound of every sub-mesh
  //! enumeration; `max_graphs` and `time_limit_s` bound all enumerations together.
  Enumeration_options enumeration;
  //! Bound on the iterations (1 = PMG, then CMG sweeps).
  index_t max_iterations = 32;
  //! Called after every sub-mesh enumeration (stage "enumeration"; `done` counts the
  //! enumerations, `total` is the number of sub-meshes, `graphs` all graphs so far).
  Progress_callback progress;
};

//! One enumeration of one sub-mesh (a cell of Table 4.1: mc#_k of iteration i#).
struct Sub_mesh_enumeration {
  index_t sub_mesh = 0;
  index_t iteration = 0;     //!< 1 = PMG, ≥ 2 = CMG
  index_t separatrices = 0;  //!< particles enumerated (own and free)
  index_t free_in = 0;       //!< free particles entering
  index_t free_out = 0;      //!< tracks of the optimum going beyond the cut
  double quasi_complexity = 0;  //!< U of this base complex (free particles included)
  std::uint64_t graphs = 0;  //!< graphs enumerated (valid vectors reached)
  double cost = 0;           //!< G_W of the sub-mesh optimum
  double t_enum_ms = 0;
};

//! How a merge ended.
enum class Merge_status : std::uint8_t {
  converged,          //!< no free particle left; whole-mesh tracks valid
  max_iterations,     //!< CMG did not settle within `max_iterations`
  max_graphs,         //!< the graph budget ran out
  time_limit,         //!< the time budget ran out
  no_valid_tracks,    //!< a sub-mesh with its free particles has no valid tracks
  invalid_whole_graph //!< settled, but the union fails A1–A4 or the layout checks
};

inline const char* merge_status_name(Merge_status s) {
  switch (s) {
  case Merge_status::converged: return "converged";
  case Merge_status::max_iterations: return "max_iterations";
  case Merge_status::max_graphs: return "max_graphs";
  case Merge_status::time_limit: return "time_limit_s";
  case Merge_status::no_valid_tracks: return "no_valid_tracks";
  default: return "invalid_whole_graph";
  }
}

//! The merged graph and the figures of Table 4.1.
struct Merged_motorcycle_graph {
  Merge_status status = Merge_status::converged;
  std::string message;                     //!< why, when not converged
  bool converged() const { return status == Merge_status::converged; }
  //! The union of the tracks (complete only when the sub-meshes settled).
  Motorcycle_graph graph;
  //! x on the whole mesh's base complex (with the same particles), when every track
  //! ends at a junction of it; empty otherwise.
  std::vector<index_t> whole_coordinates;
  Track_validity whole_validity;           //!< A1–A4 of `whole_coordinates`
  //! The vertices where free particles entered a sub-mesh in the final state: extra
  //! candidate positions of the whole mesh's coordinates (`whole_coordinates`).
  std::vector<char> entry_vertex;
  bool layout_valid = false;               //!< `compute_patch_layout(graph).checks.all()`
  std::vector<Sub_mesh_enumeration> enumerations;  //!< in the order run
  index_t iterations = 0;                  //!< sweeps that enumerated something
  std::uint64_t graphs = 0;                //!< over all enumerations
  index_t free_particles = 0;              //!< free particles whose sub-mesh has not taken them in
  double t_enum_ms = 0;
};

namespace internal {

struct Merge_part_state {
  bool processed = false;
  std::vector<index_t> incoming;             //!< entry halfedges of the last enumeration
  std::vector<index_t> starts;               //!< local separatrices' first halfedges
  std::vector<std::vector<index_t>> tracks;  //!< per local separatrix, its track
  std::vector<char> free;                    //!< per local separatrix: its track went beyond the cut
  std::vector<index_t> outgoing;             //!< last halfedges of the free tracks
};

} // namespace internal

//! Merges by PMG and CMG (file comment).
//! \param theta θ(e), degrees
//! \param particles the input's particles (cut/sub_mesh_base_complex.h)
//! \param vertex_part per vertex its sub-mesh, 0 … num_parts − 1 (null_index: isolated)
inline Merged_motorcycle_graph merge_motorcycle_graphs(const Quad_mesh& m, const std::vector<double>& theta,
                                                       const Particle_set& particles,
                                                       const std::vector<index_t>& vertex_part, index_t num_parts,
                                                       const Merge_options& o = {}) {
  using Clock = std::chrono::steady_clock;
  const Quad_topology& t = m.topology;
  if (static_cast<index_t>(vertex_part.size()) != t.num_vertices())
    throw Invalid_parameter("merge_motorcycle_graphs: vertex_part has " + std::to_string(vertex_part.size()) +
                            " entries for " + std::to_string(t.num_vertices()) + " vertices");
  if (o.max_iterations < 1) throw Invalid_parameter("merge_motorcycle_graphs: max_iterations must be at least 1");
  const auto t0 = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  Merged_motorcycle_graph res;
  std::vector<internal::Merge_part_state> state(num_parts);
  std::vector<std::vector<index_t>> own(num_parts);
  for (index_t h : particles.seeds) own[vertex_part[t.origin(h)]].push_back(h);

  auto desired_incoming = [&](index_t k) {
    std::vector<index_t> in;
    for (index_t j = 0; j < num_parts; ++j)
      for (index_t h : state[j].outgoing)
        if (vertex_part[t.target(h)] == k) in.push_back(h);
    std::sort(in.begin(), in.end());
    return in;
  };
  auto fail = [&](Merge_status s, std::string msg) {
    res.status = s;
    res.message = std::move(msg);
  };

  // One enumeration of sub-mesh k with the free particles `incoming`; false on failure.
  auto process = [&](index_t k, std::vector<index_t> incoming, index_t iteration) {
    const auto start = Clock::now();
    internal::Merge_part_state& st = state[k];
    st.processed = true;
    st.incoming = incoming;
    st.starts = own[k];
    st.starts.insert(st.starts.end(), incoming.begin(), incoming.end());
    const index_t n = static_cast<index_t>(st.starts.size());
    st.tracks.assign(n, {});
    st.free.assign(n, 0);
    st.outgoing.clear();
    Sub_mesh_enumeration rec;
    rec.sub_mesh = k;
    rec.iteration = iteration;
    rec.separatrices = n;
    rec.free_in = static_cast<index_t>(incoming.size());
    if (n == 0) {
      res.enumerations.push_back(rec);
      return true;
    }
    const Base_complex bc = compute_sub_mesh_base_complex(m, vertex_part, k, st.starts, particles.stop_vertex);
    Enumeration_options eo = o.enumeration;
    eo.lower_bounds.assign(n, 0);
    for (index_t i = static_cast<index_t>(own[k].size()); i < n; ++i) eo.lower_bounds[i] = 1;
    if (!incoming.empty()) {
      // Entry vertices are candidate positions of every separatrix through them, so
      // that two free particles entering head-on can meet there (a crack on the cut).
      eo.extra_junction_vertices.assign(t.num_vertices(), 0);
      for (index_t h : incoming) eo.extra_junction_vertices[t.target(h)] = 1;
    }
    if (res.graphs >= o.enumeration.max_graphs) {
      fail(Merge_status::max_graphs, "max_graphs reached before sub-mesh " + std::to_string(k));
      return false;
    }
    eo.max_graphs = o.enumeration.max_graphs - res.graphs;
    eo.time_limit_s = o.enumeration.time_limit_s - seconds();
    if (!(eo.time_limit_s > 0)) {
      fail(Merge_status::time_limit, "time_limit_s reached before sub-mesh " + std::to_string(k));
      return false;
    }
    Motorcycle_graph_enumerator e(m, bc, theta, eo);
    const Enumeration_result r = e.optimum();
    res.graphs += r.graphs;
    const Separatrix_coordinates& c = e.coordinates();
    for (index_t i = 0; i < n; ++i) rec.quasi_complexity += std::log2(double(std::max<index_t>(1, c.length(i))));
    rec.graphs = r.graphs;
    rec.t_enum_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    res.t_enum_ms += rec.t_enum_ms;
    if (!r.converged) {
      res.enumerations.push_back(rec);
      fail(r.stop == Enumeration_stop::time_limit ? Merge_status::time_limit : Merge_status::max_graphs,
           std::string(r.stop == Enumeration_stop::time_limit ? "time_limit_s" : "max_graphs") +
               " reached in sub-mesh " + std::to_string(k) + " (iteration " + std::to_string(iteration) + ", " +
               std::to_string(n) + " particles)");
      return false;
    }
    if (r.best.empty()) {
      res.enumerations.push_back(rec);
      fail(Merge_status::no_valid_tracks, "sub-mesh " + std::to_string(k) + " has no valid tracks with its " +
                                              std::to_string(incoming.size()) + " free particles (iteration " +
                                              std::to_string(iteration) + ")");
      return false;
    }
    rec.cost = r.best_cost;
    for (index_t i = 0; i < n; ++i) {
      const Separatrix& s = bc.separatrices[i];
      const index_t p = c.position(i, r.best[i]);
      st.tracks[i].assign(s.halfedges.begin(), s.halfedges.begin() + p);
      if (r.best[i] == c.length(i) && vertex_part[s.end_vertex(t)] != k) {
        st.free[i] = 1;
        st.outgoing.push_back(s.halfedges.back());
      }
    }
    rec.free_out = static_cast<index_t>(st.outgoing.size());
    res.enumerations.push_back(rec);
    return true;
  };

  bool settled = false;
  for (index_t iteration = 1; iteration <= o.max_iterations && !settled; ++iteration) {
    bool any = false;
    for (index_t k = 0; k < num_parts; ++k) {
      std::vector<index_t> in = desired_incoming(k);
      if (state[k].processed && in == state[k].incoming) continue;
      any = true;
      const bool ok = process(k, std::move(in), iteration);
      if (o.progress) {
        Progress_event e;
        e.stage = "enumeration";
        e.done = res.enumerations.size();
        e.total = static_cast<std::size_t>(num_parts);
        e.graphs = res.graphs;
        e.detail = (iteration == 1 ? "PMG" : "CMG iteration " + std::to_string(iteration)) + ", sub-mesh " +
                   std::to_string(k + 1) + " of " + std::to_string(num_parts) + ", " + std::to_string(res.graphs) +
                   " graphs";
        o.progress(e);
      }
      if (!ok) {
        res.iterations = iteration;
        return res;
      }
    }
    if (any) res.iterations = iteration;
    settled = !any;
  }
  if (!settled) {
    // The last sweep may still have settled everything.
    settled = true;
    for (index_t k = 0; k < num_parts && settled; ++k) settled = desired_incoming(k) == state[k].incoming;
  }
  for (index_t k = 0; k < num_parts; ++k) {
    const std::vector<index_t> in = desired_incoming(k);
    for (index_t h : in)
      if (!std::binary_search(state[k].incoming.begin(), state[k].incoming.end(), h)) ++res.free_particles;
  }
  if (!settled) {
    fail(Merge_status::max_iterations, "CMG did not settle in " + std::to_string(o.max_iterations) + " iterations (" +
                                           std::to_string(res.free_particles) + " free particles left)");
    return res;
  }

  // Assemble: follow every particle from its seed through the sub-meshes it entered.
  // A seed halfedge leaving one sub-mesh is also the first halfedge of its continuation
  // in the next: pieces are looked up by (sub-mesh, halfedge), the sub-mesh being that
  // of the seed vertex for the first piece and that of the entry vertex afterwards.
  std::vector<index_t> seed_piece(t.num_halfedges(), null_index), entry_piece(t.num_halfedges(), null_index);
  for (index_t k = 0; k < num_parts; ++k)
    for (index_t i = 0; i < static_cast<index_t>(state[k].starts.size()); ++i) {
      const index_t h = state[k].starts[i];
      (vertex_part[t.origin(h)] == k ? seed_piece : entry_piece)[h] = i;
    }
  Motorcycle_graph& g = res.graph;
  g.edge_on_graph.assign(t.num_edges(), 0);
  g.edge_path.assign(t.num_edges(), null_index);
  for (index_t e = 0; e < t.num_edges(); ++e) g.edge_on_graph[e] = t.is_boundary_edge(e) ? 1 : 0;
  std::vector<index_t> track_length(particles.seeds.size(), 0);
  for (std::size_t s = 0; s < particles.seeds.size(); ++s) {
    Motorcycle_path w;
    w.kind = particles.feature[s] ? Seed_kind::extra_seed : Seed_kind::extraordinary_vertex;
    w.seed_halfedge = particles.seeds[s];
    w.seed_vertex = t.origin(w.seed_halfedge);
    index_t h = w.seed_halfedge;
    for (index_t pieces = 0; pieces <= t.num_halfedges(); ++pieces) {
      const index_t k = vertex_part[pieces == 0 ? t.origin(h) : t.target(h)];
      const index_t i = (pieces == 0 ? seed_piece : entry_piece)[h];
      if (i == null_index) break;  // not reached when settled
      const std::vector<index_t>& tr = state[k].tracks[i];
      w.halfedges.insert(w.halfedges.end(), tr.begin() + (pieces == 0 ? 0 : 1), tr.end());
      if (!state[k].free[i]) break;
      h = tr.back();
    }
    track_length[s] = static_cast<index_t>(w.halfedges.size());
    if (w.halfedges.empty()) continue;
    w.vertices.push_back(w.seed_vertex);
    for (index_t x : w.halfedges) w.vertices.push_back(t.target(x));
    const index_t v = w.vertices.back();
    w.end = particles.stop_vertex[v] ? Path_end::extraordinary_vertex
            : t.is_boundary_vertex(v) ? Path_end::boundary : Path_end::traced_vertex;
    w.end_time = static_cast<std::int64_t>(w.halfedges.size());
    const index_t id = static_cast<index_t>(g.paths.size());
    for (index_t x : w.halfedges) {
      g.edge_on_graph[t.edge(x)] = 1;
      if (g.edge_path[t.edge(x)] == null_index) g.edge_path[t.edge(x)] = id;
    }
    g.paths.push_back(std::move(w));
  }
  // Blocking paths: the path through the end vertex (for the editors of 4.2.3).
  {
    std::vector<index_t> through(t.num_vertices(), null_index);
    for (index_t p = 0; p < static_cast<index_t>(g.paths.size()); ++p)
      for (std::size_t q = 0; q + 1 < g.paths[p].vertices.size(); ++q)
        if (through[g.paths[p].vertices[q]] == null_index) through[g.paths[p].vertices[q]] = p;
    for (Motorcycle_path& w : g.paths)
      if (w.end == Path_end::traced_vertex) w.blocking_path = through[w.vertices.back()];
  }

  // Whole-mesh check: the tracks as coordinates of the whole mesh's base complex.
  const Base_complex whole = compute_sub_mesh_base_complex(m, {}, 0, particles.seeds, particles.stop_vertex);
  // The entry vertices of free particles are candidate positions here too (a crack on
  // a cut is a track end there).
  std::vector<char> entry(t.num_vertices(), 0);
  for (const internal::Merge_part_state& st : state)
    for (index_t h : st.incoming) entry[t.target(h)] = 1;
  const Separatrix_coordinates wc = compute_separatrix_coordinates(m, whole, &entry);
  res.entry_vertex = entry;
  std::vector<index_t> x(particles.seeds.size(), 0);
  bool mapped = true;
  for (std::size_t s = 0; s < particles.seeds.size() && mapped; ++s) {
    const index_t i = static_cast<index_t>(s);
    const index_t len = track_length[s];
    if (len > whole.separatrices[s].length()) { mapped = false; break; }
    index_t j = 0;
    while (j <= wc.length(i) && wc.position(i, j) < len) ++j;
    if (j > wc.length(i) || wc.position(i, j) != len) mapped = false;
    else x[s] = j;
  }
  if (mapped) {
    // The tracks are prefixes of the whole separatrices (same straight walks).
    for (const Motorcycle_path& w : g.paths) {
      const std::size_t s = static_cast<std::size_t>(
          std::find(particles.seeds.begin(), particles.seeds.end(), w.seed_halfedge) - particles.seeds.begin());
      for (std::size_t q = 0; q < w.halfedges.size() && mapped; ++q) mapped = whole.separatrices[s].halfedges[q] == w.halfedges[q];
    }
  }
  if (mapped) {
    res.whole_coordinates = x;
    res.whole_validity = check_motorcycle_tracks(wc, x);
  } else {
    res.whole_validity.rule = Track_rule::out_of_range;
  }
  res.layout_valid = compute_patch_layout(m, g).checks.all();
  if (!res.whole_validity.valid() || !res.layout_valid)
    fail(Merge_status::invalid_whole_graph,
         std::string("the merged tracks are ") + (!mapped ? "not tracks of the whole base complex"
                                                 : !res.whole_validity.valid() ? "invalid (A1-A4) on the whole mesh"
                                                                                : "not a valid patch layout"));
  return res;
}

} // namespace quadpart

#endif
