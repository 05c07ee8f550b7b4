// Path cost F(W) = -C(W) + alpha D(W) and G_W (thesis 4.1).
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include "common/mesh_types.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <vector>

using namespace quadpart;

BOOST_AUTO_TEST_SUITE(layout)

BOOST_AUTO_TEST_CASE(cube_edges_cost) {
  // On a box every track runs along a cube edge (theta = 90 degrees > epsilon): each
  // of the 24 paths has k/2 edges, plus half an edge when k is odd.
  for (int k : {2, 3, 4}) {
    Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
    auto theta = dihedral_angles(m);
    Motorcycle_graph g = trace_motorcycle_graph(m);
    const double per_path = (k / 2 + (k % 2 ? 0.5 : 0.0)) * (-M_PI / 2);
    for (const auto& p : g.paths) BOOST_TEST(path_cost(p, m.topology, theta) == per_path, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(global_path_cost(g, m.topology, theta) == 24 * per_path, boost::test_tools::tolerance(1e-9));
    // With epsilon above 90 degrees every edge is also "flat": + alpha each.
    Path_cost_parameters all_flat{0.4, 91.0};
    BOOST_TEST(global_path_cost(g, m.topology, theta, all_flat) == 24 * per_path + 0.4 * 24 * (-per_path / (M_PI / 2)),
               boost::test_tools::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(flat_edges_cost_alpha) {
  Quad_mesh m = make_quad_mesh(make_open_grid(6, 6));
  const Quad_topology& t = m.topology;
  index_t seed = null_index;
  for (index_t h = 0; h < 4 * t.num_faces(); ++h)
    if (t.origin(h) == 1 + 3 * 7 && t.target(h) == 2 + 3 * 7) seed = h; // (1,3) -> (2,3)
  Tracing_options o;
  o.extra_seeds = {seed};
  Motorcycle_graph g = trace_motorcycle_graph(m, o);
  auto theta = dihedral_angles(m);
  BOOST_REQUIRE_EQUAL(g.paths[0].halfedges.size(), 5u); // to the boundary at (6,3)
  BOOST_TEST(path_cost(g.paths[0], t, theta, {0.25, 57.3}) == 5 * 0.25, boost::test_tools::tolerance(1e-12));
  std::vector<double> short_theta(3, 0.0);
  BOOST_CHECK_THROW(path_cost(g.paths[0], t, short_theta), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(speed_control_lowers_the_global_cost) {
  // Thesis Fig. 4.4: at default parameters SC gives G_W <= that of the MCG.
  for (const char* file : {"fandisk_pmp.off", "fandisk_qex.obj", "drillhole.off", "joint.obj", "bolt.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
      auto theta = dihedral_angles(m);
      double mcg = global_path_cost(trace_motorcycle_graph(m), m.topology, theta);
      double sc = global_path_cost(trace_motorcycle_graph(m, {}, Speed_control(theta)), m.topology, theta);
      BOOST_TEST_MESSAGE(file << ": G_W mcg " << mcg << ", sc " << sc);
      BOOST_TEST(sc <= mcg);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
