//! \file io/internal/curve_segment.h
//! The piece of a clamped cubic B-spline curve over a parameter sub-range, exact: both
//! ends are inserted as knots to full multiplicity (degree + 1 = 4, Boehm's algorithm),
//! which splits the knot vector there, and the control points between them are the
//! piece's. Used by the B-rep export (io/patch_brep.h) to cut a patch side into the
//! edges of its chains (T-junctions on it).
#ifndef QUADPART_IO_INTERNAL_CURVE_SEGMENT_H
#define QUADPART_IO_INTERNAL_CURVE_SEGMENT_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

//! A knot of `knots` within a relative 1e-12 of `x`, else `x`: a sub-range end that a
//! rounding slip puts next to a knot would otherwise give two knots one ulp apart,
//! which CAD readers refuse.
inline double snap_to_knot(const std::vector<double>& knots, double x) {
  for (double k : knots)
    if (std::abs(k - x) <= 1e-12 * std::max(1.0, std::abs(x))) return k;
  return x;
}

//! Inserts `x` into the clamped cubic (`knots`, `ctrl`) until its multiplicity is 4.
//! \pre knots[3] <= x <= knots[ctrl.size()]
inline void insert_knot_fully(std::vector<double>& knots, std::vector<Vec3>& ctrl, double x) {
  for (;;) {
    const auto range = std::equal_range(knots.begin(), knots.end(), x);
    if (range.second - range.first >= 4) return;
    const int n = static_cast<int>(ctrl.size());
    // span s: knots[s] <= x < knots[s + 1]; 3 <= s <= n - 1 for x inside the domain
    const int s = std::min(static_cast<int>(range.second - knots.begin()) - 1, n - 1);
    std::vector<Vec3> out(ctrl.size() + 1);
    for (int i = 0; i <= s - 3; ++i) out[i] = ctrl[i];
    for (int i = s - 2; i <= s; ++i) {
      const double alpha = (x - knots[i]) / (knots[i + 3] - knots[i]);  // knots[i + 3] > x >= knots[i]
      out[i] = (1 - alpha) * ctrl[i - 1] + alpha * ctrl[i];
    }
    for (int i = s + 1; i <= n; ++i) out[i] = ctrl[i - 1];
    knots.insert(knots.begin() + s + 1, x);
    ctrl = std::move(out);
  }
}

//! The clamped cubic equal to (`knots`, `ctrl`) on [lo, hi], with knots from lo to hi.
//! \throws Invalid_parameter unless knots[3] <= lo < hi <= knots[n] for n control points
inline std::pair<std::vector<double>, std::vector<Vec3>> curve_segment(std::vector<double> knots, std::vector<Vec3> ctrl,
                                                                       double lo, double hi) {
  const std::size_t n = ctrl.size();
  if (n < 4 || knots.size() != n + 4 || !(knots[3] <= lo && lo < hi && hi <= knots[n]))
    throw Invalid_parameter("curve_segment: [" + std::to_string(lo) + ", " + std::to_string(hi) +
                            "] is not a sub-range of the curve's domain");
  lo = snap_to_knot(knots, lo);
  hi = snap_to_knot(knots, hi);
  insert_knot_fully(knots, ctrl, lo);
  insert_knot_fully(knots, ctrl, hi);
  const std::size_t f = static_cast<std::size_t>(std::lower_bound(knots.begin(), knots.end(), lo) - knots.begin());
  const std::size_t g = static_cast<std::size_t>(std::lower_bound(knots.begin(), knots.end(), hi) - knots.begin());
  return {std::vector<double>(knots.begin() + f, knots.begin() + g + 4), std::vector<Vec3>(ctrl.begin() + f, ctrl.begin() + g)};
}

} // namespace internal
} // namespace quadpart

#endif
