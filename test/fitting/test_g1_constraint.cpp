// Tangent continuity across smooth layout boundaries (issue "Watertight CAD", item 4;
// key `g1`): the least squares of the patches with the cross-boundary differences of the
// first interior control row held normal to the mesh's normal field. Checked: the
// constraint equation itself, recomputed from its definition on one patch; on fandisk the
// smooth G1 defect measured by `measure_patch_continuity` drops below a bound and below the
// unconstrained fit's, on generated rounded boxes its RMS drops; G0 stays exact, a layout with only feature
// boundaries is fitted bit for bit as without g1, the same input gives the same surfaces,
// and g1 where it does not apply is an error naming the key.
#include "common/mesh_types.h"

#include <quadpart/exceptions.h>
#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

using namespace quadpart;

namespace {


struct G1c_case {
  std::string name;
  Quad_mesh mesh;
  Patch_layout layout;
  std::vector<double> theta;
};

G1c_case g1c_mcg_case(std::string name, Quad_mesh m) {
  Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  std::vector<double> theta = dihedral_angles(m);
  return {std::move(name), std::move(m), std::move(L), std::move(theta)};
}

Fit_options g1c_options(bool g1, double tolerance) {
  Fit_options o;
  o.method = Fit_method::approximate;
  o.tolerance = tolerance;
  o.g1 = g1;
  return o;
}

struct G1c_fit {
  Patch_surfaces surfaces;
  Patch_continuity continuity;
};

G1c_fit g1c_fit(const G1c_case& c, bool g1, double tolerance, double feature_angle = 45) {
  const Continuity_features f{&c.theta, feature_angle};
  G1c_fit r;
  r.surfaces = fit_bspline_patches(c.mesh, c.layout, g1c_options(g1, tolerance), f);
  r.continuity = measure_patch_continuity(c.mesh, c.layout, r.surfaces.grids, r.surfaces.surfaces, f);
  return r;
}

bool g1c_same_surfaces(const Patch_surfaces& a, const Patch_surfaces& b) {
  if (a.surfaces.size() != b.surfaces.size()) return false;
  for (std::size_t p = 0; p < a.surfaces.size(); ++p)
    if (a.surfaces[p].control_points() != b.surfaces[p].control_points() ||
        a.surfaces[p].knots_u() != b.surfaces[p].knots_u() || a.surfaces[p].knots_v() != b.surfaces[p].knots_v())
      return false;
  return true;
}

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(g1_constraint)

BOOST_AUTO_TEST_CASE(the_first_interior_row_keeps_its_differences_normal_to_the_field) {
  // A paraboloid patch with its four boundaries fixed (those of the unconstrained fit)
  // and a constant target normal on side u_min. The definition, transcribed: for the
  // interior control points j of the side, at the Greville abscissa g_j of the v knots,
  // n made orthogonal to the boundary curve's tangent there; (P_{1,j} − P_{0,j}) · n = 0.
  Point_grid data;
  data.m = 24;
  data.n = 18;
  for (int j = 0; j <= data.n; ++j)
    for (int i = 0; i <= data.m; ++i) {
      const double x = i / 24.0, y = j / 18.0;
      data.points.push_back({x, y, 0.8 * (x - 0.3) * (x - 0.3) + 0.5 * y * y});
    }
  std::vector<double> ku = {0, 0, 0, 0, 1.5, 3, 4, 6, 6, 6, 6}, kv = {0, 0, 0, 0, 1, 2.5, 4, 4, 4, 4};
  Approximation_options o;
  o.knots_u = ku;
  o.knots_v = kv;
  const Bspline_surface free_fit = approximate_patch(data, o);
  for (int s = 0; s < 4; ++s) o.fixed_boundary[s] = free_fit.boundary_control_points(static_cast<Side>(s));
  const Bspline_surface plain = approximate_patch(data, o);
  const Vec3 target = Vec3{-0.3, 0.1, 1.0} * (1.0 / norm(Vec3{-0.3, 0.1, 1.0}));
  o.cross_tangent_normals[static_cast<int>(Side::u_min)] = std::vector<Vec3>(5, target);
  const Bspline_surface g1 = approximate_patch(data, o);
  const int cv = g1.num_control_points_v();
  BOOST_REQUIRE(cv == 6);
  double worst_plain = 0, worst_g1 = 0;
  for (int j = 1; j + 1 < cv; ++j) {
    const double g = (kv[j + 1] + kv[j + 2] + kv[j + 3]) / 3;
    // Boundary tangent at g by a central difference of the boundary curve u = 0.
    const Vec3 t = g1.evaluate(0, std::min(g + 1e-6, 4.0)) - g1.evaluate(0, std::max(g - 1e-6, 0.0));
    Vec3 n = target - dot(target, t) / dot(t, t) * t;
    n *= 1.0 / norm(n);
    worst_g1 = std::max(worst_g1, std::abs(dot(g1.control_point(1, j) - g1.control_point(0, j), n)));
    worst_plain = std::max(worst_plain, std::abs(dot(plain.control_point(1, j) - plain.control_point(0, j), n)));
  }
  BOOST_TEST(worst_plain > 1e-3);  // the data alone do not meet it
  // Met up to the ridge of the constraint system (1e-6 of its mean diagonal; measured 4e-7).
  BOOST_TEST(worst_g1 < 1e-3 * worst_plain);
  // The boundary rows are untouched (G0), and so is every control point with no constraint
  // near it only up to the correction's spread: the fit stays close to the data.
  for (int s = 0; s < 4; ++s)
    BOOST_TEST(g1.boundary_control_points(static_cast<Side>(s)) == plain.boundary_control_points(static_cast<Side>(s)));
  double dev = 0;
  for (int j = 0; j <= data.n; ++j)
    for (int i = 0; i <= data.m; ++i)
      dev = std::max(dev, norm(g1.evaluate(i * 6.0 / 24, j * 4.0 / 18) - data(i, j)));
  BOOST_TEST(dev < 0.05);
}

BOOST_AUTO_TEST_CASE(cross_tangent_normals_need_fixed_boundaries_and_knots) {
  Point_grid data;
  data.m = data.n = 8;
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 8; ++i) data.points.push_back({double(i), double(j), 0.0});
  Approximation_options o;
  o.cross_tangent_normals[0] = std::vector<Vec3>(3, Vec3{0, 0, 1});
  BOOST_CHECK_THROW(approximate_patch(data, o), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(g1_lowers_the_smooth_g1_defect_on_fandisk) {
  // pf's layout of fandisk_pmp: 63 smooth boundary edges beside its feature curves. The
  // bounds are the measured values (doc/manual.md, Fitting) with a margin: tolerance fit
  // smooth G1 rms 19.0° -> 11.4°, max 77.8° -> 64.5°; fixed control_ratio fit 11.4° ->
  // 7.5°, 54.7° -> 32.5°.
  Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh("fandisk_pmp.off"));
  Path_flipping_partition pf = partition_path_flipping(m);
  BOOST_TEST_REQUIRE(pf.layout.checks.all());
  const G1c_case c{"fandisk_pmp (pf)", m, pf.layout, dihedral_angles(m)};
  const double diagonal = internal::bbox_diagonal(c.mesh.points);
  for (auto bound : {std::array<double, 3>{1e-3, 12.5, 70.0}, std::array<double, 3>{0.0, 8.5, 40.0}}) {
    BOOST_TEST_CONTEXT("fit_tolerance " << bound[0]) {
      const G1c_fit off = g1c_fit(c, false, bound[0]), on = g1c_fit(c, true, bound[0]);
      BOOST_TEST_REQUIRE(on.continuity.smooth_edges > 0u);
      BOOST_TEST(on.surfaces.g1.used);
      BOOST_TEST(on.surfaces.g1.sides_constrained > 0u);
      BOOST_TEST(on.continuity.g0.max <= 1e-9 * diagonal);
      BOOST_TEST(on.continuity.smooth_g1_deg.rms < off.continuity.smooth_g1_deg.rms);
      BOOST_TEST(on.continuity.smooth_g1_deg.max < off.continuity.smooth_g1_deg.max);
      BOOST_TEST(on.continuity.smooth_g1_deg.rms < bound[1]);
      BOOST_TEST(on.continuity.smooth_g1_deg.max < bound[2]);
    }
  }
}

BOOST_AUTO_TEST_CASE(g1_lowers_the_smooth_g1_rms_on_rounded_boxes) {
  // Two rounded boxes (Catmull-Clark of subdivided boxes: 8 valence-3 vertices each, all
  // dihedral angles below 45°, every boundary smooth), with the fixed control_ratio fit
  // and with the tolerance fit. The largest defect sits at patch corners (the valence-3
  // vertices), whose normal the fixed boundary curves set: the max does not rise, the RMS
  // drops (measured: 43.8° -> 22.6° on box 3 with the fixed fit, 5.2° -> 5.1° on box 2 with
  // the tolerance fit).
  std::vector<G1c_case> cases;
  cases.push_back(g1c_mcg_case("catmull_clark(box 3, 2)", make_quad_mesh(catmull_clark(make_subdivided_box(3), 2))));
  cases.push_back(g1c_mcg_case("catmull_clark(box 2, 3)", make_quad_mesh(catmull_clark(make_subdivided_box(2), 3))));
  for (const G1c_case& c : cases)
    for (double tolerance : {0.0, 1e-3}) {
      BOOST_TEST_CONTEXT(c.name << ", fit_tolerance " << tolerance) {
        const double diagonal = internal::bbox_diagonal(c.mesh.points);
        const G1c_fit off = g1c_fit(c, false, tolerance), on = g1c_fit(c, true, tolerance);
        BOOST_TEST_REQUIRE(on.continuity.smooth_edges > 0u);
        BOOST_TEST(on.continuity.feature_edges == 0u);
        BOOST_TEST(on.surfaces.g1.used);
        BOOST_TEST(!off.surfaces.g1.used);
        BOOST_TEST(on.surfaces.g1.sides_constrained > 0u);
        BOOST_TEST(on.surfaces.g1.control_points >= on.surfaces.g1.sides_constrained);
        BOOST_TEST(on.continuity.g0.max <= 1e-9 * diagonal);
        BOOST_TEST(on.continuity.smooth_g1_deg.rms < off.continuity.smooth_g1_deg.rms);
        BOOST_TEST(on.continuity.smooth_g1_deg.max <= off.continuity.smooth_g1_deg.max);
      }
    }
}

BOOST_AUTO_TEST_CASE(only_feature_boundaries_leave_the_fit_unchanged) {
  // A subdivided box's MCG: its 6 faces meet at 90° along the cube edges, features at
  // any feature angle below 90°: no side gets a target, the fit is the plain one bit for bit.
  const G1c_case c = g1c_mcg_case("box 4", make_quad_mesh(make_subdivided_box(4)));
  for (double tolerance : {0.0, 1e-3}) {
    const G1c_fit off = g1c_fit(c, false, tolerance), on = g1c_fit(c, true, tolerance);
    BOOST_TEST(on.surfaces.g1.used);
    BOOST_TEST(on.surfaces.g1.sides_constrained == 0u);
    BOOST_TEST(g1c_same_surfaces(off.surfaces, on.surfaces));
  }
  // A feature angle of 0 makes every boundary of the rounded box a feature (θ > 0 there).
  const G1c_case r = g1c_mcg_case("catmull_clark(box 3, 2)", make_quad_mesh(catmull_clark(make_subdivided_box(3), 2)));
  const G1c_fit off = g1c_fit(r, false, 1e-3, 0.0), on = g1c_fit(r, true, 1e-3, 0.0);
  BOOST_TEST(on.surfaces.g1.control_points == 0u);
  BOOST_TEST(g1c_same_surfaces(off.surfaces, on.surfaces));
}

BOOST_AUTO_TEST_CASE(g1_is_deterministic) {
  const G1c_case c = g1c_mcg_case("catmull_clark(box 3, 2)", make_quad_mesh(catmull_clark(make_subdivided_box(3), 2)));
  for (double tolerance : {0.0, 1e-3}) {
    const G1c_fit a = g1c_fit(c, true, tolerance), b = g1c_fit(c, true, tolerance);
    BOOST_TEST(g1c_same_surfaces(a.surfaces, b.surfaces));
  }
}

BOOST_AUTO_TEST_CASE(g1_where_it_does_not_apply_is_an_error_naming_the_key) {
  const G1c_case c = g1c_mcg_case("catmull_clark(box 3, 1)", make_quad_mesh(catmull_clark(make_subdivided_box(3), 1)));
  const Continuity_features f{&c.theta, 45};
  auto message = [&](const Fit_options& o, const Continuity_features& features) {
    try {
      fit_bspline_patches(c.mesh, c.layout, o, features);
    } catch (const Invalid_parameter& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Fit_options interpolate;
  interpolate.g1 = true;
  Fit_options independent = g1c_options(true, 0);
  independent.boundaries = Fit_boundaries::independent;
  for (const std::string& m :
       {message(interpolate, f), message(independent, f), message(g1c_options(true, 0), Continuity_features{})})
    BOOST_TEST(m.find("g1") != std::string::npos, m);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
