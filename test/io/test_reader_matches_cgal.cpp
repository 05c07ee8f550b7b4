// Our OFF/OBJ/PLY parsers against CGAL's read_polygon_soup: on every file CGAL reads,
// the same points bit for bit, the same faces in the same order and orientation.
#include "common/mesh_types.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <boost/test/unit_test.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace quadpart;
using namespace quadpart_test;

namespace {

using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

std::uint64_t bits(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, 8);
  return b;
}

//! Empty when two meshes have the same topology and report, else what differs.
std::string compare_meshes(const Quad_mesh& a, const Quad_mesh_report& ra, const Quad_mesh& b,
                           const Quad_mesh_report& rb) {
  const Quad_topology &s = a.topology, &t = b.topology;
  if (s.num_halfedges() != t.num_halfedges() || s.num_edges() != t.num_edges() ||
      s.num_vertices() != t.num_vertices() || s.num_faces() != t.num_faces() ||
      s.num_components() != t.num_components())
    return "sizes differ";
  for (index_t h = 0; h < s.num_halfedges(); ++h)
    if (s.origin(h) != t.origin(h) || s.twin(h) != t.twin(h) || s.next(h) != t.next(h) || s.edge(h) != t.edge(h) ||
        s.straight(h) != t.straight(h))
      return "halfedge " + std::to_string(h) + " differs";
  for (index_t v = 0; v < s.num_vertices(); ++v)
    if (s.vertex_halfedge(v) != t.vertex_halfedge(v) || s.valence(v) != t.valence(v))
      return "vertex " + std::to_string(v) + " differs";
  for (index_t f = 0; f < s.num_faces(); ++f)
    if (s.face_component(f) != t.face_component(f)) return "face " + std::to_string(f) + " differs";
  if (a.points.size() != b.points.size()) return "points differ";
  for (std::size_t v = 0; v < a.points.size(); ++v)
    for (int i = 0; i < 3; ++i)
      if (bits(a.points[v][i]) != bits(b.points[v][i])) return "point " + std::to_string(v) + " differs";
  if (ra.edges != rb.edges || ra.boundary_loops != rb.boundary_loops || ra.components != rb.components ||
      ra.genus != rb.genus || ra.euler_characteristic != rb.euler_characteristic ||
      ra.degenerate_face_list != rb.degenerate_face_list || ra.structured_tori != rb.structured_tori ||
      ra.extraordinary_vertices != rb.extraordinary_vertices || ra.interior_valence_histogram != rb.interior_valence_histogram ||
      ra.boundary_valence_histogram != rb.boundary_valence_histogram || ra.isolated_vertices != rb.isolated_vertices)
    return "reports differ";
  return {};
}

//! Empty when the flat quad reader gives what read_polygon_soup gives (the same refusal,
//! or the same points and corners), and make_quad_mesh the same mesh from a Quad_soup,
//! a Polygon_soup and a consumed Polygon_soup; else what differs.
std::string compare_quad_reader(const std::string& path) {
  std::string polygon_error, quad_error;
  Polygon_soup soup;
  Quad_soup quads;
  try {
    soup = read_polygon_soup(path);
  } catch (const Invalid_input& e) {
    polygon_error = e.what();
  }
  try {
    quads = read_quad_soup(path);
  } catch (const Invalid_input& e) {
    quad_error = e.what();
  }
  if (polygon_error != quad_error) return "refusals differ: '" + polygon_error + "', quads '" + quad_error + "'";
  if (!polygon_error.empty()) return {};
  if (quads.points.size() != soup.points.size() || quads.num_faces() != soup.polygons.size())
    return "the quad soup has other sizes";
  for (std::size_t v = 0; v < soup.points.size(); ++v)
    for (int i = 0; i < 3; ++i)
      if (bits(quads.points[v][i]) != bits(soup.points[v][i])) return "quad soup vertex " + std::to_string(v) + " differs";
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
    for (int k = 0; k < 4; ++k)
      if (quads.corners[4 * f + k] != soup.polygons[f][k]) return "quad soup face " + std::to_string(f) + " differs";
  Quad_mesh a, b, c;
  Quad_mesh_report ra, rb, rc;
  std::string ea, eb, ec;
  try { a = make_quad_mesh(soup, &ra); } catch (const Invalid_input& e) { ea = e.what(); }
  try { b = make_quad_mesh(Polygon_soup(soup), &rb); } catch (const Invalid_input& e) { eb = e.what(); }
  try { c = make_quad_mesh(std::move(quads), &rc); } catch (const Invalid_input& e) { ec = e.what(); }
  if (ea != eb || ea != ec) return "make_quad_mesh refusals differ: '" + ea + "', '" + eb + "', '" + ec + "'";
  if (!ea.empty()) return {};
  const std::string ab = compare_meshes(a, ra, b, rb);
  if (!ab.empty()) return "consumed Polygon_soup: " + ab;
  const std::string ac = compare_meshes(a, ra, c, rc);
  if (!ac.empty()) return "Quad_soup: " + ac;
  return {};
}

//! Empty when both readers give the same soup, else what differs.
std::string compare_with_cgal(const std::string& path) {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
    return "CGAL does not read it";
  Read_options options;
  options.allow_polygons = true;
  Polygon_soup soup;
  try {
    soup = read_polygon_soup(path, options);
  } catch (const Invalid_input& e) {
    return std::string("we refuse it: ") + e.what();
  }
  if (soup.points.size() != points.size())
    return std::to_string(soup.points.size()) + " points, CGAL " + std::to_string(points.size());
  if (soup.polygons.size() != polygons.size())
    return std::to_string(soup.polygons.size()) + " faces, CGAL " + std::to_string(polygons.size());
  for (std::size_t v = 0; v < points.size(); ++v)
    for (int i = 0; i < 3; ++i)
      if (bits(soup.points[v][i]) != bits(points[v][i])) {
        std::ostringstream s;
        s.precision(17);
        s << "vertex " << v << " coordinate " << i << ": " << soup.points[v][i] << ", CGAL " << points[v][i];
        return s.str();
      }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    bool same = soup.polygons[f].size() == polygons[f].size();
    for (std::size_t k = 0; same && k < polygons[f].size(); ++k)
      same = static_cast<std::size_t>(soup.polygons[f][k]) == polygons[f][k];
    if (!same) return "face " + std::to_string(f) + " differs";
  }
  return compare_quad_reader(path);
}

std::string out(const std::string& name) { return output_dir() + "/cmp_" + name; }

//! A box with points perturbed by random doubles of every kind of decimal length,
//! plus one triangle and one pentagon (allowed here: the comparison is about parsing).
Polygon_soup awkward_soup() {
  Polygon_soup s = make_subdivided_box(3);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    Vec3& p = s.points[v];
    switch (v % 6) {
      case 0: p.x += u(rng); break;                               // 17 significant digits
      case 1: p.y = u(rng) * 1e-300; break;                       // tiny
      case 2: p.z = u(rng) * 1e300; break;                        // huge
      case 3: p.x = -0.0; break;                                  // signed zero
      case 4: p.y = 4.9406564584124654e-324 * (1 + v % 5); break; // denormal
      default: p.z = 0.1 * static_cast<double>(v); break;         // short decimals
    }
  }
  s.polygons.push_back({0, 1, 2});
  s.polygons.push_back({0, 1, 2, 3, 4});
  return s;
}

std::string g17(double d) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  return buf;
}

void write_off_text(const std::string& path, const Polygon_soup& s, const std::string& keyword, bool crlf,
                    bool comments, bool vertex_colours, bool face_colours) {
  const std::string nl = crlf ? "\r\n" : "\n";
  std::ofstream o(path, std::ios::binary);
  if (comments) o << "# written by the reader test" << nl;
  o << keyword << nl;
  if (comments) o << "# counts" << nl;
  o << s.points.size() << ' ' << s.polygons.size() << " 0" << nl;
  for (const Vec3& p : s.points) {
    o << g17(p.x) << ' ' << g17(p.y) << ' ' << g17(p.z);
    if (vertex_colours) o << " 255 128 0";
    if (comments) o << " # a vertex";
    o << nl;
  }
  for (const auto& f : s.polygons) {
    o << f.size();
    for (index_t i : f) o << ' ' << i;
    if (face_colours) o << " 0.5 0.25 1";
    o << nl;
  }
}

void write_obj_text(const std::string& path, const Polygon_soup& s, bool crlf, bool decorated, bool relative) {
  const std::string nl = crlf ? "\r\n" : "\n";
  std::ofstream o(path, std::ios::binary);
  if (decorated) o << "# exported" << nl << "mtllib box.mtl" << nl << "o box" << nl << "g part" << nl;
  for (const Vec3& p : s.points) o << "v " << g17(p.x) << ' ' << g17(p.y) << ' ' << g17(p.z) << nl;
  if (decorated) o << "vt 0 0" << nl << "vt 1 0" << nl << "vn 0 0 1" << nl << "usemtl red" << nl << "s off" << nl;
  const long long nv = static_cast<long long>(s.points.size());
  for (const auto& f : s.polygons) {
    o << "f";
    for (index_t i : f) {
      o << ' ' << (relative ? i - nv : i + 1);
      if (decorated) o << "/1/1";
    }
    o << nl;
  }
}

template <class T>
void put(std::ofstream& o, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  o.write(b, sizeof(T));
}

//! PLY with extra properties before, between and after x, y, z, an extra element, and
//! a face property after the index list.
void write_ply(const std::string& path, const Polygon_soup& s, const std::string& format, bool float_coords) {
  std::ofstream o(path, std::ios::binary);
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  const char* t = float_coords ? "float" : "double";
  o << "ply\nformat " << format << " 1.0\ncomment extra properties\n"
    << "element vertex " << s.points.size() << "\nproperty uchar flag\nproperty " << t << " x\nproperty " << t
    << " y\nproperty short id\nproperty " << t << " z\nproperty list uchar float uv\n"
    << "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
    << "element face " << s.polygons.size() << "\nproperty list uchar int vertex_indices\nproperty ushort tag\n"
    << "end_header\n";
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    const Vec3& p = s.points[v];
    if (ascii) {
      auto num = [&](double d) { return float_coords ? g17(static_cast<float>(d)) : g17(d); };
      o << (v % 7) << ' ' << num(p.x) << ' ' << num(p.y) << ' ' << -static_cast<int>(v) << ' ' << num(p.z) << " 2 0.5 0.25\n";
    } else {
      put<std::uint8_t>(o, static_cast<std::uint8_t>(v % 7), big);
      auto num = [&](double d) { float_coords ? put<float>(o, static_cast<float>(d), big) : put<double>(o, d, big); };
      num(p.x);
      num(p.y);
      put<std::int16_t>(o, static_cast<std::int16_t>(-static_cast<int>(v)), big);
      num(p.z);
      put<std::uint8_t>(o, 2, big);
      put<float>(o, 0.5f, big);
      put<float>(o, 0.25f, big);
    }
  }
  if (ascii) o << "0 1\n";
  else { put<std::int32_t>(o, 0, big); put<std::int32_t>(o, 1, big); }
  for (const auto& f : s.polygons) {
    if (ascii) {
      o << f.size();
      for (index_t i : f) o << ' ' << i;
      o << " 9\n";
    } else {
      put<std::uint8_t>(o, static_cast<std::uint8_t>(f.size()), big);
      for (index_t i : f) put<std::int32_t>(o, i, big);
      put<std::uint16_t>(o, 9, big);
    }
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(io)

BOOST_AUTO_TEST_CASE(same_soup_as_cgal_on_the_shared_meshes) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir())) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".off" && ext != ".obj" && ext != ".ply") continue;
    ++files;
    BOOST_TEST_CONTEXT(entry.path().filename().string()) { BOOST_TEST(compare_with_cgal(entry.path().string()) == ""); }
  }
  BOOST_TEST(files >= 14);
}

BOOST_AUTO_TEST_CASE(same_soup_as_cgal_on_generated_files) {
  const Polygon_soup s = awkward_soup();
  std::vector<std::string> paths;
  auto off = [&](const std::string& name, const std::string& kw, bool crlf, bool comments, bool vc, bool fc) {
    paths.push_back(out(name));
    write_off_text(paths.back(), s, kw, crlf, comments, vc, fc);
  };
  off("plain.off", "OFF", false, false, false, false);
  off("crlf_comments.off", "OFF", true, true, false, false);
  off("coff.off", "COFF", false, false, true, false);
  off("face_colours.off", "OFF", false, false, false, true);
  off("coff_crlf.off", "COFF", true, false, true, true);
  auto obj = [&](const std::string& name, bool crlf, bool decorated, bool relative) {
    paths.push_back(out(name));
    write_obj_text(paths.back(), s, crlf, decorated, relative);
  };
  obj("plain.obj", false, false, false);
  obj("decorated.obj", false, true, false);
  obj("relative_crlf.obj", true, true, true);
  // Float coordinates: values that a float holds (no 1e300), still of every length.
  Polygon_soup sf = make_subdivided_box(3);
  {
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t v = 0; v < sf.points.size(); ++v) sf.points[v].x += v % 2 ? u(rng) : 0.1 * static_cast<double>(v);
  }
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"})
    for (bool f : {true, false}) {
      paths.push_back(out(format + (f ? "_float" : "_double") + ".ply"));
      write_ply(paths.back(), f ? sf : s, format, f);
    }
  {  // CGAL's own writers
    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> polys;
    for (const Vec3& p : s.points) points.emplace_back(p.x, p.y, p.z);
    for (const auto& f : s.polygons) polys.emplace_back(f.begin(), f.end());
    for (const std::string name : {"cgal.off", "cgal.obj", "cgal_ascii.ply"}) {
      paths.push_back(out(name));
      BOOST_REQUIRE(CGAL::IO::write_polygon_soup(paths.back(), points, polys, CGAL::parameters::stream_precision(17)));
    }
    paths.push_back(out("cgal_binary.ply"));
    BOOST_REQUIRE(CGAL::IO::write_polygon_soup(paths.back(), points, polys, CGAL::parameters::use_binary_mode(true)));
  }
  for (const std::string& p : paths) BOOST_TEST_CONTEXT(p) { BOOST_TEST(compare_with_cgal(p) == ""); }
}


namespace {
//! Empty when reading `path` on one and on two threads gives the same soup or the same
//! refusal (polygons and quads alike), else what differs.
std::string compare_threads(const std::string& path, bool allow_polygons) {
  auto read = [&](unsigned threads, Polygon_soup& s) -> std::string {
    Read_options o;
    o.allow_polygons = allow_polygons;
    o.threads = threads;
    try {
      s = read_polygon_soup(path, o);
    } catch (const Invalid_input& e) {
      return e.what();
    }
    return "";
  };
  Polygon_soup one, two;
  const std::string e1 = read(1, one), e2 = read(2, two);
  if (e1 != e2) return "refusals differ: '" + e1 + "', on two threads '" + e2 + "'";
  if (one.points.size() != two.points.size() || one.polygons != two.polygons) return "the faces differ";
  for (std::size_t v = 0; v < one.points.size(); ++v)
    for (int i = 0; i < 3; ++i)
      if (bits(one.points[v][i]) != bits(two.points[v][i])) return "vertex " + std::to_string(v) + " differs";
  if (!allow_polygons) {
    std::string q1, q2;
    Quad_soup a, b;
    try { a = read_quad_soup(path, 1); } catch (const Invalid_input& e) { q1 = e.what(); }
    try { b = read_quad_soup(path, 2); } catch (const Invalid_input& e) { q2 = e.what(); }
    if (q1 != e1 || q2 != e1) return "quad refusals differ: '" + q1 + "', '" + q2 + "'";
    if (a.corners != b.corners || a.points.size() != b.points.size()) return "the quad soups differ";
  }
  return e1.empty() ? "" : "refused alike: " + e1;
}
} // namespace

// Text OFF files large enough (>= 2^16 vertices and faces) for the faces to be parsed on
// a second thread: the same soup, and the same first refusal, as on one thread.
BOOST_AUTO_TEST_CASE(off_faces_on_a_second_thread_give_the_same_soup) {
  Polygon_soup s = make_subdivided_box(110);  // 72,600 faces
  BOOST_REQUIRE(s.points.size() + s.polygons.size() >= (1u << 16));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Vec3& p : s.points) p.x += u(rng);
  struct Variant {
    const char* name;
    bool crlf, comments, vc, fc;
  };
  for (const Variant& v : {Variant{"plain", false, false, false, false}, Variant{"crlf_comments", true, true, false, false},
                           Variant{"colours", false, false, true, true}, Variant{"all", true, true, true, true}}) {
    const std::string path = out(std::string("threads_") + v.name + ".off");
    write_off_text(path, s, v.vc ? "COFF" : "OFF", v.crlf, v.comments, v.vc, v.fc);
    BOOST_TEST_CONTEXT(v.name) {
      BOOST_TEST(compare_threads(path, false) == "");
      BOOST_TEST(compare_threads(path, true) == "");
    }
  }
  // Hostile variants: text edited after writing, line by line.
  const std::string base = out("threads_plain.off");
  std::vector<std::string> lines;
  {
    std::ifstream in(base);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  const std::size_t first_vertex = 2, first_face = 2 + s.points.size();
  auto variant = [&](const std::string& name, auto&& edit) {
    std::vector<std::string> l = lines;
    edit(l);
    const std::string path = out("threads_" + name + ".off");
    {
      std::ofstream o(path, std::ios::binary);
      for (const std::string& x : l) o << x << '\n';
    }
    return path;
  };
  const std::string bad_vertex = variant("bad_vertex", [&](auto& l) { l[first_vertex + 500] = "1 2"; });
  const std::string bad_face = variant("bad_face", [&](auto& l) { l[first_face + 700] = "4 0 1 x 3"; });
  const std::string both = variant("both", [&](auto& l) {
    l[first_vertex + 500] = "1 2 nan";
    l[first_face + 10] = "3 0 1 2";
  });
  const std::string comment_lines = variant("comment_lines", [&](auto& l) {
    l.insert(l.begin() + static_cast<long>(first_face), "# faces follow");
    l.insert(l.begin() + static_cast<long>(first_vertex + 9), "");
    l.insert(l.begin() + static_cast<long>(first_vertex + 3), "   # a comment line among the vertices");
  });
  const std::string vertex_on_two_lines = variant("vertex_on_two_lines", [&](auto& l) {
    l[first_vertex + 40] = "0.5 0.25";
    l.insert(l.begin() + static_cast<long>(first_vertex + 41), "0.125");
  });
  const std::string short_faces = variant("short_faces", [&](auto& l) { l.resize(first_face + 1000); });
  const std::string triangle = variant("triangle", [&](auto& l) { l[first_face + 30000] = "3 0 1 2"; });
  const std::string missing_vertices = variant("missing_vertices", [&](auto& l) {
    l.erase(l.begin() + static_cast<long>(first_vertex + 100), l.begin() + static_cast<long>(first_vertex + 200));
  });
  for (const std::string& p : {comment_lines})
    BOOST_TEST_CONTEXT(p) { BOOST_TEST(compare_threads(p, false) == ""); }
  for (const std::string& p : {bad_vertex, bad_face, both, vertex_on_two_lines, short_faces, triangle, missing_vertices})
    BOOST_TEST_CONTEXT(p) {
      const std::string r = compare_threads(p, false);
      BOOST_TEST(r.rfind("refused alike: ", 0) == 0, r);
      const std::string rp = compare_threads(p, true);
      BOOST_TEST((rp.rfind("refused alike: ", 0) == 0 || (rp.empty() && p == triangle)), rp);
    }
  // The first refusal in the file wins: the vertex, not the triangle after it.
  BOOST_TEST(compare_threads(both, false).find("vertex 500") != std::string::npos);
}
BOOST_AUTO_TEST_SUITE_END()
