//! \file enumeration/motorcycle_graph_validity.h
//! Validity of particle tracks given by separatrix coordinates (thesis 4.3.1,
//! conditions A1–A4, Fig. 4.19), and the motorcycle graph they form.
//!
//! Readings:
//! - Coordinates count junctions (separatrix_coordinates.h).
//! - A4's premise is read as 0 < x_i < length(S_i) (doc/thesis_readings.md 4.3.1 A4): its case (1) is
//!   the crack, both particles stopping at one vertex. The thesis' x_opp < length − x_i
//!   in cases (2)–(4) is kept: they are the non-crack cases.
//! - x_i = length(S_i) is always allowed by A4: the end is an extraordinary vertex or
//!   the boundary, or, for a separatrix truncated at a self-crossing, a vertex of its
//!   own earlier part, where the full track makes a T-junction with itself.
//! - Extended rules (thesis 4.3.2): when opp(i) is missing, A1 holds, A3 requires
//!   x_i > 0 (B3: no recursive call for x_i = 0) and A4 case (1) is unavailable; a
//!   missing left/right separatrix drops its A2 term and the A4 cases that mention it
//!   ((4) needs both).
#ifndef QUADPART_ENUMERATION_MOTORCYCLE_GRAPH_VALIDITY_H
#define QUADPART_ENUMERATION_MOTORCYCLE_GRAPH_VALIDITY_H

#include <quadpart/enumeration/internal/track_costs.h>
#include <quadpart/enumeration/separatrix_coordinates.h>
#include <quadpart/exceptions.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/structure/base_complex.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <cstdint>
#include <string>
#include <vector>

namespace quadpart {

//! Which condition a coordinate vector violates first (checked in the order A1, A2,
//! A3, A4 per separatrix, separatrices in index order).
enum class Track_rule : std::uint8_t {
  valid,
  out_of_range,  //!< wrong size, or x_i outside [0, length(S_i)]
  overlapping,   //!< A1
  crossing,      //!< A2
  inactive,      //!< A3
  dangling       //!< A4 (dangling track or L-junction)
};

//! Result of `check_motorcycle_tracks`: the rule, and where (separatrix i, junction j).
struct Track_validity {
  Track_rule rule = Track_rule::valid;
  index_t separatrix = null_index;
  index_t junction = null_index;
  bool valid() const { return rule == Track_rule::valid; }
};

//! Checks A1–A4 (with the readings above) for the coordinates `x` (one per separatrix).
inline Track_validity check_motorcycle_tracks(const Separatrix_coordinates& c, const std::vector<index_t>& x) {
  const index_t n = c.size();
  if (static_cast<index_t>(x.size()) != n) return {Track_rule::out_of_range, null_index, null_index};
  for (index_t i = 0; i < n; ++i)
    if (x[i] < 0 || x[i] > c.length(i)) return {Track_rule::out_of_range, i, x[i]};
  for (index_t i = 0; i < n; ++i) {
    const index_t len = c.length(i), o = c.opp(i), xi = x[i];
    // A1: no overlapping tracks.
    if (o != null_index && xi > len - x[o]) return {Track_rule::overlapping, i, xi};
    // A2: no crossing tracks, at every internal vertex of T_i.
    for (index_t j = 1; j < xi && j < len; ++j) {
      const Junction_crossing& l = c.left(i, j);
      const Junction_crossing& r = c.right(i, j);
      if ((l.exists() && x[l.separatrix] > l.phi) || (r.exists() && x[r.separatrix] > r.phi))
        return {Track_rule::crossing, i, j};
    }
    // A3: no inactive particles.
    if (xi == 0 && (o == null_index || x[o] != len)) return {Track_rule::inactive, i, 0};
    // A4: no dangling tracks, no L-junctions.
    if (xi > 0 && xi < len) {
      const Junction_crossing& l = c.left(i, xi);
      const Junction_crossing& r = c.right(i, xi);
      const bool crack = o != null_index && x[o] == len - xi;
      const bool l_passes = l.exists() && x[l.separatrix] >= l.phi + 1;
      const bool r_passes = r.exists() && x[r.separatrix] >= r.phi + 1;
      const bool both_stop = l.exists() && r.exists() && x[l.separatrix] == l.phi && x[r.separatrix] == r.phi;
      if (!(crack || l_passes || r_passes || both_stop)) return {Track_rule::dangling, i, xi};
    }
  }
  return {};
}

inline bool is_valid_motorcycle_tracks(const Separatrix_coordinates& c, const std::vector<index_t>& x) {
  return check_motorcycle_tracks(c, x).valid();
}

//! Per edge: 1 when the edge lies on a track T_i (the prefix of S_i up to x_i) or on the
//! mesh boundary, as `Motorcycle_graph::edge_on_graph`.
inline std::vector<std::uint8_t> track_edge_flags(const Quad_mesh& m, const Base_complex& bc,
                                                  const Separatrix_coordinates& c, const std::vector<index_t>& x) {
  const Quad_topology& t = m.topology;
  std::vector<std::uint8_t> on(t.num_edges(), 0);
  for (index_t e = 0; e < t.num_edges(); ++e) on[e] = t.is_boundary_edge(e) ? 1 : 0;
  for (index_t i = 0; i < c.size(); ++i) {
    const Separatrix& s = bc.separatrices[i];
    for (index_t q = 0; q < c.position(i, x[i]); ++q) on[t.edge(s.halfedges[q])] = 1;
  }
  return on;
}

//! The motorcycle graph of valid coordinates: one path per non-empty track (in
//! separatrix order), with its end reason and blocking path read off A4's cases.
//! \pre `is_valid_motorcycle_tracks(c, x)`
inline Motorcycle_graph tracks_to_motorcycle_graph(const Quad_mesh& m, const Base_complex& bc,
                                                   const Separatrix_coordinates& c, const std::vector<index_t>& x) {
  const Quad_topology& t = m.topology;
  Motorcycle_graph g;
  g.edge_on_graph = track_edge_flags(m, bc, c, x);
  g.edge_path.assign(t.num_edges(), null_index);
  std::vector<index_t> path_of(c.size(), null_index);
  for (index_t i = 0; i < c.size(); ++i)
    if (x[i] > 0) path_of[i] = static_cast<index_t>(g.paths.size()), g.paths.emplace_back();
  for (index_t i = 0; i < c.size(); ++i) {
    if (x[i] == 0) continue;
    const Separatrix& s = bc.separatrices[i];
    Motorcycle_path& w = g.paths[path_of[i]];
    w.kind = Seed_kind::extraordinary_vertex;
    w.seed_vertex = s.start_vertex(t);
    w.seed_halfedge = s.halfedges.front();
    const index_t p = c.position(i, x[i]);
    w.halfedges.assign(s.halfedges.begin(), s.halfedges.begin() + p);
    w.vertices.push_back(w.seed_vertex);
    for (index_t h : w.halfedges) w.vertices.push_back(t.target(h)), g.edge_path[t.edge(h)] = path_of[i];
    w.end_time = p;
    const index_t len = c.length(i);
    if (x[i] == len) {
      w.end = s.end == Separatrix_end::boundary ? Path_end::boundary
              : s.end == Separatrix_end::self_crossing ? Path_end::traced_vertex : Path_end::extraordinary_vertex;
      if (s.end == Separatrix_end::self_crossing) w.blocking_path = path_of[i];
      continue;
    }
    const index_t o = c.opp(i);
    const Junction_crossing& l = c.left(i, x[i]);
    const Junction_crossing& r = c.right(i, x[i]);
    if (o != null_index && x[o] == len - x[i]) {
      w.end = Path_end::opposite_meeting;
      w.blocking_path = path_of[o];
    } else if (l.exists() && x[l.separatrix] > l.phi) {
      w.end = Path_end::traced_vertex;
      w.blocking_path = path_of[l.separatrix];
    } else if (r.exists() && x[r.separatrix] > r.phi) {
      w.end = Path_end::traced_vertex;
      w.blocking_path = path_of[r.separatrix];
    } else {
      w.end = Path_end::multiple_meeting;
    }
  }
  return g;
}

//! G_W of the tracks (thesis 4.1), in the fixed point of enumeration/internal/track_costs.h
//! converted back to double; equals `global_path_cost(tracks_to_motorcycle_graph(...))`
//! up to 2^-33 per edge.
inline double tracks_global_cost(const Quad_mesh& m, const Base_complex& bc, const Separatrix_coordinates& c,
                                 const std::vector<index_t>& x, const std::vector<double>& theta_deg,
                                 const Path_cost_parameters& p = {}) {
  return internal::dequantize_cost(internal::Track_costs(m, bc, c, theta_deg, p).total(x));
}

//! The patch layout of the tracks (layout/patch_layout.h).
inline Patch_layout tracks_patch_layout(const Quad_mesh& m, const Base_complex& bc, const Separatrix_coordinates& c,
                                        const std::vector<index_t>& x) {
  return compute_patch_layout(m, track_edge_flags(m, bc, c, x));
}

} // namespace quadpart

#endif
