//! \file fitting/fit_boundary_curves.h
//! `fit_boundary_curves`: one cubic B-spline curve per boundary line of a patch layout
//! (fitting/boundary_lines.h), split at the patch corners on it, so that every patch
//! side is exactly a piece of its line's curve and the patches on both sides of a line,
//! T-junction sides included, share their boundary curves (issue "Watertight CAD",
//! item 1). The surfaces are then fitted with these curves fixed (thesis 4.2.3).
//!
//! - Interpolation: the uniform cubic through every vertex of the line, knots at the
//!   vertices, with the end condition of the surfaces (thesis 4.2.3: free ends). The
//!   corners are knots already; a side from vertex a to vertex b is the clamped curve of
//!   the uniform control points C_a … C_{b+2}: knots 0, …, b − a, as the clamped form of a
//!   patch surface.
//! - Approximation: least squares with max(min, round(control_ratio · (L + 1))) uniform
//!   clamped control points along a line of L edges (vertex i at t_i = i (c − 3) / L, like
//!   `approximate_patch`) through the line's end vertices, plus a small C2 correction
//!   (the natural cubic spline with knots at the corners through the residuals there), so
//!   that the line passes through every corner vertex on it and the lines crossing at a
//!   corner meet there. (Interpolation constraints at the corners inside the least
//!   squares were tried: where corners are dense the tangents of the data-free spans are
//!   ill-determined and the curve oscillates.) Splitting at a corner raises its knot to
//!   multiplicity 3; the pieces have non-uniform knots, mapped to the side's grid
//!   parameter [0, m].
//! Side ends are set to the corner vertices exactly, so corners shared by several
//! curves coincide bit for bit.
#ifndef QUADPART_FITTING_FIT_BOUNDARY_CURVES_H
#define QUADPART_FITTING_FIT_BOUNDARY_CURVES_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/boundary_lines.h>
#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/fitting/internal/banded_solve.h>
#include <quadpart/fitting/internal/mesh_samples.h>
#include <quadpart/fitting/point_grid.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace quadpart {

struct Boundary_curve_options {
  Fit_method method = Fit_method::interpolate;
  End_condition end_condition = End_condition::free;  //!< interpolation
  double control_ratio = 0.25;                         //!< approximation, per line
  int min_control_points = 4;
  double smoothing = 0;
  //! Approximation on given `line_knots` only (the tolerance-driven fit): the midpoints
  //! of the line's edges are data too, at the half-vertex parameters, so that the curve
  //! follows the polyline between its vertices, where the deviation samples it.
  bool midpoints = false;
};

//! Per patch and `Side`: the boundary curve in the patch's increasing parameter on
//! [0, m] (v sides, m = a) or [0, n] (u sides, n = b), clamped.
struct Boundary_curves {
  std::vector<std::array<Bspline_curve, 4>> sides;
  std::vector<Bspline_curve> lines;  //!< the curve of each line (empty for a line left closed)
};

namespace internal {

//! The parameter of vertex i of a line of L edges with c control points (as `data_basis`).
inline double line_parameter(int i, int L, int c) { return i == L ? c - 3.0 : i * (c - 3.0) / L; }

//! Uniform free-end (or natural) cubic through `P` in uniform form: P.size() + 2 control points.
inline std::vector<Vec3> interpolating_line(const std::vector<Vec3>& P, End_condition end) {
  const int L = static_cast<int>(P.size()) - 1;
  std::vector<Vec3> x(P.size() + 2);
  std::copy(P.begin(), P.end(), x.begin() + 1);
  blend_in_place(blending_system(L, end), x.data(), 1, 1);
  return x;
}

//! The least-squares line curve of the file comment: through P.front(), P.back() and
//! P[q] for every interior q of `splits` (sorted, ends included).
inline Bspline_curve approximating_line_on(const std::vector<Vec3>& P, const std::vector<int>& splits,
                                           std::vector<double> knots, double smoothing);

inline Bspline_curve approximating_line(const std::vector<Vec3>& P, const std::vector<int>& splits, int c,
                                        double smoothing) {
  const int L = static_cast<int>(P.size()) - 1;
  std::vector<double> interior;
  std::vector<double> split_t;
  for (int q : splits)
    if (q > 0 && q < L) split_t.push_back(line_parameter(q, L, c));
  for (int k = 1; k <= c - 4; ++k) {
    const double x = k;
    bool near = false;
    for (double s : split_t) near = near || std::abs(s - x) < 0.2;
    if (!near) interior.push_back(x);
  }
  interior.insert(interior.end(), split_t.begin(), split_t.end());
  std::sort(interior.begin(), interior.end());
  interior.erase(std::unique(interior.begin(), interior.end()), interior.end());
  std::vector<double> knots(4, 0.0);
  knots.insert(knots.end(), interior.begin(), interior.end());
  for (int r = 0; r < 4; ++r) knots.push_back(c - 3.0);
  return approximating_line_on(P, splits, std::move(knots), smoothing);
}

//! The least-squares line curve on the given clamped knot vector (domain [0, D], D its
//! last knot; vertex i at t_i = i D / L): through P.front(), P.back() and P[q] for every
//! interior q of `splits`. `approximating_line` chooses the knots from a control count,
//! the tolerance-driven fit (`fit_tolerance`) gives knots in vertex units (D = L).
inline Bspline_curve approximating_line_on(const std::vector<Vec3>& P, const std::vector<int>& splits,
                                           std::vector<double> knots, double smoothing) {
  const int L = static_cast<int>(P.size()) - 1;
  const double end = knots.back();
  auto line_t = [&](int i) { return i == L ? end : i * end / L; };
  const int n = static_cast<int>(knots.size()) - 4;  // control points

  // Normal equations AᵀA + λ LᵀL of the data, as approximate_boundary_curve.
  std::vector<Cubic_basis> basis(L + 1);
  for (int i = 0; i <= L; ++i) basis[i] = clamped_cubic_basis(knots, line_t(i));
  // A least smoothing: where corners are dense, knots sit at data points that are
  // interpolated, and the tangents of those spans are seen by the data only weakly.
  const Band_matrix g = normal_matrix(basis, n, std::max(smoothing_weight(smoothing, L + 1, n), 1e-3 * (L + 1) / n));
  std::vector<Vec3> D(n), R(n);
  for (int i = 0; i <= L; ++i)
    for (int a = 0; a < 4; ++a) R[basis[i].first + a] += basis[i].N[0][a] * P[i];
  D.front() = P.front();
  D.back() = P.back();
  const int nf = n - 2;
  std::vector<Vec3> X(nf);
  for (int k = 1; k + 1 < n; ++k) {
    Vec3 r = R[k];
    for (int q : {0, n - 1}) r -= g.full(k, q) * D[q];
    X[k - 1] = r;
  }
  const Band_cholesky H(g.block(1, nf));
  H.solve(X.data(), 1, 1, 1);

  // Interior corner constraints G X = q through the Schur complement G H⁻¹ Gᵀ.
  std::vector<Cubic_basis> cb;
  std::vector<Vec3> rhs;
  for (int q : splits) {
    if (q <= 0 || q >= L) continue;
    Cubic_basis b = clamped_cubic_basis(knots, line_t(q));
    Vec3 r = P[q];
    for (int a = 0; a < 4; ++a) {
      const int k = b.first + a;
      if (k == 0 || k == n - 1) {
        r -= b.N[0][a] * D[k];
        b.N[0][a] = 0;
      }
    }
    cb.push_back(b);
    rhs.push_back(r);
  }
  const int kc = static_cast<int>(cb.size());
  if (kc > 0) {
    // Y = H⁻¹ Gᵀ, three columns per solve (the x, y, z of a Vec3).
    Eigen::MatrixXd Y(nf, kc);
    std::vector<Vec3> col(nf);
    for (int c0 = 0; c0 < kc; c0 += 3) {
      std::fill(col.begin(), col.end(), Vec3());
      for (int d = 0; d < 3 && c0 + d < kc; ++d)
        for (int a = 0; a < 4; ++a) {
          const int k = cb[c0 + d].first + a - 1;
          if (k < 0 || k >= nf) continue;
          double& slot = d == 0 ? col[k].x : d == 1 ? col[k].y : col[k].z;
          slot += cb[c0 + d].N[0][a];
        }
      H.solve(col.data(), 1, 1, 1);
      for (int d = 0; d < 3 && c0 + d < kc; ++d)
        for (int k = 0; k < nf; ++k) Y(k, c0 + d) = d == 0 ? col[k].x : d == 1 ? col[k].y : col[k].z;
    }
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(kc, kc), res(kc, 3);
    for (int r = 0; r < kc; ++r) {
      Vec3 gx;
      for (int a = 0; a < 4; ++a) {
        const int k = cb[r].first + a - 1;
        if (k < 0 || k >= nf) continue;
        gx += cb[r].N[0][a] * X[k];
        for (int s = 0; s < kc; ++s) S(r, s) += cb[r].N[0][a] * Y(k, s);
      }
      const Vec3 d = gx - rhs[r];
      res(r, 0) = d.x, res(r, 1) = d.y, res(r, 2) = d.z;
    }
    const Eigen::MatrixXd mu = S.ldlt().solve(res);
    const Eigen::MatrixXd corr = Y * mu;
    for (int k = 0; k < nf; ++k) X[k] -= Vec3{corr(k, 0), corr(k, 1), corr(k, 2)};
  }
  for (int k = 1; k + 1 < n; ++k) D[k] = X[k - 1];
  return Bspline_curve(std::move(knots), std::move(D));
}

//! A side's curve from its own data (a side on no line): as `fit_boundary_curves`
//! would fit a line made of this side alone.
inline Bspline_curve own_side_curve(const std::vector<Vec3>& P, const Boundary_curve_options& o) {
  const int m = static_cast<int>(P.size()) - 1;
  if (o.method == Fit_method::interpolate) {
    Bspline_curve c = Bspline_curve::clamped_uniform(uniform_to_clamped(interpolating_line(P, o.end_condition)));
    c.control_points().front() = P.front();
    c.control_points().back() = P.back();
    return c;
  }
  const int n = control_points_for(m + 1, o.control_ratio, o.min_control_points);
  return approximating_line(P, {0, m}, n, o.smoothing).reparametrized(0, m);
}

} // namespace internal

//! The boundary curves of every patch side (see the file comment).
//! `line_knots` (approximation only; empty: the knots follow `control_ratio`): per line,
//! the interior knots of its curve in vertex units (domain [0, L], vertex i at i), each
//! strictly inside and not at a patch corner of the line (those are knots anyway); the
//! tolerance-driven fit (`Fit_options::tolerance`) refines them.
//! \pre `grids[p]` is the grid of patch p and `lines` was computed for them
inline Boundary_curves fit_boundary_curves(const Quad_mesh& mesh, const Boundary_lines& lines,
                                           const std::vector<Patch_grid>& grids, const Boundary_curve_options& o,
                                           const std::vector<std::vector<double>>& line_knots = {}) {
  if (!line_knots.empty() && line_knots.size() != lines.lines.size())
    throw Invalid_parameter("fit_boundary_curves: " + std::to_string(line_knots.size()) + " knot vectors for " +
                            std::to_string(lines.lines.size()) + " lines");
  Boundary_curves out;
  out.lines.resize(lines.lines.size());
  // Per line: the uniform control points (interpolation) or the split curve (approximation).
  std::vector<std::vector<Vec3>> uniform(lines.lines.size());
  std::vector<int> count(lines.lines.size(), 0);
  for (std::size_t l = 0; l < lines.lines.size(); ++l) {
    const Boundary_line& line = lines.lines[l];
    if (line.closed) continue;
    std::vector<Vec3> P;
    P.reserve(line.vertices.size());
    for (index_t v : line.vertices) P.push_back(mesh.points[v]);
    const int L = line.edges();
    if (o.method == Fit_method::interpolate) {
      uniform[l] = internal::interpolating_line(P, o.end_condition);
      out.lines[l] = Bspline_curve::clamped_uniform(internal::uniform_to_clamped(uniform[l]));
    } else if (!line_knots.empty()) {
      // Vertex units: line_parameter(i, L, L + 3) = i exactly.
      count[l] = L + 3;
      std::vector<double> interior = line_knots[l];
      for (int q : line.splits)
        if (q > 0 && q < L) interior.push_back(q);
      std::sort(interior.begin(), interior.end());
      interior.erase(std::unique(interior.begin(), interior.end()), interior.end());
      std::vector<double> knots(4, 0.0);
      knots.insert(knots.end(), interior.begin(), interior.end());
      for (int r = 0; r < 4; ++r) knots.push_back(L);
      if (o.midpoints) {  // vertex i at 2 i of 2 L + 1 points: parameter i still
        std::vector<int> splits = line.splits;
        for (int& q : splits) q *= 2;
        out.lines[l] = internal::approximating_line_on(internal::with_midpoints(P), splits, std::move(knots), o.smoothing);
      } else {
        out.lines[l] = internal::approximating_line_on(P, line.splits, std::move(knots), o.smoothing);
      }
    } else {
      count[l] = control_points_for(L + 1, o.control_ratio, o.min_control_points);
      out.lines[l] = internal::approximating_line(P, line.splits, count[l], o.smoothing);
    }
  }
  out.sides.resize(grids.size());
  for (std::size_t p = 0; p < grids.size(); ++p)
    for (int s = 0; s < 4; ++s) {
      const std::vector<index_t> sv = side_vertices(grids[p], static_cast<Side>(s));
      const Side_pieces& sp = lines.sides.empty() ? Side_pieces() : lines.sides[p][s];
      if (!sp.assigned()) {
        std::vector<Vec3> P;
        for (index_t v : sv) P.push_back(mesh.points[v]);
        out.sides[p][s] = internal::own_side_curve(P, o);
        out.sides[p][s].control_points().front() = P.front();
        out.sides[p][s].control_points().back() = P.back();
        continue;
      }
      std::vector<Bspline_curve> pieces;
      for (const Side_on_line& so : sp.pieces) {
        const int a = so.first, b = so.last;
        const Boundary_line& line = lines.lines[so.line];
        Bspline_curve curve;
        if (o.method == Fit_method::interpolate) {
          const std::vector<Vec3>& C = uniform[so.line];
          curve = Bspline_curve::clamped_uniform(
              internal::uniform_to_clamped(std::vector<Vec3>(C.begin() + a, C.begin() + b + 3)));
        } else {
          const int L = line.edges(), c = count[so.line];
          curve = out.lines[so.line]
                      .piece(internal::line_parameter(a, L, c), internal::line_parameter(b, L, c))
                      .reparametrized(0, b - a);
        }
        if (so.reversed) curve = curve.reversed();
        // Side ends and joints are the vertices themselves, so that all curves through a
        // corner meet there bit for bit.
        curve.control_points().front() = mesh.points[sv[so.from]];
        curve.control_points().back() = mesh.points[sv[so.to]];
        if (so.from > 0) curve = curve.reparametrized(so.from, so.to);
        pieces.push_back(std::move(curve));
      }
      out.sides[p][s] = concatenate(pieces);
    }
  return out;
}

} // namespace quadpart

#endif
