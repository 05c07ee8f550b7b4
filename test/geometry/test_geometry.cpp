// Face normals, dihedral angles and non-flatness (thesis 3.4.1, 4.1).
#include "common/bad_inputs.h"
#include "common/mesh_types.h"

#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/geometry/face_nonflatness.h>
#include <quadpart/geometry/face_normals.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>

using namespace quadpart;
using namespace quadpart_test;

BOOST_AUTO_TEST_SUITE(geometry)

BOOST_AUTO_TEST_CASE(box_normals_point_outwards) {
  Quad_mesh m = make_quad_mesh(make_subdivided_box(3));
  std::vector<Vec3> n = face_normals(m);
  Vec3 centre(0, 0, 0);  // make_subdivided_box is centred at the origin
  for (index_t f = 0; f < m.topology.num_faces(); ++f) {
    Vec3 c;
    for (int k = 0; k < 4; ++k) c += m.point(m.topology.face_vertex(f, k)) * 0.25;
    BOOST_TEST(std::abs(norm(n[f]) - 1.0) < 1e-12);
    BOOST_TEST(dot(n[f], c - centre) > 0);
    // axis-aligned: one component is +-1
    BOOST_TEST(std::abs(std::abs(n[f].x) + std::abs(n[f].y) + std::abs(n[f].z) - 1.0) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(box_dihedral_angles_are_0_or_90) {
  for (int k = 1; k <= 4; ++k) {
    Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
    std::vector<double> theta = dihedral_angles(m);
    int right = 0, flat = 0;
    for (double a : theta) {
      if (std::abs(a - 90.0) < 1e-9) ++right;
      else if (std::abs(a) < 1e-9) ++flat;
    }
    BOOST_TEST(right == 12 * k);  // the cube's 12 edges, k mesh edges each
    BOOST_TEST(flat + right == m.topology.num_edges());
  }
}

BOOST_AUTO_TEST_CASE(box_nonflatness) {
  const int k = 5;
  Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
  std::vector<double> F = face_nonflatness(m);
  int zero = 0, sqrt2 = 0;
  for (double x : F) {
    if (std::abs(x) < 1e-12) ++zero;
    else if (std::abs(x - std::sqrt(2.0)) < 1e-12) ++sqrt2;
  }
  BOOST_TEST(zero == 6 * (k - 2) * (k - 2));  // faces touching no cube edge
  BOOST_TEST(zero + sqrt2 == m.topology.num_faces());
}

BOOST_AUTO_TEST_CASE(boundary_edges_and_degenerate_faces_get_zero) {
  Quad_mesh grid = make_quad_mesh(make_open_grid(3, 3));
  for (double a : dihedral_angles(grid)) BOOST_TEST(a == 0.0);
  Quad_mesh z = make_quad_mesh(zero_area());
  std::vector<Vec3> n = face_normals(z);
  BOOST_TEST((n[1] == Vec3()));  // undefined normal
  BOOST_TEST(norm(n[0]) == 1.0);
  for (double a : dihedral_angles(z)) BOOST_TEST(a == 0.0);
  for (double x : face_nonflatness(z)) BOOST_TEST(x == 0.0);
}

BOOST_AUTO_TEST_CASE(normal_modes_agree_on_planar_quads_and_differ_on_warped_ones) {
  Polygon_soup s;
  s.points = {{0, 0, 0}, {2, 0, 0.5}, {1, 1, 0}, {0, 1.5, 0.9}};  // warped, asymmetric
  s.polygons = {{0, 1, 2, 3}};
  Quad_mesh m = make_quad_mesh(s);
  Vec3 a = face_normals(m, Face_normal_mode::diagonals)[0];
  Vec3 b = face_normals(m, Face_normal_mode::one_diagonal_split)[0];
  BOOST_TEST(std::abs(norm(a) - 1) < 1e-12);
  BOOST_TEST(std::abs(norm(b) - 1) < 1e-12);
  BOOST_TEST(norm(a - b) > 1e-3);
  Quad_mesh flat = make_quad_mesh(two_quads());
  BOOST_TEST(norm(face_normals(flat, Face_normal_mode::diagonals)[0] -
                  face_normals(flat, Face_normal_mode::one_diagonal_split)[0]) < 1e-15);
}

BOOST_AUTO_TEST_CASE(dihedral_angle_of_a_fold) {
  // Two unit quads folded by 60 degrees along their shared edge.
  Polygon_soup s = two_quads();
  double c = std::cos(M_PI / 3), d = std::sin(M_PI / 3);
  s.points[2] = {1 + c, 0, d};
  s.points[5] = {1 + c, 1, d};
  Quad_mesh m = make_quad_mesh(s);
  std::vector<double> theta = dihedral_angles(m);
  double maxa = 0;
  for (double a : theta) maxa = std::max(maxa, a);
  BOOST_TEST(std::abs(maxa - 60.0) < 1e-9);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(property_maps_on_every_mesh_type, Mesh, Mesh_types) {
  Polygon_soup soup = read_real_mesh("fandisk_pmp.off");
  Quad_mesh direct = make_quad_mesh(soup);
  std::vector<double> theta = dihedral_angles(direct);
  std::vector<double> F = face_nonflatness(direct);
  Mesh m;
  soup_to_face_graph(soup, m);
  using Traits = boost::graph_traits<Mesh>;
  std::map<typename Traits::edge_descriptor, double> angle;
  std::map<typename Traits::face_descriptor, double> nonflat;
  std::map<typename Traits::face_descriptor, Kernel::Vector_3> normal;
  compute_dihedral_angles(m, boost::make_assoc_property_map(angle));
  compute_face_nonflatness(m, boost::make_assoc_property_map(nonflat));
  compute_face_normals(m, boost::make_assoc_property_map(normal));
  Indexed_quad_mesh<Mesh> im = make_quad_mesh(m);
  bool same = true;
  for (index_t e = 0; e < direct.topology.num_edges(); ++e) same = same && angle.at(im.edge(e, m)) == theta[e];
  for (index_t f = 0; f < direct.topology.num_faces(); ++f) same = same && nonflat.at(im.faces[f]) == F[f];
  BOOST_TEST(same);
  BOOST_TEST(normal.size() == soup.polygons.size());
  // fandisk: 16% of the edges are sharper than 60 degrees (shared/meshes/README.md)
  int sharp = 0;
  for (double a : theta) sharp += a > 60 ? 1 : 0;
  BOOST_TEST(std::round(100.0 * sharp / theta.size()) == 16.0);
}

BOOST_AUTO_TEST_SUITE_END()
