//! \file cut/internal/descend_sub_meshes.h
//! The seeded descent of cut/merge_motorcycle_graphs.h (file comment there): sub-mesh by
//! sub-mesh, the tracks are enumerated again with the sub-mesh's boundary held (the
//! free particles entering it and the tracks leaving it as they are) and the current
//! tracks as the incumbent of branch-and-bound; a better optimum is taken when the whole
//! graph stays valid (A1–A4 and the patch layout), so G_W falls with every step taken
//! and the descent ends.
#ifndef QUADPART_CUT_INTERNAL_DESCEND_SUB_MESHES_H
#define QUADPART_CUT_INTERNAL_DESCEND_SUB_MESHES_H

#include <quadpart/cut/internal/whole_tracks.h>
#include <quadpart/cut/merged_motorcycle_graph.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/layout/patch_layout.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace quadpart {
namespace internal {

//! The graph bound of one enumeration, 2^(χ+2) (saturating).
inline std::uint64_t enumeration_graph_bound(double chi) {
  const double b = std::exp2(chi + 2);
  return b >= 9.2e18 ? std::numeric_limits<std::uint64_t>::max() : static_cast<std::uint64_t>(b);
}

//! One separatrix's term of U (thesis 4.3.2, "Number of Cuts"): log2 of its candidate
//! positions within [lo, hi], the start not counted when it is free (c_i = length(S_i)).
inline double complexity_term(index_t lo, index_t hi, index_t length) {
  if (hi <= lo) return 0;
  return std::log2(double(std::max<index_t>(1, lo == 0 && hi == length ? hi : hi - lo + 1)));
}

//! log2 of the coordinate vectors within the bounds, Σ log2(hi − lo + 1): an upper bound
//! on the graphs an enumeration evaluates (U counts a free start's positions one short).
inline double enumerated_leaves_log2(const Separatrix_coordinates& c, const std::vector<index_t>& lb,
                                     const std::vector<index_t>& ub) {
  double u = 0;
  for (index_t i = 0; i < c.size(); ++i) {
    const index_t lo = lb.empty() ? 0 : lb[i], hi = ub.empty() ? c.length(i) : std::min(ub[i], c.length(i));
    if (hi > lo) u += std::log2(double(hi - lo + 1));
  }
  return u;
}

//! Whether an enumeration with `leaves_log2` and the graph bound could pass `share` graphs.
inline bool could_pass(double leaves_log2, std::uint64_t bound, std::uint64_t share) {
  return std::min(std::exp2(leaves_log2), double(bound)) > double(share);
}

//! U of the separatrices not held (bounds empty: free).
inline double enumerated_complexity(const Separatrix_coordinates& c, const std::vector<index_t>& lb,
                                    const std::vector<index_t>& ub) {
  double u = 0;
  for (index_t i = 0; i < c.size(); ++i)
    u += complexity_term(lb.empty() ? 0 : lb[i], ub.empty() ? c.length(i) : std::min(ub[i], c.length(i)), c.length(i));
  return u;
}

//! The descent from the valid tracks `length` (per particle, along `whole`). Returns 0, or
//! −1 when a limit of the user's stopped it (res.status set). Enumerations are appended
//! to `res.enumerations` with iterations from `iteration` on.
//! \param own per sub-mesh, the seeds of its particles (in particle order)
template <typename Seconds, typename Progress>
int descend_sub_meshes(const Quad_mesh& m, const std::vector<double>& theta, const Particle_set& particles,
                       const std::vector<index_t>& vertex_part, index_t num_parts, const Base_complex& whole,
                       const Merge_options& o, std::uint64_t bound, const std::vector<std::vector<index_t>>& own,
                       const std::vector<char>& seed_vertices, std::vector<index_t>& length, index_t iteration,
                       Merged_motorcycle_graph& res, Seconds seconds, Progress progress) {
  using Clock = std::chrono::steady_clock;
  const Quad_topology& t = m.topology;
  const Path_cost_parameters& cp = o.enumeration.cost;
  std::int64_t current = whole_tracks_cost(t, whole, length, theta, cp);
  std::vector<index_t> particle_of(t.num_halfedges(), null_index);
  for (std::size_t s = 0; s < particles.seeds.size(); ++s) particle_of[particles.seeds[s]] = static_cast<index_t>(s);
  // Candidate positions of every enumeration: the seed's track ends, then per sub-mesh
  // its entry vertices and current track ends.
  std::vector<char> base_extra(t.num_vertices(), 0);
  for (std::size_t v = 0; v < seed_vertices.size() && v < base_extra.size(); ++v) base_extra[v] = seed_vertices[v];
  std::vector<index_t> touched, scratch;
  // Per sub-mesh, the tracks entering it (entry halfedge, its index along the particle's
  // separatrix, the particle), in particle order: one pass over all tracks, again only
  // after a step changed them (before: one pass per sub-mesh).
  struct Entry {
    index_t halfedge, offset, particle;
  };
  std::vector<std::vector<Entry>> entering_of(num_parts);
  bool entering_stale = true;
  auto collect_entering = [&] {
    for (std::vector<Entry>& v : entering_of) v.clear();
    for (std::size_t s = 0; s < length.size(); ++s) {
      const Separatrix& sep = whole.separatrices[s];
      index_t part = vertex_part[t.origin(sep.halfedges.front())];
      for (index_t q = 0; q < length[s]; ++q) {
        const index_t next = vertex_part[t.target(sep.halfedges[q])];
        if (next == part) continue;
        part = next;
        if (part != null_index) entering_of[part].push_back({sep.halfedges[q], q, static_cast<index_t>(s)});
      }
    }
    for (std::vector<Entry>& v : entering_of)
      std::stable_sort(v.begin(), v.end(), [](const Entry& x, const Entry& y) { return x.halfedge < y.halfedge; });
    entering_stale = false;
  };
  // Per sub-mesh, its last enumeration: the key (starts, the pieces' particles and offsets,
  // the current local tracks) and what came of it. The result is a function of the key
  // (the base complex depends on the starts only, the bounds and candidate positions on
  // the tracks) when the search was complete or stopped by the fixed bound 2^(χ+2), not by
  // its share of max_graphs; only such results are kept. So a sub-mesh whose boundary and
  // tracks did not change since is not enumerated again: its optimum is offered again
  // (the rest of the graph may have changed since it was refused), recorded with `cached`
  // and 0 graphs.
  struct Cached {
    bool have = false;
    std::vector<index_t> starts, piece_particle, offset, track, local_length;
    std::vector<char> leaves;
    bool enumerated = false;  // consistent, valid and run
    bool step = false;        // converged with an optimum other than the current tracks
    std::vector<index_t> best;  // the optimum's local track lengths (edges)
    Sub_mesh_enumeration rec;
  };
  std::vector<Cached> cache(num_parts);
  // Offers a sub-mesh optimum (its local track lengths `best`, tracks that exit held):
  // taken when it lowers G_W and the whole graph stays valid (A1–A4, patch layout).
  auto offer = [&](const std::vector<index_t>& best, const std::vector<char>& exits,
                   const std::vector<index_t>& piece_particle, const std::vector<index_t>& offset) {
    std::vector<index_t> next = length;
    for (std::size_t i = 0; i < best.size(); ++i)
      if (!exits[i]) next[piece_particle[i]] = offset[i] + best[i];
    const std::int64_t cost = whole_tracks_cost(t, whole, next, theta, cp);
    if (!(cost < current && check_whole_tracks(m, whole, next, scratch).valid() &&
          compute_patch_layout(m, whole_tracks_graph(m, particles, whole, next)).checks.all()))
      return false;
    length = std::move(next);
    current = cost;
    entering_stale = true;
    ++res.descent_moves;
    return true;
  };
  // Holds the separatrices with the most candidate positions, one by one, at their
  // current coordinates x until U ≤ u_max (with `leaves`: until the coordinate vectors
  // within the bounds are at most 2^u_max, enumerated_leaves_log2).
  auto hold = [&](const Separatrix_coordinates& c, std::vector<index_t>& lb, std::vector<index_t>& ub,
                  const std::vector<index_t>& x, Sub_mesh_enumeration& rec, double u_max, bool leaves) {
    auto above = [&] { return (leaves ? enumerated_leaves_log2(c, lb, ub) : rec.quasi_complexity) > u_max; };
    if (!above()) return;
    const index_t n = c.size();
    std::vector<index_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](index_t a, index_t b) {
      return complexity_term(lb[a], ub[a], c.length(a)) > complexity_term(lb[b], ub[b], c.length(b));
    });
    for (index_t i : order) {
      if (!above()) break;
      if (lb[i] == ub[i]) continue;
      rec.quasi_complexity -= complexity_term(lb[i], ub[i], c.length(i));
      lb[i] = ub[i] = x[i];
      ++rec.held;
    }
  };
  for (index_t sweep = 0; sweep < o.max_iterations; ++sweep, ++iteration) {
    bool changed = false;
    for (index_t k = 0; k < num_parts; ++k) {
      const auto start = Clock::now();
      if (entering_stale) collect_entering();
      // The pieces of the current tracks in k: its own particles, then the continuations
      // of tracks entering it, by entry halfedge (the order of PMG/CMG).
      std::vector<index_t> starts = own[k], piece_particle, offset;
      for (index_t h : own[k]) piece_particle.push_back(particle_of[h]), offset.push_back(0);
      for (const Entry& e : entering_of[k])
        starts.push_back(e.halfedge), piece_particle.push_back(e.particle), offset.push_back(e.offset);
      const index_t n = static_cast<index_t>(starts.size()), n_own = static_cast<index_t>(own[k].size());
      if (n == 0) continue;
      Cached& ca = cache[k];
      const bool same_starts = o.reuse_unchanged_sub_meshes && ca.have && ca.starts == starts;
      Base_complex bc;
      if (!same_starts) bc = compute_sub_mesh_base_complex(m, vertex_part, k, starts, particles.stop_vertex);
      // Current local tracks (in edges), exits, candidate positions at their ends.
      std::vector<index_t> track(n, 0), local_length(n, 0);
      std::vector<char> exits(n, 0), leaves(n, 0);
      for (index_t i = 0; i < n; ++i) {
        local_length[i] = same_starts ? ca.local_length[i] : bc.separatrices[i].length();
        leaves[i] = same_starts ? ca.leaves[i] : vertex_part[bc.separatrices[i].end_vertex(t)] != k;
        const index_t rest = length[piece_particle[i]] - offset[i];
        track[i] = std::max<index_t>(0, std::min(rest, local_length[i]));
        exits[i] = leaves[i] && track[i] == local_length[i];
      }
      if (same_starts && ca.piece_particle == piece_particle && ca.offset == offset && ca.track == track) {
        if (!ca.enumerated) continue;
        Sub_mesh_enumeration rec = ca.rec;
        rec.iteration = iteration, rec.graphs = 0, rec.cached = true, rec.improved = false;
        if (ca.step) rec.improved = offer(ca.best, exits, piece_particle, offset);
        changed = changed || rec.improved;
        rec.t_enum_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        res.t_enum_ms += rec.t_enum_ms;
        res.enumerations.push_back(rec);
        res.iterations = iteration;
        progress(k, iteration, "descent");
        continue;
      }
      if (same_starts) bc = compute_sub_mesh_base_complex(m, vertex_part, k, starts, particles.stop_vertex);
      ca = Cached{};
      ca.have = true, ca.starts = starts, ca.piece_particle = piece_particle, ca.offset = offset, ca.track = track;
      ca.local_length = local_length, ca.leaves = leaves;
      bool consistent = true;
      for (index_t i = 0; i < n && consistent; ++i) {
        const Separatrix& ls = bc.separatrices[i];
        const Separatrix& ws = whole.separatrices[piece_particle[i]];
        for (index_t q = 0; q < track[i] && consistent; ++q) consistent = ls.halfedges[q] == ws.halfedges[offset[i] + q];
        if (i >= n_own) touched.push_back(t.target(starts[i]));
        if (track[i] > 0) touched.push_back(t.target(ls.halfedges[track[i] - 1]));
      }
      Enumeration_options eo = o.enumeration;
      eo.extra_junction_vertices = base_extra;
      for (index_t v : touched) eo.extra_junction_vertices[v] = 1;
      touched.clear();
      if (!consistent) continue;
      // Nothing left of max_graphs: no enumeration, the tracks stay (issue 18).
      if (res.graphs >= o.enumeration.max_graphs) {
        ++res.descent_skipped;
        continue;
      }
      const std::uint64_t left = o.enumeration.max_graphs - res.graphs;
      eo.max_graphs = std::min(left - left / 2, bound);
      eo.time_limit_s = o.enumeration.time_limit_s - seconds();
      if (!(eo.time_limit_s > 0)) {
        res.status = Merge_status::time_limit, res.message = "time_limit_s reached before sub-mesh " + std::to_string(k);
        return -1;
      }
      Motorcycle_graph_enumerator e(m, bc, theta, eo);
      const Separatrix_coordinates& c = e.coordinates();
      std::vector<index_t> x(n, 0), lb(n, 0), ub(n, 0);
      for (index_t i = 0; i < n && consistent; ++i) {
        while (x[i] < c.length(i) && c.position(i, x[i]) < track[i]) ++x[i];
        consistent = c.position(i, x[i]) == track[i];
        lb[i] = i >= n_own ? 1 : 0;
        ub[i] = c.length(i);
        if (exits[i]) lb[i] = c.length(i);
        else if (leaves[i]) ub[i] = c.length(i) - 1;
        consistent = consistent && lb[i] <= x[i] && x[i] <= ub[i];
      }
      if (!consistent || !check_motorcycle_tracks(c, x).valid()) continue;
      // Hold the separatrices with the most candidate positions until U ≤ χ.
      Sub_mesh_enumeration rec;
      rec.sub_mesh = k, rec.iteration = iteration, rec.descent = true, rec.separatrices = n;
      rec.free_in = n - n_own;
      for (index_t i = 0; i < n; ++i) rec.free_out += exits[i];
      rec.quasi_complexity = enumerated_complexity(c, lb, ub);
      hold(c, lb, ub, x, rec, o.chi, false);
      e.restrict(lb, ub, x);
      Enumeration_result r = e.optimum();
      // The search gets half of what is left of max_graphs (above χ ≈ 30 less than the
      // bound 2^(χ+2)). Cut short by that share, it proves nothing, so more tracks are held,
      // until its coordinate vectors fit in what is left then (at least the other half; a
      // search stops at leaf max_graphs + 1), and the sub-mesh is enumerated again: max_graphs
      // ends the descent's enumerations, whose current tracks are a valid graph, only when
      // it is spent (issue 18: no fallback at max_graphs, default or the user's).
      bool again = false;
      if (!r.converged && r.stop == Enumeration_stop::max_graphs && eo.max_graphs < bound &&
          res.graphs + r.graphs < o.enumeration.max_graphs) {
        again = rec.retried = true;
        res.graphs += r.graphs;
        const std::uint64_t left = o.enumeration.max_graphs - res.graphs;
        hold(c, lb, ub, x, rec, std::log2(double(left)), true);
        Enumeration_options eo2 = eo;
        eo2.max_graphs = left;
        eo2.time_limit_s = o.enumeration.time_limit_s - seconds();
        Motorcycle_graph_enumerator e2(m, bc, theta, eo2);
        e2.restrict(lb, ub, x);
        const std::uint64_t first = r.graphs;
        r = e2.optimum();
        res.graphs -= first;
        r.graphs += first;
      }
      rec.graphs = r.graphs;
      rec.cost = r.best_cost;
      res.graphs += r.graphs;
      res.most_graphs = std::max(res.most_graphs, r.graphs);
      if (!r.converged && r.stop == Enumeration_stop::time_limit) {
        rec.t_enum_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        res.t_enum_ms += rec.t_enum_ms;
        res.enumerations.push_back(rec);
        res.status = Merge_status::time_limit;
        res.message = "time_limit_s reached in the descent, sub-mesh " + std::to_string(k);
        return -1;
      }
      // A search cut short by the graph bound or max_graphs proves nothing: no step.
      ca.step = r.converged && r.best != x;
      if (ca.step) {
        for (index_t i = 0; i < n; ++i) ca.best.push_back(c.position(i, r.best[i]));
        rec.improved = offer(ca.best, exits, piece_particle, offset);
        changed = changed || rec.improved;
      }
      // A result that depended on what was left of max_graphs is not reused.
      ca.have = !again && (r.converged || eo.max_graphs == bound);
      ca.enumerated = true, ca.rec = rec;
      rec.t_enum_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      res.t_enum_ms += rec.t_enum_ms;
      res.enumerations.push_back(rec);
      res.iterations = iteration;
      progress(k, iteration, "descent");
    }
    if (!changed) break;
  }
  return 0;
}

} // namespace internal
} // namespace quadpart

#endif
