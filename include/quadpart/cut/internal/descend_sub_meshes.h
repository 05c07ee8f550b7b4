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
  std::vector<char> extra(t.num_vertices(), 0);
  std::vector<index_t> touched, scratch;
  for (index_t sweep = 0; sweep < o.max_iterations; ++sweep, ++iteration) {
    bool changed = false;
    for (index_t k = 0; k < num_parts; ++k) {
      const auto start = Clock::now();
      // The pieces of the current tracks in k: its own particles, then the continuations
      // of tracks entering it, by entry halfedge (the order of PMG/CMG).
      std::vector<index_t> starts = own[k], piece_particle, offset;
      for (index_t h : own[k]) piece_particle.push_back(particle_of[h]), offset.push_back(0);
      std::vector<std::pair<index_t, index_t>> entering;  // (entry halfedge, its index along the particle's separatrix)
      std::vector<index_t> entering_particle;
      for (std::size_t s = 0; s < length.size(); ++s) {
        const Separatrix& sep = whole.separatrices[s];
        index_t part = vertex_part[t.origin(sep.halfedges.front())];
        for (index_t q = 0; q < length[s]; ++q) {
          const index_t next = vertex_part[t.target(sep.halfedges[q])];
          if (next == part) continue;
          part = next;
          if (part == k) entering.push_back({sep.halfedges[q], q}), entering_particle.push_back(static_cast<index_t>(s));
        }
      }
      std::vector<std::size_t> by_halfedge(entering.size());
      std::iota(by_halfedge.begin(), by_halfedge.end(), 0);
      std::sort(by_halfedge.begin(), by_halfedge.end(),
                [&](std::size_t a, std::size_t b) { return entering[a].first < entering[b].first; });
      for (std::size_t e : by_halfedge)
        starts.push_back(entering[e].first), piece_particle.push_back(entering_particle[e]), offset.push_back(entering[e].second);
      const index_t n = static_cast<index_t>(starts.size()), n_own = static_cast<index_t>(own[k].size());
      if (n == 0) continue;
      const Base_complex bc = compute_sub_mesh_base_complex(m, vertex_part, k, starts, particles.stop_vertex);
      // Current local tracks (in edges), exits, candidate positions at their ends.
      std::vector<index_t> track(n, 0);
      std::vector<char> exits(n, 0), leaves(n, 0);
      bool consistent = true;
      for (index_t i = 0; i < n && consistent; ++i) {
        const Separatrix& ls = bc.separatrices[i];
        const Separatrix& ws = whole.separatrices[piece_particle[i]];
        const index_t rest = length[piece_particle[i]] - offset[i];
        track[i] = std::max<index_t>(0, std::min(rest, ls.length()));
        for (index_t q = 0; q < track[i] && consistent; ++q) consistent = ls.halfedges[q] == ws.halfedges[offset[i] + q];
        leaves[i] = vertex_part[ls.end_vertex(t)] != k;
        exits[i] = leaves[i] && track[i] == ls.length();
        if (i >= n_own) touched.push_back(t.target(starts[i]));
        if (track[i] > 0) touched.push_back(t.target(ls.halfedges[track[i] - 1]));
      }
      for (index_t v : touched) extra[v] = 1;
      Enumeration_options eo = o.enumeration;
      eo.extra_junction_vertices = extra;
      for (std::size_t v = 0; v < seed_vertices.size(); ++v)
        if (seed_vertices[v]) eo.extra_junction_vertices[v] = 1;
      for (index_t v : touched) extra[v] = 0;
      touched.clear();
      if (!consistent) continue;
      if (res.graphs >= o.enumeration.max_graphs) {
        res.status = Merge_status::max_graphs, res.message = "max_graphs reached before sub-mesh " + std::to_string(k);
        return -1;
      }
      eo.max_graphs = std::min(o.enumeration.max_graphs - res.graphs, bound);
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
      if (rec.quasi_complexity > o.chi) {
        std::vector<index_t> order(n);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](index_t a, index_t b) {
          return complexity_term(lb[a], ub[a], c.length(a)) > complexity_term(lb[b], ub[b], c.length(b));
        });
        for (index_t i : order) {
          if (rec.quasi_complexity <= o.chi) break;
          if (lb[i] == ub[i]) continue;
          rec.quasi_complexity -= complexity_term(lb[i], ub[i], c.length(i));
          lb[i] = ub[i] = x[i];
          ++rec.held;
        }
      }
      e.restrict(lb, ub, x);
      const Enumeration_result r = e.optimum();
      rec.graphs = r.graphs;
      rec.cost = r.best_cost;
      res.graphs += r.graphs;
      res.most_graphs = std::max(res.most_graphs, r.graphs);
      if (!r.converged && (r.stop == Enumeration_stop::time_limit || res.graphs >= o.enumeration.max_graphs)) {
        rec.t_enum_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        res.t_enum_ms += rec.t_enum_ms;
        res.enumerations.push_back(rec);
        res.status = r.stop == Enumeration_stop::time_limit ? Merge_status::time_limit : Merge_status::max_graphs;
        res.message = std::string(r.stop == Enumeration_stop::time_limit ? "time_limit_s" : "max_graphs") +
                      " reached in the descent, sub-mesh " + std::to_string(k);
        return -1;
      }
      // A search cut short by the graph bound proves nothing: no step.
      if (r.converged && r.best != x) {
        std::vector<index_t> next = length;
        for (index_t i = 0; i < n; ++i)
          if (!exits[i]) next[piece_particle[i]] = offset[i] + c.position(i, r.best[i]);
        const std::int64_t cost = whole_tracks_cost(t, whole, next, theta, cp);
        if (cost < current && check_whole_tracks(m, whole, next, scratch).valid() &&
            compute_patch_layout(m, whole_tracks_graph(m, particles, whole, next)).checks.all()) {
          length = std::move(next);
          current = cost;
          changed = rec.improved = true;
          ++res.descent_moves;
        }
      }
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
