// Fit to a tolerance (issue "Watertight CAD", item 5; key `fit_tolerance`): the
// least-squares fit with shared boundary curves starts coarse and inserts knots where the
// data deviate, until every patch meets the tolerance or has reached its data. Checked
// here independently of the fit's own bookkeeping: the distance of every data point to
// its surface point recomputed, the spans around the points still above the tolerance,
// G0 of the shared boundary curves, monotonicity in the tolerance, determinism.
#include "common/mesh_types.h"
#include "fitting/fitting_fixtures.h"
#include "fitting/knot_span_around.h"

#include <quadpart/exceptions.h>
#include <quadpart/fitting/deviation.h>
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

// The criterion of the fit recomputed: the surface of patch p sampled where the deviation
// samples it (grid points, edge midpoints, face centres: half-grid parameters), a grid
// point's sample against its vertex, the others against the triangulated mesh.
double ft_sample_error(const Quad_mesh& m, const internal::Mesh_distance& to_mesh, const Patch_grid& g,
                       const Bspline_surface& f, int I, int J) {
  const Vec3 x = f.evaluate(I == 2 * g.a ? f.u_max() : I * f.u_max() / (2 * g.a),
                            J == 2 * g.b ? f.v_max() : J * f.v_max() / (2 * g.b));
  if (I % 2 == 0 && J % 2 == 0) return norm(x - m.points[g.vertex(I / 2, J / 2)]);
  return to_mesh(x);
}

double ft_patch_deviation(const Quad_mesh& m, const internal::Mesh_distance& to_mesh, const Patch_surfaces& s,
                          std::size_t p) {
  const Patch_grid& g = s.grids[p];
  double worst = 0;
  for (int J = 0; J <= 2 * g.b; ++J)
    for (int I = 0; I <= 2 * g.a; ++I) worst = std::max(worst, ft_sample_error(m, to_mesh, g, s.surfaces[p], I, J));
  return worst;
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
        const internal::Mesh_distance to_mesh(c.mesh, Quad_split::both_diagonals);
        const Deviation_report dev = compute_deviation(c.mesh, s.grids, s.surfaces);
        BOOST_TEST(s.tolerance.used);
        BOOST_TEST(s.tolerance.asked == T);
        double reached = 0;
        std::size_t above = 0;
        for (std::size_t p = 0; p < s.surfaces.size(); ++p) {
          // The fit's own value bounds the recomputed one and equals it above the tolerance
          // (below it, a sample within T of a point of the mesh is not measured further).
          const double d = ft_patch_deviation(c.mesh, to_mesh, s, p), own = s.tolerance.patch_deviation[p];
          reached = std::max(reached, own);
          if (own > T) BOOST_TEST(own == d / diag, boost::test_tools::tolerance(1e-12));
          else BOOST_TEST(d / diag <= T * (1 + 1e-12));
          // ... and it bounds what the deviation measures (both directions, fit.max).
          BOOST_TEST(dev.patches[p].both.max <= std::max(own, T) * diag * (1 + 1e-9));
          if (own <= T) continue;
          ++above;
          // Reached its data: around every interior sample above the tolerance, the
          // surface's spans are at most one grid spacing long in u and in v.
          const Patch_grid& g = s.grids[p];
          const Bspline_surface& f = s.surfaces[p];
          for (int J = 1; J < 2 * g.b; ++J)
            for (int I = 1; I < 2 * g.a; ++I) {
              if (ft_sample_error(c.mesh, to_mesh, g, f, I, J) <= T * diag) continue;
              BOOST_TEST(quadpart_test::knot_span_around(f.knots_u(), I * f.u_max() / (2 * g.a)) <= f.u_max() / g.a);
              BOOST_TEST(quadpart_test::knot_span_around(f.knots_v(), J * f.v_max() / (2 * g.b)) <= f.v_max() / g.b);
            }
        }
        BOOST_TEST(s.tolerance.reached == reached);
        BOOST_TEST(static_cast<std::size_t>(s.tolerance.patches_at_data) == above);
        // Boundary lines: a vertex or edge midpoint above the tolerance sits in a span of
        // its line's curve at most half a vertex spacing long.
        for (std::size_t l = 0; l < s.lines.lines.size(); ++l) {
          const Boundary_line& line = s.lines.lines[l];
          const Bspline_curve& curve = s.boundary_curves.lines[l];
          if (curve.num_control_points() == 0) continue;
          for (int I = 0; I <= 2 * line.edges(); ++I) {
            const Vec3 x = curve.evaluate(0.5 * I);
            const double e = I % 2 == 0 ? norm(x - c.mesh.points[line.vertices[I / 2]]) : to_mesh(x);
            if (e > T * diag) BOOST_TEST(quadpart_test::knot_span_around(curve.knots(), 0.5 * I) <= 0.5);
          }
        }
        // The shared boundary curves keep holding: G0 at rounding level.
        const Patch_continuity cont = measure_patch_continuity(c.mesh, c.layout, s.grids, s.surfaces);
        BOOST_TEST(cont.g0.max <= 1e-9 * diag);
      }
    }
}

// One open grid patch bent by `height`: the layout of a grid without extraordinary
// vertices is that single patch, so every feature of the height field is inside it.
template <class Height>
Ft_case ft_bent_sheet(std::string name, int k, Height height) {
  Polygon_soup soup = make_open_grid(k, k, 1.0 / k, 1.0 / k);
  for (Vec3& p : soup.points) p.z = height(p.x, p.y);
  Quad_mesh m = make_quad_mesh(soup);
  Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  return {std::move(name), std::move(m), std::move(L)};
}

BOOST_AUTO_TEST_CASE(creases_and_curvature_inside_a_patch) {
  // A 90° crease along a grid line inside the patch: the default tolerance is met, with
  // fewer control points than interpolation.
  {
    const Ft_case c = ft_bent_sheet("crease on a grid line", 24, [](double x, double) { return 0.5 * std::abs(x - 0.5); });
    BOOST_TEST_REQUIRE(c.layout.patches.size() == 1u);
    Fit_options o;
    o.method = Fit_method::approximate;  // the default tolerance, 1e-3
    const Patch_surfaces s = fit_bspline_patches(c.mesh, c.layout, o);
    const Patch_surfaces in = fit_bspline_patches(c.mesh, c.layout, Fit_options{});
    const Deviation_report dev = compute_deviation(c.mesh, s.grids, s.surfaces);
    BOOST_TEST(s.tolerance.reached <= 1e-3);
    BOOST_TEST(dev.both.max <= 1e-3 * dev.bbox_diagonal);
    BOOST_TEST(s.surfaces[0].control_points().size() < in.surfaces[0].control_points().size());
  }
  // A crease slanted across the grid and a strongly curved cap: not met today (a known
  // limit, doc/manual.md: the slanted kink cannot be followed by a C2 surface with knots
  // one vertex apart, and the cap stays about 2e-3 from its data where the ridge of
  // coons_and_correction holds the interior towards the Coons net of its boundary curves).
  // What holds: the fit reaches its data, and `reached` bounds the measured deviation.
  for (const Ft_case& c :
       {ft_bent_sheet("slanted crease", 24, [](double x, double y) { return 0.4 * std::abs(x + 0.37 * y - 0.61); }),
        ft_bent_sheet("curved cap", 24,
                      [](double x, double y) { return 0.3 * std::sin(3.0 * x) * std::cos(2.5 * y - 1.0); })}) {
    BOOST_TEST_CONTEXT(c.name) {
      BOOST_TEST_REQUIRE(c.layout.patches.size() == 1u);
      Fit_options o;
      o.method = Fit_method::approximate;
      const Patch_surfaces s = fit_bspline_patches(c.mesh, c.layout, o);
      const Deviation_report dev = compute_deviation(c.mesh, s.grids, s.surfaces);
      BOOST_TEST_MESSAGE(c.name << ": fit.max " << dev.relative(dev.both.max) << ", reached " << s.tolerance.reached
                                << ", " << s.surfaces[0].control_points().size() << " control points");
      BOOST_TEST(dev.relative(dev.both.max) <= s.tolerance.reached * (1 + 1e-9));
      BOOST_TEST(s.tolerance.patches_at_data == (s.tolerance.reached > 1e-3 ? 1 : 0));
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

// Deterministic everywhere; coarser than interpolation on the stair and the voxel cross.
// Not on the Catmull-Clark box (2166 against 1350 control points): its smooth patches
// reach their data there (the known limit of the cap above).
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
      if (c.name.rfind("catmull_clark", 0) != 0) BOOST_TEST(ca < ci);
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
