// Quad-dominant input (mesh/refine_polygon_soup.h, mesh/make_quad_dominant_mesh.h): the
// generator makes triangles and planar hexagons; linear refinement gives a valid quad
// mesh on the same surface with the same creases; one Catmull-Clark step gives a valid
// quad mesh, reproduces a regular planar grid, keeps boundary corners and smooths a
// box; triangle meshes and non-manifold edges are refused naming the problem.
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_dominant_mesh.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/refine_polygon_soup.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace quadpart;

namespace {

std::map<std::size_t, std::size_t> face_sizes(const Polygon_soup& s) {
  std::map<std::size_t, std::size_t> h;
  for (const auto& p : s.polygons) ++h[p.size()];
  return h;
}

std::size_t count_edges(const Polygon_soup& s) {
  std::set<std::pair<index_t, index_t>> e;
  for (const auto& p : s.polygons)
    for (std::size_t k = 0; k < p.size(); ++k)
      e.insert({std::min(p[k], p[(k + 1) % p.size()]), std::max(p[k], p[(k + 1) % p.size()])});
  return e.size();
}

std::size_t creases(const Polygon_soup& quads, double angle = 45) {
  const Quad_mesh m = make_quad_mesh(quads);
  const std::vector<double> theta = dihedral_angles(m);
  return static_cast<std::size_t>(std::count_if(theta.begin(), theta.end(), [&](double t) { return t > angle; }));
}

//! The generated quad-dominant meshes: a box, an open grid, an L-shaped block.
std::vector<std::pair<Polygon_soup, Polygon_soup>> quad_and_dominant() {
  std::vector<std::pair<Polygon_soup, Polygon_soup>> out;
  for (const Polygon_soup& q : {make_subdivided_box(6), make_open_grid(9, 7), make_l_shape(0)})
    out.emplace_back(q, make_quad_dominant_mesh(q));
  return out;
}

} // namespace

BOOST_AUTO_TEST_SUITE(mesh)
BOOST_AUTO_TEST_SUITE(quad_dominant_input)

BOOST_AUTO_TEST_CASE(generator_makes_triangles_and_planar_hexagons) {
  for (const auto& qd : quad_and_dominant()) {
    const Polygon_soup& d = qd.second;
    const auto h = face_sizes(d);
    BOOST_TEST(h.count(3) == 1u);
    BOOST_TEST(h.count(6) == 1u);
    BOOST_TEST(h.at(3) > 0u);
    BOOST_TEST(h.at(6) > 0u);
    BOOST_TEST((h.size() == 3u));  // triangles, quads, hexagons only
    BOOST_TEST(2 * count_non_quad_faces(d) < d.polygons.size());
    // Triangles come in pairs, a hexagon replaces two quads: the area is the same.
    BOOST_TEST(h.at(4) + h.at(3) / 2 + 2 * h.at(6) == qd.first.polygons.size());
    BOOST_TEST(count_edges(d) == count_edges(qd.first) + h.at(3) / 2 - h.at(6));
    const Quad_mesh_report r = check_quad_mesh(d);
    BOOST_TEST(!r.valid);
    BOOST_TEST((r.problem == Input_problem::non_quad_face));
  }
}

BOOST_AUTO_TEST_CASE(linear_keeps_the_surface_and_its_creases) {
  for (const auto& qd : quad_and_dominant()) {
    const Polygon_soup& q = qd.first;
    const Polygon_soup& d = qd.second;
    const Refined_polygon_soup r = refine_polygon_soup(d, Refinement::linear);
    std::size_t corners = 0;
    for (const auto& p : d.polygons) corners += p.size();
    BOOST_TEST(r.soup.polygons.size() == corners);
    BOOST_TEST(r.soup.points.size() == d.points.size() + count_edges(d) + d.polygons.size());
    BOOST_TEST(r.input_face.size() == r.soup.polygons.size());
    const Quad_mesh_report rep = check_quad_mesh(r.soup);
    BOOST_TEST(rep.valid, rep.message);
    BOOST_TEST(rep.genus == check_quad_mesh(q).genus);
    BOOST_TEST(rep.boundary_loops == check_quad_mesh(q).boundary_loops);
    // Input vertices are kept; every refined face starts at a corner of its input face
    // and its face point is that face's centroid.
    for (std::size_t v = 0; v < d.points.size(); ++v) BOOST_TEST((r.soup.points[v] == d.points[v]));
    for (std::size_t f = 0; f < r.soup.polygons.size(); ++f) {
      const auto& in = d.polygons[r.input_face[f]];
      BOOST_TEST((std::find(in.begin(), in.end(), r.soup.polygons[f][0]) != in.end()));
      Vec3 c{0, 0, 0};
      for (index_t v : in) c += d.points[v];
      c *= 1.0 / in.size();
      BOOST_TEST(norm(r.soup.points[r.soup.polygons[f][2]] - c) < 1e-12);
    }
    // The same creases: every 90-degree edge of the quad mesh is now two edges.
    BOOST_TEST(creases(r.soup) == 2 * creases(q));
    // And every point lies on the input's surface (planar faces: in their plane).
    for (std::size_t f = 0; f < r.soup.polygons.size(); ++f) {
      const auto& in = d.polygons[r.input_face[f]];
      const Vec3 n = cross(d.points[in[1]] - d.points[in[0]], d.points[in[2]] - d.points[in[0]]);
      for (index_t v : r.soup.polygons[f])
        BOOST_TEST(std::abs(dot(r.soup.points[v] - d.points[in[0]], n)) <= 1e-12 * norm(n));
    }
  }
}

BOOST_AUTO_TEST_CASE(catmull_clark_is_one_smoothing_step) {
  // A regular planar grid is its own limit: Catmull-Clark equals linear refinement
  // there (straight boundaries, kept corners).
  const Polygon_soup grid = make_open_grid(5, 4);
  const Refined_polygon_soup cc = refine_polygon_soup(grid, Refinement::catmull_clark);
  const Refined_polygon_soup lin = refine_polygon_soup(grid, Refinement::linear);
  BOOST_TEST_REQUIRE(cc.soup.points.size() == lin.soup.points.size());
  BOOST_TEST((cc.soup.polygons == lin.soup.polygons));
  for (std::size_t v = 0; v < cc.soup.points.size(); ++v) BOOST_TEST(norm(cc.soup.points[v] - lin.soup.points[v]) < 1e-12);
  // On quad-dominant meshes: a valid quad mesh, the corners of a box pulled inwards,
  // the result deterministic.
  for (const auto& qd : quad_and_dominant()) {
    const Refined_polygon_soup r = refine_polygon_soup(qd.second, Refinement::catmull_clark);
    const Quad_mesh_report rep = check_quad_mesh(r.soup);
    BOOST_TEST(rep.valid, rep.message);
    BOOST_TEST((refine_polygon_soup(qd.second, Refinement::catmull_clark).soup.points == r.soup.points));
  }
  const Polygon_soup box = make_subdivided_box(4);
  const Refined_polygon_soup b = refine_polygon_soup(box, Refinement::catmull_clark);
  // Corner (0.5, 0.5, 0.5) of the unit box, valence 3, moves towards the centre.
  for (std::size_t v = 0; v < box.points.size(); ++v)
    if (std::abs(box.points[v].x) == 0.5 && std::abs(box.points[v].y) == 0.5 && std::abs(box.points[v].z) == 0.5)
      BOOST_TEST(norm(b.soup.points[v]) < norm(box.points[v]) - 0.01);
  BOOST_TEST(creases(b.soup) < 2 * creases(box));  // smoothed, not kept
}

BOOST_AUTO_TEST_CASE(none_is_the_identity) {
  const Polygon_soup d = make_quad_dominant_mesh(make_subdivided_box(3));
  const Refined_polygon_soup r = refine_polygon_soup(d, Refinement::none);
  BOOST_TEST((r.soup.polygons == d.polygons));
  for (std::size_t f = 0; f < r.input_face.size(); ++f) BOOST_TEST(r.input_face[f] == static_cast<index_t>(f));
  BOOST_CHECK_THROW(refinement_from_string("loop"), Invalid_parameter);
  BOOST_TEST((refinement_from_string("catmull_clark") == Refinement::catmull_clark));
}

BOOST_AUTO_TEST_CASE(triangle_meshes_and_bad_faces_are_refused) {
  // Every quad of a box split into two triangles: refused, pointing to a quad remesher.
  Polygon_soup tri = make_subdivided_box(3);
  std::vector<std::vector<index_t>> faces;
  for (const auto& p : tri.polygons) faces.push_back({p[0], p[1], p[2]}), faces.push_back({p[0], p[2], p[3]});
  tri.polygons = faces;
  for (Refinement mode : {Refinement::linear, Refinement::catmull_clark}) {
    try {
      refine_polygon_soup(tri, mode);
      BOOST_FAIL("a triangle mesh was refined");
    } catch (const Invalid_input& e) {
      BOOST_TEST(std::string(e.what()).find("quad remesher") != std::string::npos, e.what());
    }
  }
  // Exactly half not quads is still refined: a quad and a triangle.
  Polygon_soup half;
  half.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0.5, 0}};
  half.polygons = {{0, 1, 2, 3}, {1, 4, 2}};
  const Refined_polygon_soup h = refine_polygon_soup(half, Refinement::linear);
  BOOST_TEST(h.soup.polygons.size() == 7u);
  BOOST_TEST(check_quad_mesh(h.soup).valid, check_quad_mesh(h.soup).message);
  // A face with a repeated corner, and an edge of three faces, are named.
  Polygon_soup bad = make_open_grid(2, 2);
  bad.polygons[1][2] = bad.polygons[1][0];
  try {
    refine_polygon_soup(bad, Refinement::linear);
    BOOST_FAIL("a repeated corner was accepted");
  } catch (const Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find("face 1") != std::string::npos, e.what());
  }
  Polygon_soup fin = make_open_grid(2, 1);
  fin.points.push_back({0.5, 0.5, 1});
  fin.points.push_back({0.5, 0.5, 2});
  const index_t a = fin.polygons[0][1], b = fin.polygons[0][2];
  fin.polygons.push_back({b, a, static_cast<index_t>(fin.points.size() - 2), static_cast<index_t>(fin.points.size() - 1)});
  try {
    refine_polygon_soup(fin, Refinement::catmull_clark);
    BOOST_FAIL("a non-manifold edge was accepted");
  } catch (const Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find("non-manifold edge") != std::string::npos, e.what());
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
