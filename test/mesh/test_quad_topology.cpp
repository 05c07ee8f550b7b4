// The index-based quad topology: halfedge tables and the "straight on" continuation.
#include "common/bad_inputs.h"
#include "common/mesh_types.h"

#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <boost/test/unit_test.hpp>

using namespace quadpart;
using namespace quadpart_test;

namespace {
// Checks every table invariant on a validated mesh.
void check_topology_invariants(const Quad_mesh& m) {
  const Quad_topology& t = m.topology;
  int bad = 0;
  for (index_t h = 0; h < t.num_halfedges(); ++h) {
    if (t.twin(t.twin(h)) != h) ++bad;
    if (t.origin(t.twin(h)) != t.target(h)) ++bad;
    if (t.prev(t.next(h)) != h || t.next(t.prev(h)) != h) ++bad;
    if (t.target(h) != t.origin(t.next(h))) ++bad;
    if (t.edge(h) != t.edge(t.twin(h))) ++bad;
    if (t.is_boundary_halfedge(h) && t.is_boundary_halfedge(t.twin(h))) ++bad;
    if (t.rotate_cw(t.rotate_ccw(h)) != h) ++bad;
    index_t s = t.straight(h);
    if (s != null_index) {
      if (t.origin(s) != t.target(h)) ++bad;
      if (t.straight(t.twin(s)) != t.twin(h)) ++bad;  // reversible
      if (t.face(s) == t.face(h) && t.face(s) != null_index) ++bad;  // no turn inside a face
    }
  }
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (t.is_isolated(v)) continue;
    int n = 0;
    index_t o0 = t.vertex_halfedge(v), o = o0;
    do { ++n; if (t.origin(o) != v) ++bad; o = t.rotate_ccw(o); } while (o != o0 && n < 1000);
    if (n != t.valence(v)) ++bad;
    if (!t.is_boundary_vertex(v) && t.valence(v) == 4) {
      // Opposite outgoing halfedges around a regular vertex share no face.
      index_t o2 = t.rotate_ccw(t.rotate_ccw(o0));
      if (t.straight(t.twin(o0)) != o2) ++bad;
    }
  }
  for (index_t e = 0; e < t.num_edges(); ++e)
    if (t.edge(t.edge_halfedge(e)) != e) ++bad;
  BOOST_TEST(bad == 0);
}
} // namespace

BOOST_AUTO_TEST_SUITE(mesh)
BOOST_AUTO_TEST_SUITE(topology)

BOOST_AUTO_TEST_CASE(invariants_on_generated_and_real_meshes) {
  check_topology_invariants(make_quad_mesh(make_subdivided_box(3)));
  check_topology_invariants(make_quad_mesh(make_open_grid(4, 3)));
  check_topology_invariants(make_quad_mesh(make_structured_torus(8, 6)));
  for (const Real_mesh& rm : real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) { check_topology_invariants(make_quad_mesh(read_real_mesh(rm.file))); }
  }
}

BOOST_AUTO_TEST_CASE(straight_on_walks_grid_lines) {
  // A 4x3 open grid: vertex (i, j) = j * 5 + i. Walking +x from (0,1) reaches (4,1).
  Quad_mesh m = make_quad_mesh(make_open_grid(4, 3));
  const Quad_topology& t = m.topology;
  auto vid = [](int i, int j) { return j * 5 + i; };
  index_t h = null_index;
  for (index_t g = 0; g < t.num_halfedges(); ++g)
    if (t.origin(g) == vid(0, 1) && t.target(g) == vid(1, 1)) h = g;
  BOOST_REQUIRE(h != null_index);
  int steps = 1;
  while (t.straight(h) != null_index) { h = t.straight(h); ++steps; }
  BOOST_TEST(t.target(h) == vid(4, 1));  // stops on the boundary
  BOOST_TEST(steps == 4);
  // Along the boundary, straight on continues through the valence-3 vertices.
  for (index_t g = 0; g < t.num_halfedges(); ++g)
    if (t.origin(g) == vid(0, 0) && t.target(g) == vid(1, 0)) h = g;
  steps = 1;
  while (t.straight(h) != null_index) { h = t.straight(h); ++steps; }
  BOOST_TEST(t.target(h) == vid(4, 0));  // the corner (valence 2) ends the walk
  BOOST_TEST(steps == 4);
}

BOOST_AUTO_TEST_CASE(turns_follow_the_face_orientation) {
  // In the plane z = 0 with faces counter-clockwise seen from +z, walking +x
  // through an interior vertex, right is -y and left is +y.
  Quad_mesh m = make_quad_mesh(make_open_grid(4, 4));
  const Quad_topology& t = m.topology;
  auto vid = [](int i, int j) { return j * 5 + i; };
  index_t h = null_index;
  for (index_t g = 0; g < t.num_halfedges(); ++g)
    if (t.origin(g) == vid(1, 2) && t.target(g) == vid(2, 2)) h = g;
  BOOST_REQUIRE(h != null_index);
  BOOST_TEST(t.target(t.straight(h)) == vid(3, 2));
  BOOST_TEST(t.target(t.turn_right(h)) == vid(2, 1));
  BOOST_TEST(t.target(t.turn_left(h)) == vid(2, 3));
}

BOOST_AUTO_TEST_CASE(numbering_follows_the_input_order) {
  Quad_mesh m = make_quad_mesh(two_quads());
  const Quad_topology& t = m.topology;
  BOOST_TEST(t.num_faces() == 2);
  BOOST_TEST(t.num_edges() == 7);
  BOOST_TEST(t.num_halfedges() == 14);
  BOOST_TEST(t.face_vertex(0, 0) == 0);
  BOOST_TEST(t.face_vertex(1, 0) == 1);
  BOOST_TEST(t.edge_vertex(0, 0) == 0);
  BOOST_TEST(t.edge_vertex(0, 1) == 1);
  BOOST_TEST(t.valence(1) == 3);
  BOOST_TEST(t.is_boundary_vertex(1));
  BOOST_TEST(!t.is_extraordinary(1));
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
