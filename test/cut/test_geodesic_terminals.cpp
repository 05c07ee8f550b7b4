// Geodesic distances (Dijkstra against Floyd-Warshall) and terminal selection
// (thesis 4.3.2, "Selection of Terminals"; ERRATA: group centre).
#include <quadpart/cut/geodesic_distances.h>
#include <quadpart/cut/select_terminals.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace quadpart;

namespace {

// All-pairs shortest paths over the edges, written independently of the library.
std::vector<std::vector<double>> floyd_warshall(const Quad_mesh& m) {
  const Quad_topology& t = m.topology;
  const index_t n = t.num_vertices();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (index_t v = 0; v < n; ++v) d[v][v] = 0;
  for (index_t f = 0; f < t.num_faces(); ++f)
    for (int k = 0; k < 4; ++k) {
      const index_t a = t.face_vertex(f, k), b = t.face_vertex(f, (k + 1) % 4);
      const Vec3 p = m.point(a), q = m.point(b);
      const double l = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                 (p[2] - q[2]) * (p[2] - q[2]));
      d[a][b] = std::min(d[a][b], l);
      d[b][a] = std::min(d[b][a], l);
    }
  for (index_t k = 0; k < n; ++k)
    for (index_t i = 0; i < n; ++i)
      for (index_t j = 0; j < n; ++j)
        if (d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
  return d;
}

std::vector<Quad_mesh> small_meshes() {
  std::vector<Quad_mesh> out;
  out.push_back(make_quad_mesh(make_subdivided_box(2, 3, 1, {1, 2, 0.5})));
  out.push_back(make_quad_mesh(make_open_grid(4, 3, 1.0, 0.7)));
  out.push_back(make_quad_mesh(make_l_shape(1)));
  out.push_back(make_quad_mesh(make_voxel_cross(0)));
  out.push_back(make_quad_mesh(make_two_boxes(1)));  // two components: unreachable vertices
  return out;
}

} // namespace

BOOST_AUTO_TEST_SUITE(cut)
BOOST_AUTO_TEST_SUITE(geodesic_distances)

BOOST_AUTO_TEST_CASE(dijkstra_equals_floyd_warshall) {
  for (const Quad_mesh& m : small_meshes()) {
    const auto fw = floyd_warshall(m);
    const auto length = compute_edge_lengths(m);
    const index_t n = m.topology.num_vertices();
    for (index_t s = 0; s < n; ++s) {
      const auto d = compute_geodesic_distances(m, length, {s});
      for (index_t v = 0; v < n; ++v) {
        if (fw[s][v] == std::numeric_limits<double>::infinity()) {
          BOOST_TEST(d[v] == unreachable_distance);
        } else {
          BOOST_TEST(d[v] == fw[s][v], boost::test_tools::tolerance(1e-12));
        }
      }
    }
    // Several sources: the minimum over them, and nearest_source names one that attains it.
    const std::vector<index_t> sources = {0, n / 2, n - 1};
    std::vector<index_t> nearest;
    const auto d = compute_geodesic_distances(m, length, sources, &nearest);
    for (index_t v = 0; v < n; ++v) {
      double best = std::numeric_limits<double>::infinity();
      for (index_t s : sources) best = std::min(best, fw[s][v]);
      if (best == std::numeric_limits<double>::infinity()) {
        BOOST_TEST(nearest[v] == null_index);
        continue;
      }
      BOOST_TEST(d[v] == best, boost::test_tools::tolerance(1e-12));
      BOOST_TEST_REQUIRE(nearest[v] != null_index);
      BOOST_TEST(fw[sources[nearest[v]]][v] == best, boost::test_tools::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(early_stop_keeps_targets_exact) {
  const Quad_mesh m = make_quad_mesh(make_voxel_cross(1));
  const auto length = compute_edge_lengths(m);
  const auto full = compute_geodesic_distances(m, length, {3});
  Geodesic_distance_options o;
  o.targets = {0, 10, 20};
  const auto part = compute_geodesic_distances(m, length, {3}, nullptr, o);
  for (index_t v : o.targets) BOOST_TEST(part[v] == full[v]);
  BOOST_CHECK_THROW(compute_geodesic_distances(m, length, {m.topology.num_vertices()}), Invalid_parameter);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(terminals)

BOOST_AUTO_TEST_CASE(box_corners_split_four_and_four) {
  // A k x k x k box centred at the origin: the 8 corners are its extraordinary vertices.
  // The farthest pair is antipodal (3 along the edges of a unit box); each group is
  // one corner and its three neighbours, whose centre is that corner (sum 3 < 5).
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(3));
  const Cut_terminals c = select_terminals(m);
  BOOST_TEST_REQUIRE(c.found());
  BOOST_TEST(c.farthest_distance == 3.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c.source_group.size() == 4u);
  BOOST_TEST(c.sink_group.size() == 4u);
  BOOST_TEST(c.source == c.p1);
  BOOST_TEST(c.sink == c.p2);
  for (int k = 0; k < 3; ++k) BOOST_TEST(m.point(c.source)[k] == -m.point(c.sink)[k]);
  // Deterministic: the first antipodal pair in vertex order.
  std::vector<index_t> ev;
  for (index_t v = 0; v < m.topology.num_vertices(); ++v)
    if (m.topology.is_extraordinary(v)) ev.push_back(v);
  BOOST_TEST(c.p1 == ev.front());
}

BOOST_AUTO_TEST_CASE(symmetric_cross_balances_groups) {
  // The voxel cross is symmetric under the swaps of axes: the two groups have equal
  // size, and source and sink mirror each other through the centre of the cross.
  const Quad_mesh m = make_quad_mesh(make_voxel_cross(0));
  const Cut_terminals c = select_terminals(m);
  BOOST_TEST_REQUIRE(c.found());
  BOOST_TEST(c.source_group.size() == c.sink_group.size());
  BOOST_TEST(c.source != c.sink);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Vec3& p : m.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  for (int k = 0; k < 3; ++k)
    BOOST_TEST(m.point(c.source)[k] + m.point(c.sink)[k] == lo[k] + hi[k], boost::test_tools::tolerance(1e-12));
  // Group membership: every vertex is in the group of the nearer of p1, p2.
  const auto d1 = compute_geodesic_distances(m, c.p1), d2 = compute_geodesic_distances(m, c.p2);
  for (index_t v : c.source_group) BOOST_TEST(d1[v] <= d2[v] + 1e-12);
  for (index_t v : c.sink_group) BOOST_TEST(d2[v] <= d1[v] + 1e-12);
  // The centre minimises the sum of distances within its group.
  for (const auto* g : {&c.source_group, &c.sink_group}) {
    const index_t centre = g == &c.source_group ? c.source : c.sink;
    auto sum = [&](index_t a) {
      const auto da = compute_geodesic_distances(m, a);
      double s = 0;
      for (index_t b : *g) s += da[b];
      return s;
    };
    const double best = sum(centre);
    for (index_t v : *g) BOOST_TEST(sum(v) >= best - 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(fewer_than_two_extraordinary_vertices) {
  const Quad_mesh grid = make_quad_mesh(make_open_grid(3, 3));
  BOOST_TEST(!select_terminals(grid).found());
  BOOST_CHECK_THROW(select_terminals(make_quad_mesh(make_two_boxes(1))), Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
