//! \file layout/path_cost.h
//! The path cost of thesis 4.1: F(W) = -C(W) + α D(W), with C(W) = Σ θ(e) in radians
//! over the edges of W and D(W) the number of its edges with θ(e) ≤ ε; the global cost
//! G_W = Σ_k F(W_k). An edge where two particles met head-on counts half in each of
//! the two paths (doc/decisions.md, "Motorcycle rules"). Fixed paths count like the others.
#ifndef QUADPART_LAYOUT_PATH_COST_H
#define QUADPART_LAYOUT_PATH_COST_H

#include <quadpart/exceptions.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <cmath>
#include <string>
#include <vector>

namespace quadpart {

//! Parameters of F(W) (the parameter table (doc/manual.md); angles in degrees).
struct Path_cost_parameters {
  double alpha = 0.4;    //!< α, weight of the flat-edge count D(W)
  double epsilon = 57.3; //!< ε in degrees: edges with θ(e) ≤ ε are flat (d(e) = 1)
};

namespace internal {
inline double edge_cost(double theta_deg, const Path_cost_parameters& p) {
  return -theta_deg * (M_PI / 180.0) + (theta_deg <= p.epsilon ? p.alpha : 0.0);
}
inline void require_angles(const std::vector<double>& theta_deg, index_t e) {
  if (e < 0 || static_cast<std::size_t>(e) >= theta_deg.size())
    throw Invalid_parameter("path edge " + std::to_string(e) + " has no dihedral angle (" +
                            std::to_string(theta_deg.size()) + " given)");
}
} // namespace internal

//! F(W) of one path. \param theta_deg θ(e) in degrees per edge id (geometry/dihedral_angles.h)
//! \param t the topology the path was traced on (halfedge → edge)
inline double path_cost(const Motorcycle_path& w, const Quad_topology& t, const std::vector<double>& theta_deg,
                        const Path_cost_parameters& p = {}) {
  double f = 0.0;
  for (index_t h : w.halfedges) {
    const index_t e = t.edge(h);
    internal::require_angles(theta_deg, e);
    f += internal::edge_cost(theta_deg[e], p);
  }
  if (w.mid_edge_halfedge != null_index) {
    const index_t e = t.edge(w.mid_edge_halfedge);
    internal::require_angles(theta_deg, e);
    f += 0.5 * internal::edge_cost(theta_deg[e], p);
  }
  return f;
}

//! G_W = Σ F(W_k) over all paths of the graph.
inline double global_path_cost(const Motorcycle_graph& g, const Quad_topology& t, const std::vector<double>& theta_deg,
                               const Path_cost_parameters& p = {}) {
  double sum = 0.0;
  for (const Motorcycle_path& w : g.paths) sum += path_cost(w, t, theta_deg, p);
  return sum;
}

} // namespace quadpart

#endif
