//! \file tracing/speed_policies.h
//! Speed policies of the motorcycle tracer: how long a particle takes for one edge.
//!
//! A policy is a copyable class with
//! - `std::int64_t duration(index_t e) const`: the time for edge e, a positive integer.
//!
//! Times are integers so that every comparison the tracer makes (which particle comes
//! first, do two arrive together) is exact and deterministic (issue 3: "never
//! floating-point noise or container order").
#ifndef QUADPART_TRACING_SPEED_POLICIES_H
#define QUADPART_TRACING_SPEED_POLICIES_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace quadpart {

//! Eppstein's motorcycle graph (thesis 2.2.1): every particle moves one edge per time step.
struct Constant_speed {
  std::int64_t duration(index_t) const { return 1; }
};

//! Speed control (SC, thesis 4.2.2.1): on edge e a particle moves at f = T(θ(e)/(π/2)),
//! T(x) = γ for x ≤ γ, x for γ < x ≤ 1, 1 for x > 1.
//!
//! Time is counted in units of 2^-20 of the time one edge takes at speed 1: edge e takes
//! `round(2^20 / f(e))` units. The rounding (at most 2^-21 of an edge-time per edge) is
//! a deterministic function of θ(e), so arrival times are exact integer sums; two
//! arrivals whose rounded times are equal are simultaneous and follow the meeting rules.
//! Bound: after n edges an arrival time is off the real-number time by at most n/2 units
//! (n·2^-21 edge-times), so two arrivals after n1 and n2 edges keep their real order
//! whenever their real times differ by more than (n1 + n2)·2^-21; closer ones may be
//! decided as a tie. With γ ≥ 2^-20 every duration fits, and paths of 10^8 edges stay
//! below 2^63.
//! Options of `Speed_control` (key `gamma`).
struct Speed_control_options {
  double gamma = 0.01;  //!< γ of thesis 4.2.2.1, in [2^-20, 1]
};

class Speed_control {
public:
  static constexpr std::int64_t unit = std::int64_t(1) << 20;

  //! \param theta_deg θ(e) in degrees per edge (geometry/dihedral_angles.h)
  //! \param gamma γ of thesis 4.2.2.1, in [2^-20, 1] (`Speed_control_options`)
  Speed_control(const std::vector<double>& theta_deg, const Speed_control_options& options)
      : Speed_control(theta_deg, options.gamma) {}
  explicit Speed_control(const std::vector<double>& theta_deg) : Speed_control(theta_deg, Speed_control_options()) {}
  Speed_control(const std::vector<double>& theta_deg, double gamma) : gamma_(gamma) {
    if (!(gamma > 0.0 && gamma <= 1.0) || gamma < 1.0 / double(unit))
      throw Invalid_parameter("gamma must lie in [2^-20, 1], got " + std::to_string(gamma));
    duration_.resize(theta_deg.size());
    for (std::size_t e = 0; e < theta_deg.size(); ++e)
      duration_[e] = std::llround(double(unit) / speed(theta_deg[e]));
  }

  //! f = T(θ/(π/2)) for θ in degrees.
  double speed(double theta_deg) const {
    double x = theta_deg / 90.0;
    return x <= gamma_ ? gamma_ : (x <= 1.0 ? x : 1.0);
  }
  double gamma() const { return gamma_; }
  std::int64_t duration(index_t e) const { return duration_[e]; }

private:
  double gamma_;
  std::vector<std::int64_t> duration_;
};

} // namespace quadpart

#endif
