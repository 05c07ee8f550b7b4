//! \file optimisation/internal/extend_particles.h
//! Incremental MCG tracing for the optimisation layer (thesis 4.2.2.2, 4.2.3): only the
//! released particles move, against a graph that is otherwise frozen.
//!
//! The result is, by construction, what `trace_motorcycle_graph` gives for the same
//! configuration expressed through `Tracing_options` (every frozen path a fixed path,
//! every released particle an extra seed, `extraordinary_seeds = false`): frozen
//! vertices and extraordinary vertices are traced at time 0, released particles leave
//! at time 0, and arrivals of one time are decided vertex by vertex by the same rules
//! (doc/decisions.md, "Motorcycle rules"; the same code: tracing/motorcycle_rules.h).
//! test/optimisation checks the equivalence on real meshes. The work is proportional to the length of the extensions, not to the mesh,
//! which is what makes the greedy search fast (issue 4: "evaluate the cost change of a
//! PF operation incrementally").
#ifndef QUADPART_OPTIMISATION_INTERNAL_EXTEND_PARTICLES_H
#define QUADPART_OPTIMISATION_INTERNAL_EXTEND_PARTICLES_H

#include <quadpart/mesh/quad_topology.h>
#include <quadpart/tracing/motorcycle_graph.h>
#include <quadpart/tracing/motorcycle_rules.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

//! A released particle: it leaves `vertex` along `halfedge` at time 0.
struct Released_particle {
  index_t path = null_index;     //!< the path it extends (caller's id, copied to the result)
  index_t halfedge = null_index;
};

//! What one released particle traced.
struct Extension {
  index_t path = null_index;
  std::vector<index_t> halfedges; //!< from the release vertex on
  Path_end end = Path_end::traced_vertex;
  index_t blocking_particle = null_index; //!< index into the particle list, or null
  index_t mid_edge_halfedge = null_index;
  std::int64_t end_time = 0;
};

//! Moves the released particles over a frozen graph.
//! \param frozen_vertex  true for every vertex of a frozen path (traced from time 0)
//! \param frozen_edge    true for every edge of a frozen path
//! Extraordinary vertices count as traced from time 0 as well.
template <typename SpeedPolicy, typename FrozenVertex>
std::vector<Extension> extend_particles(const Quad_topology& t, const SpeedPolicy& speed,
                                        const std::vector<Released_particle>& released, FrozenVertex frozen_vertex,
                                        Right_hand_rule rule = Right_hand_rule::from_right_continues) {
  constexpr std::int64_t untraced = std::numeric_limits<std::int64_t>::max();
  const index_t n = static_cast<index_t>(released.size());
  std::vector<Extension> out(n);
  std::unordered_map<index_t, std::int64_t> traced_time; // dynamic only
  std::unordered_map<index_t, index_t> occupant;         // edge -> particle on it
  std::vector<index_t> cur(n, null_index);
  std::vector<std::int64_t> left_at(n, 0);
  std::vector<char> active(n, 1);
  using Event = std::pair<std::int64_t, index_t>;
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> heap;

  auto time_of = [&](index_t v) -> std::int64_t {
    if (t.is_extraordinary(v) || frozen_vertex(v)) return 0;
    auto it = traced_time.find(v);
    return it == traced_time.end() ? untraced : it->second;
  };
  auto stop = [&](index_t p, Path_end why, index_t by, std::int64_t when) {
    active[p] = 0;
    out[p].end = why;
    out[p].blocking_particle = by;
    out[p].end_time = when;
  };
  auto depart = [&](index_t p, index_t h, std::int64_t now) {
    const index_t e = t.edge(h);
    const std::int64_t d = speed.duration(e);
    auto it = occupant.find(e);
    if (it == occupant.end() || it->second == null_index) {
      occupant[e] = p;
      cur[p] = h;
      left_at[p] = now;
      heap.emplace(now + d, p);
      return;
    }
    const index_t q = it->second;
    it->second = null_index;
    const Head_on_meeting met = head_on_meeting(now, left_at[q], d);
    if (met.end == Path_end::head_on_mid_edge) {
      out[p].mid_edge_halfedge = h;
      out[q].mid_edge_halfedge = cur[q];
    } else {
      out[q].halfedges.push_back(cur[q]);
    }
    stop(p, met.end, q, met.time);
    stop(q, met.end, p, met.time);
  };

  for (index_t p = 0; p < n; ++p) {
    out[p].path = released[p].path;
    const index_t v = t.origin(released[p].halfedge);
    if (time_of(v) == untraced) traced_time[v] = 0;
  }
  for (index_t p = 0; p < n; ++p) depart(p, released[p].halfedge, 0);

  std::vector<index_t> batch;
  std::vector<std::pair<index_t, index_t>> departures;
  while (!heap.empty()) {
    const std::int64_t now = heap.top().first;
    batch.clear();
    while (!heap.empty() && heap.top().first == now) {
      if (active[heap.top().second]) batch.push_back(heap.top().second);
      heap.pop();
    }
    for (index_t p : batch) {
      auto it = occupant.find(t.edge(cur[p]));
      if (it != occupant.end() && it->second == p) it->second = null_index;
      out[p].halfedges.push_back(cur[p]);
    }
    departures.clear();
    decide_arrivals(batch, [&](index_t p) { return t.target(cur[p]); }, [&](index_t w, const index_t* ps, std::size_t k) {
      const bool traced_before = time_of(w) < now;
      const index_t go = decide_meeting(
          t, w, ps, k, traced_before, null_index, rule, [&](index_t p) { return cur[p]; },
          [&](index_t p, Path_end why, index_t blocking) { stop(p, why, blocking, now); });
      if (!traced_before) traced_time[w] = now;
      if (go != null_index) departures.emplace_back(go, t.straight(cur[go]));
    });
    for (auto& d : departures) depart(d.first, d.second, now);
  }
  return out;
}

} // namespace internal
} // namespace quadpart

#endif
