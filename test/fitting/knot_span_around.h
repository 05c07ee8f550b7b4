// Test helper of the tolerance fits (test_fit_tolerance.cpp, test_bimonotone_tolerance.cpp).
#ifndef QUADPART_TEST_FITTING_KNOT_SPAN_AROUND_H
#define QUADPART_TEST_FITTING_KNOT_SPAN_AROUND_H

#include <algorithm>
#include <vector>

namespace quadpart_test {

// Length of the shortest non-empty knot span of the clamped cubic knot vector `t` whose
// closed range holds x (the shorter one when x is a knot).
inline double knot_span_around(const std::vector<double>& t, double x) {
  double best = t.back() - t.front();
  for (std::size_t k = 3; k + 4 < t.size(); ++k)
    if (t[k + 1] > t[k] && x >= t[k] && x <= t[k + 1]) best = std::min(best, t[k + 1] - t[k]);
  return best;
}

} // namespace quadpart_test

#endif
