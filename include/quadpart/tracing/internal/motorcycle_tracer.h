//! \file tracing/internal/motorcycle_tracer.h
//! The event-driven engine behind `trace_motorcycle_graph` (thesis 2.2.1; 4.2.2.1,
//! "Implementation of MCG tracing"; doc/decisions.md, "Motorcycle rules").
//!
//! Each moving particle has exactly one pending event, its arrival at the far end of
//! the edge it is on, kept in a binary heap keyed by (integer time, particle id). All
//! arrivals of one time are taken out together and decided vertex by vertex (a vertex's
//! outcome depends only on the particles arriving there and on whether it was traced
//! before), then the survivors leave along their next edges. No decision depends on
//! the order of the heap or of any container, so the graph does not depend on how
//! vertices and faces are numbered (only path ids do). This replaces the thesis'
//! "moved one by one sequentially ... at the initial step, the order is random"
//! (4.2.2.1), which makes simultaneous arrivals depend on that order. The meeting rules
//! themselves are tracing/motorcycle_rules.h (shared with the optimisation layer's
//! incremental extension).
#ifndef QUADPART_TRACING_INTERNAL_MOTORCYCLE_TRACER_H
#define QUADPART_TRACING_INTERNAL_MOTORCYCLE_TRACER_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/tracing/motorcycle_graph.h>
#include <quadpart/tracing/motorcycle_rules.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

namespace internal {

template <typename SpeedPolicy, typename BranchPolicy>
class Motorcycle_tracer {
public:
  Motorcycle_tracer(const Quad_mesh& m, const Tracing_options& options, const SpeedPolicy& speed,
                    const BranchPolicy& branch)
      : m_(m), t_(m.topology), opt_(options), speed_(speed), branch_(branch) {}

  Motorcycle_graph run() {
    const index_t nv = t_.num_vertices(), ne = t_.num_edges();
    traced_time_.assign(nv, untraced);
    traced_by_.assign(nv, null_index);
    occupant_.assign(ne, null_index);
    g_.edge_on_graph.assign(ne, 0);
    g_.edge_path.assign(ne, null_index);
    g_.paths.clear();

    for (index_t v = 0; v < nv; ++v)
      if (t_.is_extraordinary(v)) traced_time_[v] = 0;
    add_fixed_paths();
    std::vector<std::pair<index_t, index_t>> departures;
    if (opt_.extraordinary_seeds)
      for (index_t v = 0; v < nv; ++v) {
        if (!t_.is_extraordinary(v)) continue;
        index_t o = t_.vertex_halfedge(v);
        for (int k = 0; k < t_.valence(v); ++k, o = t_.rotate_ccw(o)) {
          index_t e = t_.edge(o);
          // Boundary extraordinary vertices send particles along interior edges only;
          // an edge already on a fixed path needs no particle.
          if (t_.is_boundary_edge(e) || g_.edge_on_graph[e]) continue;
          departures.emplace_back(new_particle(Seed_kind::extraordinary_vertex, o, null_index), o);
        }
      }
    add_extra_seeds(departures);
    for (auto& d : departures) depart(d.first, d.second, 0);

    std::vector<index_t> batch;
    while (!heap_.empty()) {
      const std::int64_t now = heap_.top().first;
      batch.clear();
      while (!heap_.empty() && heap_.top().first == now) {
        index_t p = heap_.top().second;
        heap_.pop();
        if (active_[p]) batch.push_back(p);
      }
      arrive(batch, now);
    }
    for (index_t e = 0; e < ne; ++e)
      if (t_.is_boundary_edge(e)) g_.edge_on_graph[e] = 1;
    return std::move(g_);
  }

private:
  static constexpr std::int64_t untraced = std::numeric_limits<std::int64_t>::max();
  using Event = std::pair<std::int64_t, index_t>; // (arrival time, particle id)

  index_t new_particle(Seed_kind kind, index_t h, index_t parent) {
    Motorcycle_path p;
    p.kind = kind;
    p.seed_vertex = t_.origin(h);
    p.seed_halfedge = h;
    p.parent = parent;
    p.vertices.push_back(t_.origin(h));
    g_.paths.push_back(std::move(p));
    cur_h_.push_back(null_index);
    depart_time_.push_back(0);
    active_.push_back(1);
    return static_cast<index_t>(g_.paths.size() - 1);
  }

  void put_on_graph(index_t e, index_t p) {
    g_.edge_on_graph[e] = 1;
    if (g_.edge_path[e] == null_index) g_.edge_path[e] = p;
  }

  void add_fixed_paths() {
    for (std::size_t i = 0; i < opt_.fixed_paths.size(); ++i) {
      const auto& hs = opt_.fixed_paths[i];
      const std::string name = "fixed path " + std::to_string(i);
      if (hs.empty()) throw Invalid_parameter(name + " is empty");
      for (std::size_t k = 0; k < hs.size(); ++k) {
        if (hs[k] < 0 || hs[k] >= t_.num_halfedges())
          throw Invalid_parameter(name + ": halfedge " + std::to_string(hs[k]) + " does not exist");
        if (k > 0 && t_.origin(hs[k]) != t_.target(hs[k - 1]))
          throw Invalid_parameter(name + ": halfedge " + std::to_string(hs[k]) + " does not start where halfedge " +
                                  std::to_string(hs[k - 1]) + " ends");
      }
      index_t id = new_particle(Seed_kind::fixed, hs.front(), null_index);
      active_[id] = 0;
      Motorcycle_path& p = g_.paths[id];
      p.end = Path_end::fixed;
      for (index_t h : hs) {
        p.halfedges.push_back(h);
        p.vertices.push_back(t_.target(h));
        put_on_graph(t_.edge(h), id);
      }
      for (index_t v : p.vertices)
        if (traced_time_[v] == untraced || traced_by_[v] == null_index) {
          traced_time_[v] = 0;
          if (!t_.is_extraordinary(v)) traced_by_[v] = id;
        }
    }
  }

  void add_extra_seeds(std::vector<std::pair<index_t, index_t>>& departures) {
    std::vector<index_t> sorted = opt_.extra_seeds;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw Invalid_parameter("extra seed halfedge " + std::to_string(*std::adjacent_find(sorted.begin(), sorted.end())) +
                              " is given twice");
    for (index_t h : opt_.extra_seeds) {
      const std::string name = "extra seed halfedge " + std::to_string(h);
      if (h < 0 || h >= t_.num_halfedges()) throw Invalid_parameter(name + " does not exist");
      if (t_.is_boundary_edge(t_.edge(h))) throw Invalid_parameter(name + " runs along the mesh boundary");
      index_t v = t_.origin(h);
      if (t_.is_extraordinary(v))
        throw Invalid_parameter(name + " leaves extraordinary vertex " + std::to_string(v) +
                                ", which has its own particles");
      if (g_.edge_on_graph[t_.edge(h)]) throw Invalid_parameter(name + " runs along a fixed path");
      index_t id = new_particle(Seed_kind::extra_seed, h, null_index);
      if (traced_time_[v] == untraced) {
        traced_time_[v] = 0;
        traced_by_[v] = id;
      }
      departures.emplace_back(id, h);
    }
  }

  void stop(index_t p, Path_end why, index_t blocking, std::int64_t when) {
    active_[p] = 0;
    Motorcycle_path& path = g_.paths[p];
    path.end = why;
    path.blocking_path = blocking;
    path.end_time = when;
  }

  //! p leaves origin(h) along h at time `now`.
  void depart(index_t p, index_t h, std::int64_t now) {
    const index_t e = t_.edge(h);
    const std::int64_t d = speed_.duration(e);
    const index_t q = occupant_[e];
    if (q == null_index) {
      occupant_[e] = p;
      cur_h_[p] = h;
      depart_time_[p] = now;
      heap_.emplace(now + d, p);
      return;
    }
    // q is on e coming towards origin(h): no particle can follow another along an edge,
    // since its start vertex was traced when the first one left it.
    occupant_[e] = null_index;
    put_on_graph(e, std::min(p, q));
    const Head_on_meeting met = head_on_meeting(now, depart_time_[q], d);
    if (met.end == Path_end::head_on_mid_edge) {
      // Head-on in the middle of the edge: the edge is traced, both stop there.
      g_.paths[p].mid_edge_halfedge = h;
      g_.paths[q].mid_edge_halfedge = cur_h_[q];
    } else {
      // Variable speed: q left first, so they meet nearer origin(h); both stop there.
      Motorcycle_path& qp = g_.paths[q];
      qp.halfedges.push_back(cur_h_[q]);
      qp.vertices.push_back(t_.origin(h));
      g_.edge_path[e] = q;
    }
    stop(p, met.end, q, met.time);
    stop(q, met.end, p, met.time);
  }

  void arrive(std::vector<index_t>& batch, std::int64_t now) {
    for (index_t p : batch) {
      const index_t h = cur_h_[p], e = t_.edge(h);
      if (occupant_[e] == p) occupant_[e] = null_index;
      g_.paths[p].halfedges.push_back(h);
      g_.paths[p].vertices.push_back(t_.target(h));
      put_on_graph(e, p);
    }
    departures_.clear();
    decide_arrivals(batch, [&](index_t p) { return t_.target(cur_h_[p]); },
                    [&](index_t w, const index_t* ps, std::size_t k) { decide(w, ps, k, now); });
    for (auto& d : departures_) depart(d.first, d.second, now);
  }

  //! The k particles in `ps` (ascending ids) reach w at time `now` (tracing/motorcycle_rules.h).
  void decide(index_t w, const index_t* ps, std::size_t k, std::int64_t now) {
    // Traced before: an extraordinary vertex, a seed, or a vertex some particle reached
    // at an earlier time (it may be sitting on it or have left it).
    const bool traced_before = traced_time_[w] < now;
    const index_t go = decide_meeting(
        t_, w, ps, k, traced_before, traced_by_[w], opt_.right_hand_rule, [&](index_t p) { return cur_h_[p]; },
        [&](index_t p, Path_end why, index_t blocking) { stop(p, why, blocking, now); });
    if (!traced_before) {
      traced_time_[w] = now;
      traced_by_[w] = go != null_index ? go : ps[0];
    }
    if (go == null_index) return;
    const index_t h = cur_h_[go], next = t_.straight(h);
    if (!branch_.branches(m_, h, next)) {
      departures_.emplace_back(go, next);
      return;
    }
    // EMG (thesis 3.3): stop and branch into the left and right paths. A branch along
    // an edge already on the graph (e.g. the edge a losing particle just came along)
    // would only retrace it, so it is not started.
    stop(go, Path_end::crease, null_index, now);
    for (index_t hb : {t_.turn_left(h), t_.turn_right(h)})
      if (!g_.edge_on_graph[t_.edge(hb)])
        departures_.emplace_back(new_particle(Seed_kind::crease_branch, hb, go), hb);
  }

  const Quad_mesh& m_;
  const Quad_topology& t_;
  const Tracing_options& opt_;
  const SpeedPolicy& speed_;
  const BranchPolicy& branch_;

  Motorcycle_graph g_;
  std::vector<std::int64_t> traced_time_; // per vertex: first time reached (0 = seeds, EVs)
  std::vector<index_t> traced_by_;        // per vertex: first path to reach it
  std::vector<index_t> occupant_;         // per edge: the particle on it
  std::vector<index_t> cur_h_;            // per particle: halfedge it is on
  std::vector<std::int64_t> depart_time_; // per particle: when it left origin(cur_h_)
  std::vector<char> active_;
  std::vector<std::pair<index_t, index_t>> departures_;
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> heap_;
};

} // namespace internal
} // namespace quadpart

#endif
