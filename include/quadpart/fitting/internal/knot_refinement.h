//! \file fitting/internal/knot_refinement.h
//! Knot spans to split where a fit deviates more than its tolerance (the tolerance-driven
//! least squares of fit_bspline_patches.h, `Fit_options::tolerance`; the data-reduction
//! fit of thesis 4.2.3 refined until the data are met): every span that holds a data
//! point deviating too much gets a knot at its midpoint, unless it is at most
//! `min_length` long (one vertex spacing for boundary lines, two data spacings for
//! surfaces: there the fit has "reached its data").
#ifndef QUADPART_FITTING_INTERNAL_KNOT_REFINEMENT_H
#define QUADPART_FITTING_INTERNAL_KNOT_REFINEMENT_H

#include <quadpart/fitting/bspline_curve.h>

#include <cmath>
#include <vector>

namespace quadpart {
namespace internal {

//! Marks (in `marked`, one flag per knot index, the span's first knot) the non-empty
//! spans of the clamped knot vector `t` whose closed range holds x: one span, two when x
//! is an interior knot.
inline void mark_spans(const std::vector<double>& t, double x, std::vector<char>& marked) {
  const int s = clamped_span(t, x);
  marked[s] = 1;
  if (x == t[s] && s > 3) {
    int r = s - 1;
    while (r > 3 && !(t[r + 1] > t[r])) --r;
    if (t[r + 1] > t[r]) marked[r] = 1;
  }
}

//! The midpoints of the marked spans longer than `min_length`, increasing.
inline std::vector<double> split_marked_spans(const std::vector<double>& t, const std::vector<char>& marked,
                                              double min_length) {
  std::vector<double> out;
  for (std::size_t s = 3; s + 4 < t.size(); ++s)
    if (marked[s] && t[s + 1] - t[s] > min_length) out.push_back(0.5 * (t[s] + t[s + 1]));
  return out;
}

//! Inserts into `c` every knot of `extra` that is farther than `tolerance` from all of
//! its knots (shape unchanged).
inline void insert_new_knots(Bspline_curve& c, const std::vector<double>& extra, double tolerance) {
  for (double x : extra) {
    bool near = false;
    for (double k : c.knots()) near = near || std::abs(k - x) <= tolerance;
    if (!near && x > c.domain_min() && x < c.domain_max()) c.insert_knot(x);
  }
}

} // namespace internal
} // namespace quadpart

#endif
