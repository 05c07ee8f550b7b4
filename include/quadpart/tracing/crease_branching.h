//! \file tracing/crease_branching.h
//! Branch policies of the motorcycle tracer: whether a particle that would go straight
//! on stops and branches into its left and right paths instead.
//!
//! A policy is a copyable class with
//! - `bool branches(const Quad_mesh& m, index_t h_in, index_t h_out) const`: the particle
//!   arrived along `h_in` at an untraced regular vertex it won, and would continue along `h_out`.
#ifndef QUADPART_TRACING_CREASE_BRANCHING_H
#define QUADPART_TRACING_CREASE_BRANCHING_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/safe_scale.h>

#include <cmath>
#include <string>

namespace quadpart {

//! Plain motorcycle graph: particles always go straight on.
struct No_crease_branching {
  bool branches(const Quad_mesh&, index_t, index_t) const { return false; }
};

//! Extended motorcycle graph (EMG, thesis 3.3): a particle stops where the turning
//! angle between two consecutive edges of its path exceeds T_ψ, and branches into the
//! left and right paths. The turning angle is 0° for a straight continuation
//! (reference/doc/thesis_readings.md, "3.3 EMG"); a zero-length edge never branches.
//! Options of `Crease_branching` (key `crease_angle`).
struct Crease_branching_options {
  double crease_angle = 40.0;  //!< T_ψ in degrees, in [0, 180)
};

class Crease_branching {
public:
  explicit Crease_branching(const Crease_branching_options& options = {}) : Crease_branching(options.crease_angle) {}
  //! \param crease_angle T_ψ in degrees, in [0, 180)
  explicit Crease_branching(double crease_angle) : angle_deg_(crease_angle) {
    if (!(crease_angle >= 0.0 && crease_angle < 180.0))
      throw Invalid_parameter("crease_angle must lie in [0, 180) degrees, got " + std::to_string(crease_angle));
    cos_limit_ = std::cos(crease_angle * M_PI / 180.0);
  }
  double crease_angle() const { return angle_deg_; }

  bool branches(const Quad_mesh& m, index_t h_in, index_t h_out) const {
    const Quad_topology& t = m.topology;
    // The turning angle has no unit: huge or tiny edges are scaled by a power of two.
    const Vec3 &p = m.point(t.origin(h_in)), &q = m.point(t.target(h_in)), &r = m.point(t.origin(h_out)),
               &u = m.point(t.target(h_out));
    const double s = safe_scale({p, q, r, u});
    Vec3 a = q * s - p * s;
    Vec3 b = u * s - r * s;
    double la = norm(a), lb = norm(b);
    if (la == 0.0 || lb == 0.0) return false;
    // angle > T_psi  <=>  cos(angle) < cos(T_psi)
    return dot(a, b) < cos_limit_ * la * lb;
  }

private:
  double angle_deg_;
  double cos_limit_;
};

} // namespace quadpart

#endif
