// Least-squares patches share the boundary control points of every whole shared side
// (G0; issue "B-spline surfaces", item 3). On generated meshes with the MCG layout.
#include "fitting/fitting_fixtures.h"

#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/fitting/shared_sides.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <string>
#include <utility>
#include <vector>

using namespace quadpart;

namespace {

struct Shared_named_mesh {
  std::string name;
  Quad_mesh mesh;
};

std::vector<Shared_named_mesh> curved_meshes() {
  std::vector<Shared_named_mesh> out;
  out.push_back({"catmull_clark(box 3, 2)", make_quad_mesh(catmull_clark(make_subdivided_box(3), 2))});
  out.push_back({"l_shape(2)", make_quad_mesh(make_l_shape(2))});
  out.push_back({"stair(2)", make_quad_mesh(make_stair(2))});
  out.push_back({"voxel_cross(2)", make_quad_mesh(make_voxel_cross(2))});
  return out;
}

Fit_options approximate(bool share) {
  Fit_options o;
  o.method = Fit_method::approximate;
  o.boundaries = Fit_boundaries::independent;  // whole shared sides only (fit_boundaries=independent)
  o.share_boundaries = share;
  return o;
}

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(shared_boundaries)

BOOST_AUTO_TEST_CASE(shared_sides_of_a_box_layout) {
  // The MCG of a subdivided box: 6 patches, 12 cube edges, each a side shared whole.
  Quad_mesh m = make_quad_mesh(make_subdivided_box(4));
  Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  BOOST_REQUIRE(L.num_patches() == 6u);
  Patch_surfaces s = fit_bspline_patches(m, L, approximate(true));
  BOOST_TEST(s.shared_sides.size() == 12u);
  for (const Shared_side& sh : s.shared_sides) {
    std::vector<index_t> a = side_vertices(s.grids[sh.patch[0]], sh.side[0]);
    std::vector<index_t> b = side_vertices(s.grids[sh.patch[1]], sh.side[1]);
    if (sh.reversed) std::reverse(b.begin(), b.end());
    BOOST_TEST(a == b);
    BOOST_TEST(sh.patch[0] != sh.patch[1]);
  }
}

BOOST_AUTO_TEST_CASE(whole_shared_sides_meet_exactly_with_least_squares) {
  for (const Shared_named_mesh& nm : curved_meshes()) {
    const Quad_mesh& m = nm.mesh;
    Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
    BOOST_REQUIRE(L.checks.all());
    const double diag = internal::bbox_diagonal(m.points);
    Patch_surfaces free_fit = fit_bspline_patches(m, L, approximate(false));
    Patch_surfaces g0_fit = fit_bspline_patches(m, L, approximate(true));
    Patch_surfaces interp = fit_bspline_patches(m, L);
    BOOST_TEST_REQUIRE(!g0_fit.shared_sides.empty());
    Patch_continuity before = measure_patch_continuity(m, L, free_fit.grids, free_fit.surfaces);
    Patch_continuity after = measure_patch_continuity(m, L, g0_fit.grids, g0_fit.surfaces);
    Patch_continuity ci = measure_patch_continuity(m, L, interp.grids, interp.surfaces);
    BOOST_TEST_REQUIRE(after.whole_side_edges > 0u);
    BOOST_TEST(after.whole_side_edges == before.whole_side_edges);
    // Unconstrained least squares leaves a gap along whole shared sides; sharing the
    // boundary control points closes it up to rounding.
    BOOST_TEST(before.whole_side_g0.max > 1e-6 * diag, nm.name);
    BOOST_TEST(after.whole_side_g0.max <= 1e-12 * diag, nm.name);
    BOOST_TEST(ci.whole_side_g0.max <= 1e-12 * diag, nm.name);
    // Corners shared by several patches coincide: the shared curves end at the vertices.
    for (const Shared_side& sh : g0_fit.shared_sides)
      for (int k = 0; k < 2; ++k) {
        const Bspline_surface& srf = g0_fit.surfaces[sh.patch[k]];
        const std::vector<Vec3> row = srf.boundary_control_points(sh.side[k]);
        const std::vector<index_t> sv = side_vertices(g0_fit.grids[sh.patch[k]], sh.side[k]);
        BOOST_TEST(norm(row.front() - m.points[sv.front()]) == 0.0);
        BOOST_TEST(norm(row.back() - m.points[sv.back()]) == 0.0);
      }
    Deviation_report d_free = compute_deviation(m, free_fit.grids, free_fit.surfaces);
    Deviation_report d_g0 = compute_deviation(m, g0_fit.grids, g0_fit.surfaces);
    BOOST_TEST_MESSAGE(nm.name << ": " << L.num_patches() << " patches, " << g0_fit.shared_sides.size()
                               << " whole shared sides, " << after.whole_side_edges << " of " << after.shared_edges
                               << " shared edges on them; whole-side G0 max / diag: least squares "
                               << before.whole_side_g0.max / diag << " -> " << after.whole_side_g0.max / diag
                               << ", interpolation " << ci.whole_side_g0.max / diag << "; all shared edges G0 max / diag "
                               << before.g0.max / diag << " -> " << after.g0.max / diag
                               << "; deviation (both ways) rms / diag " << d_free.relative(d_free.both.rms) << " -> "
                               << d_g0.relative(d_g0.both.rms) << ", max / diag " << d_free.relative(d_free.both.max)
                               << " -> " << d_g0.relative(d_g0.both.max));
    // The constraint costs little accuracy: the fit stays close to the unconstrained one.
    BOOST_TEST(d_g0.both.rms <= 1.5 * d_free.both.rms + 1e-4 * diag, nm.name);
    BOOST_TEST(d_g0.both.max <= 2.0 * d_free.both.max + 1e-4 * diag, nm.name);
  }
}

BOOST_AUTO_TEST_CASE(sharing_needs_consistent_control_counts_and_clamped_knots) {
  Quad_mesh m = make_quad_mesh(catmull_clark(make_subdivided_box(2, 3, 4, {1, 1, 1}), 1));
  Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  Fit_options o = approximate(true);
  o.approximation.control_points_u = 4;
  o.approximation.control_points_v = 5;  // a u side and a v side of two patches meet
  BOOST_CHECK_THROW(fit_bspline_patches(m, L, o), Invalid_parameter);
  o.share_boundaries = false;
  BOOST_CHECK_NO_THROW(fit_bspline_patches(m, L, o));
  Fit_options u = approximate(true);
  u.approximation.knot_form = Knot_form::uniform;
  BOOST_CHECK_THROW(fit_bspline_patches(m, L, u), Invalid_parameter);
  Fit_options f = approximate(true);
  f.approximation.fixed_boundary[0] = std::vector<Vec3>(4);
  BOOST_CHECK_THROW(fit_bspline_patches(m, L, f), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(boundary_curve_reverses_with_its_points) {
  std::vector<Vec3> p;
  for (int i = 0; i <= 12; ++i) p.push_back({double(i), std::sin(0.4 * i), 0.1 * i * i});
  std::vector<Vec3> c = internal::approximate_boundary_curve(p, 6, 0.0);
  std::vector<Vec3> r(p.rbegin(), p.rend());
  std::vector<Vec3> cr = internal::approximate_boundary_curve(r, 6, 0.0);
  std::reverse(cr.begin(), cr.end());
  BOOST_TEST(quadpart_test::max_difference(c, cr) < 1e-12);
  BOOST_TEST(norm(c.front() - p.front()) == 0.0);
  BOOST_TEST(norm(c.back() - p.back()) == 0.0);
  // as many points as control points: interpolation
  std::vector<Vec3> q(p.begin(), p.begin() + 6);
  std::vector<Vec3> ci = internal::approximate_boundary_curve(q, 6, 0.0);
  Bspline_surface as_surface(6, 4, [&] {
    std::vector<Vec3> g;
    for (int l = 0; l < 4; ++l) g.insert(g.end(), ci.begin(), ci.end());
    return g;
  }(), Knot_form::clamped);
  for (int i = 0; i < 6; ++i) BOOST_TEST(norm(as_surface.evaluate(i * 3.0 / 5, 0.5) - q[i]) < 1e-12);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
