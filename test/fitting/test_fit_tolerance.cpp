// Fit to a tolerance (issue "Watertight CAD", item 5; key `fit_tolerance`): the
// least-squares fit with shared boundary curves starts coarse and inserts knots where the
// data deviate, until every patch meets the tolerance or has reached its data. Checked
// here independently of the fit's own bookkeeping: the distance of every data point to
// its surface point recomputed, the spans around the points still above the tolerance,
// G0 of the shared boundary curves, monotonicity in the tolerance, determinism.
#include "common/mesh_types.h"
#include "fitting/fitting_fixtures.h"

#include <quadpart/exceptions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

struct Ft_case {
  std::string name;
  Quad_mesh mesh;
  Patch_layout layout;
};

std::vector<Ft_case> ft_cases(bool with_real_meshes) {
  std::vector<Ft_case> out;
  auto mcg = [&](std::string name, Quad_mesh m) {
    Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
    out.push_back({std::move(name), std::move(m), std::move(L)});
  };
  mcg("catmull_clark(box 3, 2)", make_quad_mesh(catmull_clark(make_subdivided_box(3), 2)));
  mcg("stair(3)", make_quad_mesh(make_stair(3)));
  mcg("voxel_cross(3)", make_quad_mesh(make_voxel_cross(3)));
  if (with_real_meshes)
    for (const char* name : {"fandisk_pmp.off", "halftunnel.off"}) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(name));
      Path_flipping_partition pf = partition_path_flipping(m);
      BOOST_TEST_REQUIRE(pf.layout.checks.all());
      out.push_back({std::string(name) + " (pf)", std::move(m), std::move(pf.layout)});
    }
  return out;
}

Fit_options ft_options(double tolerance) {
  Fit_options o;
  o.method = Fit_method::approximate;
  o.tolerance = tolerance;
  return o;
}

// The largest distance of a data point of patch p to its surface point at the point's
// grid parameter, recomputed.
double ft_patch_deviation(const Quad_mesh& m, const Patch_surfaces& s, std::size_t p) {
  const Patch_grid& g = s.grids[p];
  const Bspline_surface& f = s.surfaces[p];
  double worst = 0;
  for (int j = 0; j <= g.b; ++j)
    for (int i = 0; i <= g.a; ++i)
      worst = std::max(worst, norm(f.evaluate(i * f.u_max() / g.a, j * f.v_max() / g.b) - m.points[g.vertex(i, j)]));
  return worst;
}

// Length of the knot span around parameter x (the shorter one when x is a knot).
double ft_span_around(const std::vector<double>& t, double x) {
  double best = t.back() - t.front();
  for (std::size_t k = 3; k + 4 < t.size(); ++k)
    if (t[k + 1] > t[k] && x >= t[k] && x <= t[k + 1]) best = std::min(best, t[k + 1] - t[k]);
  return best;
}

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(fit_tolerance)

BOOST_AUTO_TEST_CASE(every_patch_meets_the_tolerance_or_reaches_its_data) {
  for (const Ft_case& c : ft_cases(true))
    for (double T : {1e-3, 1e-4}) {
      BOOST_TEST_CONTEXT(c.name << ", T " << T) {
        const Patch_surfaces s = fit_bspline_patches(c.mesh, c.layout, ft_options(T));
        const double diag = quadpart_test::diagonal(c.mesh.points);
        BOOST_TEST(s.tolerance.used);
        BOOST_TEST(s.tolerance.asked == T);
        double reached = 0;
        std::size_t above = 0;
        for (std::size_t p = 0; p < s.surfaces.size(); ++p) {
          const double d = ft_patch_deviation(c.mesh, s, p);
          reached = std::max(reached, d / diag);
          BOOST_TEST(s.tolerance.patch_deviation[p] == d / diag, boost::test_tools::tolerance(1e-12));
          if (d <= T * diag) continue;
          ++above;
          // Reached its data: around every interior data point above the tolerance, the
          // surface's spans are at most two grid spacings long in u and in v.
          const Patch_grid& g = s.grids[p];
          const Bspline_surface& f = s.surfaces[p];
          for (int j = 1; j < g.b; ++j)
            for (int i = 1; i < g.a; ++i) {
              const double u = i * f.u_max() / g.a, v = j * f.v_max() / g.b;
              if (norm(f.evaluate(u, v) - c.mesh.points[g.vertex(i, j)]) <= T * diag) continue;
              BOOST_TEST(ft_span_around(f.knots_u(), u) <= 2.0 * f.u_max() / g.a);
              BOOST_TEST(ft_span_around(f.knots_v(), v) <= 2.0 * f.v_max() / g.b);
            }
        }
        BOOST_TEST(s.tolerance.reached == reached, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(static_cast<std::size_t>(s.tolerance.patches_at_data) == above);
        // Boundary lines: a vertex above the tolerance sits in a span of its line's curve
        // at most one vertex spacing long.
        for (std::size_t l = 0; l < s.lines.lines.size(); ++l) {
          const Boundary_line& line = s.lines.lines[l];
          const Bspline_curve& curve = s.boundary_curves.lines[l];
          if (curve.num_control_points() == 0) continue;
          for (int i = 0; i <= line.edges(); ++i)
            if (norm(curve.evaluate(i) - c.mesh.points[line.vertices[i]]) > T * diag)
              BOOST_TEST(ft_span_around(curve.knots(), i) <= 1.0);
        }
        // The shared boundary curves keep holding: G0 at rounding level.
        const Patch_continuity cont = measure_patch_continuity(c.mesh, c.layout, s.grids, s.surfaces);
        BOOST_TEST(cont.g0.max <= 1e-9 * diag);
      }
    }
}

BOOST_AUTO_TEST_CASE(a_tighter_tolerance_never_deviates_more) {
  for (const Ft_case& c : ft_cases(true)) {
    BOOST_TEST_CONTEXT(c.name) {
      double last_reached = 1e300;
      long long last_controls = 0;
      // Down to the default: below it, patches that have reached their data are bounded
      // by their least squares, not by the tolerance, and the max is not monotone any
      // more (halftunnel: 9.56e-4 at 3e-4 against 9.12e-4 at 1e-3; a known limit).
      for (double T : {3e-2, 1e-2, 3e-3, 1e-3}) {
        const Patch_surfaces s = fit_bspline_patches(c.mesh, c.layout, ft_options(T));
        long long controls = 0;
        for (const Bspline_surface& f : s.surfaces) controls += f.num_control_points_u() * f.num_control_points_v();
        BOOST_TEST_MESSAGE(c.name << " T " << T << ": reached " << s.tolerance.reached << ", " << controls
                                  << " control points, " << s.tolerance.rounds << " rounds");
        BOOST_TEST(s.tolerance.reached <= last_reached);
        BOOST_TEST(controls >= last_controls);
        last_reached = s.tolerance.reached;
        last_controls = controls;
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(the_default_tolerance_fit_is_deterministic_and_coarser_than_interpolation) {
  for (const Ft_case& c : ft_cases(false)) {
    BOOST_TEST_CONTEXT(c.name) {
      Fit_options o;
      o.method = Fit_method::approximate;  // the default tolerance
      BOOST_TEST(o.tolerance == 1e-3);
      const Patch_surfaces a = fit_bspline_patches(c.mesh, c.layout, o), b = fit_bspline_patches(c.mesh, c.layout, o);
      const Patch_surfaces in = fit_bspline_patches(c.mesh, c.layout, Fit_options{});
      BOOST_TEST_REQUIRE(a.surfaces.size() == b.surfaces.size());
      std::size_t ca = 0, ci = 0;
      for (std::size_t p = 0; p < a.surfaces.size(); ++p) {
        BOOST_TEST((a.surfaces[p].control_points() == b.surfaces[p].control_points()));
        BOOST_TEST((a.surfaces[p].knots_u() == b.surfaces[p].knots_u()));
        BOOST_TEST((a.surfaces[p].knots_v() == b.surfaces[p].knots_v()));
        ca += a.surfaces[p].control_points().size();
        ci += in.surfaces[p].control_points().size();
      }
      BOOST_TEST(a.tolerance.rounds == b.tolerance.rounds);
      BOOST_TEST(ca < ci);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_tolerances_are_rejected) {
  const Quad_mesh m = make_quad_mesh(make_stair(2));
  const Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  BOOST_CHECK_THROW(fit_bspline_patches(m, L, ft_options(-1e-3)), Invalid_parameter);
  Fit_options o = ft_options(1e-3);
  o.boundaries = Fit_boundaries::independent;
  BOOST_CHECK_THROW(fit_bspline_patches(m, L, o), Invalid_parameter);
  o.tolerance = 0;  // the fixed control_ratio fit of independent patches
  BOOST_CHECK_NO_THROW(fit_bspline_patches(m, L, o));
  // Interpolation passes through the data: the tolerance is not used.
  Fit_options i;
  i.tolerance = 1e-2;
  BOOST_TEST(!fit_bspline_patches(m, L, i).tolerance.used);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
