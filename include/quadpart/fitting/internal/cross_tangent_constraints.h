//! \file fitting/internal/cross_tangent_constraints.h
//! Tangent-continuity (G1) constraints of a least-squares patch whose four boundary rows
//! are fixed (`coons_and_correction`; issue "Watertight CAD", item 4): along a side on a
//! smooth layout boundary the cross-boundary differences of the first interior control
//! row are held in the plane normal to a target normal field n taken from the mesh,
//!   (P_{1,j} − P_{0,j}) · n_j = 0   (u_min; the other sides alike),
//! n_j being the field at the Greville abscissa of the side's control point j, made
//! orthogonal to the boundary curve's tangent there. The cross derivative S_u(0, v) is a
//! blend of these differences, so it lies (up to the change of n between neighbouring
//! Greville points) in the plane that also holds the shared boundary tangent S_v: the
//! surface normal there is ±n on both sides of the boundary, whatever the neighbour's
//! knots (G1 up to the Greville-point approximation). The least squares of thesis 3.7 /
//! 4.2.3 is minimised subject to these linear equalities.
//!
//! The free block X of the control grid solves Gu X Gv = R (Gu, Gv the banded normal
//! matrices of the free rows, ridge included), i.e. it minimises a quadratic form with the
//! Hessian Gv ⊗ Gu (per coordinate). With constraints C x = d the minimiser is
//!   x = x0 − H⁻¹ Cᵀ λ,  (C H⁻¹ Cᵀ) λ = C x0 − d,
//! and H⁻¹ Cᵀ factors: the column of the constraint on control point (k, l) with normal n
//! is (Gu⁻¹ e_k)(Gv⁻¹ e_l)ᵀ ⊗ n. So only the dense inverses of the two small banded
//! matrices are needed, and S = C H⁻¹ Cᵀ has the entries (n_a · n_b) Gu⁻¹(k_a, k_b)
//! Gv⁻¹(l_a, l_b). A corner control point next to two constrained sides gets both
//! constraints when their normals differ by more than 30°; closer (the two sides meet at
//! one mesh corner of a smooth region, so the two planes are nearly parallel and their
//! intersection may lie far away) they are merged into one, the normalised mean normal
//! through the mean of the two base points. S gets a small ridge (1e-6 of its mean
//! diagonal) against dependent rows; the constraints are met to about 1e-4 of their
//! defect (the ridge of the normal matrices bounds the condition of S by about 1e2).
//! Deterministic (fixed order, no threads).
#ifndef QUADPART_FITTING_INTERNAL_CROSS_TANGENT_CONSTRAINTS_H
#define QUADPART_FITTING_INTERNAL_CROSS_TANGENT_CONSTRAINTS_H

#include <quadpart/fitting/internal/banded_solve.h>
#include <quadpart/fitting/internal/cubic_basis.h>
#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/mesh/vec3.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace quadpart {
namespace internal {

//! One constraint X(k, l) · n = d on the free block (k along u, l along v, 0-based in
//! the free block, i.e. control point (k + 1, l + 1)).
struct Cross_tangent_constraint {
  int k = 0, l = 0;
  Vec3 n;
  double d = 0;
  Vec3 offset;  //!< boundary control point − the Coons net's (d = offset · n)
};

//! The target normal of a side field at parameter t of the side's domain [0, T]: the
//! field has one normal per grid point of the side, equally spaced over [0, T], the zero
//! vector where the side is not smooth; linear in between. Zero (no constraint) when
//! either grid point around t has none.
inline Vec3 side_field_normal(const std::vector<Vec3>& field, double t, double T) {
  const int L = static_cast<int>(field.size()) - 1;
  if (L < 1 || !(T > 0)) return Vec3();
  const double x = std::min(std::max(t / T * L, 0.0), static_cast<double>(L));
  const int i = std::min(static_cast<int>(std::floor(x)), L - 1);
  const double w = x - i;
  const Vec3 &a = field[i], &b = field[i + 1];
  if (norm(a) == 0 || norm(b) == 0) return Vec3();
  const Vec3 n = (1 - w) * a + w * b;
  const double l = norm(n);
  return l > 0 ? (1.0 / l) * n : Vec3();
}

//! The constraints of the side fields `normals` (indexed by `Side`; an empty field: that
//! side unconstrained) on the control grid `D` (cu × cv, row-major in u, its boundary
//! rows fixed and its interior the Coons net the correction starts from), general
//! clamped knots `ku`, `kv`.
inline std::vector<Cross_tangent_constraint> cross_tangent_constraints(const std::vector<double>& ku,
                                                                      const std::vector<double>& kv,
                                                                      const std::vector<Vec3>& D,
                                                                      const std::array<std::vector<Vec3>, 4>& normals) {
  const int cu = static_cast<int>(ku.size()) - 4, cv = static_cast<int>(kv.size()) - 4;
  std::vector<Cross_tangent_constraint> out;
  if (cu < 4 || cv < 4) return out;
  auto at = [&](int k, int l) { return D[static_cast<std::size_t>(l) * cu + k]; };
  for (int s = 0; s < 4; ++s) {
    if (normals[s].empty()) continue;
    const bool u_side = s < 2;  // u_min / u_max: runs along v
    const std::vector<double>& t = u_side ? kv : ku;
    const int c = u_side ? cv : cu;
    const double T = t[t.size() - 4];
    const int edge = s == 0 || s == 2 ? 0 : (u_side ? cu - 1 : cv - 1), inner = s == 0 || s == 2 ? 1 : edge - 1;
    for (int j = 1; j + 1 < c; ++j) {
      const double g = (t[j + 1] + t[j + 2] + t[j + 3]) / 3;  // Greville abscissa
      Vec3 n = side_field_normal(normals[s], g, T);
      if (norm(n) == 0) continue;
      // The boundary curve's tangent at g: the target plane must hold it.
      const Cubic_basis b = clamped_cubic_basis(t, g);
      Vec3 tangent;
      for (int a = 0; a < 4; ++a) tangent += b.N[1][a] * (u_side ? at(edge, b.first + a) : at(b.first + a, edge));
      const double tl = norm(tangent);
      if (tl > 0) n -= dot(n, tangent) / (tl * tl) * tangent;
      const double nl = norm(n);
      if (!(nl > 1e-6)) continue;  // tangent along the normal: no plane to hold it
      n *= 1.0 / nl;
      Cross_tangent_constraint k;
      k.k = (u_side ? inner : j) - 1;
      k.l = (u_side ? j : inner) - 1;
      k.n = n;
      const Vec3 base = u_side ? at(edge, j) : at(j, edge), start = u_side ? at(inner, j) : at(j, inner);
      k.offset = base - start;
      k.d = dot(k.offset, n);  // X · n = (P_boundary − P_coons) · n
      // A corner control point constrained from the other side already: merged when
      // the planes are within 30° (see the file comment).
      bool merged = false;
      for (Cross_tangent_constraint& o : out) {
        if (o.k != k.k || o.l != k.l || !(dot(o.n, n) > std::cos(M_PI / 6))) continue;
        Vec3 mean = o.n + n;
        mean *= 1.0 / norm(mean);
        o.offset = 0.5 * (o.offset + k.offset);
        o.n = mean;
        o.d = dot(o.offset, mean);
        merged = true;
        break;
      }
      if (!merged) out.push_back(k);
    }
  }
  return out;
}

//! Dense inverse of a factored band matrix of size n (entry (i, j) at [i n + j]).
inline std::vector<double> dense_inverse(const Band_cholesky& f, int n) {
  std::vector<Vec3> x(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i) * n + i].x = 1;
  f.solve(x.data(), n, n, 1);
  std::vector<double> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = x[i].x;
  return out;
}

//! Corrects the free block X (fu × fv, X(k, l) at [l fu + k], solving Fu X Fv = R for the
//! factors `Fu`, `Fv`) to the constrained minimiser of the file comment.
inline void apply_cross_tangent_constraints(const Band_cholesky& Fu, const Band_cholesky& Fv, int fu, int fv,
                                            const std::vector<Cross_tangent_constraint>& c, std::vector<Vec3>& X) {
  const int K = static_cast<int>(c.size());
  if (K == 0) return;
  const std::vector<double> Gu = dense_inverse(Fu, fu), Gv = dense_inverse(Fv, fv);
  auto gu = [&](int i, int j) { return Gu[static_cast<std::size_t>(i) * fu + j]; };
  auto gv = [&](int i, int j) { return Gv[static_cast<std::size_t>(i) * fv + j]; };
  Eigen::MatrixXd S(K, K);
  Eigen::VectorXd r(K);
  double trace = 0;
  for (int a = 0; a < K; ++a) {
    for (int b = 0; b < K; ++b) S(a, b) = dot(c[a].n, c[b].n) * gu(c[a].k, c[b].k) * gv(c[a].l, c[b].l);
    trace += S(a, a);
    r(a) = dot(X[static_cast<std::size_t>(c[a].l) * fu + c[a].k], c[a].n) - c[a].d;
  }
  const double ridge = 1e-6 * trace / K;
  for (int a = 0; a < K; ++a) S(a, a) += ridge;
  const Eigen::VectorXd lambda = S.ldlt().solve(r);
  for (int a = 0; a < K; ++a) {
    const Vec3 w = lambda(a) * c[a].n;
    for (int l = 0; l < fv; ++l) {
      const double y = gv(l, c[a].l);
      if (y == 0) continue;
      for (int k = 0; k < fu; ++k) X[static_cast<std::size_t>(l) * fu + k] -= (gu(k, c[a].k) * y) * w;
    }
  }
}

} // namespace internal
} // namespace quadpart

#endif
