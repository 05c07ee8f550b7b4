// Deviation between fitted surfaces and the input mesh, both ways; deviation.ply.
#include "fitting/fitting_fixtures.h"

#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/io/write_deviation_ply.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <boost/test/unit_test.hpp>

#include <fstream>
#include <sstream>

using namespace quadpart;
using namespace quadpart_test;

namespace {

// Patch (i0..i1) × (j0..j1) of a generated mesh whose vertex (i, j) is i + j·stride.
Patch_grid grid_patch(int i0, int i1, int j0, int j1, int stride, int wrap_i = 0) {
  Patch_grid g;
  g.a = i1 - i0;
  g.b = j1 - j0;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) g.vertices.push_back((wrap_i ? i % wrap_i : i) + j * stride);
  return g;
}

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(deviation)

BOOST_AUTO_TEST_CASE(zero_for_a_planar_grid) {
  Quad_mesh mesh = make_quad_mesh(make_open_grid(8, 5, 0.5, 0.7));
  const std::vector<Patch_grid> layouts[2] = {{grid_patch(0, 8, 0, 5, 9)},
                                              {grid_patch(0, 3, 0, 5, 9), grid_patch(3, 8, 0, 5, 9)}};
  for (const auto& grids : layouts)
    for (int method = 0; method < 3; ++method) {
      std::vector<Bspline_surface> surfaces;
      for (const Patch_grid& g : grids) {
        Point_grid data = gather_points(mesh, g);
        Interpolation_options io;
        io.end_condition = method == 1 ? End_condition::natural : End_condition::free;
        surfaces.push_back(method < 2 ? interpolate_patch(data, io) : approximate_patch(data));
      }
      Deviation_report r = compute_deviation(mesh, grids, surfaces);
      BOOST_TEST(r.bbox_diagonal == std::hypot(4.0, 3.5), boost::test_tools::tolerance(1e-14));
      BOOST_TEST(r.both.max <= 1e-12 * r.bbox_diagonal);
      BOOST_TEST(r.relative(r.both.max) <= 1e-12);
      BOOST_TEST(r.patches.size() == grids.size());
      std::size_t samples = 0;
      for (const Patch_grid& g : grids) samples += static_cast<std::size_t>(2 * g.a + 1) * (2 * g.b + 1);
      BOOST_TEST(r.surface_to_mesh.count == samples);
      BOOST_TEST(r.mesh_to_surface.count == mesh.points.size());
      BOOST_TEST(r.both.count == samples + mesh.points.size());
    }
}

BOOST_AUTO_TEST_CASE(interpolation_passes_through_vertices_but_not_between) {
  // A torus patch: interpolation has no mesh → surface deviation, only surface → mesh;
  // least squares with fewer control points has both.
  const int nu = 24, nv = 12;
  Quad_mesh mesh = make_quad_mesh(make_structured_torus(nu, nv));
  std::vector<Patch_grid> grids = {grid_patch(0, 8, 0, 6, nu), grid_patch(8, 24, 0, 6, nu, nu)};
  std::vector<Bspline_surface> interpolated, approximated;
  for (const Patch_grid& g : grids) {
    Point_grid data = gather_points(mesh, g);
    interpolated.push_back(interpolate_patch(data));
    approximated.push_back(approximate_patch(data));
  }
  Deviation_report ri = compute_deviation(mesh, grids, interpolated);
  BOOST_TEST(ri.mesh_to_surface.max <= 1e-12 * ri.bbox_diagonal);
  BOOST_TEST(ri.surface_to_mesh.max > 1e-5 * ri.bbox_diagonal);  // the mesh is faceted
  BOOST_TEST(ri.surface_to_mesh.max < 0.02 * ri.bbox_diagonal);
  BOOST_TEST(ri.both.max == ri.surface_to_mesh.max);
  BOOST_TEST(ri.patches[0].newton_not_converged == 0);
  Deviation_report ra = compute_deviation(mesh, grids, approximated);
  BOOST_TEST(ra.mesh_to_surface.max > 1e-5 * ra.bbox_diagonal);
  BOOST_TEST(ra.both.max >= std::max(ra.mesh_to_surface.max, ra.surface_to_mesh.max));
  BOOST_TEST(ra.both.rms > 0.0);
  // vertices outside both patches (rows j > 6) have no value
  BOOST_TEST(ra.vertex_mesh_to_surface[7 * nu] == -1.0);
  BOOST_TEST(ra.vertex_mesh_to_surface[3 * nu + 2] >= 0.0);
  // a denser sampling only finds more
  Deviation_options dense;
  dense.subdivision = 6;
  BOOST_TEST(compute_deviation(mesh, grids, interpolated, dense).surface_to_mesh.max >= ri.surface_to_mesh.max - 1e-15);
  Deviation_options one;
  one.split = Quad_split::diagonal_02;
  BOOST_TEST(compute_deviation(mesh, grids, interpolated, one).surface_to_mesh.max >= ri.surface_to_mesh.max - 1e-15);
  BOOST_CHECK_THROW(compute_deviation(mesh, grids, {interpolated[0]}), Invalid_parameter);

  // deviation.ply: one distance per vertex
  const std::string path = std::string(QUADPART_TEST_OUTPUT_DIR) + "/deviation.ply";
  write_deviation_ply(path, mesh, ra);
  std::ifstream in(path);
  std::string line, header;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  BOOST_TEST(header.find("element vertex " + std::to_string(mesh.points.size())) != std::string::npos);
  BOOST_TEST(header.find("property double distance") != std::string::npos);
  std::getline(in, line);
  std::istringstream first(line);
  double x, y, z, d;
  int r, g, b;
  first >> x >> y >> z >> r >> g >> b >> d;
  BOOST_TEST(d == ra.vertex_distance(0), boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
