//! \file tracing/motorcycle_graph.h
//! What the motorcycle tracer produces: the path set of thesis 4.1 ("Definitions")
//! and the per-edge "on the graph" flags.
#ifndef QUADPART_TRACING_MOTORCYCLE_GRAPH_H
#define QUADPART_TRACING_MOTORCYCLE_GRAPH_H

#include <quadpart/mesh/quad_topology.h>

#include <cstdint>
#include <vector>

namespace quadpart {

//! Where a path's seed came from.
enum class Seed_kind : std::uint8_t {
  extraordinary_vertex, //!< one of the particles of an extraordinary vertex (thesis 2.2.1)
  extra_seed,           //!< a caller-given seed at a regular vertex (feature curves, 4.2.2.3)
  crease_branch,        //!< a left or right branch of a path stopped at a crease (EMG, 3.3)
  fixed                 //!< a caller-given fixed path, on the graph from the start
};

//! Why a path stopped (doc/decisions.md, "Motorcycle rules").
enum class Path_end : std::uint8_t {
  traced_vertex,        //!< reached a vertex traced before (own track or another's)
  extraordinary_vertex, //!< reached an extraordinary vertex (or a seed vertex) traced from the start
  boundary,             //!< reached the mesh boundary
  opposite_meeting,     //!< met a particle coming from the opposite direction at an untraced vertex
  right_hand_rule,      //!< lost a perpendicular meeting at an untraced vertex
  multiple_meeting,     //!< three or four particles reached an untraced vertex at once
  head_on_mid_edge,     //!< met a particle head-on in the middle of an edge
  head_on_near_vertex,  //!< variable speed: met a particle head-on on an edge, off its midpoint
  crease,               //!< EMG: stopped at a crease and branched (thesis 3.3)
  fixed                 //!< a fixed path given by the caller
};

//! One path W = <v_1, e_1, v_2, ..., v_m> (thesis 4.1). `halfedges[k]` runs from
//! `vertices[k]` to `vertices[k+1]`, so `vertices.size() == halfedges.size() + 1`.
struct Motorcycle_path {
  Seed_kind kind = Seed_kind::extraordinary_vertex;
  index_t seed_vertex = null_index;   //!< v_1
  index_t seed_halfedge = null_index; //!< e_1, leaving v_1 (the seed <v_1, e_1>)
  index_t parent = null_index;        //!< crease branches: the path that branched
  std::vector<index_t> vertices;
  std::vector<index_t> halfedges;
  Path_end end = Path_end::fixed;
  //! The path whose track stopped this one (its own id for a self-crossing; the other
  //! particle for a meeting); null_index at the boundary, an extraordinary vertex, and
  //! for meetings of three or more particles.
  index_t blocking_path = null_index;
  //! Head-on meetings on an edge (`head_on_mid_edge`): the halfedge this particle was
  //! travelling along when it stopped, from `vertices.back()`. The edge is on the graph
  //! and counts half in this path's cost (doc/decisions.md). null_index otherwise.
  index_t mid_edge_halfedge = null_index;
  //! Time at which the path stopped, in the speed policy's integer time unit (for a
  //! meeting on an edge, the meeting time rounded down).
  std::int64_t end_time = 0;
};

//! The result of `trace_motorcycle_graph`.
struct Motorcycle_graph {
  std::vector<Motorcycle_path> paths;
  //! Per edge: 1 when the edge is a partition boundary, i.e. traced by a path or on the
  //! mesh boundary (boundary edges count as graph edges, doc/decisions.md).
  std::vector<std::uint8_t> edge_on_graph;
  //! Per edge: the path that traced it first (the smaller id of two particles meeting
  //! head-on in its middle; null_index for untraced and mesh-boundary edges).
  std::vector<index_t> edge_path;

  std::size_t num_paths() const { return paths.size(); }
};

} // namespace quadpart

#endif
