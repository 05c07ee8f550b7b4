//! \file tracing/trace_motorcycle_graph.h
//! Motorcycle graph tracing (thesis 2.2.1; EMG 3.3; SC 4.2.2.1) under exactly the
//! rules of doc/decisions.md ("Motorcycle rules").
//!
//! Particles start at every extraordinary vertex, one per incident interior edge, and
//! at the caller's extra seeds; they move along edges, straight on at regular vertices.
//! A particle stops on reaching a vertex already traced (its own track, another's, an
//! extraordinary vertex, a seed) or the boundary. Particles that reach an untraced vertex
//! at the same time meet: two from opposite directions both stop; two from perpendicular
//! directions follow the right-hand rule (the one coming from the right of the other,
//! looking along the other's direction of travel and with respect to the faces'
//! orientation, continues); three or four all stop. Two particles meeting head-on in
//! the middle of an edge trace it and both stop there.
//!
//! "Already traced" at one time step: a vertex is traced from the time a particle first
//! reaches it (time 0 for extraordinary vertices, seeds and fixed paths). A particle
//! arriving at time t stops when the vertex was traced at a time < t, whether the
//! particle that traced it is still sitting on it, has left it or has stopped there.
//! Arrivals at exactly the same time t at an untraced vertex are a meeting, decided by
//! the meeting rules, never by processing order. A vertex that a particle is heading
//! for but has not reached is not traced yet.
//!
//! \code
//!   quadpart::Motorcycle_graph g = quadpart::trace_motorcycle_graph(mesh);   // MCG
//!   auto theta = quadpart::dihedral_angles(mesh);
//!   auto sc = quadpart::trace_motorcycle_graph(mesh, {}, quadpart::Speed_control(theta));
//!   auto emg = quadpart::trace_motorcycle_graph(mesh, {}, quadpart::Constant_speed{},
//!                                               quadpart::Crease_branching(40));
//! \endcode
#ifndef QUADPART_TRACING_TRACE_MOTORCYCLE_GRAPH_H
#define QUADPART_TRACING_TRACE_MOTORCYCLE_GRAPH_H

#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/tracing/crease_branching.h>
#include <quadpart/tracing/internal/motorcycle_tracer.h>
#include <quadpart/tracing/motorcycle_graph.h>
#include <quadpart/tracing/speed_policies.h>

#include <type_traits>
#include <unordered_map>
#include <vector>

namespace quadpart {

//! Traces the motorcycle graph of `m` (index-based core).
//! \tparam SpeedPolicy `Constant_speed` (Eppstein's MCG) or `Speed_control` (SC)
//! \tparam BranchPolicy `No_crease_branching` or `Crease_branching` (EMG)
//! \pre `m` is a validated quad mesh (`make_quad_mesh`).
//! \post every path ends; `edge_on_graph` holds the traced and the boundary edges.
//! Runs in O(T log P) for T traced edges and P particles, on plain arrays.
template <typename SpeedPolicy = Constant_speed, typename BranchPolicy = No_crease_branching>
Motorcycle_graph trace_motorcycle_graph(const Quad_mesh& m, const Tracing_options& options = {},
                                        const SpeedPolicy& speed = SpeedPolicy(),
                                        const BranchPolicy& branch = BranchPolicy()) {
  return internal::Motorcycle_tracer<SpeedPolicy, BranchPolicy>(m, options, speed, branch).run();
}

//! Which tracer the FaceGraph overload runs.
enum class Tracing_speed { constant, speed_control };

//! Options of the FaceGraph overload (angles in degrees, the parameter table (doc/manual.md)).
template <typename FaceGraph>
struct Motorcycle_tracing_options {
  using halfedge_descriptor = typename boost::graph_traits<FaceGraph>::halfedge_descriptor;
  Tracing_speed speed = Tracing_speed::constant; //!< constant: MCG; speed_control: SC
  double gamma = Speed_control_options().gamma;  //!< γ of SC (4.2.2.1)
  bool crease_branching = false;                 //!< EMG (3.3)
  double crease_angle = Crease_branching_options().crease_angle;  //!< T_ψ of EMG, degrees
  Right_hand_rule right_hand_rule = Right_hand_rule::from_right_continues;
  //! Extra seeds: halfedges leaving regular vertices (the seed <origin, edge>).
  std::vector<halfedge_descriptor> extra_seeds;
};

namespace internal {
template <typename FaceGraph>
Motorcycle_graph trace_indexed(const Indexed_quad_mesh<FaceGraph>& im, const Motorcycle_tracing_options<FaceGraph>& o) {
  Tracing_options to;
  to.right_hand_rule = o.right_hand_rule;
  if (!o.extra_seeds.empty()) {
    std::unordered_map<typename Motorcycle_tracing_options<FaceGraph>::halfedge_descriptor, index_t> index;
    for (std::size_t h = 0; h < im.halfedges.size(); ++h) index.emplace(im.halfedges[h], static_cast<index_t>(h));
    for (auto h : o.extra_seeds) {
      auto it = index.find(h);
      if (it == index.end()) throw Invalid_parameter("an extra seed is not a halfedge of the mesh");
      to.extra_seeds.push_back(it->second);
    }
  }
  if (o.speed == Tracing_speed::constant && !o.crease_branching)
    return trace_motorcycle_graph(im.mesh, to);
  if (o.speed == Tracing_speed::constant)
    return trace_motorcycle_graph(im.mesh, to, Constant_speed{}, Crease_branching(o.crease_angle));
  Speed_control sc(dihedral_angles(im.mesh), o.gamma);
  if (!o.crease_branching) return trace_motorcycle_graph(im.mesh, to, sc);
  return trace_motorcycle_graph(im.mesh, to, sc, Crease_branching(o.crease_angle));
}
} // namespace internal

//! Traces the motorcycle graph of any FaceGraph and writes, for every edge, whether it
//! is on the graph (traced or on the mesh boundary) into `edge_on_graph_map`
//! (key `edge_descriptor`, value convertible from bool). Returns the number of paths.
//! \param np optional `vertex_point_map`
//! \throws Invalid_input when `g` is not a valid quad mesh; Invalid_parameter for bad options.
template <typename FaceGraph, typename EdgeOnGraphMap, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!std::is_same<FaceGraph, Quad_mesh>::value>>
std::size_t trace_motorcycle_graph(const FaceGraph& g, EdgeOnGraphMap edge_on_graph_map,
                                   const Motorcycle_tracing_options<FaceGraph>& options = {},
                                   const NamedParameters& np = parameters::default_values()) {
  auto im = make_quad_mesh(g, np);
  Motorcycle_graph mg = internal::trace_indexed(im, options);
  put_edge_flags(im, g, edge_on_graph_map, mg.edge_on_graph);
  return mg.num_paths();
}

} // namespace quadpart

#endif
