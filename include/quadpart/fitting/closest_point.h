//! \file fitting/closest_point.h
//! `closest_point`: foot point of a point on a `Bspline_surface` by Newton iteration
//! from a starting parameter, kept inside the parameter domain. Used for the mesh →
//! surface deviation, started at a vertex's grid parameters.
#ifndef QUADPART_FITTING_CLOSEST_POINT_H
#define QUADPART_FITTING_CLOSEST_POINT_H

#include <quadpart/fitting/bspline_surface.h>

#include <algorithm>
#include <cmath>

namespace quadpart {

struct Closest_point_options {
  int max_iterations = 50;
  //! Converged when a step moves (u, v) by less than this (parameter units).
  double parameter_tolerance = 1e-13;
};

struct Closest_point {
  double u = 0, v = 0;
  Vec3 point;
  double distance = 0;
  int iterations = 0;
  bool converged = false;
};

//! Local minimum of |S(u, v) − p| over the domain, reached from (u0, v0) (clamped to
//! the domain). Newton on f = |S − p|² / 2 with gradient (S_u·r, S_v·r), r = S − p, and
//! Hessian [S_u·S_u + S_uu·r, S_u·S_v + S_uv·r; …; S_v·S_v + S_vv·r]; where that
//! Hessian is not positive definite the Gauss–Newton matrix (the r-free terms) is
//! used. A parameter on a side of the domain whose gradient points outwards is held
//! (projected Newton), and every step is halved until f does not increase.
inline Closest_point closest_point(const Bspline_surface& s, const Vec3& p, double u0, double v0,
                                   const Closest_point_options& options = {}) {
  const double U = s.u_max(), V = s.v_max();
  double u = std::clamp(u0, 0.0, U), v = std::clamp(v0, 0.0, V);
  Closest_point out;
  Vec3 r = s.evaluate(u, v) - p;
  double f = dot(r, r);
  for (int it = 0; it < options.max_iterations; ++it) {
    out.iterations = it + 1;
    const Surface_derivatives d = s.derivatives(u, v);
    r = d.S - p;
    const double gu = dot(d.Su, r), gv = dot(d.Sv, r);
    const double juu = dot(d.Su, d.Su), juv = dot(d.Su, d.Sv), jvv = dot(d.Sv, d.Sv);
    double huu = juu + dot(d.Suu, r), huv = juv + dot(d.Suv, r), hvv = jvv + dot(d.Svv, r);
    const bool hold_u = (u <= 0 && gu > 0) || (u >= U && gu < 0);
    const bool hold_v = (v <= 0 && gv > 0) || (v >= V && gv < 0);
    double du = 0, dv = 0;
    if (!hold_u && !hold_v) {
      double det = huu * hvv - huv * huv;
      if (!(huu > 0 && det > 1e-300)) {
        huu = juu;
        huv = juv;
        hvv = jvv;
        det = huu * hvv - huv * huv;
      }
      if (det > 1e-300 && huu > 0) {
        du = -(hvv * gu - huv * gv) / det;
        dv = -(huu * gv - huv * gu) / det;
      }
    } else if (!hold_u) {
      const double h = huu > 0 ? huu : juu;
      if (h > 0) du = -gu / h;
    } else if (!hold_v) {
      const double h = hvv > 0 ? hvv : jvv;
      if (h > 0) dv = -gv / h;
    }
    if (du == 0 && dv == 0) {
      out.converged = true;
      break;
    }
    double t = 1, nu = u, nv = v, nf = f;
    bool accepted = false;
    for (int halving = 0; halving < 40; ++halving, t *= 0.5) {
      nu = std::clamp(u + t * du, 0.0, U);
      nv = std::clamp(v + t * dv, 0.0, V);
      Vec3 nr = s.evaluate(nu, nv) - p;
      nf = dot(nr, nr);
      if (nf <= f) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      out.converged = true;  // no descent left: a (numerical) local minimum
      break;
    }
    const double moved = std::abs(nu - u) + std::abs(nv - v);
    u = nu;
    v = nv;
    f = nf;
    if (moved < options.parameter_tolerance) {
      out.converged = true;
      break;
    }
  }
  out.u = u;
  out.v = v;
  out.point = s.evaluate(u, v);
  out.distance = norm(out.point - p);
  return out;
}

} // namespace quadpart

#endif
