// Shared fixtures of the fitting tests: seeded random control grids with the end
// conditions of thesis 4.2.3, and sampling of a surface at its data parameters.
#ifndef QUADPART_TEST_FITTING_FIXTURES_H
#define QUADPART_TEST_FITTING_FIXTURES_H

#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/fitting/point_grid.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace quadpart_test {

using quadpart::Bspline_surface;
using quadpart::Knot_form;
using quadpart::Point_grid;
using quadpart::Vec3;

//! A wavy height field plus seeded noise on an nu × nv control grid.
inline std::vector<Vec3> random_control_grid(int nu, int nv, unsigned seed, double noise = 0.3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  std::vector<Vec3> c(static_cast<std::size_t>(nu) * nv);
  for (int l = 0; l < nv; ++l)
    for (int k = 0; k < nu; ++k)
      c[static_cast<std::size_t>(l) * nu + k] = {k + u(rng), l + u(rng), std::sin(0.7 * k) * std::cos(0.5 * l) + u(rng)};
  return c;
}

//! Imposes an end condition of 4.2.3 on both ends of every row and column:
//! free: C_0 = C_1; natural: C_0 = 2 C_1 − C_2.
inline void impose_end_condition(std::vector<Vec3>& c, int nu, int nv, quadpart::End_condition e) {
  auto at = [&](int k, int l) -> Vec3& { return c[static_cast<std::size_t>(l) * nu + k]; };
  auto fix = [&](Vec3& x0, const Vec3& x1, const Vec3& x2) {
    x0 = e == quadpart::End_condition::free ? x1 : 2.0 * x1 - x2;
  };
  for (int l = 0; l < nv; ++l) {
    fix(at(0, l), at(1, l), at(2, l));
    fix(at(nu - 1, l), at(nu - 2, l), at(nu - 3, l));
  }
  for (int k = 0; k < nu; ++k) {
    fix(at(k, 0), at(k, 1), at(k, 2));
    fix(at(k, nv - 1), at(k, nv - 2), at(k, nv - 3));
  }
}

//! S sampled at (i u_max / m, j v_max / n).
inline Point_grid sample(const Bspline_surface& s, int m, int n) {
  Point_grid g;
  g.m = m;
  g.n = n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= m; ++i)
      g.points.push_back(s.evaluate(i == m ? s.u_max() : i * s.u_max() / m, j == n ? s.v_max() : j * s.v_max() / n));
  return g;
}

inline double diagonal(const std::vector<Vec3>& p) {
  Vec3 lo = p[0], hi = p[0];
  for (const Vec3& q : p) {
    lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
    hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
  }
  return quadpart::norm(hi - lo);
}

inline double max_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, quadpart::norm(a[i] - b[i]));
  return d;
}

} // namespace quadpart_test

#endif
