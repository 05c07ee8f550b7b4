// The procedural test data (mesh/generators.h): exact counts and valence
// histograms from check_quad_mesh, outward orientation, and the same report on every
// mesh type.
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include "common/mesh_types.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using quadpart::index_t;
using quadpart::Polygon_soup;
using quadpart::Quad_mesh_report;
using quadpart::Vec3;
using Histogram = std::map<int, std::size_t>;

//! Twice the vector area of a quad (the cross product of its diagonals).
Vec3 vector_area2(const Polygon_soup& s, const std::vector<index_t>& q) {
  return cross(s.points[q[2]] - s.points[q[0]], s.points[q[3]] - s.points[q[1]]);
}

Vec3 centroid(const Polygon_soup& s, const std::vector<index_t>& q) {
  Vec3 c;
  for (index_t i : q) c += s.points[i];
  return c * 0.25;
}

//! Enclosed volume by the divergence theorem, each quad split into two triangles:
//! positive exactly when the faces are oriented outwards.
double signed_volume(const Polygon_soup& s) {
  double v = 0;
  for (const auto& q : s.polygons) {
    const Vec3 &a = s.points[q[0]], &b = s.points[q[1]], &c = s.points[q[2]], &d = s.points[q[3]];
    v += dot(a, cross(b, c)) + dot(a, cross(c, d));
  }
  return v / 6;
}

//! The points of the vertices of valence `d` (through the validated topology).
std::vector<Vec3> points_of_valence(const Polygon_soup& s, int d) {
  quadpart::Quad_mesh m = quadpart::make_quad_mesh(s);
  std::vector<Vec3> out;
  for (index_t v = 0; v < m.topology.num_vertices(); ++v)
    if (m.topology.valence(v) == d) out.push_back(m.point(v));
  return out;
}

bool same_point_set(std::vector<Vec3> a, std::vector<Vec3> b) {
  auto less = [](const Vec3& p, const Vec3& q) {
    return std::make_tuple(p.x, p.y, p.z) < std::make_tuple(q.x, q.y, q.z);
  };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  return a == b;
}

bool same_soup(const Polygon_soup& a, const Polygon_soup& b) {
  return a.points == b.points && a.polygons == b.polygons;
}

//! The checks every generated closed or open surface shares: a valid pure-quad mesh.
void require_clean(const Quad_mesh_report& r) {
  BOOST_TEST_REQUIRE(r.valid, r.message);
  BOOST_TEST(r.message.empty());
  BOOST_TEST(r.pure_quad);
  BOOST_TEST(r.edge_manifold);
  BOOST_TEST(r.vertex_manifold);
  BOOST_TEST(r.consistently_oriented);
  BOOST_TEST(r.orientable);
  BOOST_TEST(r.isolated_vertices == 0u);
  BOOST_TEST(r.degenerate_faces == 0u);
  BOOST_TEST(r.euler_characteristic == long(r.vertices) - long(r.edges) + long(r.faces));
}

//! One voxel shape at one Catmull-Clark level, with its counts worked out by hand
//! (see the doc comments in generators.h) and confirmed by check_quad_mesh.
struct Voxel_case {
  std::string name;
  std::function<Polygon_soup(int)> make;
  int steps;
  std::size_t voxels, vertices, faces, edges;
  long genus, euler;
  Histogram extraordinary;
};

std::vector<Voxel_case> voxel_cases() {
  const Histogram l = {{3, 10}, {5, 2}}, stair = {{3, 12}, {5, 4}}, cross = {{3, 24}, {6, 8}},
                  ring = {{3, 8}, {5, 8}};
  return {
      {"l_shape", quadpart::make_l_shape, 0, 3, 16, 14, 28, 0, 2, l},
      {"l_shape", quadpart::make_l_shape, 1, 3, 58, 56, 112, 0, 2, l},
      {"l_shape", quadpart::make_l_shape, 2, 3, 226, 224, 448, 0, 2, l},
      {"stair", quadpart::make_stair, 0, 6, 26, 24, 48, 0, 2, stair},
      {"stair", quadpart::make_stair, 1, 6, 98, 96, 192, 0, 2, stair},
      {"stair", quadpart::make_stair, 2, 6, 386, 384, 768, 0, 2, stair},
      {"cross", quadpart::make_voxel_cross, 0, 7, 32, 30, 60, 0, 2, cross},
      {"cross", quadpart::make_voxel_cross, 1, 7, 122, 120, 240, 0, 2, cross},
      {"cross", quadpart::make_voxel_cross, 2, 7, 482, 480, 960, 0, 2, cross},
      {"ring", quadpart::make_voxel_ring, 0, 8, 32, 32, 64, 1, 0, ring},
      {"ring", quadpart::make_voxel_ring, 1, 8, 128, 128, 256, 1, 0, ring},
      {"ring", quadpart::make_voxel_ring, 2, 8, 512, 512, 1024, 1, 0, ring},
  };
}

//! A 3 x 3 x 3 block without its centre: an outer and an inner (cavity) sphere.
Polygon_soup make_hollow_block() {
  std::vector<quadpart::Voxel> v;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x)
        if (x != 1 || y != 1 || z != 1) v.push_back({x, y, z});
  return quadpart::make_voxel_surface(v);
}

//! Every generator once, for the mesh-type and determinism tests.
std::vector<std::pair<std::string, std::function<Polygon_soup()>>> all_generated() {
  return {
      {"box 1", [] { return quadpart::make_subdivided_box(1); }},
      {"box 3", [] { return quadpart::make_subdivided_box(3); }},
      {"box 1x2x3", [] { return quadpart::make_subdivided_box(1, 2, 3, Vec3(1, 2, 3)); }},
      {"grid 4x3", [] { return quadpart::make_open_grid(4, 3, 0.5, 2); }},
      {"grid 1x1", [] { return quadpart::make_open_grid(1, 1); }},
      {"torus 8x6", [] { return quadpart::make_structured_torus(8, 6); }},
      {"l_shape 0", [] { return quadpart::make_l_shape(0); }},
      {"l_shape 1", [] { return quadpart::make_l_shape(1); }},
      {"stair 1", [] { return quadpart::make_stair(1); }},
      {"cross 0", [] { return quadpart::make_voxel_cross(0); }},
      {"cross 2", [] { return quadpart::make_voxel_cross(2); }},
      {"ring 1", [] { return quadpart::make_voxel_ring(1); }},
      {"hollow block", [] { return make_hollow_block(); }},
      {"two boxes 2", [] { return quadpart::make_two_boxes(2); }},
  };
}

} // namespace

BOOST_AUTO_TEST_SUITE(mesh)
BOOST_AUTO_TEST_SUITE(generators)

BOOST_AUTO_TEST_CASE(subdivided_box_counts) {
  for (std::size_t k = 1; k <= 5; ++k) {
    BOOST_TEST_CONTEXT("k = " << k) {
      Polygon_soup s = quadpart::make_subdivided_box(int(k));
      Quad_mesh_report r = quadpart::check_quad_mesh(s);
      require_clean(r);
      BOOST_TEST(r.vertices == 6 * k * k + 2);
      BOOST_TEST(r.faces == 6 * k * k);
      BOOST_TEST(r.edges == 12 * k * k);
      BOOST_TEST(r.euler_characteristic == 2);
      BOOST_TEST(r.genus == 0);
      BOOST_TEST(r.components == 1u);
      BOOST_TEST(r.boundary_loops == 0u);
      BOOST_TEST(r.boundary_edges == 0u);
      BOOST_TEST(r.structured_tori == 0u);
      BOOST_TEST(r.extraordinary_vertices == 8u);
      BOOST_TEST(r.boundary_extraordinary_vertices == 0u);
      BOOST_TEST((r.extraordinary_valence_histogram == Histogram{{3, 8}}));
      Histogram interior = {{3, 8}};
      if (k > 1) interior[4] = 6 * k * k - 6;
      BOOST_TEST((r.interior_valence_histogram == interior));
      BOOST_TEST(r.boundary_valence_histogram.empty());
    }
  }
}

BOOST_AUTO_TEST_CASE(subdivided_box_geometry_and_orientation) {
  for (int k = 1; k <= 5; ++k) {
    BOOST_TEST_CONTEXT("k = " << k) {
      Polygon_soup s = quadpart::make_subdivided_box(k);
      BOOST_TEST(signed_volume(s) == 1.0, boost::test_tools::tolerance(1e-12));
      // Convex and centred at the origin: every normal points away from the origin.
      for (const auto& q : s.polygons) BOOST_TEST(dot(vector_area2(s, q), centroid(s, q)) > 0);
      for (const Vec3& p : s.points)
        BOOST_TEST(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) == 0.5);
      std::vector<Vec3> corners;
      for (double x : {-0.5, 0.5})
        for (double y : {-0.5, 0.5})
          for (double z : {-0.5, 0.5}) corners.emplace_back(x, y, z);
      BOOST_TEST(same_point_set(points_of_valence(s, 3), corners));
    }
  }
}

BOOST_AUTO_TEST_CASE(subdivided_box_per_axis) {
  Polygon_soup s = quadpart::make_subdivided_box(1, 2, 3, Vec3(1, 2, 3));
  Quad_mesh_report r = quadpart::check_quad_mesh(s);
  require_clean(r);
  // V = 2 (kx ky + ky kz + kz kx) + 2, F = V - 2, E = 2F.
  BOOST_TEST(r.vertices == 24u);
  BOOST_TEST(r.faces == 22u);
  BOOST_TEST(r.edges == 44u);
  BOOST_TEST(r.genus == 0);
  BOOST_TEST((r.extraordinary_valence_histogram == Histogram{{3, 8}}));
  BOOST_TEST(signed_volume(s) == 6.0, boost::test_tools::tolerance(1e-12));
  for (const auto& q : s.polygons) BOOST_TEST(dot(vector_area2(s, q), centroid(s, q)) > 0);
  // Unit cells: every quad is a unit square.
  for (const auto& q : s.polygons) BOOST_TEST(norm(vector_area2(s, q)) == 2.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(open_grid_counts) {
  Polygon_soup s = quadpart::make_open_grid(4, 3, 0.5, 2);
  Quad_mesh_report r = quadpart::check_quad_mesh(s);
  require_clean(r);
  BOOST_TEST(r.vertices == 20u);
  BOOST_TEST(r.faces == 12u);
  BOOST_TEST(r.edges == 31u);  // 4 x 4 + 3 x 5
  BOOST_TEST(r.euler_characteristic == 1);
  BOOST_TEST(r.genus == 0);
  BOOST_TEST(r.components == 1u);
  BOOST_TEST(r.boundary_loops == 1u);
  BOOST_TEST(r.boundary_edges == 14u);
  BOOST_TEST(r.extraordinary_vertices == 0u);
  BOOST_TEST(r.extraordinary_valence_histogram.empty());
  BOOST_TEST((r.boundary_valence_histogram == Histogram{{2, 4}, {3, 10}}));
  BOOST_TEST((r.interior_valence_histogram == Histogram{{4, 6}}));
  BOOST_TEST(r.structured_tori == 0u);
  for (const auto& q : s.polygons) {
    Vec3 n = vector_area2(s, q);
    BOOST_TEST(n.x == 0.0);
    BOOST_TEST(n.y == 0.0);
    BOOST_TEST(n.z == 2.0);  // twice the area 0.5 x 2, normal +z
  }
  BOOST_TEST((s.points.back() == Vec3(2, 6, 0)));

  Quad_mesh_report one = quadpart::check_quad_mesh(quadpart::make_open_grid(1, 1));
  require_clean(one);
  BOOST_TEST(one.vertices == 4u);
  BOOST_TEST(one.edges == 4u);
  BOOST_TEST(one.boundary_loops == 1u);
  BOOST_TEST((one.boundary_valence_histogram == Histogram{{2, 4}}));
  BOOST_TEST(one.extraordinary_vertices == 0u);

  Quad_mesh_report strip = quadpart::check_quad_mesh(quadpart::make_open_grid(1, 3));
  require_clean(strip);
  BOOST_TEST((strip.boundary_valence_histogram == Histogram{{2, 4}, {3, 4}}));
  BOOST_TEST(strip.interior_valence_histogram.empty());
  BOOST_TEST(strip.extraordinary_vertices == 0u);
}

BOOST_AUTO_TEST_CASE(structured_torus_counts) {
  const double R = 2, r_minor = 0.7;
  Polygon_soup s = quadpart::make_structured_torus(8, 6, R, r_minor);
  Quad_mesh_report r = quadpart::check_quad_mesh(s);
  require_clean(r);  // a torus is a valid input to check; partition refuses it later
  BOOST_TEST(r.vertices == 48u);
  BOOST_TEST(r.faces == 48u);
  BOOST_TEST(r.edges == 96u);
  BOOST_TEST(r.euler_characteristic == 0);
  BOOST_TEST(r.genus == 1);
  BOOST_TEST(r.components == 1u);
  BOOST_TEST(r.boundary_loops == 0u);
  BOOST_TEST(r.structured_tori == 1u);
  BOOST_TEST(r.extraordinary_vertices == 0u);
  BOOST_TEST((r.interior_valence_histogram == Histogram{{4, 48}}));
  // Outwards: away from the tube's centre circle; the inscribed polyhedron encloses
  // less than the smooth torus's 2 pi^2 R r^2.
  for (const auto& q : s.polygons) {
    Vec3 c = centroid(s, q);
    double rho = std::hypot(c.x, c.y);
    Vec3 tube_centre(R * c.x / rho, R * c.y / rho, 0);
    BOOST_TEST(dot(vector_area2(s, q), c - tube_centre) > 0);
  }
  const double pi = std::acos(-1.0);
  double v = signed_volume(s);
  BOOST_TEST(v > 0.9 * 2 * pi * pi * R * r_minor * r_minor * std::sin(2 * pi / 8) / (2 * pi / 8) *
                     std::sin(2 * pi / 6) / (2 * pi / 6));
  BOOST_TEST(v < 2 * pi * pi * R * r_minor * r_minor);
}

BOOST_AUTO_TEST_CASE(voxel_shapes_counts) {
  for (const Voxel_case& c : voxel_cases()) {
    BOOST_TEST_CONTEXT(c.name << ", " << c.steps << " Catmull-Clark steps") {
      Polygon_soup s = c.make(c.steps);
      Quad_mesh_report r = quadpart::check_quad_mesh(s);
      require_clean(r);
      BOOST_TEST(r.vertices == c.vertices);
      BOOST_TEST(r.faces == c.faces);
      BOOST_TEST(r.edges == c.edges);
      BOOST_TEST(r.genus == c.genus);
      BOOST_TEST(r.euler_characteristic == c.euler);
      BOOST_TEST(r.components == 1u);
      BOOST_TEST(r.boundary_loops == 0u);
      BOOST_TEST(r.structured_tori == 0u);
      BOOST_TEST((r.extraordinary_valence_histogram == c.extraordinary));
      std::size_t evs = 0;
      for (const auto& kv : c.extraordinary) evs += kv.second;
      BOOST_TEST(r.extraordinary_vertices == evs);
      // Every other vertex is regular: 4 * chi = sum over vertices of (4 - valence).
      Histogram interior = c.extraordinary;
      if (c.vertices > evs) interior[4] = c.vertices - evs;  // the cross has none at step 0
      BOOST_TEST((r.interior_valence_histogram == interior));
      long curvature = 0;
      for (const auto& kv : r.interior_valence_histogram) curvature += (4 - kv.first) * long(kv.second);
      BOOST_TEST(curvature == 4 * c.euler);
      // Unit cubes enclose exactly their number; Catmull-Clark shrinks the solid.
      const double v = signed_volume(s);
      if (c.steps == 0)
        BOOST_TEST(v == double(c.voxels), boost::test_tools::tolerance(1e-12));
      else {
        BOOST_TEST(v > 0.5 * double(c.voxels));
        BOOST_TEST(v < double(c.voxels));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(voxel_shapes_extraordinary_vertices_where_expected) {
  auto grid = [](std::initializer_list<double> xs, std::initializer_list<double> ys,
                 std::initializer_list<double> zs) {
    std::vector<Vec3> out;
    for (double x : xs)
      for (double y : ys)
        for (double z : zs) out.emplace_back(x, y, z);
    return out;
  };
  // The L's inner corner, top and bottom.
  BOOST_TEST(same_point_set(points_of_valence(quadpart::make_l_shape(0), 5), grid({1}, {1}, {0, 1})));
  // The stair's two inner profile corners (x, z) = (2, 1), (1, 2), front and back.
  std::vector<Vec3> stair5 = grid({2}, {0, 1}, {1});
  for (const Vec3& p : grid({1}, {0, 1}, {2})) stair5.push_back(p);
  BOOST_TEST(same_point_set(points_of_valence(quadpart::make_stair(0), 5), stair5));
  // The cross's hidden centre cube [0, 1]^3.
  BOOST_TEST(same_point_set(points_of_valence(quadpart::make_voxel_cross(0), 6), grid({0, 1}, {0, 1}, {0, 1})));
  BOOST_TEST(points_of_valence(quadpart::make_voxel_cross(0), 5).empty());
  // The ring's hole [1, 2]^2.
  BOOST_TEST(same_point_set(points_of_valence(quadpart::make_voxel_ring(0), 5), grid({1, 2}, {1, 2}, {0, 1})));
  BOOST_TEST(same_point_set(points_of_valence(quadpart::make_voxel_ring(0), 3), grid({0, 3}, {0, 3}, {0, 1})));
}

BOOST_AUTO_TEST_CASE(voxel_surface_is_a_function_of_the_union) {
  // Order and duplicates do not matter.
  Polygon_soup shuffled = quadpart::make_voxel_surface({{0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}});
  BOOST_TEST(same_soup(shuffled, quadpart::make_l_shape(0)));
  // A single voxel is the 1 x 1 box, moved by (1/2, 1/2, 1/2).
  Quad_mesh_report r = quadpart::check_quad_mesh(quadpart::make_voxel_surface({{5, -2, 7}}));
  require_clean(r);
  BOOST_TEST(r.vertices == 8u);
  BOOST_TEST(r.faces == 6u);
  BOOST_TEST((r.extraordinary_valence_histogram == Histogram{{3, 8}}));
}

BOOST_AUTO_TEST_CASE(voxel_surface_with_cavity) {
  Polygon_soup s = make_hollow_block();
  Quad_mesh_report r = quadpart::check_quad_mesh(s);
  require_clean(r);
  // Outer 3 x 3 x 3 box (56 vertices, 54 faces) plus the cavity's unit cube (8, 6).
  BOOST_TEST(r.vertices == 64u);
  BOOST_TEST(r.faces == 60u);
  BOOST_TEST(r.edges == 120u);
  BOOST_TEST(r.components == 2u);
  BOOST_TEST(r.genus == 0);
  BOOST_TEST(r.euler_characteristic == 4);
  BOOST_TEST((r.extraordinary_valence_histogram == Histogram{{3, 16}}));
  // The cavity's faces point into it, so the enclosed volume is 27 - 1.
  BOOST_TEST(signed_volume(s) == 26.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(voxel_surface_refuses_non_manifold_unions) {
  auto message_of = [](const std::vector<quadpart::Voxel>& v) -> std::string {
    try {
      quadpart::make_voxel_surface(v);
    } catch (const quadpart::Invalid_input& e) {
      return e.what();
    }
    return "";
  };
  std::string edge = message_of({{0, 0, 0}, {1, 1, 0}});
  BOOST_TEST_MESSAGE("edge: " << edge);
  BOOST_TEST(edge.find("non-manifold edge") != std::string::npos);
  BOOST_TEST(edge.find("(0, 0, 0)") != std::string::npos);
  BOOST_TEST(edge.find("(1, 1, 0)") != std::string::npos);
  BOOST_TEST(edge.find("(1, 1, 1)") != std::string::npos);  // the edge's far end

  std::string corner = message_of({{0, 0, 0}, {1, 1, 1}});
  BOOST_TEST_MESSAGE("corner: " << corner);
  BOOST_TEST(corner.find("non-manifold vertex") != std::string::npos);
  BOOST_TEST(corner.find("(1, 1, 1)") != std::string::npos);

  // The complement pattern: a 2 x 2 x 2 block without two opposite octants; every
  // edge has at most three voxels, the centre vertex has two fans of faces.
  std::string hollow = message_of({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}});
  BOOST_TEST_MESSAGE("complement: " << hollow);
  BOOST_TEST(hollow.find("non-manifold vertex") != std::string::npos);
  BOOST_TEST(hollow.find("(1, 1, 1)") != std::string::npos);

  // A bent chain that touches itself only along an edge.
  std::string chain = message_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}});
  BOOST_TEST(chain.find("non-manifold edge") != std::string::npos);

  BOOST_CHECK_THROW(quadpart::make_voxel_surface({}), quadpart::Invalid_input);
  BOOST_CHECK_THROW(quadpart::make_voxel_surface({{0, 0, 0}}, -1), quadpart::Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(two_boxes_counts) {
  for (std::size_t k = 1; k <= 3; ++k) {
    BOOST_TEST_CONTEXT("k = " << k) {
      Polygon_soup s = quadpart::make_two_boxes(int(k));
      Quad_mesh_report r = quadpart::check_quad_mesh(s);
      require_clean(r);
      BOOST_TEST(r.vertices == 2 * (6 * k * k + 2));
      BOOST_TEST(r.faces == 12 * k * k);
      BOOST_TEST(r.edges == 24 * k * k);
      BOOST_TEST(r.components == 2u);
      BOOST_TEST(r.genus == 0);
      BOOST_TEST(r.euler_characteristic == 4);
      BOOST_TEST(r.extraordinary_vertices == 16u);
      BOOST_TEST((r.extraordinary_valence_histogram == Histogram{{3, 16}}));
      BOOST_TEST(signed_volume(s) == 2.0, boost::test_tools::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_parameters_are_refused) {
  using quadpart::Invalid_parameter;
  BOOST_CHECK_THROW(quadpart::make_subdivided_box(0), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_subdivided_box(2, Vec3(1, 0, 1)), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_subdivided_box(1, 1, -1, Vec3(1, 1, 1)), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_open_grid(0, 3), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_open_grid(2, 3, 1, std::nan("")), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_structured_torus(2, 6), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_structured_torus(6, 6, 1, 1), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_structured_torus(6, 6, 2, 0), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_l_shape(-1), Invalid_parameter);
  BOOST_CHECK_THROW(quadpart::make_two_boxes(0), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(generators_are_deterministic) {
  for (const auto& g : all_generated()) {
    BOOST_TEST_CONTEXT(g.first) {
      Polygon_soup a = g.second(), b = g.second();
      BOOST_TEST(same_soup(a, b));
      for (const auto& q : a.polygons) BOOST_TEST(q.size() == 4u);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(generated_soups_build_every_mesh_type, Mesh, quadpart_test::Mesh_types) {
  for (const auto& g : all_generated()) {
    BOOST_TEST_CONTEXT(g.first) {
      Polygon_soup s = g.second();
      Mesh m;
      quadpart_test::build(s, m);
      BOOST_TEST(num_vertices(m) == s.points.size());
      BOOST_TEST(num_faces(m) == s.polygons.size());
      BOOST_TEST(CGAL::is_valid_polygon_mesh(m));
      Quad_mesh_report a = quadpart::check_quad_mesh(s), b = quadpart::check_quad_mesh(m);
      BOOST_TEST(b.valid == a.valid);
      BOOST_TEST(b.vertices == a.vertices);
      BOOST_TEST(b.faces == a.faces);
      BOOST_TEST(b.edges == a.edges);
      BOOST_TEST(b.genus == a.genus);
      BOOST_TEST(b.euler_characteristic == a.euler_characteristic);
      BOOST_TEST(b.components == a.components);
      BOOST_TEST(b.boundary_loops == a.boundary_loops);
      BOOST_TEST(b.boundary_edges == a.boundary_edges);
      BOOST_TEST(b.structured_tori == a.structured_tori);
      BOOST_TEST(b.extraordinary_vertices == a.extraordinary_vertices);
      BOOST_TEST((b.extraordinary_valence_histogram == a.extraordinary_valence_histogram));
      BOOST_TEST((b.interior_valence_histogram == a.interior_valence_histogram));
      BOOST_TEST((b.boundary_valence_histogram == a.boundary_valence_histogram));
      // The mesh keeps the soup's points in order, in double precision.
      BOOST_TEST((quadpart::face_graph_to_soup(m).soup.points == s.points));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END() // generators
BOOST_AUTO_TEST_SUITE_END() // mesh
