// G0 gap and G1 angle defect across patches (issue "B-spline surfaces", item 3).
#include "common/mesh_types.h"

#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

using namespace quadpart;

BOOST_AUTO_TEST_SUITE(fitting)

BOOST_AUTO_TEST_CASE(whole_shared_sides_are_g0_and_cube_edges_are_90_degrees) {
  // The MCG of a subdivided box: its 6 faces, every side shared whole (no T-junction).
  // Two-stage interpolation makes each boundary curve depend on that side's data
  // points only, so neighbouring surfaces meet exactly.
  Quad_mesh m = make_quad_mesh(make_subdivided_box(5));
  Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  BOOST_REQUIRE(L.num_patches() == 6u);
  Patch_surfaces s = fit_bspline_patches(m, L);
  Patch_continuity c = measure_patch_continuity(m, L, s.grids, s.surfaces);
  BOOST_TEST(c.shared_edges == 60u);  // 12 cube edges of 5 mesh edges
  BOOST_TEST(c.g0.max < 1e-12);
  BOOST_TEST(std::abs(c.g1_deg.max - 90.0) < 1e-6);
  BOOST_TEST(std::abs(c.g1_deg.rms - 90.0) < 1e-6);
}

BOOST_AUTO_TEST_CASE(t_junction_sides_have_a_gap_on_curved_meshes_when_fitted_independently) {
  Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh("fandisk_pmp.off"));
  Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  BOOST_REQUIRE(L.t_junctions > 0u);
  Fit_options o;
  o.boundaries = Fit_boundaries::independent;  // each patch on its own (today's shared curves close the gap)
  Patch_surfaces s = fit_bspline_patches(m, L, o);
  Patch_continuity c = measure_patch_continuity(m, L, s.grids, s.surfaces);
  BOOST_TEST(c.shared_edges > 0u);
  BOOST_TEST(c.g0.max > 1e-9);             // sides that meet at T-junctions differ
  BOOST_TEST(c.g0.max < 0.05 * 7.62);      // but stay close (bbox diagonal 7.62)
  BOOST_TEST(c.g1_deg.max > 45.0);         // feature curves lie on patch boundaries
}

BOOST_AUTO_TEST_SUITE_END()
