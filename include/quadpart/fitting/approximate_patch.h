//! \file fitting/approximate_patch.h
//! `approximate_patch`: least-squares bicubic B-spline with fewer control points than
//! data points (data reduction; `control_ratio` of doc/decisions.md), an optional smoothing
//! term, and optional fixed boundary curves so that patches sharing a whole side can
//! share its control points (G0). Complements the interpolation of thesis 4.2.3; the
//! least-squares step of 3.7 ("Fitting of B-splines") works the same way.
//!
//! Data point P_{i,j} gets the uniform parameters (u_i, v_j) = (i (nu − 3) / m,
//! j (nv − 3) / n) (quad meshes are regularly sampled, thesis 4.2.3). With the basis
//! matrices A ((m+1) × nu, A_{ik} = N_k(u_i)) and B ((n+1) × nv) the control grid D
//! minimises
//!   ‖A D Bᵀ − P‖² + λ_u ‖L_u D Bᵀ‖² + λ_v ‖A D L_vᵀ‖² + λ_u λ_v ‖L_u D L_vᵀ‖²,
//! L the second-difference matrices of the control rows (a thin-plate-like bending
//! penalty). This is the tensor-product form of smoothing: its normal equations
//! (AᵀA + λ_u L_uᵀL_u) D (BᵀB + λ_v L_vᵀL_v) = Aᵀ P B split into banded solves along
//! u and along v (half-bandwidth 3), O(data + control points) in all.
//! λ_u = smoothing · (m + 1) / nu makes `smoothing` independent of the data density.
//! With all four boundaries fixed and general knots, optional tangent-continuity
//! constraints on the first interior control rows (`cross_tangent_normals`, key `g1`;
//! fitting/internal/cross_tangent_constraints.h).
#ifndef QUADPART_FITTING_APPROXIMATE_PATCH_H
#define QUADPART_FITTING_APPROXIMATE_PATCH_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/internal/banded_solve.h>
#include <quadpart/fitting/internal/cross_tangent_constraints.h>
#include <quadpart/fitting/knot_form.h>
#include <quadpart/fitting/point_grid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace quadpart {

//! How B-spline surfaces are fitted: interpolation of the data points (quad patches
//! only) or least squares (`Approximation_options`).
enum class Fit_method { interpolate, approximate };

struct Approximation_options {
  //! Control points per data point along each side (doc/decisions.md `control_ratio`).
  double control_ratio = 0.25;
  //! Never fewer control points per side than this (a cubic needs 4).
  int min_control_points = 4;
  //! Explicit control grid size; 0 takes the size from `control_ratio`.
  int control_points_u = 0, control_points_v = 0;
  //! Weight of the second-difference smoothing term (0: plain least squares). A side
  //! with fewer data points than control points always gets at least 1e-8, which
  //! picks the smoothest of the exact fits.
  double smoothing = 0;
  Knot_form knot_form = Knot_form::clamped;
  //! Optional fixed boundary curves, indexed by `Side`: the control points of the
  //! boundary curve in increasing parameter (nv of them on u sides, nu on v sides),
  //! i.e. the boundary row of the clamped control grid. Requires `Knot_form::clamped`;
  //! where two fixed sides meet their corner control points must agree.
  std::array<std::optional<std::vector<Vec3>>, 4> fixed_boundary;
  //! Optional general clamped knot vectors (fitting/bspline_curve.h) on [0, U] and
  //! [0, V]; they set the control grid size (knots − 4) and need `Knot_form::clamped`.
  //! Data point (i, j) then sits at (i U / m, j V / n). Empty: the integer knots of the
  //! knot form.
  std::vector<double> knots_u, knots_v;
  //! Optional G1 targets per `Side` (key `g1`; fitting/internal/cross_tangent_constraints.h):
  //! one unit normal per grid point of the side, equally spaced over the side's parameter
  //! domain, the zero vector where the side is not smooth; empty: the side is free of
  //! them. The first interior control row next to the side then keeps its cross-boundary
  //! differences normal to the field. Needs all four `fixed_boundary` and `knots_u`/`_v`.
  std::array<std::vector<Vec3>, 4> cross_tangent_normals;
};

//! Control points along a side with `data_points` data points: max(minimum, round(ratio · data_points)).
//! \throws Invalid_parameter when ratio is not a positive finite number
inline int control_points_for(int data_points, double ratio, int minimum = 4) {
  if (!(ratio > 0) || !std::isfinite(ratio))
    throw Invalid_parameter("control_ratio must be a positive number, got " + std::to_string(ratio));
  return std::max(std::max(minimum, 4), static_cast<int>(std::lround(ratio * data_points)));
}

namespace internal {

//! Basis functions of a cubic with c control points at the data parameters
//! u_i = i (c − 3) / m, i = 0 … m.
inline std::vector<Cubic_basis> data_basis(int m, int c, Knot_form form) {
  std::vector<double> knots(c + 4);
  for (int k = 0; k < c + 4; ++k) knots[k] = cubic_knot(form, c, k);
  std::vector<Cubic_basis> out(m + 1);
  const double L = c - 3.0;
  for (int i = 0; i <= m; ++i) {
    double u = i == m ? L : i * L / m;
    out[i] = form == Knot_form::uniform ? uniform_cubic_basis(u, c - 3) : general_cubic_basis(knots.data(), u, c - 3);
  }
  return out;
}

//! Basis functions of a general clamped cubic at u_i = i U / m, i = 0 … m, U its domain end.
inline std::vector<Cubic_basis> data_basis(int m, const std::vector<double>& knots) {
  const double U = knots[knots.size() - 4];
  std::vector<Cubic_basis> out(m + 1);
  for (int i = 0; i <= m; ++i) out[i] = clamped_cubic_basis(knots, i == m ? U : i * U / m);
  return out;
}

//! AᵀA + λ LᵀL (half-bandwidth 3).
inline Band_matrix normal_matrix(const std::vector<Cubic_basis>& basis, int c, double lambda) {
  Band_matrix g(c, 3);
  for (const Cubic_basis& b : basis)
    for (int r = 0; r < 4; ++r)
      for (int s = r; s < 4; ++s) g.at(b.first + r, b.first + s) += b.N[0][r] * b.N[0][s];
  if (lambda > 0) {
    const double d[3] = {1, -2, 1};
    for (int r0 = 0; r0 + 2 < c; ++r0)
      for (int r = 0; r < 3; ++r)
        for (int s = r; s < 3; ++s) g.at(r0 + r, r0 + s) += lambda * d[r] * d[s];
  }
  return g;
}

//! The control grid size `approximate_patch` chooses for an m × n grid: explicit
//! counts when given, else `control_points_for` of each side's data point count. A
//! side's count depends on its edge count only, so two patches that share a whole side
//! choose the same count along it (what sharing its control points needs).
inline std::pair<int, int> control_grid_size(int m, int n, const Approximation_options& options) {
  if (!options.knots_u.empty() || !options.knots_v.empty()) {
    auto count = [&](const std::vector<double>& k, int data_points) {
      return k.empty() ? control_points_for(data_points, options.control_ratio, options.min_control_points)
                       : static_cast<int>(k.size()) - 4;
    };
    return {count(options.knots_u, m + 1), count(options.knots_v, n + 1)};
  }
  const int cu = options.control_points_u > 0 ? options.control_points_u
                                              : control_points_for(m + 1, options.control_ratio, options.min_control_points);
  const int cv = options.control_points_v > 0 ? options.control_points_v
                                              : control_points_for(n + 1, options.control_ratio, options.min_control_points);
  return {cu, cv};
}

//! Weight of the second-difference term for a side with `data_points` data points and
//! c control points (see the file comment).
inline double smoothing_weight(double smoothing, int data_points, int c) {
  double w = std::max(smoothing, data_points < c ? 1e-8 : 0.0);
  return w * data_points / c;
}

//! Least squares with all four boundary rows of the control grid `D` fixed (general
//! knots `ku`, `kv`, bases `bu`, `bv` at the data parameters): the interior starts as the
//! discrete Coons net of the boundary rows (bilinear blend at the Greville abscissae),
//! then the correction X (zero on the boundary) minimising ‖A X Bᵀ − (P − A D Bᵀ)‖² is
//! added, solved as (A_fᵀA_f + μ) X (B_fᵀB_f + μ) = A_fᵀ (P − A D Bᵀ) B_f on the free
//! block with a ridge μ = 0.01 · data / controls (and the second-difference term when
//! `smoothing` > 0). Control points that the data reach weakly or not at all (thin
//! patches, short spans between the knots of the two opposite sides) stay near the Coons
//! net instead of taking the amplified values of a nearly singular system (with μ =
//! 1e-8 the pf fit of gargoyle_quadriflow deviated 4 times more in RMS).
inline std::vector<Vec3> coons_and_correction(const Point_grid& data, const std::vector<double>& ku,
                                              const std::vector<double>& kv, const std::vector<Cubic_basis>& bu,
                                              const std::vector<Cubic_basis>& bv, std::vector<Vec3> D, double smoothing,
                                              const std::array<std::vector<Vec3>, 4>& g1 = {}) {
  const int m = data.m, n = data.n, cu = static_cast<int>(ku.size()) - 4, cv = static_cast<int>(kv.size()) - 4;
  auto at = [&](int k, int l) -> Vec3& { return D[static_cast<std::size_t>(l) * cu + k]; };
  auto greville = [](const std::vector<double>& t, int k) {
    const double U = t[t.size() - 4];
    return (t[k + 1] + t[k + 2] + t[k + 3]) / (3 * U);
  };
  const Vec3 c00 = at(0, 0), c10 = at(cu - 1, 0), c01 = at(0, cv - 1), c11 = at(cu - 1, cv - 1);
  for (int l = 1; l + 1 < cv; ++l) {
    const double t = greville(kv, l);
    for (int k = 1; k + 1 < cu; ++k) {
      const double s = greville(ku, k);
      at(k, l) = (1 - t) * at(k, 0) + t * at(k, cv - 1) + (1 - s) * at(0, l) + s * at(cu - 1, l) -
                 ((1 - s) * (1 - t) * c00 + s * (1 - t) * c10 + (1 - s) * t * c01 + s * t * c11);
    }
  }
  if (cu <= 2 || cv <= 2) return D;
  // Residual of the Coons net at the data points, then R = Aᵀ residual B on the free block.
  std::vector<Vec3> T(static_cast<std::size_t>(m + 1) * cv), res(static_cast<std::size_t>(m + 1) * (n + 1));
  for (int l = 0; l < cv; ++l)
    for (int i = 0; i <= m; ++i) {
      Vec3 x;
      for (int a = 0; a < 4; ++a) x += bu[i].N[0][a] * at(bu[i].first + a, l);
      T[static_cast<std::size_t>(l) * (m + 1) + i] = x;
    }
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= m; ++i) {
      Vec3 x;
      for (int b = 0; b < 4; ++b) x += bv[j].N[0][b] * T[static_cast<std::size_t>(bv[j].first + b) * (m + 1) + i];
      res[static_cast<std::size_t>(j) * (m + 1) + i] = data(i, j) - x;
    }
  const int fu = cu - 2, fv = cv - 2;
  std::vector<Vec3> W(static_cast<std::size_t>(m + 1) * fv), X(static_cast<std::size_t>(fu) * fv);
  for (int j = 0; j <= n; ++j)
    for (int b = 0; b < 4; ++b) {
      const int l = bv[j].first + b - 1;
      if (l < 0 || l >= fv) continue;
      for (int i = 0; i <= m; ++i)
        W[static_cast<std::size_t>(l) * (m + 1) + i] += bv[j].N[0][b] * res[static_cast<std::size_t>(j) * (m + 1) + i];
    }
  for (int l = 0; l < fv; ++l)
    for (int i = 0; i <= m; ++i)
      for (int a = 0; a < 4; ++a) {
        const int k = bu[i].first + a - 1;
        if (k < 0 || k >= fu) continue;
        X[static_cast<std::size_t>(l) * fu + k] += bu[i].N[0][a] * W[static_cast<std::size_t>(l) * (m + 1) + i];
      }
  auto free_normal = [&](const std::vector<Cubic_basis>& b, int c, int data_points) {
    const double lambda = smoothing > 0 ? smoothing_weight(smoothing, data_points, c) : 0.0;
    Band_matrix g = normal_matrix(b, c, lambda).block(1, static_cast<std::size_t>(c) - 2);
    const double mu = 1e-2 * data_points / c;
    for (std::size_t i = 0; i < g.size(); ++i) g.at(i, i) += mu;
    return g;
  };
  const Band_cholesky Fu(free_normal(bu, cu, m + 1)), Fv(free_normal(bv, cv, n + 1));
  Fu.solve(X.data(), fv, 1, fu);
  Fv.solve(X.data(), fu, fu, 1);
  apply_cross_tangent_constraints(Fu, Fv, fu, fv, cross_tangent_constraints(ku, kv, D, g1), X);
  for (int l = 0; l < fv; ++l)
    for (int k = 0; k < fu; ++k) at(k + 1, l + 1) += X[static_cast<std::size_t>(l) * fu + k];
  return D;
}

//! Least-squares clamped cubic curve with c control points through the end points of
//! `points` (its first and last control points are `points.front()` and `points.back()`),
//! data point i at u_i = i (c − 3) / m like one row of `approximate_patch`, with the
//! same second-difference smoothing. Used for the boundary curves that neighbouring
//! patches share: both end at the corner vertices, so corners shared by several patches
//! coincide. Reversing `points` gives the reversed control points (the clamped uniform
//! knots are symmetric).
inline std::vector<Vec3> approximate_boundary_curve(const std::vector<Vec3>& points, int c, double smoothing) {
  const int m = static_cast<int>(points.size()) - 1;
  if (m < 1 || c < 4) throw Invalid_parameter("approximate_boundary_curve: needs >= 2 points and >= 4 control points");
  const std::vector<Cubic_basis> basis = data_basis(m, c, Knot_form::clamped);
  const Band_matrix g = normal_matrix(basis, c, smoothing_weight(smoothing, m + 1, c));
  std::vector<Vec3> D(c), R(c);
  for (int i = 0; i <= m; ++i)
    for (int a = 0; a < 4; ++a) R[basis[i].first + a] += basis[i].N[0][a] * points[i];
  D.front() = points.front();
  D.back() = points.back();
  std::vector<Vec3> X(c - 2);
  for (int k = 1; k + 1 < c; ++k) {
    Vec3 r = R[k];
    for (int q : {0, c - 1}) r -= g.full(k, q) * D[q];
    X[k - 1] = r;
  }
  Band_cholesky(g.block(1, c - 2)).solve(X.data(), 1, 1, 1);
  for (int k = 1; k + 1 < c; ++k) D[k] = X[k - 1];
  return D;
}

} // namespace internal

//! Least-squares bicubic B-spline of the (m+1) × (n+1) data points, domain
//! [0, nu − 3] × [0, nv − 3], data point (i, j) at (i (nu − 3)/m, j (nv − 3)/n).
//! With as many data points as control points per side and no smoothing it is the
//! interpolant at those parameters; given samples of a B-spline with this control grid
//! it returns that B-spline.
//! \throws Invalid_parameter on a malformed grid, bad options, fixed boundaries with
//!         the uniform form, wrong fixed-boundary sizes or disagreeing corners
inline Bspline_surface approximate_patch(const Point_grid& data, const Approximation_options& options = {}) {
  internal::require_grid(data.m, data.n, data.points.size(), "approximate_patch");
  const int m = data.m, n = data.n;
  // Not a structured binding: C++17 lambdas (below) cannot capture one (clang refuses).
  const std::pair<int, int> control_grid = internal::control_grid_size(m, n, options);
  const int cu = control_grid.first, cv = control_grid.second;
  if (cu < 4 || cv < 4) throw Invalid_parameter("approximate_patch: needs at least 4 control points per side");
  if (!(options.smoothing >= 0) || !std::isfinite(options.smoothing))
    throw Invalid_parameter("approximate_patch: smoothing must be >= 0");
  const auto& fixed = options.fixed_boundary;
  const bool any_fixed = fixed[0] || fixed[1] || fixed[2] || fixed[3];
  if (any_fixed && options.knot_form != Knot_form::clamped)
    throw Invalid_parameter("approximate_patch: fixed boundary curves need Knot_form::clamped");
  for (int s = 0; s < 4; ++s) {
    const std::size_t want = s < 2 ? cv : cu;
    if (fixed[s] && fixed[s]->size() != want)
      throw Invalid_parameter("approximate_patch: fixed boundary " + std::to_string(s) + " has " +
                              std::to_string(fixed[s]->size()) + " control points, the grid needs " + std::to_string(want));
  }

  const bool general = !options.knots_u.empty() || !options.knots_v.empty();
  for (const auto& g1 : options.cross_tangent_normals)
    if (!g1.empty() && !(general && fixed[0] && fixed[1] && fixed[2] && fixed[3]))
      throw Invalid_parameter("approximate_patch: cross_tangent_normals (g1) need all four fixed boundaries and "
                              "explicit knot vectors");
  std::vector<double> ku = options.knots_u, kv = options.knots_v;
  if (general) {
    if (options.knot_form != Knot_form::clamped)
      throw Invalid_parameter("approximate_patch: explicit knot vectors need Knot_form::clamped");
    auto fill = [](std::vector<double>& k, int c) {
      if (!k.empty()) return;
      k.resize(static_cast<std::size_t>(c) + 4);
      for (int r = 0; r < c + 4; ++r) k[r] = internal::cubic_knot(Knot_form::clamped, c, r);
    };
    fill(ku, cu);
    fill(kv, cv);
    internal::require_clamped_knots(ku, cu, "approximate_patch (u knots)");
    internal::require_clamped_knots(kv, cv, "approximate_patch (v knots)");
  }
  const std::vector<internal::Cubic_basis> bu = general ? internal::data_basis(m, ku) : internal::data_basis(m, cu, options.knot_form);
  const std::vector<internal::Cubic_basis> bv = general ? internal::data_basis(n, kv) : internal::data_basis(n, cv, options.knot_form);
  // General knots may leave a span without data: a least smoothing keeps the system definite.
  auto lambda = [&](int data_points, int c) {
    const double w = internal::smoothing_weight(options.smoothing, data_points, c);
    return general ? std::max(w, 1e-8 * data_points / c) : w;
  };
  auto surface = [&](std::vector<Vec3>&& D) {
    return general ? Bspline_surface(ku, kv, std::move(D)) : Bspline_surface(cu, cv, std::move(D), options.knot_form);
  };
  const internal::Band_matrix gu = internal::normal_matrix(bu, cu, lambda(m + 1, cu));
  const internal::Band_matrix gv = internal::normal_matrix(bv, cv, lambda(n + 1, cv));

  // R = Aᵀ P B, through T = P B ((m+1) × cv).
  std::vector<Vec3> T(static_cast<std::size_t>(m + 1) * cv), R(static_cast<std::size_t>(cu) * cv);
  for (int j = 0; j <= n; ++j)
    for (int b = 0; b < 4; ++b) {
      const double w = bv[j].N[0][b];
      Vec3* t = &T[static_cast<std::size_t>(bv[j].first + b) * (m + 1)];
      const Vec3* p = &data.points[static_cast<std::size_t>(j) * (m + 1)];
      for (int i = 0; i <= m; ++i) t[i] += w * p[i];
    }
  for (int l = 0; l < cv; ++l) {
    const Vec3* t = &T[static_cast<std::size_t>(l) * (m + 1)];
    Vec3* r = &R[static_cast<std::size_t>(l) * cu];
    for (int i = 0; i <= m; ++i)
      for (int a = 0; a < 4; ++a) r[bu[i].first + a] += bu[i].N[0][a] * t[i];
  }

  // Fixed boundary rows: D0 holds them, the free block is [u0, u1) × [v0, v1).
  std::vector<Vec3> D(static_cast<std::size_t>(cu) * cv);
  auto at = [&](std::vector<Vec3>& g, int k, int l) -> Vec3& { return g[static_cast<std::size_t>(l) * cu + k]; };
  const int u0 = fixed[0] ? 1 : 0, u1 = cu - (fixed[1] ? 1 : 0), v0 = fixed[2] ? 1 : 0, v1 = cv - (fixed[3] ? 1 : 0);
  if (any_fixed) {
    std::vector<char> is_set(D.size(), 0);
    auto put = [&](int k, int l, const Vec3& p) {
      Vec3& d = at(D, k, l);
      char& was_set = is_set[static_cast<std::size_t>(l) * cu + k];
      if (was_set) {  // a corner of two fixed sides
        if (norm(d - p) > 1e-9 * (1 + norm(p)))
          throw Invalid_parameter("approximate_patch: fixed boundaries disagree at the corner control point (" +
                                  std::to_string(k) + ", " + std::to_string(l) + ")");
      }
      d = p;
      was_set = 1;
    };
    for (int l = 0; l < cv; ++l) {
      if (fixed[0]) put(0, l, (*fixed[0])[l]);
      if (fixed[1]) put(cu - 1, l, (*fixed[1])[l]);
    }
    for (int k = 0; k < cu; ++k) {
      if (fixed[2]) put(k, 0, (*fixed[2])[k]);
      if (fixed[3]) put(k, cv - 1, (*fixed[3])[k]);
    }
    if (general && fixed[0] && fixed[1] && fixed[2] && fixed[3])
      return surface(internal::coons_and_correction(data, ku, kv, bu, bv, std::move(D), options.smoothing,
                                                    options.cross_tangent_normals));
    // R -= Gu D0 Gv on the free block.
    std::vector<Vec3> W(D.size());
    for (int k = 0; k < cu; ++k)
      for (int l = 0; l < cv; ++l) {
        Vec3 s;
        for (int q = std::max(0, l - 3); q <= std::min(cv - 1, l + 3); ++q) s += gv.full(q, l) * at(D, k, q);
        at(W, k, l) = s;
      }
    for (int l = v0; l < v1; ++l)
      for (int k = u0; k < u1; ++k) {
        Vec3 s;
        for (int q = std::max(0, k - 3); q <= std::min(cu - 1, k + 3); ++q) s += gu.full(k, q) * at(W, q, l);
        at(R, k, l) -= s;
      }
  }
  if (u1 <= u0 || v1 <= v0) return surface(std::move(D));

  // Solve Gu_ff X Gv_ff = R_ff: along u for every column, then along v for every row.
  const std::size_t fu = u1 - u0, fv = v1 - v0;
  std::vector<Vec3> X(fu * fv);
  for (std::size_t l = 0; l < fv; ++l)
    for (std::size_t k = 0; k < fu; ++k) X[l * fu + k] = at(R, static_cast<int>(k) + u0, static_cast<int>(l) + v0);
  internal::Band_cholesky(gu.block(u0, fu)).solve(X.data(), fv, 1, fu);
  internal::Band_cholesky(gv.block(v0, fv)).solve(X.data(), fu, fu, 1);
  for (std::size_t l = 0; l < fv; ++l)
    for (std::size_t k = 0; k < fu; ++k) at(D, static_cast<int>(k) + u0, static_cast<int>(l) + v0) = X[l * fu + k];
  return surface(std::move(D));
}

} // namespace quadpart

#endif
