//! \file fitting/interpolate_patch.h
//! `interpolate_patch`: the uniform bicubic B-spline through every data point of a quad
//! patch by two-stage curve blending (thesis 4.2.3, "B-spline Surface Fitting").
//!
//! Rows first: for every row j the m + 3 control points C_{0,j} … C_{m+2,j} of the
//! uniform cubic through P_{0,j} … P_{m,j} solve the thesis' system
//! \code
//!   [ 1 -1          ]   [ C_0     ]   [ 0      ]
//!   [ 1  4  1       ]   [ C_1     ]   [ 6 P_0  ]
//!   [    1  4  1    ] × [  ...    ] = [  ...   ]
//!   [       1  4  1 ]   [ C_{m+1} ]   [ 6 P_m  ]
//!   [         -1  1 ]   [ C_{m+2} ]   [ 0      ]
//! \endcode
//! (doc/thesis_readings.md: the right-hand side ends with 6 P_m; the end rows say C_0 = C_1 and
//! C_{m+2} = C_{m+1}, the thesis' "free end"). Then every column i of the C_{i,j} is
//! blended the same way in j, giving V_{i,0} … V_{i,n+2}. The natural end condition
//! (second derivative 0 at the ends: C_0 − 2 C_1 + C_2 = 0) is an option.
//!
//! Solving: each end row gives C_0 = α C_1 + β C_2 (free: α = 1, β = 0; natural:
//! α = 2, β = −1); substituting it into the first data row leaves a strictly
//! diagonally dominant tridiagonal system for C_1 … C_{m+1} with diagonal
//! (4 + α, 4, …, 4, 4 + α) and off-diagonals 1 except the first row's super-diagonal
//! and the last row's sub-diagonal, 1 + β: the same solution
//! as the thesis' matrix. It is factored once per direction and applied to all rows
//! (columns) together: O((m + 1)(n + 1)) work and memory.
#ifndef QUADPART_FITTING_INTERPOLATE_PATCH_H
#define QUADPART_FITTING_INTERPOLATE_PATCH_H

#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/internal/banded_solve.h>
#include <quadpart/fitting/point_grid.h>

#include <array>
#include <string>
#include <vector>

namespace quadpart {

//! End condition of the interpolation systems (thesis 4.2.3).
enum class End_condition {
  free,    //!< the thesis' rows [1 −1 …] and [… −1 1]: C_0 = C_1, C_{m+2} = C_{m+1}
  natural  //!< zero second derivative at both ends: C_0 − 2 C_1 + C_2 = 0
};

struct Interpolation_options {
  End_condition end_condition = End_condition::free;  //!< in both directions
};

namespace internal {

//! The factored reduced system for C_1 … C_{m+1} and the end rule C_0 = α C_1 + β C_2.
struct Blending_system {
  Tridiagonal_factor factor;
  double alpha, beta;
};

inline Blending_system blending_system(int m, End_condition end) {
  const double alpha = end == End_condition::free ? 1.0 : 2.0, beta = end == End_condition::free ? 0.0 : -1.0;
  std::vector<double> d(m + 1, 4.0), sub(m, 1.0), super(m, 1.0);
  d.front() += alpha;
  d.back() += alpha;
  super.front() += beta;  // row 0: (4 + α) C_1 + (1 + β) C_2 = 6 P_0
  sub.back() += beta;     // row m: (1 + β) C_m + (4 + α) C_{m+1} = 6 P_m
  return {Tridiagonal_factor(sub, d, super), alpha, beta};
}

//! Blends `width` sequences side by side, in place: on entry rows 1 … m + 1 of `x`
//! (row k at x + k · row_stride, sequence s at offset s) hold the data points
//! P_0 … P_m, on exit rows 0 … m + 2 hold the control points C_0 … C_{m+2}.
inline void blend_in_place(const Blending_system& sys, Vec3* x, std::size_t row_stride, std::size_t width) {
  const std::size_t m = sys.factor.size() - 1;
  for (std::size_t k = 1; k <= m + 1; ++k) {
    Vec3* row = x + k * row_stride;
    for (std::size_t s = 0; s < width; ++s) row[s] *= 6.0;
  }
  sys.factor.solve(x + row_stride, width, row_stride, 1);
  Vec3* c0 = x;
  Vec3* last = x + (m + 2) * row_stride;
  const Vec3 *c1 = x + row_stride, *c2 = x + 2 * row_stride;
  const Vec3 *cm1 = x + (m + 1) * row_stride, *cm = x + m * row_stride;
  for (std::size_t s = 0; s < width; ++s) {
    c0[s] = sys.alpha * c1[s] + sys.beta * c2[s];
    last[s] = sys.alpha * cm1[s] + sys.beta * cm[s];
  }
}

//! Blends every row of a row-major (w fastest) array of h rows on its own into rows of
//! w + 2 control points (`out`, h rows of w + 2). Rows go through a transposed buffer in
//! blocks of 16 so that the Thomas sweeps run over contiguous memory, as in the column stage.
inline void blend_rows(const Blending_system& sys, const Vec3* in, std::size_t w, std::size_t h, Vec3* out) {
  const std::size_t nc = w + 2;
  constexpr std::size_t block = 16;
  Vec3 buffer[block * 64];
  std::vector<Vec3> heap;
  Vec3* t = buffer;
  if (nc * block > block * 64) {
    heap.resize(nc * block);
    t = heap.data();
  }
  for (std::size_t j0 = 0; j0 < h; j0 += block) {
    const std::size_t bw = std::min(block, h - j0);
    for (std::size_t r = 0; r < bw; ++r)
      for (std::size_t k = 0; k < w; ++k) t[(k + 1) * bw + r] = in[(j0 + r) * w + k];
    blend_in_place(sys, t, bw, bw);
    for (std::size_t r = 0; r < bw; ++r)
      for (std::size_t k = 0; k < nc; ++k) out[(j0 + r) * nc + k] = t[k * bw + r];
  }
}

} // namespace internal

//! The uniform bicubic B-spline (`Knot_form::uniform`, (m + 3) × (n + 3) control
//! points, domain [0, m] × [0, n]) with S(i, j) = P_{i,j} for every data point.
//! \pre data.m, data.n ≥ 1, data.points.size() == (m + 1)(n + 1)
//! \throws Invalid_parameter otherwise
inline Bspline_surface interpolate_patch(const Point_grid& data, const Interpolation_options& options = {}) {
  internal::require_grid(data.m, data.n, data.points.size(), "interpolate_patch");
  const std::size_t m = data.m, n = data.n, nu = m + 3, nv = n + 3;
  // Stage 1, rows (thesis: "each row is blended to form a curve"): the row control
  // points C_{·,j} go straight into rows 1 … n + 1 of the final grid,
  std::vector<Vec3> V(nu * nv);
  internal::blend_rows(internal::blending_system(data.m, options.end_condition), data.points.data(), m + 1, n + 1,
                       V.data() + nu);
  // stage 2, columns: there the C_{i,·} are blended in j, all columns side by side.
  internal::blend_in_place(internal::blending_system(data.n, options.end_condition), V.data(), nu, nu);
  return Bspline_surface(static_cast<int>(nu), static_cast<int>(nv), std::move(V), Knot_form::uniform);
}

namespace internal {

//! Interior knots of multiplicity 3 (C0 joints) of a clamped knot vector, as integers.
inline std::vector<int> knot_joints(const std::vector<double>& t) {
  std::vector<int> out;
  for (std::size_t k = 4; k + 4 < t.size();) {
    std::size_t j = k;
    while (j + 4 < t.size() && t[j] == t[k]) ++j;
    if (j - k >= 3) out.push_back(static_cast<int>(t[k]));
    k = j;
  }
  return out;
}

//! The clamped control points of the cubic through P_0 … P_m with knots at the integers
//! (blended with the end condition), with the interior joints of `cuts` (0, q_1, …, m)
//! inserted twice more so that the curve lies in the space of the boundary curves with
//! C0 joints there (m + 3 + 2 (cuts − 2) points; the curve itself stays C2).
inline std::vector<Vec3> interpolant_with_joints(const std::vector<Vec3>& P, const std::vector<int>& cuts, End_condition end) {
  const int m = static_cast<int>(P.size()) - 1;
  std::vector<Vec3> x(P.size() + 2);
  std::copy(P.begin(), P.end(), x.begin() + 1);
  blend_in_place(blending_system(m, end), x.data(), 1, 1);
  std::vector<Vec3> c = uniform_to_clamped(x);
  if (cuts.size() <= 2) return c;
  std::vector<double> t(c.size() + 4);
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = cubic_knot(Knot_form::clamped, static_cast<int>(c.size()), static_cast<int>(k));
  for (std::size_t q = 1; q + 1 < cuts.size(); ++q)
    for (int r = 0; r < 2; ++r) insert_knot(t, c, cuts[q]);
  return c;
}

} // namespace internal

//! The clamped bicubic B-spline on [0, m] × [0, n] with S(i, j) = P_{i,j} at every
//! interior data point and the four given boundary curves (indexed by `Side`, in
//! increasing parameter, clamped cubics with knots at the integers of [0, m] or [0, n]
//! through the side's data points, possibly with C0 joints (knots of multiplicity 3):
//! pieces of curves fitted along whole boundary lines, fitting/fit_boundary_curves.h).
//! Opposite boundary curves are first given one knot vector (the union of their knots);
//! a joint of either becomes a knot of multiplicity 3 of the surface. Two-stage blending
//! as `interpolate_patch` (each row and column one C2 interpolant, with the joints
//! inserted as knots, so the surface is C0 along a joint only near a kinked side): the interior rows
//! are blended with the end condition, the rows j = 0 and j = n are the v boundary
//! curves; then the columns of row control points, whose first and last entries are the
//! boundary curves' control points, are blended the same way, except the outer two,
//! which are the u boundary curves. Integer knots (as `Knot_form::clamped`) when there is
//! no joint, general knots otherwise.
//! \pre the corner control points of adjacent boundary curves are equal
//! \throws Invalid_parameter on a malformed grid or boundary curves of the wrong size
inline Bspline_surface interpolate_patch(const Point_grid& data, std::array<Bspline_curve, 4> boundary,
                                         const Interpolation_options& options = {}) {
  internal::require_grid(data.m, data.n, data.points.size(), "interpolate_patch");
  const int m = data.m, n = data.n;
  for (int s = 0; s < 4; ++s) {
    const double L = s < 2 ? n : m;
    if (boundary[s].num_control_points() < 4 || boundary[s].domain_min() != 0 || boundary[s].domain_max() != L)
      throw Invalid_parameter("interpolate_patch: boundary curve " + std::to_string(s) + " is not a cubic on [0, " +
                              std::to_string(static_cast<int>(L)) + "]");
  }
  make_compatible(boundary[2], boundary[3], 0);
  make_compatible(boundary[0], boundary[1], 0);
  std::vector<int> cu = internal::knot_joints(boundary[2].knots()), cv = internal::knot_joints(boundary[0].knots());
  const bool joints = !cu.empty() || !cv.empty();
  cu.insert(cu.begin(), 0), cu.push_back(m);
  cv.insert(cv.begin(), 0), cv.push_back(n);
  const int nu = m + 3 + 2 * (static_cast<int>(cu.size()) - 2), nv = n + 3 + 2 * (static_cast<int>(cv.size()) - 2);
  if (boundary[2].num_control_points() != nu || boundary[0].num_control_points() != nv)
    throw Invalid_parameter("interpolate_patch: the boundary curves do not have their knots at the integers");
  // Rows (clamped in u): C[j * nu + k].
  std::vector<Vec3> C(static_cast<std::size_t>(nu) * (n + 1)), row(m + 1), col(n + 1);
  for (int j = 0; j <= n; ++j) {
    std::vector<Vec3> r;
    if (j == 0 || j == n) {
      r = boundary[j == 0 ? 2 : 3].control_points();
    } else {
      for (int i = 0; i <= m; ++i) row[i] = data(i, j);
      r = internal::interpolant_with_joints(row, cu, options.end_condition);
    }
    std::copy(r.begin(), r.end(), C.begin() + static_cast<std::ptrdiff_t>(j) * nu);
  }
  // Columns (clamped in v).
  std::vector<Vec3> V(static_cast<std::size_t>(nu) * nv);
  for (int k = 0; k < nu; ++k) {
    std::vector<Vec3> out;
    if (k == 0 || k == nu - 1) {
      out = boundary[k == 0 ? 0 : 1].control_points();
    } else {
      for (int j = 0; j <= n; ++j) col[j] = C[static_cast<std::size_t>(j) * nu + k];
      out = internal::interpolant_with_joints(col, cv, options.end_condition);
      out.front() = C[k];
      out.back() = C[static_cast<std::size_t>(n) * nu + k];
    }
    for (int l = 0; l < nv; ++l) V[static_cast<std::size_t>(l) * nu + k] = out[l];
  }
  if (!joints) return Bspline_surface(nu, nv, std::move(V), Knot_form::clamped);
  return Bspline_surface(boundary[2].knots(), boundary[0].knots(), std::move(V));
}

} // namespace quadpart

#endif
