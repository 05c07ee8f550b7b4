//! \file fitting/internal/cubic_basis.h
//! Cubic B-spline basis functions and their first two derivatives, for the two knot
//! forms of `Bspline_surface` (thesis 4.2.3: uniform cubic B-splines), and Boehm knot
//! insertion for turning the uniform form into the clamped one.
#ifndef QUADPART_FITTING_INTERNAL_CUBIC_BASIS_H
#define QUADPART_FITTING_INTERNAL_CUBIC_BASIS_H

#include <quadpart/fitting/knot_form.h>
#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace quadpart {

namespace internal {

//! Values, first and second derivatives of the four cubic basis functions that are
//! non-zero on one knot span: `N[d][r]` is the d-th derivative of the basis function
//! of control point `first + r`.
struct Cubic_basis {
  int first = 0;
  double N[3][4];
};

//! Index k of the span [k, k+1] of the domain [0, L] that holds u (the last span for
//! u = L; values outside the domain use the nearest end span, i.e. the polynomial
//! continuation of the end piece).
inline int cubic_span(double u, int L) {
  double f = std::floor(u);
  if (!(f >= 0)) return 0;  // also NaN
  if (f >= L - 1) return L - 1;
  return static_cast<int>(f);
}

//! The uniform basis in closed form: on span k with t = u − k the non-zero functions
//! belong to control points k … k+3.
inline Cubic_basis uniform_cubic_basis(double u, int L) {
  Cubic_basis b;
  int k = cubic_span(u, L);
  double t = u - k, s = 1 - t, t2 = t * t, t3 = t2 * t;
  b.first = k;
  b.N[0][0] = s * s * s / 6;
  b.N[0][1] = (3 * t3 - 6 * t2 + 4) / 6;
  b.N[0][2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6;
  b.N[0][3] = t3 / 6;
  b.N[1][0] = -s * s / 2;
  b.N[1][1] = (3 * t2 - 4 * t) / 2;
  b.N[1][2] = (-3 * t2 + 2 * t + 1) / 2;
  b.N[1][3] = t2 / 2;
  b.N[2][0] = s;
  b.N[2][1] = 3 * t - 2;
  b.N[2][2] = -3 * t + 1;
  b.N[2][3] = t;
  return b;
}

//! Knot t_k of a cubic with `c` control points in the given form (0 ≤ k ≤ c + 3).
inline double cubic_knot(Knot_form form, int c, int k) {
  if (form == Knot_form::uniform) return k - 3.0;
  return static_cast<double>(std::clamp(k - 3, 0, c - 3));
}

//! The basis on knot span s ([t_s, t_{s+1}], non-empty) of any cubic knot vector `t`:
//! the functions of control points s − 3 … s.
inline Cubic_basis general_cubic_basis_at(const double* t, double u, int s) {
  Cubic_basis b;
  b.first = s - 3;
  // ndu[j][r] (r < j): knot differences; ndu[r][j] (r ≤ j): basis of degree j.
  double ndu[4][4], left[4], right[4];
  ndu[0][0] = 1;
  for (int j = 1; j <= 3; ++j) {
    left[j] = u - t[s + 1 - j];
    right[j] = t[s + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      double q = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * q;
      saved = left[j - r] * q;
    }
    ndu[j][j] = saved;
  }
  for (int r = 0; r <= 3; ++r) b.N[0][r] = ndu[r][3];
  // Derivatives: differences of the lower-degree functions divided by knot spans.
  for (int r = 0; r <= 3; ++r) {
    double a[2][4] = {{1, 0, 0, 0}, {0, 0, 0, 0}};
    int s1 = 0, s2 = 1;
    for (int d = 1; d <= 2; ++d) {
      double sum = 0;
      const int rk = r - d, pk = 3 - d;
      if (r >= d) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        sum = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk, j2 = (r - 1 <= pk) ? d - 1 : 3 - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        sum += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][d] = -a[s1][d - 1] / ndu[pk + 1][r];
        sum += a[s2][d] * ndu[r][pk];
      }
      b.N[d][r] = sum;
      std::swap(s1, s2);
    }
  }
  for (int r = 0; r <= 3; ++r) {
    b.N[1][r] *= 3;
    b.N[2][r] *= 6;
  }
  return b;
}

//! The basis on the span of u for any knot vector `t` (flat, c + 4 knots) whose span
//! k + 3 is [k, k+1]: the triangular Cox–de Boor scheme with derivatives.
inline Cubic_basis general_cubic_basis(const double* t, double u, int L) {
  return general_cubic_basis_at(t, u, cubic_span(u, L) + 3);
}

//! Inserts the knot `x` (inside the domain, ends included) once into the cubic curve
//! (`knots`, `ctrl`): Boehm's algorithm.
inline void insert_knot(std::vector<double>& knots, std::vector<Vec3>& ctrl, double x) {
  // span s: knots[s] <= x < knots[s+1], taken as the last such index
  int s = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), x) - knots.begin()) - 1;
  s = std::min(s, static_cast<int>(ctrl.size()) - 1);
  std::vector<Vec3> out(ctrl.size() + 1);
  for (int i = 0; i <= s - 3; ++i) out[i] = ctrl[i];
  for (int i = s - 2; i <= s; ++i) {  // s >= 3 for knots inside the domain
    double den = knots[i + 3] - knots[i];
    double alpha = den > 0 ? (x - knots[i]) / den : 0.0;
    out[i] = (1 - alpha) * ctrl[i - 1] + alpha * ctrl[i];
  }
  for (std::size_t i = static_cast<std::size_t>(s) + 1; i < out.size(); ++i) out[i] = ctrl[i - 1];
  knots.insert(knots.begin() + s + 1, x);
  ctrl = std::move(out);
}

//! The clamped control points of the uniform cubic curve `ctrl` restricted to its domain
//! [0, c − 3]: insert 0 and c − 3 until they have multiplicity 4, then drop the three
//! outer control points on each side. Same count c, same curve on the domain.
inline std::vector<Vec3> uniform_to_clamped(const std::vector<Vec3>& ctrl) {
  const int c = static_cast<int>(ctrl.size());
  std::vector<double> knots(c + 4);
  for (int k = 0; k < c + 4; ++k) knots[k] = k - 3.0;
  std::vector<Vec3> p = ctrl;
  for (int r = 0; r < 3; ++r) insert_knot(knots, p, 0.0);
  for (int r = 0; r < 3; ++r) insert_knot(knots, p, static_cast<double>(c - 3));
  return std::vector<Vec3>(p.begin() + 3, p.begin() + 3 + c);
}

} // namespace internal
} // namespace quadpart

#endif
