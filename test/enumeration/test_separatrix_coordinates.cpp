// Separatrix junction coordinates (thesis 4.3.1, Fig. 4.18; DESIGN.md "Separatrix
// coordinates ... count junctions").
#include <quadpart/enumeration/separatrix_coordinates.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include "enumeration/enumeration_fixtures.h"

#include <boost/test/unit_test.hpp>

#include <random>

using namespace quadpart;
using namespace quadpart_test;

namespace {

// The invariants every coordinate system must satisfy.
void check_invariants(const Quad_mesh& m) {
  const Quad_topology& t = m.topology;
  const Base_complex bc = compute_base_complex(m);
  const Separatrix_coordinates c = compute_separatrix_coordinates(m, bc);
  BOOST_REQUIRE_EQUAL(c.size(), static_cast<index_t>(bc.separatrices.size()));
  for (index_t i = 0; i < c.size(); ++i) {
    const Separatrix& s = bc.separatrices[i];
    const index_t len = c.length(i);
    BOOST_TEST_REQUIRE(len >= 1);
    BOOST_TEST(c.vertex(i, 0) == s.start_vertex(t));
    BOOST_TEST(c.vertex(i, len) == s.end_vertex(t));
    BOOST_TEST(c.position(i, len) == s.length());
    for (index_t j = 1; j <= len; ++j) BOOST_TEST(c.position(i, j) > c.position(i, j - 1));
    if (c.opp(i) != null_index) {  // opposites share their junctions, reversed
      const index_t o = c.opp(i);
      BOOST_TEST_REQUIRE(c.length(o) == len);
      for (index_t j = 0; j <= len; ++j) BOOST_TEST(c.vertex(o, len - j) == c.vertex(i, j));
    }
    for (index_t j = 1; j < len; ++j) {
      const index_t v = c.vertex(i, j);
      BOOST_TEST(phi(c, i, v) == j);
      const Junction_crossing& l = c.left(i, j);
      const Junction_crossing& r = c.right(i, j);
      BOOST_TEST((l.exists() || r.exists()), "internal junction " << j << " of S_" << i << " has no crossing");
      const index_t h = s.halfedges[c.position(i, j) - 1];
      for (int side = 0; side < 2; ++side) {
        const Junction_crossing& x = side == 0 ? l : r;
        if (!x.exists()) continue;
        const index_t k = x.separatrix;
        BOOST_TEST(c.vertex(k, x.phi) == v);
        BOOST_TEST((x.phi > 0 && x.phi < c.length(k)));
        // k leaves v to the left (right) of S_i: along turn_left(h) (turn_right(h)).
        const index_t out = bc.separatrices[k].halfedges[c.position(k, x.phi)];
        BOOST_TEST(out == (side == 0 ? t.turn_left(h) : t.turn_right(h)));
        // Crossing is symmetric: i crosses k at v.
        const Junction_crossing& a = c.left(k, x.phi);
        const Junction_crossing& b = c.right(k, x.phi);
        BOOST_TEST(((a.separatrix == i && a.phi == j) || (b.separatrix == i && b.phi == j)));
      }
      // On a closed mesh the left and right separatrices are opposite (Fig. 4.18).
      if (l.exists() && r.exists() && c.opp(l.separatrix) != null_index) {
        BOOST_TEST(c.opp(l.separatrix) == r.separatrix);
        BOOST_TEST(l.phi + r.phi == c.length(l.separatrix));
      }
    }
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(enumeration)
BOOST_AUTO_TEST_SUITE(separatrix_coordinates)

BOOST_AUTO_TEST_CASE(box_has_no_internal_junction) {
  // Every separatrix of a subdivided box runs along a box edge from corner to corner;
  // no other separatrix crosses it, so its only candidate positions are its two ends.
  for (int k : {1, 2, 3}) {
    Quad_mesh m = make_quad_mesh(make_subdivided_box(k, k + 1, k + 2, {1, 1, 1}));
    Base_complex bc = compute_base_complex(m);
    Separatrix_coordinates c = compute_separatrix_coordinates(m, bc);
    BOOST_TEST(c.size() == 24);
    for (index_t i = 0; i < c.size(); ++i) {
      BOOST_TEST(c.length(i) == 1);
      BOOST_TEST(c.opp(i) != null_index);
      BOOST_TEST(c.opp(c.opp(i)) == i);
    }
    check_invariants(m);
  }
}

BOOST_AUTO_TEST_CASE(crossing_separatrices_in_a_polyomino) {
  // A 3 x 3 square with one cell added on the right of its middle row and one on top of
  // its middle column: reflex corners (3,1), (3,2), (1,3), (2,3). The separatrices from
  // (3,1) and (3,2) run left to the boundary along y = 1, 2; those from (1,3), (2,3) run
  // down along x = 1, 2; each crosses the two others of the other direction.
  std::set<std::pair<int, int>> cells;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) cells.insert({x, y});
  cells.insert({3, 1});
  cells.insert({1, 3});
  Quad_mesh m = make_quad_mesh(make_polyomino(cells, 1));
  Base_complex bc = compute_base_complex(m);
  Separatrix_coordinates c = compute_separatrix_coordinates(m, bc);
  BOOST_TEST_REQUIRE(c.size() == 8);  // two opposite pairs of length 1 (edges (3,1)-(3,2), (1,3)-(2,3)) and 4 long ones
  int long_ones = 0;
  for (index_t i = 0; i < c.size(); ++i) {
    if (c.opp(i) != null_index) {
      BOOST_TEST(c.length(i) == 1);
      continue;
    }
    ++long_ones;
    BOOST_TEST((bc.separatrices[i].end == Separatrix_end::boundary));
    BOOST_TEST(c.length(i) == 3);  // two crossings, then the boundary
    for (index_t j = 1; j < 3; ++j) BOOST_TEST((c.left(i, j).exists() != c.right(i, j).exists()));
  }
  BOOST_TEST(long_ones == 4);
  check_invariants(m);
}

BOOST_AUTO_TEST_CASE(invariants_on_generated_meshes_and_pieces) {
  for (const Polygon_soup& s : {make_l_shape(0), make_l_shape(1), make_stair(1), make_voxel_ring(1), make_voxel_cross(0)})
    check_invariants(make_quad_mesh(s));
  std::mt19937 rng(3);
  for (int k = 0; k < 30; ++k) check_invariants(make_quad_mesh(make_polyomino(random_polyomino(rng, 10 + k % 12, 8), 1 + k % 2)));
  const Polygon_soup ring = make_voxel_ring(1);
  Quad_mesh full = make_quad_mesh(ring);
  for (index_t f0 = 0; f0 < full.topology.num_faces(); f0 += 17) {
    Polygon_soup piece = sub_soup(ring, grow_faces(full, f0, 40));
    if (check_quad_mesh(piece).valid) check_invariants(make_quad_mesh(piece));
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
