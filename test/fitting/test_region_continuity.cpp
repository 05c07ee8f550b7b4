// G0/G1 across the boundaries of either kind of layout, split into feature and smooth
// boundaries by the dihedral angle (issue "Watertight CAD", item 4: report.json gives
// G0/G1 separately for feature and smooth boundaries, for every pipeline including
// bimonotone).
#include "common/mesh_types.h"
#include "fitting/bimonotone_fixtures.h"

#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

using namespace quadpart;

namespace {

std::size_t interior_region_boundary_edges(const Quad_topology& t, const Patch_layout& L) {
  std::size_t n = 0;
  for (index_t e = 0; e < t.num_edges(); ++e) n += !t.is_boundary_edge(e) && L.edge_is_patch_boundary[e];
  return n;
}

// Three bi-monotone partitions of an affine grid in a plane (fitting/bimonotone_fixtures.h).
Bimonotone_grid_case continuity_plane_case(int k) {
  return make_bimonotone_grid_case(k, [](int i, int j) {
    return Vec3(0.2, 1.1, -0.7) + double(i) * Vec3(0.6, 0.2, 0.3) + double(j) * Vec3(-0.1, 0.7, 0.5);
  });
}

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(region_continuity)

BOOST_AUTO_TEST_CASE(partitions_of_a_plane_meet_with_g0_and_g1) {
  // A plane is reproduced by every partition's least-squares surface with linear
  // precision, so neighbours meet exactly, tangent to each other: all boundaries smooth.
  Bimonotone_grid_case c = continuity_plane_case(2);
  Partition_surfaces r = fit_bimonotone_partitions(c.mesh, c.layout);
  const std::vector<double> theta = dihedral_angles(c.mesh);
  Patch_continuity k = measure_partition_continuity(c.mesh, c.layout, r.surfaces, Continuity_features{&theta, 45.0});
  BOOST_TEST(k.shared_edges == interior_region_boundary_edges(c.mesh.topology, c.layout));
  BOOST_TEST(k.shared_edges > 0u);
  BOOST_TEST(k.g0.max <= 1e-9 * r.deviation.bbox_diagonal);
  BOOST_TEST(k.g1_deg.max < 1e-6);
  BOOST_TEST(k.smooth_edges == k.shared_edges);
  BOOST_TEST(k.feature_edges == 0u);
  BOOST_TEST(k.whole_side_edges == 0u);
  BOOST_CHECK_THROW(measure_partition_continuity(c.mesh, c.layout, {}), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(box_edges_are_feature_boundaries) {
  Quad_mesh m = make_quad_mesh(make_subdivided_box(5));
  Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  Patch_surfaces s = fit_bspline_patches(m, L);
  const std::vector<double> theta = dihedral_angles(m);
  Patch_continuity c = measure_patch_continuity(m, L, s.grids, s.surfaces, Continuity_features{&theta, 45.0});
  BOOST_TEST(c.feature_edges == 60u);  // the 12 cube edges, 90 degrees each
  BOOST_TEST(c.smooth_edges == 0u);
  BOOST_TEST(std::abs(c.feature_g1_deg.rms - 90.0) < 1e-6);
  Patch_continuity none = measure_patch_continuity(m, L, s.grids, s.surfaces);
  BOOST_TEST(none.feature_edges + none.smooth_edges == 0u);  // no θ: no split
  BOOST_TEST(none.g0.max == c.g0.max);
}

BOOST_AUTO_TEST_CASE(feature_and_smooth_boundaries_partition_the_shared_edges) {
  Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh("fandisk_pmp.off"));
  const std::vector<double> theta = dihedral_angles(m);
  const Continuity_features features{&theta, 45.0};
  Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  Patch_surfaces s = fit_bspline_patches(m, L);
  Patch_continuity c = measure_patch_continuity(m, L, s.grids, s.surfaces, features);
  BOOST_TEST(c.feature_edges + c.smooth_edges == c.shared_edges);
  BOOST_TEST(c.feature_edges > 0u);
  BOOST_TEST(c.smooth_edges > 0u);
  BOOST_TEST(c.feature_g1_deg.rms > c.smooth_g1_deg.rms);  // creases lie on feature boundaries
  BOOST_TEST(c.feature_g0.count + c.smooth_g0.count == c.g0.count);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
