// Validation (issue "Foundation", item 3) on bad inputs, real meshes and all three
// mesh types.
#include "common/bad_inputs.h"
#include "common/mesh_types.h"

#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <boost/test/unit_test.hpp>

#include <string>

using namespace quadpart;
using namespace quadpart_test;

namespace {
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

void expect_invalid(const Polygon_soup& soup, Input_problem p, const std::string& names) {
  Quad_mesh_report r = check_quad_mesh(soup);
  BOOST_TEST(!r.valid);
  BOOST_TEST(static_cast<int>(r.problem) == static_cast<int>(p));
  BOOST_TEST(contains(r.message, names), "message '" << r.message << "' should name '" << names << "'");
  BOOST_CHECK_THROW(require_quad_mesh(soup), Invalid_input);
  try {
    make_quad_mesh(soup);
    BOOST_FAIL("make_quad_mesh accepted an invalid soup");
  } catch (const Invalid_input& e) {
    BOOST_TEST(contains(e.what(), names));
  }
}

void expect_same_counts(const Quad_mesh_report& a, const Quad_mesh_report& b) {
  BOOST_TEST(a.valid == b.valid);
  BOOST_TEST(a.vertices == b.vertices);
  BOOST_TEST(a.faces == b.faces);
  BOOST_TEST(a.edges == b.edges);
  BOOST_TEST(a.boundary_loops == b.boundary_loops);
  BOOST_TEST(a.components == b.components);
  BOOST_TEST(a.genus == b.genus);
  BOOST_TEST(a.extraordinary_vertices == b.extraordinary_vertices);
  BOOST_TEST((a.extraordinary_valence_histogram == b.extraordinary_valence_histogram));
  BOOST_TEST((a.interior_valence_histogram == b.interior_valence_histogram));
  BOOST_TEST((a.boundary_valence_histogram == b.boundary_valence_histogram));
}
} // namespace

BOOST_AUTO_TEST_SUITE(mesh)
BOOST_AUTO_TEST_SUITE(validation)

BOOST_AUTO_TEST_CASE(valid_grid) {
  Quad_mesh_report r = check_quad_mesh(two_quads());
  BOOST_TEST(r.valid);
  BOOST_TEST(r.message.empty());
  BOOST_TEST(r.edges == 7u);
  BOOST_TEST(r.boundary_loops == 1u);
  BOOST_TEST(r.boundary_edges == 6u);
  BOOST_TEST(r.euler_characteristic == 1);
  BOOST_TEST(r.genus == 0);
  BOOST_TEST(r.extraordinary_vertices == 0u);  // boundary valences 2 and 3 only
  BOOST_TEST(r.boundary_valence_histogram.at(2) == 4u);
  BOOST_TEST(r.boundary_valence_histogram.at(3) == 2u);
}

BOOST_AUTO_TEST_CASE(triangle_names_the_face) {
  expect_invalid(with_triangle(), Input_problem::non_quad_face, "face 2");
  BOOST_TEST(!check_quad_mesh(with_triangle()).pure_quad);
}

BOOST_AUTO_TEST_CASE(non_manifold_edge_names_the_edge) {
  expect_invalid(non_manifold_edge(), Input_problem::non_manifold_edge, "edge (0, 1)");
  BOOST_TEST(!check_quad_mesh(non_manifold_edge()).edge_manifold);
}

BOOST_AUTO_TEST_CASE(moebius_strip_is_non_orientable) {
  Quad_mesh_report r = check_quad_mesh(moebius_strip());
  BOOST_TEST(r.edge_manifold);
  BOOST_TEST(!r.orientable);
  expect_invalid(moebius_strip(), Input_problem::non_orientable, "not orientable");
}

BOOST_AUTO_TEST_CASE(inconsistent_orientation_is_not_repaired) {
  Quad_mesh_report r = check_quad_mesh(flipped_face());
  BOOST_TEST(r.orientable);
  BOOST_TEST(!r.consistently_oriented);
  expect_invalid(flipped_face(), Input_problem::inconsistent_orientation, "edge (1, 4)");
}

BOOST_AUTO_TEST_CASE(non_manifold_vertex_names_the_vertex) {
  expect_invalid(bowtie_vertex(), Input_problem::non_manifold_vertex, "vertex 0");
}

BOOST_AUTO_TEST_CASE(nan_coordinate_names_the_vertex) {
  expect_invalid(with_nan(), Input_problem::non_finite_coordinate, "vertex 4");
}

BOOST_AUTO_TEST_CASE(repeated_vertex_names_the_face) {
  expect_invalid(repeated_vertex(), Input_problem::repeated_vertex, "face 1");
}

BOOST_AUTO_TEST_CASE(bad_index_names_the_face) {
  Polygon_soup s = two_quads();
  s.polygons[1][2] = 17;
  expect_invalid(s, Input_problem::bad_vertex_index, "face 1");
}

BOOST_AUTO_TEST_CASE(empty_soup) {
  expect_invalid(Polygon_soup{}, Input_problem::empty, "empty");
}

BOOST_AUTO_TEST_CASE(zero_area_faces_are_reported_not_rejected) {
  Quad_mesh_report r = check_quad_mesh(zero_area());
  BOOST_TEST(r.valid);
  BOOST_TEST(r.degenerate_faces == 1u);
  BOOST_TEST(r.degenerate_face_list.at(0) == 1);
}

BOOST_AUTO_TEST_CASE(structured_torus_is_flagged) {
  Quad_mesh_report r = check_quad_mesh(make_structured_torus(12, 8));
  BOOST_TEST(r.valid);  // a valid input: layout completion cuts it into disks
  BOOST_TEST(r.structured_tori == 1u);
  BOOST_TEST(r.genus == 1);
  BOOST_TEST(r.extraordinary_vertices == 0u);
}

BOOST_AUTO_TEST_CASE(several_components_are_valid) {
  Quad_mesh_report r = check_quad_mesh(make_two_boxes(3));
  BOOST_TEST(r.valid);
  BOOST_TEST(r.components == 2u);
  BOOST_TEST(r.genus == 0);
  BOOST_TEST(r.extraordinary_vertices == 16u);
  Quad_mesh m = make_quad_mesh(make_two_boxes(3));
  BOOST_TEST(m.topology.num_components() == 2);
  BOOST_TEST(m.topology.face_component(0) == 0);
  BOOST_TEST(m.topology.face_component(m.topology.num_faces() - 1) == 1);
}

BOOST_AUTO_TEST_CASE(every_real_mesh_matches_its_readme) {
  for (const Real_mesh& rm : real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Quad_mesh_report r = check_quad_mesh(read_real_mesh(rm.file));
      BOOST_TEST(r.valid);
      BOOST_TEST(r.pure_quad);
      BOOST_TEST(r.vertices == rm.vertices);
      BOOST_TEST(r.faces == rm.faces);
      BOOST_TEST(r.extraordinary_vertices == rm.extraordinary_vertices);
      BOOST_TEST(r.boundary_loops == rm.boundary_loops);
      BOOST_TEST(r.genus == rm.genus);
      BOOST_TEST(r.components == 1u);
    }
  }
}

BOOST_AUTO_TEST_CASE(neptune_histogram) {
  Quad_mesh_report r = check_quad_mesh(read_real_mesh("neptune.obj"));
  std::map<int, std::size_t> expected = {{2, 9}, {3, 161}, {5, 151}, {6, 15}, {7, 3}, {9, 1}};
  BOOST_TEST((r.extraordinary_valence_histogram == expected));
  BOOST_TEST(r.boundary_extraordinary_vertices == 4u);
  BOOST_TEST(r.extraordinary_vertices == 344u);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(mesh_types)

BOOST_AUTO_TEST_CASE_TEMPLATE(reports_agree_with_the_soup, Mesh, Mesh_types) {
  for (const std::string file : {"fandisk_pmp.off", "halftunnel.off", "botijo_miq.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Polygon_soup soup = read_real_mesh(file);
      Mesh m;
      soup_to_face_graph(soup, m);
      expect_same_counts(check_quad_mesh(m), check_quad_mesh(soup));
    }
  }
  Polygon_soup box = make_subdivided_box(4);
  Mesh m;
  soup_to_face_graph(box, m);
  expect_same_counts(check_quad_mesh(m), check_quad_mesh(box));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(points_keep_double_precision, Mesh, Mesh_types) {
  Polygon_soup s = two_quads();
  s.points[4] = {1.0000000000000002, 1.0 / 3.0, 1e-300};
  Mesh m;
  auto ig = soup_to_face_graph(s, m);
  auto back = face_graph_to_soup(m);
  BOOST_TEST(back.soup.points.size() == s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i) BOOST_TEST((back.soup.points[i] == s.points[i]));
  BOOST_TEST(ig.faces.size() == 2u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(topology_is_the_same_for_every_mesh_type, Mesh, Mesh_types) {
  Polygon_soup soup = read_real_mesh("fandisk_qex.obj");
  Quad_mesh direct = make_quad_mesh(soup);
  Mesh m;
  soup_to_face_graph(soup, m);
  Indexed_quad_mesh<Mesh> im = make_quad_mesh(m);
  const Quad_topology &a = direct.topology, &b = im.mesh.topology;
  BOOST_REQUIRE(a.num_halfedges() == b.num_halfedges());
  BOOST_REQUIRE(a.num_edges() == b.num_edges());
  bool same = true;
  for (index_t h = 0; h < a.num_halfedges(); ++h)
    same = same && a.origin(h) == b.origin(h) && a.twin(h) == b.twin(h) && a.edge(h) == b.edge(h) &&
           a.straight(h) == b.straight(h);
  BOOST_TEST(same);
  // Topology halfedges map to FaceGraph halfedges with the same end vertices.
  bool mapped = true;
  for (index_t h = 0; h < b.num_halfedges(); ++h) {
    auto hd = im.halfedges[h];
    mapped = mapped && im.vertices[b.origin(h)] == source(hd, m) && im.vertices[b.target(h)] == target(hd, m);
  }
  BOOST_TEST(mapped);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
