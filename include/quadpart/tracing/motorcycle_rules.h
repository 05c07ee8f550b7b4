//! \file tracing/motorcycle_rules.h
//! The motorcycle meeting rules (thesis 2.2.1, 4.2.2.1; doc/decisions.md, "Motorcycle
//! rules"), written once for every tracer: the whole tracing of `trace_motorcycle_graph`
//! (tracing/internal/motorcycle_tracer.h) and the incremental extension of released
//! particles over a frozen graph of the optimisation layer
//! (optimisation/internal/extend_particles.h) decide every meeting with these functions,
//! so the two cannot disagree.
//!
//! - `decide_arrivals`: the particles arriving at one time, grouped by vertex (in
//!   ascending vertex order, each group in ascending particle order), so that no decision
//!   depends on the order of a heap or container.
//! - `decide_meeting`: the outcome at one vertex: traced before (all stop), boundary (all
//!   stop), one particle (it goes on), two from opposite directions (both stop), two
//!   perpendicular (the right-hand rule), three or four (all stop).
//! - `head_on_meeting`: two particles on one edge from its two ends: where and when both
//!   stop (the middle at equal departure times, otherwise near the vertex of the later one).
#ifndef QUADPART_TRACING_MOTORCYCLE_RULES_H
#define QUADPART_TRACING_MOTORCYCLE_RULES_H

#include <quadpart/mesh/quad_topology.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace quadpart {

//! The two readings of the right-hand rule at a perpendicular meeting.
enum class Right_hand_rule : std::uint8_t {
  //! doc/decisions.md: the particle coming from the right of the other (right with respect to
  //! the faces' orientation, looking along the other's direction of travel) continues.
  from_right_continues,
  //! The other reading: the particle coming from the left continues.
  from_left_continues
};

//! Input of the tracer besides the mesh and the policies.
struct Tracing_options {
  //! Extra seeds <v, e> (thesis 4.1): each an interior halfedge leaving a regular vertex
  //! v = origin(h), not along the mesh boundary. The seed vertex is traced from the start.
  std::vector<index_t> extra_seeds;
  //! Fixed paths, each a chain of halfedges (target of one = origin of the next): on the
  //! graph from the start, their vertices traced (thesis 4.2.2.3, feature curves).
  std::vector<std::vector<index_t>> fixed_paths;
  //! Place one particle per interior edge at every extraordinary vertex (thesis 2.2.1).
  bool extraordinary_seeds = true;
  Right_hand_rule right_hand_rule = Right_hand_rule::from_right_continues;
};

//! Sorts the particles `batch` that arrive at one time by the vertex they reach
//! (`target(p)`), then by id, and calls `decide(w, ps, k)` for each vertex w with its k
//! particles `ps[0..k)` (ascending ids).
template <typename Target, typename Decide>
void decide_arrivals(std::vector<index_t>& batch, Target target, Decide decide) {
  std::sort(batch.begin(), batch.end(), [&](index_t a, index_t b) {
    const index_t va = target(a), vb = target(b);
    return va != vb ? va < vb : a < b;
  });
  for (std::size_t i = 0; i < batch.size();) {
    const index_t w = target(batch[i]);
    std::size_t j = i + 1;
    while (j < batch.size() && target(batch[j]) == w) ++j;
    decide(w, &batch[i], j - i);
    i = j;
  }
}

//! The outcome at vertex w of the k particles `ps` (ascending ids) that reach it at one
//! time, each along the halfedge `arriving(p)` (whose target is w). `traced_before`: w was
//! traced at an earlier time (an extraordinary vertex, a seed, a fixed path's vertex or a
//! vertex reached earlier); the particles then stop, blocked by `traced_by`.
//! `stop(p, why, blocking)` is called for every particle that stops (`blocking`: the
//! particle or path that stopped it, or `null_index`). Returns the particle that goes on
//! through w, or `null_index` when all stop.
template <typename Arriving, typename Stop>
index_t decide_meeting(const Quad_topology& t, index_t w, const index_t* ps, std::size_t k, bool traced_before,
                       index_t traced_by, Right_hand_rule rule, Arriving arriving, Stop stop) {
  if (traced_before) {
    const Path_end why = t.is_extraordinary(w) ? Path_end::extraordinary_vertex : Path_end::traced_vertex;
    for (std::size_t i = 0; i < k; ++i) stop(ps[i], why, traced_by);
    return null_index;
  }
  if (t.is_boundary_vertex(w)) {
    for (std::size_t i = 0; i < k; ++i) stop(ps[i], Path_end::boundary, null_index);
    return null_index;
  }
  if (k == 1) return ps[0];
  if (k == 2) {
    const index_t a = ps[0], b = ps[1], ha = arriving(a), hb = arriving(b);
    if (t.straight(ha) == t.twin(hb)) {
      stop(a, Path_end::opposite_meeting, b);
      stop(b, Path_end::opposite_meeting, a);
      return null_index;
    }
    // Looking along a's direction of travel, b comes from the right when it arrives
    // along the edge that a would turn right into.
    const bool b_from_right = t.twin(hb) == t.turn_right(ha);
    const bool b_wins = (rule == Right_hand_rule::from_right_continues) == b_from_right;
    const index_t go = b_wins ? b : a;
    stop(b_wins ? a : b, Path_end::right_hand_rule, go);
    return go;
  }
  for (std::size_t i = 0; i < k; ++i) stop(ps[i], Path_end::multiple_meeting, null_index);
  return null_index;
}

//! Where two particles meeting head-on on an edge stop: one leaves its end of the edge at
//! time `now` while the other, which left the other end at `other_left_at`, is on it; the
//! edge takes `duration` to cross.
struct Head_on_meeting {
  //! `head_on_mid_edge` (both left at the same time: they meet in the middle of the edge)
  //! or `head_on_near_vertex` (variable speed: the other left first, so they meet nearer
  //! the vertex the particle leaves, where both stop; the other has crossed the edge).
  Path_end end = Path_end::head_on_mid_edge;
  std::int64_t time = 0;  //!< when they meet
};

inline Head_on_meeting head_on_meeting(std::int64_t now, std::int64_t other_left_at, std::int64_t duration) {
  Head_on_meeting m;
  m.end = other_left_at == now ? Path_end::head_on_mid_edge : Path_end::head_on_near_vertex;
  m.time = (now + other_left_at + duration) / 2;
  return m;
}

}  // namespace quadpart

#endif
