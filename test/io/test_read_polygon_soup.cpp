// Reading files: order and orientation kept, typed errors with the path.
#include "common/mesh_types.h"

#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/io/write_patch_layout.h>
#include <quadpart/io/write_polygon_soup.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace quadpart;
using namespace quadpart_test;

namespace {
std::string write_text(const std::string& name, const std::string& text) {
  std::string path = output_dir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}
bool throws_naming(const std::string& path, const std::string& part) {
  try {
    read_polygon_soup(path);
  } catch (const Invalid_input& e) {
    return std::string(e.what()).find(part) != std::string::npos;
  }
  return false;
}
} // namespace

BOOST_AUTO_TEST_SUITE(io)

BOOST_AUTO_TEST_CASE(missing_empty_and_unreadable_files) {
  BOOST_TEST(throws_naming(output_dir() + "/does_not_exist.off", "does_not_exist.off"));
  BOOST_TEST(throws_naming(write_text("empty.off", ""), "empty.off"));
  BOOST_TEST(throws_naming(write_text("garbage.off", "this is not a mesh\n"), "garbage.off"));
  BOOST_TEST(throws_naming(write_text("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "nofaces.off"));
  BOOST_TEST(throws_naming(write_text("mesh.stl", "solid x\nendsolid x\n"), "mesh.stl"));
}

BOOST_AUTO_TEST_CASE(non_finite_coordinates_in_files_name_the_vertex) {
  BOOST_TEST(throws_naming(write_text("nan.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 nan 0\n0 1 0\n4 0 1 2 3\n"), "vertex 2"));
  BOOST_TEST(throws_naming(write_text("inf.obj", "v 0 0 0\nv 1 0 inf\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"), "vertex 1"));
  BOOST_TEST(throws_naming(write_text("nan.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\n"
                                                 "property double y\nproperty double z\nelement face 1\n"
                                                 "property list uchar int vertex_indices\nend_header\n"
                                                 "0 0 0\n1 0 0\n1 1 0\nnan 1 0\n4 0 1 2 3\n"),
                           "vertex 3"));
}

BOOST_AUTO_TEST_CASE(triangle_in_a_file_names_the_face) {
  std::string path = write_text("triangle.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n4 0 1 2 3\n3 1 4 2\n");
  // Refused while reading (quads only by default), naming the face, its line and the option.
  BOOST_TEST(throws_naming(path, "line 9: face 1 has 3 vertices"));
  BOOST_TEST(throws_naming(path, "refine=linear"));
  // Read as polygons, the check names it.
  Read_options polygons;
  polygons.allow_polygons = true;
  Quad_mesh_report r = check_quad_mesh(read_polygon_soup(path, polygons));
  BOOST_TEST(!r.valid);
  BOOST_TEST(r.message.find("face 1") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(order_and_orientation_are_kept) {
  Polygon_soup box = make_subdivided_box(2);
  for (const std::string ext : {"off", "obj", "ply"}) {
    BOOST_TEST_CONTEXT(ext) {
      std::string path = output_dir() + "/order." + ext;
      if (ext == "off") {
        write_off(path, box);
      } else if (ext == "obj") {
        std::ofstream out(path);
        out.precision(17);
        for (const Vec3& p : box.points) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
        for (const auto& f : box.polygons) out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << ' ' << f[3] + 1 << '\n';
      } else {
        write_patches_ply(path, make_quad_mesh(box), std::vector<index_t>(box.polygons.size(), 0));
      }
      Polygon_soup back = read_polygon_soup(path);
      BOOST_REQUIRE(back.points.size() == box.points.size());
      BOOST_REQUIRE(back.polygons.size() == box.polygons.size());
      bool same = true;
      for (std::size_t i = 0; i < box.points.size(); ++i) same = same && back.points[i] == box.points[i];
      if (ext != "ply") {  // the PLY writer starts faces at their smallest vertex
        for (std::size_t f = 0; f < box.polygons.size(); ++f) same = same && back.polygons[f] == box.polygons[f];
      }
      BOOST_TEST(same);
    }
  }
}

BOOST_AUTO_TEST_CASE(writes_are_atomic) {
  // A writer that fails half-way leaves neither the target nor a temporary file.
  std::string path = output_dir() + "/atomic.txt";
  std::remove(path.c_str());
  BOOST_CHECK_THROW(internal::write_file_atomically(path, [](std::ostream& out) {
                      out << "half";
                      throw Error("interrupted");
                    }),
                    Error);
  std::ifstream in(path);
  BOOST_TEST(!in.good());
  for (const auto& entry : std::filesystem::directory_iterator(output_dir()))
    BOOST_TEST(entry.path().filename().string().rfind("atomic.txt.tmp", 0) != 0u);
}

BOOST_AUTO_TEST_CASE(edge_polylines_chain_between_junctions) {
  // The 12 cube edges of a subdivided box, each k mesh edges long, end at the corners.
  const int k = 3;
  Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
  std::vector<double> theta = dihedral_angles(m);
  std::vector<std::uint8_t> flag(m.topology.num_edges());
  for (index_t e = 0; e < m.topology.num_edges(); ++e) flag[e] = theta[e] > 45 ? 1 : 0;
  auto chains = edge_polylines(m.topology, flag);
  BOOST_TEST(chains.size() == 12u);
  for (const auto& c : chains) {
    BOOST_TEST(c.size() == static_cast<std::size_t>(k + 1));
    BOOST_TEST(m.topology.is_extraordinary(c.front()));
    BOOST_TEST(m.topology.is_extraordinary(c.back()));
  }
  // A closed loop without junctions: the boundary of an open grid, one chain.
  Quad_mesh g = make_quad_mesh(make_open_grid(3, 2));
  std::vector<std::uint8_t> b(g.topology.num_edges());
  for (index_t e = 0; e < g.topology.num_edges(); ++e) b[e] = g.topology.is_boundary_edge(e);
  auto loop = edge_polylines(g.topology, b);
  BOOST_TEST(loop.size() == 1u);
  BOOST_TEST(loop[0].size() == 11u);  // 10 edges, closed
  BOOST_TEST(loop[0].front() == loop[0].back());
}

BOOST_AUTO_TEST_SUITE_END()
