// `fit_layout`, the one fitting entry for both kinds of region layout (issue "One source
// of truth", item 2): for either kind it gives what its parts give (the surfaces of
// fit_bspline_patches or fit_bimonotone_partitions, their deviation, their continuity),
// in region order, and the kind's trimming curves.
#include "common/mesh_types.h"
#include "fitting/bimonotone_fixtures.h"

#include <quadpart/fitting/fit_layout.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/pipeline/fitting_stages.h>
#include <quadpart/pipeline/tracing_stages.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace quadpart;

namespace {

bool same_surfaces_fl(const std::vector<Bspline_surface>& a, const std::vector<Bspline_surface>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].num_control_points_u() != b[k].num_control_points_u() ||
        a[k].num_control_points_v() != b[k].num_control_points_v() || a[k].knots_u() != b[k].knots_u() ||
        a[k].knots_v() != b[k].knots_v())
      return false;
    for (std::size_t i = 0; i < a[k].control_points().size(); ++i)
      if (!(a[k].control_points()[i] == b[k].control_points()[i])) return false;
  }
  return true;
}

bool same_statistics_fl(const Deviation_statistics& a, const Deviation_statistics& b) {
  return a.max == b.max && a.rms == b.rms && a.count == b.count;
}

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(fit_layout_entry)

BOOST_AUTO_TEST_CASE(quad_patches_get_what_their_parts_give) {
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(3, Vec3(1, 1.5, 0.7)));
  const Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
  BOOST_REQUIRE(L.checks.all());
  const std::vector<double> theta = dihedral_angles(m);
  for (Fit_method method : {Fit_method::interpolate, Fit_method::approximate}) {
    Layout_fit_options o;
    o.patches.method = method;
    o.features = Continuity_features{&theta, 30.0};
    const Layout_surfaces s = fit_layout(m, L, o);
    BOOST_TEST((s.kind == Layout_kind::quad_patches));
    BOOST_TEST(!s.trimmed());
    BOOST_TEST(s.trims().empty());
    BOOST_TEST(s.surfaces().size() == L.patches.size());
    const Patch_surfaces parts = fit_bspline_patches(m, L, o.patches);
    BOOST_TEST(same_surfaces_fl(s.surfaces(), parts.surfaces));
    const Deviation_report d = compute_deviation(m, parts.grids, parts.surfaces);
    BOOST_TEST(same_statistics_fl(s.deviation.both, d.both));
    BOOST_TEST(s.deviation.both.count > 0u);
    const Patch_continuity c = measure_patch_continuity(m, L, parts.grids, parts.surfaces, o.features);
    BOOST_TEST(same_statistics_fl(s.continuity.g0, c.g0));
    BOOST_TEST(s.continuity.smooth_edges + s.continuity.feature_edges == s.continuity.shared_edges);
    BOOST_TEST(s.continuity.shared_edges > 0u);
    BOOST_TEST(s.partitions.surfaces.empty());
  }
}

BOOST_AUTO_TEST_CASE(bimonotone_partitions_get_what_their_parts_give) {
  // Three partitions of a curved grid: trimmed least squares, the deviation measured on
  // the partitions' cells, G0/G1 across their boundaries.
  Bimonotone_grid_case c = make_bimonotone_grid_case(1, [](int i, int j) {
    return Vec3(0.3 * i, 0.3 * j, 0.4 * std::sin(0.25 * i) * std::cos(0.2 * j));
  });
  const std::vector<double> theta = dihedral_angles(c.mesh);
  Layout_fit_options o;
  o.features = Continuity_features{&theta, 30.0};
  const Layout_surfaces s = fit_layout(c.mesh, c.layout, o);
  BOOST_TEST((s.kind == Layout_kind::bimonotone_partitions));
  BOOST_TEST(s.trimmed());
  BOOST_TEST(s.surfaces().size() == c.layout.patches.size());
  BOOST_TEST(s.trims().size() == c.layout.patches.size());
  BOOST_TEST(s.patches.surfaces.empty());
  const Partition_surfaces parts = fit_bimonotone_partitions(c.mesh, c.layout, o.partitions);
  BOOST_TEST(same_surfaces_fl(s.surfaces(), parts.surfaces));
  BOOST_TEST(same_statistics_fl(s.deviation.both, parts.deviation.both));
  BOOST_TEST(same_statistics_fl(s.deviation.surface_to_mesh, parts.deviation.surface_to_mesh));
  BOOST_TEST(s.deviation.both.count > 0u);
  BOOST_TEST(s.deviation.both.max > 0.0);  // curved: least squares does not reproduce it
  BOOST_TEST(s.partitions.deviation.both.count == 0u);  // moved, not kept twice
  const Patch_continuity k = measure_partition_continuity(c.mesh, c.layout, parts.surfaces, o.features);
  BOOST_TEST(same_statistics_fl(s.continuity.g0, k.g0));
  BOOST_TEST(s.continuity.shared_edges > 0u);
  BOOST_TEST(s.continuity.whole_side_edges == 0u);
  // Options of the other kind do not apply: interpolation is a quad-patch option.
  Layout_fit_options bad;
  bad.partitions.method = Fit_method::interpolate;
  BOOST_CHECK_THROW(fit_layout(c.mesh, c.layout, bad), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(the_fitting_stage_leaves_one_result) {
  // The pipeline's fitting stage runs the same entry: its state equals fit_layout's.
  const Quad_mesh m = make_quad_mesh(make_l_shape(1));
  Pipeline<Eppstein_tracing_stage, Patch_fitting_stage> p;
  const Pipeline_state s = p.run(m);
  BOOST_REQUIRE(s.fitting.fitted);
  const Layout_surfaces direct = fit_layout(m, s.layout);
  BOOST_TEST(same_surfaces_fl(s.fitting.surfaces(), direct.surfaces()));
  BOOST_TEST(same_statistics_fl(s.fitting.deviation.both, direct.deviation.both));
  BOOST_TEST(same_statistics_fl(s.fitting.continuity.g1_deg, direct.continuity.g1_deg));
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
