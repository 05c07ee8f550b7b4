// Coordinates whose squares overflow or underflow are valid input (DESIGN.md): the
// geometry is computed on points scaled by a power of two (mesh/safe_scale.h), so a
// mesh scaled by 2^±1000 gives the same normals, angles, patches and (scaled) surfaces as
// the mesh itself, bit for bit, and one quad near 1e308 never raises a signal (issue 15).
#include <quadpart/cut/geodesic_distances.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/geometry/face_nonflatness.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <vector>

namespace {

using namespace quadpart;

Polygon_soup scaled(Polygon_soup soup, int exponent) {
  for (Vec3& p : soup.points) p *= std::ldexp(1.0, exponent);
  return soup;
}

} // namespace

BOOST_AUTO_TEST_SUITE(geometry)
BOOST_AUTO_TEST_SUITE(huge_coordinates)

BOOST_AUTO_TEST_CASE(normals_angles_and_lengths_do_not_depend_on_a_power_of_two) {
  const Polygon_soup soup = make_l_shape(1);
  const Quad_mesh m = make_quad_mesh(soup);
  const std::vector<Vec3> n = face_normals(m);
  const std::vector<double> theta = dihedral_angles(m), F = face_nonflatness(m);
  const std::vector<double> length = compute_edge_lengths(m);
  for (int e : {1000, 600, -600, -1000}) {
    BOOST_TEST_CONTEXT("scale 2^" << e) {
      const Quad_mesh s = make_quad_mesh(scaled(soup, e));
      BOOST_TEST(check_quad_mesh(scaled(soup, e)).degenerate_faces == 0u);
      const std::vector<Vec3> ns = face_normals(s);
      for (std::size_t f = 0; f < n.size(); ++f) BOOST_TEST((ns[f] == n[f]));
      BOOST_TEST(dihedral_angles(s) == theta, boost::test_tools::per_element());
      BOOST_TEST(face_nonflatness(s) == F, boost::test_tools::per_element());
      const std::vector<double> ls = compute_edge_lengths(s);
      for (std::size_t k = 0; k < length.size(); ++k) BOOST_TEST(ls[k] == std::ldexp(length[k], e));
    }
  }
}

BOOST_AUTO_TEST_CASE(pipelines_and_fitting_do_not_depend_on_a_power_of_two) {
  const Polygon_soup soup = make_l_shape(1);
  const Quad_mesh m = make_quad_mesh(soup);
  const Path_flipping_partition pf = partition_path_flipping(m);
  Cut_and_merge_options co;
  co.merge.enumeration.max_graphs = 2000;
  const Cut_and_merge_partition cm = partition_cut_and_merge(m, co);
  const Bimonotone_partitioning bm = partition_bimonotone(m, {});
  BOOST_REQUIRE(pf.layout.checks.all());
  const Patch_surfaces fit = fit_bspline_patches(m, pf.layout);
  const Deviation_report dev = compute_deviation(m, fit.grids, fit.surfaces);
  const Patch_continuity cont = measure_patch_continuity(m, pf.layout, fit.grids, fit.surfaces);
  const Partition_surfaces bfit = fit_bimonotone_partitions(m, bm.layout);
  for (int e : {1000, -1000}) {
    BOOST_TEST_CONTEXT("scale 2^" << e) {
      const Quad_mesh s = make_quad_mesh(scaled(soup, e));
      const Path_flipping_partition pfs = partition_path_flipping(s);
      BOOST_TEST(pfs.layout.face_patch == pf.layout.face_patch, boost::test_tools::per_element());
      BOOST_TEST(partition_cut_and_merge(s, co).layout.face_patch == cm.layout.face_patch,
                 boost::test_tools::per_element());
      const Bimonotone_partitioning bms = partition_bimonotone(s, {});
      BOOST_TEST(bms.layout.face_patch == bm.layout.face_patch, boost::test_tools::per_element());

      const Patch_surfaces fs = fit_bspline_patches(s, pfs.layout);
      BOOST_REQUIRE(fs.surfaces.size() == fit.surfaces.size());
      for (std::size_t p = 0; p < fit.surfaces.size(); ++p)
        for (std::size_t k = 0; k < fit.surfaces[p].control_points().size(); ++k) {
          const Vec3 a = fit.surfaces[p].control_points()[k], b = fs.surfaces[p].control_points()[k];
          BOOST_TEST((b == Vec3(std::ldexp(a.x, e), std::ldexp(a.y, e), std::ldexp(a.z, e))));
        }
      const Deviation_report ds = compute_deviation(s, fs.grids, fs.surfaces);
      BOOST_TEST(ds.both.max == std::ldexp(dev.both.max, e));
      BOOST_TEST(ds.both.rms == std::ldexp(dev.both.rms, e));
      BOOST_TEST(ds.relative(ds.both.max) == dev.relative(dev.both.max));
      const Patch_continuity cs = measure_patch_continuity(s, pfs.layout, fs.grids, fs.surfaces);
      BOOST_TEST(cs.g0.max == std::ldexp(cont.g0.max, e));
      BOOST_TEST(cs.g1_deg.max == cont.g1_deg.max);
      const Partition_surfaces bs = fit_bimonotone_partitions(s, bms.layout);
      BOOST_TEST(bs.deviation.both.max == std::ldexp(bfit.deviation.both.max, e));
    }
  }
}

// The finding: one quad near 1e308 made every pipeline with --fit die of SIGFPE
// (the distance query of the deviation got infinite surface points).
BOOST_AUTO_TEST_CASE(one_quad_near_the_largest_double_is_no_signal) {
  Polygon_soup soup;
  soup.points = {{0, 0, 0}, {1e308, 0, 0}, {1e308, 1e308, 0}, {0, 1e308, 0}};
  soup.polygons = {{0, 1, 2, 3}};
  BOOST_TEST(check_quad_mesh(soup).degenerate_faces == 0u);
  const Quad_mesh m = make_quad_mesh(soup);
  BOOST_TEST((face_normals(m)[0] == Vec3(0, 0, 1)));
  const Path_flipping_partition pf = partition_path_flipping(m);
  BOOST_REQUIRE(pf.layout.checks.all());
  const Patch_surfaces fit = fit_bspline_patches(m, pf.layout);
  const Deviation_report d = compute_deviation(m, fit.grids, fit.surfaces);
  BOOST_TEST(std::isfinite(d.both.max));
  BOOST_TEST(d.both.max <= 1e-6 * 1e308);  // the bilinear quad is reproduced
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
