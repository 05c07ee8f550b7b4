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
//! on the whole mesh's separatrix coordinates, and the patch layout). The union is
//! settled only when both hold: A1–A4 are local, and on a mesh with a tunnel or a hole
//! a union valid at every vertex can leave a patch glued to itself along a track (a band
//! crossed by a single track); seeded, the descent then starts from the seed.
//!
//! Deviation (documented): the thesis' CMG enumerates "only ... free particles and
//! linked particles" and keeps the other tracks of the sub-mesh; here every particle of
//! a sub-mesh whose free particles changed is enumerated again, i.e. all of them count
//! as linked. This finds at least as good a graph per step (a superset of the thesis'
//! search space) and needs no rule for which particles are linked; it costs the
//! enumeration of the whole sub-mesh with its free particles.
//!
//! Bounds (χ): no enumeration may reach more than 2^(χ+2) graphs (`Merge_options::chi`);
//! with a seed, free particles also count towards U: an enumeration whose U (Σ log2
//! length(S_i) over the separatrices it enumerates, free ones included, measured with
//! them) exceeds χ + 2 is not run. Either ends PMG/CMG unsettled. PMG/CMG also ends unsettled
//! when a sub-mesh is offered a set of free particles it had before (a cycle: the sweeps
//! would repeat) or after `max_iterations` sweeps. The thesis notes that CMG "may not
//! always converge" and proposes no rule.
//!
//! Seeded descent (termination by G_W): with a seed graph (`merge_motorcycle_graphs`'
//! `seed`, the `pf` pipeline's graph, whose particles are among `particles`), the start is
//! the better of the settled PMG/CMG union and the seed. Then every sub-mesh in turn is
//! enumerated with its boundary held: the free particles entering it are those of the
//! current graph, a separatrix that leaves it must leave (x = length) exactly when its
//! current track does, and the current tracks are the incumbent of branch-and-bound. A
//! better optimum replaces the sub-mesh's tracks when the whole graph stays valid (A1–A4),
//! so G_W falls strictly with every accepted step and the descent ends; sweeps go on until
//! one changes nothing (or `max_iterations` sweeps). When an enumeration would exceed χ,
//! the tracks with the most candidate positions are held at their current coordinates
//! until U ≤ χ. Seeded, `max_graphs` ends no merge in the fallback: PMG/CMG leave an
//! enumeration whose graphs could pass half of what is left to the descent and stop
//! unsettled when it is spent; each descent enumeration gets half of what is left and, cut
//! short by it, runs again with more tracks held until its coordinate vectors fit in what is left;
//! a sub-mesh for which nothing is left is not enumerated (`descent_skipped`). The current
//! tracks are always a valid graph, at most the seed's G_W. The result is never worse than the seed: G_W(merge) ≤ G_W(seed).
#ifndef QUADPART_CUT_MERGE_MOTORCYCLE_GRAPHS_H
#define QUADPART_CUT_MERGE_MOTORCYCLE_GRAPHS_H

#include <quadpart/cut/internal/descend_sub_meshes.h>
#include <quadpart/cut/internal/whole_tracks.h>
#include <quadpart/cut/merged_motorcycle_graph.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/enumeration/motorcycle_graph_validity.h>
#include <quadpart/exceptions.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/progress.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace quadpart {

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

//! Merges by PMG and CMG, then the seeded descent when `seed` is given (file comment).
//! \param theta θ(e), degrees
//! \param particles the input's particles (cut/sub_mesh_base_complex.h)
//! \param vertex_part per vertex its sub-mesh, 0 … num_parts − 1 (null_index: isolated)
//! \param seed a valid motorcycle graph whose paths are tracks of `particles` (or null)
//! \param seed_vertices per vertex (or empty): extra candidate positions of every
//!        enumeration, e.g. where the seed's tracks end
inline Merged_motorcycle_graph merge_motorcycle_graphs(const Quad_mesh& m, const std::vector<double>& theta,
                                                       const Particle_set& particles,
                                                       const std::vector<index_t>& vertex_part, index_t num_parts,
                                                       const Merge_options& o = {}, const Motorcycle_graph* seed = nullptr,
                                                       const std::vector<char>& seed_vertices = {}) {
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
  const std::uint64_t bound = internal::enumeration_graph_bound(o.chi);
  res.graph_bound = bound;
  std::vector<char> extra(t.num_vertices(), 0);  // scratch: candidate positions of one enumeration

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
  auto cmg_unsettled = [&](Merge_status s, std::string msg) {
    res.cmg_status = s;
    res.cmg_message = std::move(msg);
  };
  auto report_progress = [&](index_t k, index_t iteration, const char* what) {
    if (!o.progress) return;
    Progress_event e;
    e.stage = "enumeration";
    e.done = res.enumerations.size();
    e.total = static_cast<std::size_t>(num_parts);
    e.graphs = res.graphs;
    e.detail = std::string(what) + (iteration == 1 ? "" : " iteration " + std::to_string(iteration)) + ", sub-mesh " +
               std::to_string(k + 1) + " of " + std::to_string(num_parts) + ", " + std::to_string(res.graphs) + " graphs";
    o.progress(e);
  };
  // The limits of the next enumeration; false (and the merge fails) when one is spent.
  auto limits = [&](Enumeration_options& eo, index_t k) {
    if (res.graphs >= o.enumeration.max_graphs) {
      fail(Merge_status::max_graphs, "max_graphs reached before sub-mesh " + std::to_string(k));
      return false;
    }
    eo.max_graphs = std::min(o.enumeration.max_graphs - res.graphs, bound);
    eo.time_limit_s = o.enumeration.time_limit_s - seconds();
    if (!(eo.time_limit_s > 0)) {
      fail(Merge_status::time_limit, "time_limit_s reached before sub-mesh " + std::to_string(k));
      return false;
    }
    return true;
  };
  // An enumeration stopped by a limit: the user's (the merge fails) or the graph bound.
  auto stopped = [&](const Enumeration_result& r, index_t k, index_t iteration, index_t n) {
    const std::string where = " in sub-mesh " + std::to_string(k) + " (iteration " + std::to_string(iteration) + ", " +
                              std::to_string(n) + " particles)";
    if (r.stop == Enumeration_stop::time_limit) fail(Merge_status::time_limit, "time_limit_s reached" + where);
    else if (res.graphs >= o.enumeration.max_graphs) fail(Merge_status::max_graphs, "max_graphs reached" + where);
    return "2^(chi+2) = " + std::to_string(bound) + " graphs reached" + where;
  };
  auto record = [&](Sub_mesh_enumeration& rec, const Enumeration_result& r, Clock::time_point start) {
    rec.graphs = r.graphs;
    rec.t_enum_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    res.graphs += r.graphs;
    res.t_enum_ms += rec.t_enum_ms;
    res.most_graphs = std::max(res.most_graphs, r.graphs);
  };

  // PMG/CMG: one enumeration of sub-mesh k with the free particles `incoming`. Returns 1
  // when done, 0 when PMG/CMG cannot go on (cmg_status), −1 when the merge fails.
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
      return 1;
    }
    const Base_complex bc = compute_sub_mesh_base_complex(m, vertex_part, k, st.starts, particles.stop_vertex);
    Enumeration_options eo = o.enumeration;
    eo.lower_bounds.assign(n, 0);
    for (index_t i = static_cast<index_t>(own[k].size()); i < n; ++i) eo.lower_bounds[i] = 1;
    // Entry vertices are candidate positions of every separatrix through them, so that
    // two free particles entering head-on can meet there (a crack on the cut).
    std::vector<index_t> touched;
    for (index_t h : incoming) extra[t.target(h)] = 1, touched.push_back(t.target(h));
    if (!incoming.empty()) eo.extra_junction_vertices = extra;
    for (index_t v : touched) extra[v] = 0;
    // Seeded, a spent budget ends PMG/CMG, not the merge: the descent starts from the seed.
    if (seed && res.graphs >= o.enumeration.max_graphs) {
      res.enumerations.push_back(rec);
      cmg_unsettled(Merge_status::max_graphs, "max_graphs spent before sub-mesh " + std::to_string(k) + " (iteration " +
                                                  std::to_string(iteration) + ")");
      return 0;
    }
    if (!limits(eo, k)) return -1;
    Motorcycle_graph_enumerator e(m, bc, theta, eo);
    const Separatrix_coordinates& c = e.coordinates();
    rec.quasi_complexity = internal::enumerated_complexity(c, eo.lower_bounds, {});
    // Free particles count towards U: seeded, an enumeration above χ + 2 is left to the
    // descent, which holds tracks until U ≤ χ (the graph bound limits leaves, not the
    // nodes of a search that prunes them all). So is one whose coordinate vectors (and the
    // bound) could pass half of what is left of `max_graphs` (the rest is the descent's),
    // internal::enumerated_leaves_log2: unseeded it could only
    // end in the fallback, while the descent starts from the seed, a valid graph, has it as
    // the incumbent of branch-and-bound and holds tracks until its leaves fit (3holes at
    // χ = 40: one sub-mesh of 87 separatrices, U = 29.9, spent 10^9 graphs unseeded).
    const bool above_chi = rec.quasi_complexity > o.chi + 2;
    const std::uint64_t left = o.enumeration.max_graphs - res.graphs, share = left - left / 2;
    if (seed && (above_chi || internal::could_pass(internal::enumerated_leaves_log2(c, eo.lower_bounds, {}), bound, share))) {
      res.enumerations.push_back(rec);
      cmg_unsettled(Merge_status::max_graphs,
                    "U = " + std::to_string(rec.quasi_complexity) +
                        (above_chi ? " > chi + 2" : ": its graphs could pass half the max_graphs left (" + std::to_string(share) + ")") +
                        " with the free particles in sub-mesh " + std::to_string(k) + " (iteration " +
                        std::to_string(iteration) + ")");
      return 0;
    }
    const Enumeration_result r = e.optimum();
    record(rec, r, start);
    res.enumerations.push_back(rec);
    if (!r.converged) {
      const std::string why = stopped(r, k, iteration, n);
      if (res.status != Merge_status::converged) return -1;
      cmg_unsettled(Merge_status::max_graphs, why);
      return 0;
    }
    if (r.best.empty()) {
      cmg_unsettled(Merge_status::no_valid_tracks, "sub-mesh " + std::to_string(k) + " has no valid tracks with its " +
                                                       std::to_string(incoming.size()) + " free particles (iteration " +
                                                       std::to_string(iteration) + ")");
      return 0;
    }
    res.enumerations.back().cost = r.best_cost;
    for (index_t i = 0; i < n; ++i) {
      const Separatrix& s = bc.separatrices[i];
      const index_t p = c.position(i, r.best[i]);
      st.tracks[i].assign(s.halfedges.begin(), s.halfedges.begin() + p);
      if (r.best[i] == c.length(i) && vertex_part[s.end_vertex(t)] != k) {
        st.free[i] = 1;
        st.outgoing.push_back(s.halfedges.back());
      }
    }
    res.enumerations.back().free_out = static_cast<index_t>(st.outgoing.size());
    return 1;
  };

  const Base_complex whole = compute_sub_mesh_base_complex(m, {}, 0, particles.seeds, particles.stop_vertex);
  std::vector<index_t> x_scratch;
  auto whole_valid = [&](const std::vector<index_t>& length) {
    return internal::check_whole_tracks(m, whole, length, x_scratch).valid();
  };
  auto whole_cost = [&](const std::vector<index_t>& length) {
    return internal::whole_tracks_cost(t, whole, length, theta, o.enumeration.cost);
  };

  // --- PMG, CMG ---------------------------------------------------------------------
  bool settled = false;
  index_t iteration = 1;
  {
    std::vector<std::set<std::vector<index_t>>> offered(num_parts);
    bool going = true;
    for (; iteration <= o.max_iterations && going && !settled; ++iteration) {
      bool any = false;
      for (index_t k = 0; k < num_parts && going; ++k) {
        std::vector<index_t> in = desired_incoming(k);
        if (state[k].processed && in == state[k].incoming) continue;
        if (!offered[k].insert(in).second) {
          cmg_unsettled(Merge_status::max_iterations, "CMG cycles: sub-mesh " + std::to_string(k) +
                                                          " is offered free particles it had before (iteration " +
                                                          std::to_string(iteration) + ")");
          going = false;
          break;
        }
        any = true;
        const int ok = process(k, std::move(in), iteration);
        report_progress(k, iteration, iteration == 1 ? "PMG" : "CMG");
        if (ok < 0) {
          res.iterations = iteration;
          return res;
        }
        if (ok == 0) going = false;
      }
      if (any) res.iterations = iteration;
      settled = going && !any;
    }
    if (going && !settled) {
      // The last sweep may still have settled everything.
      settled = true;
      for (index_t k = 0; k < num_parts && settled; ++k) settled = desired_incoming(k) == state[k].incoming;
      if (!settled) cmg_unsettled(Merge_status::max_iterations, "CMG did not settle in " + std::to_string(o.max_iterations) + " iterations");
    }
    for (index_t k = 0; k < num_parts; ++k) {
      const std::vector<index_t> in = desired_incoming(k);
      for (index_t h : in)
        if (!std::binary_search(state[k].incoming.begin(), state[k].incoming.end(), h)) ++res.free_particles;
    }
    if (!settled && res.cmg_message.empty()) cmg_unsettled(Merge_status::max_iterations, "CMG did not settle");
  }

  // The union as whole tracks: follow every particle from its seed through the
  // sub-meshes it entered (a seed halfedge leaving one sub-mesh is also the first
  // halfedge of its continuation in the next: pieces are looked up by (sub-mesh,
  // halfedge)); each must run along the particle's whole separatrix.
  std::vector<index_t> length;
  bool have = false;
  if (settled) {
    std::vector<index_t> seed_piece(t.num_halfedges(), null_index), entry_piece(t.num_halfedges(), null_index);
    for (index_t k = 0; k < num_parts; ++k)
      for (index_t i = 0; i < static_cast<index_t>(state[k].starts.size()); ++i) {
        const index_t h = state[k].starts[i];
        (vertex_part[t.origin(h)] == k ? seed_piece : entry_piece)[h] = i;
      }
    length.assign(particles.seeds.size(), 0);
    bool mapped = true;
    for (std::size_t s = 0; s < particles.seeds.size() && mapped; ++s) {
      std::vector<index_t> w;
      index_t h = particles.seeds[s];
      for (index_t pieces = 0; pieces <= t.num_halfedges(); ++pieces) {
        const index_t k = vertex_part[pieces == 0 ? t.origin(h) : t.target(h)];
        const index_t i = (pieces == 0 ? seed_piece : entry_piece)[h];
        if (i == null_index) break;  // not reached when settled
        const std::vector<index_t>& tr = state[k].tracks[i];
        w.insert(w.end(), tr.begin() + (pieces == 0 ? 0 : 1), tr.end());
        if (!state[k].free[i]) break;
        h = tr.back();
      }
      const Separatrix& sep = whole.separatrices[s];
      mapped = static_cast<index_t>(w.size()) <= sep.length() && std::equal(w.begin(), w.end(), sep.halfedges.begin());
      length[s] = static_cast<index_t>(w.size());
    }
    // A1–A4 (4.3.1) are local rules: on a mesh with a tunnel or a hole, tracks valid at
    // every vertex can still leave a patch that meets itself along a track (a band around
    // the tunnel crossed by one track: a rectangle glued to itself, no structured disk),
    // and every sub-mesh enumeration chose its optimum by them alone. Such a union is no
    // result: it must pass the layout checks as well before it is compared with the seed
    // (otherwise it would replace a valid seed, and the merge would fail at the end).
    const bool a1_a4 = mapped && whole_valid(length);
    res.cmg_settled = a1_a4 && compute_patch_layout(m, internal::whole_tracks_graph(m, particles, whole, length)).checks.all();
    if (res.cmg_settled) {
      have = true;
      res.cmg_cost = internal::dequantize_cost(whole_cost(length));
    } else {
      cmg_unsettled(Merge_status::invalid_whole_graph,
                    a1_a4    ? "the merged tracks are not a valid patch layout"
                    : mapped ? "the merged tracks are invalid (A1-A4) on the whole mesh"
                             : "the merged tracks are not tracks of the whole base complex");
    }
  }

  // --- the seed, and the descent ------------------------------------------------------
  // A seed graph may leave particles without a track where x = 0 is no valid track (A3):
  // pf's flat-path removal takes whole paths away. Such particles are *removed*: the
  // descent and the result use the other particles only (their separatrices are traced
  // alone, so the others' do not change).
  Particle_set active = particles;
  std::vector<std::vector<index_t>> active_own = own;
  Base_complex active_whole;
  bool reduced = false;
  if (seed) {
    res.seeded = true;
    std::vector<index_t> seed_length;
    if (internal::whole_tracks_of_graph(t, particles, whole, *seed, seed_length)) {
      std::vector<char> removed(particles.seeds.size(), 0);
      for (std::size_t s = 0; s < seed_length.size(); ++s) {
        const index_t op = whole.separatrices[s].opposite;
        removed[s] = seed_length[s] == 0 && (op == null_index || seed_length[op] != whole.separatrices[op].length());
      }
      Particle_set kept;
      kept.stop_vertex = particles.stop_vertex;
      std::vector<index_t> kept_length;
      for (std::size_t s = 0; s < seed_length.size(); ++s)
        if (!removed[s])
          kept.seeds.push_back(particles.seeds[s]), kept.feature.push_back(particles.feature[s]),
              kept_length.push_back(seed_length[s]);
      const bool some = kept.seeds.size() < particles.seeds.size();
      Base_complex kept_whole = some ? compute_sub_mesh_base_complex(m, {}, 0, kept.seeds, kept.stop_vertex) : Base_complex{};
      const Base_complex& kw = some ? kept_whole : whole;
      res.seed_in_search_space = internal::check_whole_tracks(m, kw, kept_length, x_scratch).valid();
      if (res.seed_in_search_space) {
        const std::int64_t sc = internal::whole_tracks_cost(t, kw, kept_length, theta, o.enumeration.cost);
        res.seed_cost = internal::dequantize_cost(sc);
        if (!have || sc < whole_cost(length)) {
          length = std::move(kept_length), res.started_from_seed = true, reduced = some;
          if (some) {
            active = std::move(kept), active_whole = std::move(kept_whole);
            for (std::vector<index_t>& v : active_own) v.clear();
            for (index_t h : active.seeds) active_own[vertex_part[t.origin(h)]].push_back(h);
          }
        }
        have = true;
      }
    }
  }
  if (!have) {
    fail(res.cmg_status == Merge_status::converged ? Merge_status::invalid_whole_graph : res.cmg_status, res.cmg_message);
    return res;
  }
  const Base_complex& w = reduced ? active_whole : whole;
  res.removed_particles = static_cast<index_t>(particles.seeds.size() - active.seeds.size());
  res.seeds = active.seeds;
  if (res.seed_in_search_space) {
    const int d = internal::descend_sub_meshes(m, theta, active, vertex_part, num_parts, w, o, bound, active_own,
                                               seed_vertices, length, iteration, res, seconds, report_progress);
    if (d < 0) return res;
  }

  // The result: the graph, its whole-mesh coordinates and layout.
  res.graph = internal::whole_tracks_graph(m, active, w, length);
  res.whole_validity = internal::check_whole_tracks(m, w, length, res.whole_coordinates);
  res.entry_vertex.assign(t.num_vertices(), 0);
  for (std::size_t s = 0; s < length.size(); ++s)
    if (length[s] > 0) res.entry_vertex[t.target(w.separatrices[s].halfedges[length[s] - 1])] = 1;
  res.layout_valid = compute_patch_layout(m, res.graph).checks.all();
  if (!res.whole_validity.valid() || !res.layout_valid)
    fail(Merge_status::invalid_whole_graph, std::string("the merged tracks are ") +
                                                (!res.whole_validity.valid() ? "invalid (A1-A4) on the whole mesh"
                                                                             : "not a valid patch layout"));
  return res;
}

} // namespace quadpart

#endif
