// Layout writers: patches.ply (binary and ASCII) read back by a reader of its own, its
// colours a proper colouring of the patch adjacency graph; layout.obj with only the
// vertices its polylines use.
#include "common/mesh_types.h"

#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/io/write_patch_layout.h>
#include <quadpart/layout/colour_patches.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/structure/base_complex.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace quadpart;
using namespace quadpart_test;

namespace {

// What patches.ply holds, read without the library's readers.
struct Ply_faces {
  std::string format;
  std::vector<Vec3> points;
  std::vector<std::array<index_t, 4>> faces;
  std::vector<std::array<int, 3>> colours;
  std::vector<index_t> patch;
};

template <typename T>
T little_endian(const std::string& bytes, std::size_t& at) {
  unsigned char b[sizeof(T)];
  for (std::size_t k = 0; k < sizeof(T); ++k) b[k] = static_cast<unsigned char>(bytes.at(at + k));  // file order
  at += sizeof(T);
  std::uint64_t bits = 0;  // the value's bits, assembled whatever the host's byte order
  for (std::size_t k = sizeof(T); k-- > 0;) bits = (bits << 8) | b[k];
  T v;
  if constexpr (sizeof(T) == 8) {
    std::memcpy(&v, &bits, 8);
  } else {
    const std::uint32_t low = static_cast<std::uint32_t>(bits);
    std::memcpy(&v, &low, 4);
  }
  return v;
}

// Reads exactly the layout written by write_patches_ply; fails the test on anything else.
Ply_faces read_patches_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t end = all.find("end_header\n");
  BOOST_REQUIRE(end != std::string::npos);
  std::istringstream header(all.substr(0, end));
  Ply_faces r;
  std::size_t nv = 0, nf = 0;
  for (std::string line; std::getline(header, line);) {
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format") ls >> r.format;
    if (word == "element") {
      std::string what;
      ls >> what;
      ls >> (what == "vertex" ? nv : nf);
    }
  }
  std::size_t at = end + std::string("end_header\n").size();
  r.points.resize(nv);
  r.faces.resize(nf);
  r.colours.resize(nf);
  r.patch.resize(nf);
  if (r.format == "binary_little_endian") {
    for (Vec3& p : r.points) {
      p.x = little_endian<double>(all, at);
      p.y = little_endian<double>(all, at);
      p.z = little_endian<double>(all, at);
    }
    for (std::size_t f = 0; f < nf; ++f) {
      BOOST_REQUIRE_EQUAL(int(static_cast<unsigned char>(all.at(at++))), 4);
      for (int k = 0; k < 4; ++k) r.faces[f][k] = little_endian<std::int32_t>(all, at);
      for (int c = 0; c < 3; ++c) r.colours[f][c] = static_cast<unsigned char>(all.at(at++));
      r.patch[f] = little_endian<std::int32_t>(all, at);
    }
    BOOST_TEST(at == all.size());
  } else {
    BOOST_REQUIRE_EQUAL(r.format, "ascii");
    std::istringstream body(all.substr(at));
    for (Vec3& p : r.points) body >> p.x >> p.y >> p.z;
    for (std::size_t f = 0; f < nf; ++f) {
      int n = 0;
      body >> n;
      BOOST_REQUIRE_EQUAL(n, 4);
      for (int k = 0; k < 4; ++k) body >> r.faces[f][k];
      for (int c = 0; c < 3; ++c) body >> r.colours[f][c];
      body >> r.patch[f];
    }
    BOOST_REQUIRE(!body.fail());
    std::string rest;
    body >> rest;
    BOOST_TEST(rest.empty());
  }
  return r;
}

// The file holds the mesh and `face_patch`; faces of different patches across an edge
// differ in colour. Returns the number of distinct colours.
std::size_t check_patches_ply(const Quad_mesh& m, const std::vector<index_t>& face_patch, Ply_format format,
                              const std::string& name) {
  const std::string path = output_dir() + "/" + name + (format == Ply_format::ascii ? "_ascii" : "") + ".ply";
  write_patches_ply(path, m, face_patch, format);
  const Ply_faces r = read_patches_ply(path);
  const Quad_topology& t = m.topology;
  BOOST_REQUIRE_EQUAL(r.points.size(), m.points.size());
  BOOST_REQUIRE_EQUAL(r.faces.size(), static_cast<std::size_t>(t.num_faces()));
  bool same_points = true, same_faces = true;
  for (std::size_t v = 0; v < m.points.size(); ++v) same_points = same_points && r.points[v] == m.points[v];
  for (index_t f = 0; f < t.num_faces(); ++f)
    for (int k = 0; k < 4; ++k) same_faces = same_faces && r.faces[f][k] == t.face_vertex(f, k);
  BOOST_TEST(same_points);
  BOOST_TEST(same_faces);
  BOOST_TEST(r.patch == face_patch);
  std::size_t clashes = 0;
  std::set<std::array<int, 3>> distinct;
  for (index_t h = 0; h < 4 * t.num_faces(); ++h) {
    const index_t f = t.face(h), g = t.face(t.twin(h));
    distinct.insert(r.colours[f]);
    if (g == null_index || face_patch[f] == face_patch[g]) continue;
    clashes += r.colours[f] == r.colours[g] ? 1 : 0;
  }
  BOOST_TEST(clashes == 0u);
  return distinct.size();
}

std::vector<std::pair<std::string, Polygon_soup>> layout_io_generated_meshes() {
  return {{"box", make_subdivided_box(4)},
          {"box_3x2x5", make_subdivided_box(3, 2, 5, {1, 1, 1})},
          {"grid", make_open_grid(6, 4)},
          {"lshape", make_l_shape(1)},
          {"cross", make_voxel_cross(1)},
          {"ring", make_voxel_ring(1)},
          {"two_boxes", make_two_boxes(3)}};
}

} // namespace

BOOST_AUTO_TEST_SUITE(io)

BOOST_AUTO_TEST_CASE(dsatur_colours_an_odd_wheel_with_four_colours) {
  // Hub 0 and a rim of 5: needs 4 colours; a cycle of 6 needs 2.
  std::vector<std::vector<index_t>> wheel(6);
  for (index_t k = 1; k <= 5; ++k) {
    const index_t next = k % 5 + 1, prev = (k + 3) % 5 + 1;
    wheel[0].push_back(k);
    wheel[k] = {0, prev, next};
  }
  for (auto& a : wheel) std::sort(a.begin(), a.end());
  const std::vector<int> c = colour_patches(wheel);
  for (index_t p = 0; p < 6; ++p)
    for (index_t q : wheel[p]) BOOST_TEST(c[p] != c[q]);
  BOOST_TEST(*std::max_element(c.begin(), c.end()) == 3);
  std::vector<std::vector<index_t>> cycle(6);
  for (index_t k = 0; k < 6; ++k) cycle[k] = {(k + 5) % 6, (k + 1) % 6}, std::sort(cycle[k].begin(), cycle[k].end());
  const std::vector<int> d = colour_patches(cycle);
  BOOST_TEST(*std::max_element(d.begin(), d.end()) == 1);
  BOOST_TEST(colour_patches(wheel) == c);  // deterministic
}

BOOST_AUTO_TEST_CASE(palette_colours_are_distinct) {
  std::set<std::array<unsigned char, 3>> seen;
  for (int c = 0; c < 3 * patch_palette_size; ++c) seen.insert(patch_palette_colour(c));
  BOOST_TEST(seen.size() == std::size_t(3 * patch_palette_size));
}

BOOST_AUTO_TEST_CASE(neighbouring_patches_differ_in_colour_on_generated_meshes) {
  for (const auto& named : layout_io_generated_meshes()) {
    BOOST_TEST_CONTEXT(named.first) {
      const Quad_mesh m = make_quad_mesh(named.second);
      const Base_complex bc = compute_base_complex(m);
      check_patches_ply(m, bc.face_patch, Ply_format::binary_little_endian, "colours_bc_" + named.first);
      check_patches_ply(m, bc.face_patch, Ply_format::ascii, "colours_bc_" + named.first);
      const Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
      check_patches_ply(m, L.face_patch, Ply_format::binary_little_endian, "colours_mcg_" + named.first);
    }
  }
  // Faces without a patch stay grey and are no patch's neighbour.
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(3));
  std::vector<index_t> half(m.topology.num_faces(), null_index);
  for (index_t f = 0; f < m.topology.num_faces(); f += 2) half[f] = f / 2;
  check_patches_ply(m, half, Ply_format::binary_little_endian, "colours_unassigned");
}

BOOST_AUTO_TEST_CASE(neighbouring_patches_differ_in_colour_on_shared_meshes) {
  for (const Real_mesh& rm : real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      const Quad_mesh m = make_quad_mesh(read_real_mesh(rm.file));
      const Base_complex bc = compute_base_complex(m);
      const std::size_t colours = check_patches_ply(m, bc.face_patch, Ply_format::binary_little_endian, "colours_shared");
      BOOST_TEST(colours <= std::size_t(patch_palette_size));  // saturated palette only
      const Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
      check_patches_ply(m, L.face_patch, Ply_format::binary_little_endian, "colours_shared_mcg");
    }
  }
}

BOOST_AUTO_TEST_CASE(polylines_obj_holds_only_the_vertices_it_uses) {
  // The 12 crease chains of a subdivided box use its 8 corners and k - 1 vertices per cube edge.
  const int k = 3;
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
  const std::vector<double> theta = dihedral_angles(m);
  std::vector<std::uint8_t> flag(m.topology.num_edges());
  for (index_t e = 0; e < m.topology.num_edges(); ++e) flag[e] = theta[e] > 45 ? 1 : 0;
  const std::vector<std::vector<index_t>> chains = edge_polylines(m.topology, flag);
  const std::string path = output_dir() + "/creases.obj";
  write_layout_obj(path, m, flag);
  std::ifstream in(path);
  std::vector<Vec3> v;
  std::vector<std::vector<index_t>> lines;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Vec3 p;
      ls >> p.x >> p.y >> p.z;
      v.push_back(p);
    } else if (tag == "l") {
      lines.emplace_back();
      for (index_t i; ls >> i;) lines.back().push_back(i);
    }
  }
  BOOST_TEST(v.size() == std::size_t(8 + 12 * (k - 1)));
  BOOST_REQUIRE(lines.size() == chains.size());
  for (std::size_t c = 0; c < chains.size(); ++c) {
    BOOST_REQUIRE(lines[c].size() == chains[c].size());
    for (std::size_t j = 0; j < chains[c].size(); ++j) {
      BOOST_REQUIRE(lines[c][j] >= 1);
      BOOST_REQUIRE(lines[c][j] <= static_cast<index_t>(v.size()));
      BOOST_TEST((v[lines[c][j] - 1] == m.points[chains[c][j]]));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
