// Bi-monotone partitions fitted to a tolerance (issue "Watertight CAD", item 5; key
// `fit_tolerance`): from the fixed `control_ratio` least squares, knots are inserted
// where a partition's surface samples or vertices deviate more than the tolerance, until
// it meets it or has reached its data. Checked on a curved open grid with the hand-made
// L / staircase / rest layout (bimonotone_fixtures.h): fit.max (the deviation report,
// measured on its own path) at or below the default tolerance, or the partitions above it
// at their data (knot spans around their deviating vertices recomputed), where the fixed
// fit is far above it; the criterion an upper bound of fit.max, non-uniform knots, fewer
// control points than vertices, monotonicity in the tolerance, tolerance 0 = the fixed fit.
#include "fitting/bimonotone_fixtures.h"
#include "fitting/knot_span_around.h"

#include <quadpart/exceptions.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace quadpart;
using namespace quadpart_test;

namespace {

// A curved grid the fixed fit misses: a long wave plus a narrow bump inside the staircase.
Bimonotone_grid_case bt_curved_case() {
  return make_bimonotone_grid_case(3, [](int i, int j) {
    const double x = 0.25 * i, y = 0.25 * j;
    const double bump = 0.6 * std::exp(-((x - 6.5) * (x - 6.5) + (y - 4.2) * (y - 4.2)) / 0.5);
    return Vec3(x, y, 0.8 * std::sin(0.9 * x) * std::cos(0.7 * y) + bump);
  });
}

Bimonotone_fit_options bt_options(double tolerance) {
  Bimonotone_fit_options o;
  o.tolerance = tolerance;
  return o;
}

double bt_max(const Partition_surfaces& r) { return r.deviation.both.max / r.deviation.bbox_diagonal; }

long bt_controls(const Partition_surfaces& r) {
  long n = 0;
  for (const Bspline_surface& s : r.surfaces) n += static_cast<long>(s.num_control_points_u()) * s.num_control_points_v();
  return n;
}

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(bimonotone_tolerance)

BOOST_AUTO_TEST_CASE(the_default_tolerance_is_met_on_a_curved_grid) {
  const Bimonotone_grid_case c = bt_curved_case();
  const Partition_surfaces fixed = fit_bimonotone_partitions(c.mesh, c.layout, bt_options(0));
  const Partition_surfaces r = fit_bimonotone_partitions(c.mesh, c.layout);
  BOOST_TEST_REQUIRE(Bimonotone_fit_options{}.tolerance == 1e-3);
  BOOST_TEST(bt_max(fixed) > 3e-3);  // the case needs refinement
  BOOST_TEST_REQUIRE(r.tolerance.used);
  BOOST_TEST(r.tolerance.asked == 1e-3);
  BOOST_TEST(r.tolerance.rounds >= 1);
  BOOST_TEST(bt_max(r) < 0.5 * bt_max(fixed));
  // The criterion samples what fit.max samples (and vertices at their parameters, an
  // upper bound of their closest-point distance): reached bounds fit.max from above.
  BOOST_TEST(r.tolerance.reached >= bt_max(r) * (1 - 1e-12));
  int at_data = 0;
  for (std::size_t p = 0; p < r.partitions.size(); ++p) {
    const double diag = r.deviation.bbox_diagonal;
    const double pmax = r.deviation.patches[p].both.max / diag;
    BOOST_TEST(r.partitions[p].deviation >= pmax * (1 - 1e-12), "partition " << p);
    if (r.partitions[p].deviation <= 1e-3) continue;
    // Above the tolerance only at its data: every vertex farther than T from its surface
    // point (recomputed) sits in u and v knot spans of at most one data spacing.
    ++at_data;
    const Bspline_surface& s = r.surfaces[p];
    const double su = s.u_max() / c.layout.patches[p].a, sv = s.v_max() / c.layout.patches[p].b;
    for (std::size_t k = 0; k < r.partitions[p].vertices.size(); ++k) {
      const Parameter_point q = r.partitions[p].parameters[k];
      if (norm(s.evaluate(q.u, q.v) - c.mesh.points[r.partitions[p].vertices[k]]) <= 1e-3 * diag) continue;
      BOOST_TEST(quadpart_test::knot_span_around(s.knots_u(), q.u) <= su * (1 + 1e-12), "partition " << p << " vertex " << k);
      BOOST_TEST(quadpart_test::knot_span_around(s.knots_v(), q.v) <= sv * (1 + 1e-12), "partition " << p << " vertex " << k);
    }
  }
  BOOST_TEST(r.tolerance.partitions_at_data == at_data);
  BOOST_TEST((bt_max(r) <= 1e-3 || at_data > 0));
  // Knots were inserted where needed only: some span shorter than the start's, not all.
  bool general = false, non_uniform = false;
  for (const Bspline_surface& s : r.surfaces) {
    general = general || s.has_general_knots();
    for (const std::vector<double>* t : {&s.knots_u(), &s.knots_v()}) {
      double lo = 1e300, hi = 0;
      for (std::size_t k = 3; k + 4 < t->size(); ++k)
        if ((*t)[k + 1] > (*t)[k]) lo = std::min(lo, (*t)[k + 1] - (*t)[k]), hi = std::max(hi, (*t)[k + 1] - (*t)[k]);
      non_uniform = non_uniform || hi > 1.5 * lo;
    }
  }
  BOOST_TEST(general);
  BOOST_TEST(non_uniform);
  // The domain (and so the trims) is the fixed fit's; more control points, fewer than vertices.
  for (std::size_t p = 0; p < r.surfaces.size(); ++p) {
    BOOST_TEST(r.surfaces[p].u_max() == fixed.surfaces[p].u_max());
    BOOST_TEST(r.surfaces[p].v_max() == fixed.surfaces[p].v_max());
  }
  BOOST_TEST(bt_controls(r) > bt_controls(fixed));
  BOOST_TEST(bt_controls(r) < static_cast<long>(c.mesh.points.size()));
}

BOOST_AUTO_TEST_CASE(a_tighter_tolerance_gives_no_larger_max) {
  const Bimonotone_grid_case c = bt_curved_case();
  double last_max = 1e300;
  long last_controls = 0;
  for (double T : {1e-2, 3e-3, 1e-3, 5e-4}) {
    const Partition_surfaces r = fit_bimonotone_partitions(c.mesh, c.layout, bt_options(T));
    BOOST_TEST(bt_max(r) <= last_max, "T " << T);
    BOOST_TEST(bt_controls(r) >= last_controls, "T " << T);
    BOOST_TEST((r.tolerance.reached <= T || r.tolerance.partitions_at_data > 0), "T " << T);
    last_max = bt_max(r);
    last_controls = bt_controls(r);
  }
}

BOOST_AUTO_TEST_CASE(tolerance_zero_is_the_fixed_fit_and_a_met_tolerance_adds_nothing) {
  const Bimonotone_grid_case c = bt_curved_case();
  const Partition_surfaces fixed = fit_bimonotone_partitions(c.mesh, c.layout, bt_options(0));
  BOOST_TEST(!fixed.tolerance.used);
  for (std::size_t p = 0; p < fixed.surfaces.size(); ++p) {
    BOOST_TEST(!fixed.surfaces[p].has_general_knots());
    BOOST_TEST(fixed.partitions[p].rounds == 0);
  }
  // A tolerance the fixed fit already meets: no round, the same surfaces bit for bit.
  const Partition_surfaces loose = fit_bimonotone_partitions(c.mesh, c.layout, bt_options(0.5));
  BOOST_TEST(loose.tolerance.used);
  BOOST_TEST(loose.tolerance.rounds == 0);
  BOOST_TEST_REQUIRE(loose.surfaces.size() == fixed.surfaces.size());
  for (std::size_t p = 0; p < fixed.surfaces.size(); ++p)
    BOOST_TEST((loose.surfaces[p].control_points() == fixed.surfaces[p].control_points()), "partition " << p);
}

BOOST_AUTO_TEST_CASE(tolerance_fit_deterministic_and_checked) {
  const Bimonotone_grid_case c = bt_curved_case();
  const Partition_surfaces a = fit_bimonotone_partitions(c.mesh, c.layout), b = fit_bimonotone_partitions(c.mesh, c.layout);
  BOOST_TEST_REQUIRE(a.surfaces.size() == b.surfaces.size());
  for (std::size_t p = 0; p < a.surfaces.size(); ++p) {
    BOOST_TEST((a.surfaces[p].knots_u() == b.surfaces[p].knots_u()));
    BOOST_TEST((a.surfaces[p].knots_v() == b.surfaces[p].knots_v()));
    BOOST_TEST((a.surfaces[p].control_points() == b.surfaces[p].control_points()));
  }
  BOOST_CHECK_THROW(fit_bimonotone_partitions(c.mesh, c.layout, bt_options(-1e-3)), Invalid_parameter);
  BOOST_CHECK_THROW(fit_bimonotone_partitions(c.mesh, c.layout, bt_options(std::nan(""))), Invalid_parameter);
  Bimonotone_fit_options uniform = bt_options(1e-3);
  uniform.knot_form = Knot_form::uniform;
  BOOST_CHECK_THROW(fit_bimonotone_partitions(c.mesh, c.layout, uniform), Invalid_parameter);
  uniform.tolerance = 0;
  BOOST_CHECK_NO_THROW(fit_bimonotone_partitions(c.mesh, c.layout, uniform));
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
