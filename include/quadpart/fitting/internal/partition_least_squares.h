//! \file fitting/internal/partition_least_squares.h
//! The least squares of fit_bimonotone_partitions.h (thesis 3.7): a bicubic B-spline over
//! a partition's bounding rectangle minimising the squared distances to the data plus
//! λ times the thin-plate energy ∫∫ |S_uu|² + 2 |S_uv|² + |S_vv|² du dv over the whole
//! rectangle. Two knot layouts: the integer knots of a `Knot_form` (the fixed
//! `control_ratio` fit) and general clamped knot vectors (the tolerance-driven fit,
//! `Bimonotone_fit_options::tolerance`, whose knots are inserted where the data deviate).
#ifndef QUADPART_FITTING_INTERNAL_PARTITION_LEAST_SQUARES_H
#define QUADPART_FITTING_INTERNAL_PARTITION_LEAST_SQUARES_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/internal/cubic_basis.h>
#include <quadpart/fitting/knot_form.h>
#include <quadpart/fitting/trim_curve.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

//! Gram matrices G_d[k][k'] = ∫_0^L N_k^(d) N_k'^(d) du (d = 0, 1, 2) of a cubic with c
//! control points, exact by 4-point Gauss–Legendre quadrature on every knot span.
inline std::array<std::vector<double>, 3> cubic_gram(int c, Knot_form form) {
  std::array<std::vector<double>, 3> g;
  for (auto& x : g) x.assign(static_cast<std::size_t>(c) * c, 0.0);
  std::vector<double> knots(c + 4);
  for (int k = 0; k < c + 4; ++k) knots[k] = cubic_knot(form, c, k);
  const double a = std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(6.0 / 5)), b = std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(6.0 / 5));
  const double wa = (18 + std::sqrt(30.0)) / 36, wb = (18 - std::sqrt(30.0)) / 36;
  const double x[4] = {-b, -a, a, b}, w[4] = {wb, wa, wa, wb};
  const int L = c - 3;
  for (int s = 0; s < L; ++s)
    for (int q = 0; q < 4; ++q) {
      const double u = s + 0.5 + 0.5 * x[q];
      const Cubic_basis B = form == Knot_form::uniform ? uniform_cubic_basis(u, L) : general_cubic_basis(knots.data(), u, L);
      for (int d = 0; d < 3; ++d)
        for (int r = 0; r < 4; ++r)
          for (int t = 0; t < 4; ++t)
            g[d][static_cast<std::size_t>(B.first + r) * c + B.first + t] += 0.5 * w[q] * B.N[d][r] * B.N[d][t];
    }
  return g;
}

//! The same Gram matrices for a general clamped cubic knot vector `t` (c + 4 knots):
//! 4-point Gauss–Legendre on every non-empty span, exact (the products are of degree ≤ 6).
inline std::array<std::vector<double>, 3> clamped_cubic_gram(const std::vector<double>& t) {
  const int c = static_cast<int>(t.size()) - 4;
  std::array<std::vector<double>, 3> g;
  for (auto& x : g) x.assign(static_cast<std::size_t>(c) * c, 0.0);
  const double a = std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(6.0 / 5)), b = std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(6.0 / 5));
  const double wa = (18 + std::sqrt(30.0)) / 36, wb = (18 - std::sqrt(30.0)) / 36;
  const double x[4] = {-b, -a, a, b}, w[4] = {wb, wa, wa, wb};
  for (int s = 3; s < c; ++s) {
    const double h = t[s + 1] - t[s];
    if (!(h > 0)) continue;
    for (int q = 0; q < 4; ++q) {
      const Cubic_basis B = general_cubic_basis_at(t.data(), t[s] + h * (0.5 + 0.5 * x[q]), s);
      for (int d = 0; d < 3; ++d)
        for (int r = 0; r < 4; ++r)
          for (int k = 0; k < 4; ++k)
            g[d][static_cast<std::size_t>(B.first + r) * c + B.first + k] += 0.5 * h * w[q] * B.N[d][r] * B.N[d][k];
    }
  }
  return g;
}

//! Least squares with the thin-plate term for data `points` at parameters `par`.
class Partition_least_squares {
public:
  //! The integer knots of `form` (nu × nv control points on [0, nu − 3] × [0, nv − 3]).
  Partition_least_squares(int nu, int nv, Knot_form form, double lambda) : nu_(nu), nv_(nv), form_(form) {
    knots_u_.resize(nu + 4);
    knots_v_.resize(nv + 4);
    for (int k = 0; k < nu + 4; ++k) knots_u_[k] = cubic_knot(form, nu, k);
    for (int k = 0; k < nv + 4; ++k) knots_v_[k] = cubic_knot(form, nv, k);
    add_energy(cubic_gram(nu, form), cubic_gram(nv, form), lambda);
  }
  //! General clamped knot vectors starting at 0 (the surface has general knots).
  Partition_least_squares(std::vector<double> knots_u, std::vector<double> knots_v, double lambda)
      : nu_(static_cast<int>(knots_u.size()) - 4), nv_(static_cast<int>(knots_v.size()) - 4), form_(Knot_form::clamped),
        general_(true), knots_u_(std::move(knots_u)), knots_v_(std::move(knots_v)) {
    require_clamped_knots(knots_u_, nu_, "fit_bimonotone_partitions (u knots)");
    require_clamped_knots(knots_v_, nv_, "fit_bimonotone_partitions (v knots)");
    add_energy(clamped_cubic_gram(knots_u_), clamped_cubic_gram(knots_v_), lambda);
  }

  Bspline_surface fit(const std::vector<Vec3>& points, const std::vector<Parameter_point>& par) const {
    const int n = nu_ * nv_;
    // AᵀA accumulated per unknown over its 7 × 7 neighbourhood (|Δk|, |Δl| ≤ 3), then
    // handed to Eigen once: O(data) work without a triplet per data-point product.
    std::vector<double> band(static_cast<std::size_t>(n) * 49, 0.0);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const Cubic_basis bu = basis(par[p].u, nu_, knots_u_), bv = basis(par[p].v, nv_, knots_v_);
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) {
          const int row = (bv.first + b) * nu_ + bu.first + a;
          const double wr = bu.N[0][a] * bv.N[0][b];
          rhs(row, 0) += wr * points[p].x;
          rhs(row, 1) += wr * points[p].y;
          rhs(row, 2) += wr * points[p].z;
          double* br = &band[static_cast<std::size_t>(row) * 49];
          for (int d = 0; d < 4; ++d)
            for (int c = 0; c < 4; ++c) br[(d - b + 3) * 7 + (c - a + 3)] += wr * bu.N[0][c] * bv.N[0][d];
        }
    }
    std::vector<Eigen::Triplet<double>> trip(energy_);
    trip.reserve(energy_.size() + band.size());
    for (int row = 0; row < n; ++row) {
      const int k = row % nu_, l = row / nu_;
      for (int dl = -3; dl <= 3; ++dl)
        for (int dk = -3; dk <= 3; ++dk) {
          const double x = band[static_cast<std::size_t>(row) * 49 + (dl + 3) * 7 + dk + 3];
          if (x != 0) trip.emplace_back(row, (l + dl) * nu_ + k + dk, x);
        }
    }
    Eigen::SparseMatrix<double> M(n, n);
    M.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(M);
    if (solver.info() != Eigen::Success)
      throw Error("fit_bimonotone_partitions: the normal equations could not be factored");
    const Eigen::MatrixXd x = solver.solve(rhs);
    std::vector<Vec3> ctrl(n);
    for (int i = 0; i < n; ++i) ctrl[i] = {x(i, 0), x(i, 1), x(i, 2)};
    if (general_) return Bspline_surface(knots_u_, knots_v_, std::move(ctrl));
    return Bspline_surface(nu_, nv_, std::move(ctrl), form_);
  }

private:
  void add_energy(const std::array<std::vector<double>, 3>& gu, const std::array<std::vector<double>, 3>& gv,
                  double lambda) {
    const int nu = nu_, nv = nv_;
    // E = G2u ⊗ G0v + 2 G1u ⊗ G1v + G0u ⊗ G2v, unknown (k, l) at l nu + k.
    for (int l = 0; l < nv; ++l)
      for (int k = 0; k < nu; ++k)
        for (int l2 = std::max(0, l - 3); l2 <= std::min(nv - 1, l + 3); ++l2)
          for (int k2 = std::max(0, k - 3); k2 <= std::min(nu - 1, k + 3); ++k2) {
            const std::size_t iu = static_cast<std::size_t>(k) * nu + k2, iv = static_cast<std::size_t>(l) * nv + l2;
            const double e = gu[2][iu] * gv[0][iv] + 2 * gu[1][iu] * gv[1][iv] + gu[0][iu] * gv[2][iv];
            if (e != 0) energy_.emplace_back(l * nu + k, l2 * nu + k2, lambda * e);
          }
  }
  Cubic_basis basis(double u, int c, const std::vector<double>& knots) const {
    if (general_) return clamped_cubic_basis(knots, u);
    return form_ == Knot_form::uniform ? uniform_cubic_basis(u, c - 3) : general_cubic_basis(knots.data(), u, c - 3);
  }
  int nu_ = 0, nv_ = 0;
  Knot_form form_;
  bool general_ = false;
  std::vector<Eigen::Triplet<double>> energy_;
  std::vector<double> knots_u_, knots_v_;
};

} // namespace internal
} // namespace quadpart

#endif
