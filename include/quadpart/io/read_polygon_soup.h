//! \file io/read_polygon_soup.h
//! Reading OFF, OBJ and PLY files as a polygon soup through CGAL's IO, keeping the
//! file's vertex and face order and orientation (DESIGN.md: never repair, merge or
//! reorient). Building the mesh is `soup_to_face_graph` or `make_quad_mesh`.
#ifndef QUADPART_IO_READ_POLYGON_SOUP_H
#define QUADPART_IO_READ_POLYGON_SOUP_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/polygon_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <fstream>
#include <string>
#include <vector>

namespace quadpart {
namespace internal {

//! When CGAL's reader refuses a file, finds the first vertex with a non-finite
//! coordinate in an ASCII OFF, OBJ or PLY file (CGAL's readers stop at "nan" or "inf"
//! without saying where), so that the error names the vertex. Empty when none.
inline std::string find_non_finite_vertex(const std::string& path, const std::string& ext) {
  std::ifstream in(path);
  std::string line;
  auto non_finite = [](const std::string& text, int first_token, int count) {
    std::istringstream ls(text);
    std::string tok;
    for (int i = 0; i < first_token + count && (ls >> tok); ++i) {
      if (i < first_token) continue;
      char* end = nullptr;
      double x = std::strtod(tok.c_str(), &end);
      if (end != tok.c_str() && !std::isfinite(x)) return true;
    }
    return false;
  };
  auto named = [&](long v) {
    return "'" + path + "': vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)";
  };
  long v = 0;
  if (ext == "obj") {
    while (std::getline(in, line))
      if (line.rfind("v ", 0) == 0 || line.rfind("v\t", 0) == 0) {
        if (non_finite(line, 1, 3)) return named(v);
        ++v;
      }
    return {};
  }
  // OFF and ASCII PLY: skip the header, then one vertex a line.
  long nv = -1;
  if (ext == "off") {
    std::vector<long> counts;
    while (counts.size() < 3 && (in >> line)) {
      if (line[0] == '#') { std::getline(in, line); continue; }
      if (line.find("OFF") != std::string::npos) continue;
      counts.push_back(std::strtol(line.c_str(), nullptr, 10));
    }
    if (counts.empty()) return {};
    nv = counts[0];
    std::getline(in, line);
  } else {
    while (std::getline(in, line)) {
      if (line.rfind("format", 0) == 0 && line.find("ascii") == std::string::npos) return {};
      if (line.rfind("element vertex", 0) == 0) nv = std::strtol(line.c_str() + 14, nullptr, 10);
      if (line.rfind("end_header", 0) == 0) break;
    }
  }
  while (v < nv && std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (non_finite(line, 0, 3)) return named(v);
    ++v;
  }
  return {};
}

} // namespace internal

//! Reads `path` (.off, .obj, .ply; the extension decides). Throws `Invalid_input`
//! with the path in the message when the file is missing, unreadable, of another
//! format, or holds no face.
inline Polygon_soup read_polygon_soup(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Invalid_input("cannot open '" + path + "': no such file or not readable");
    probe.peek();
    if (probe.eof()) throw Invalid_input("'" + path + "' is empty");
  }
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != "off" && ext != "obj" && ext != "ply")
    throw Invalid_input("'" + path + "': unknown mesh format '." + ext + "' (OFF, OBJ and PLY are read)");

  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    throw Invalid_input("cannot read '" + path + "': " + e.what());
  }
  if (!ok) {
    std::string why = internal::find_non_finite_vertex(path, ext);
    throw Invalid_input(why.empty() ? "cannot read '" + path + "': not a valid ." + ext + " file" : why);
  }
  if (polygons.empty()) throw Invalid_input("'" + path + "' holds no face (empty mesh)");

  Polygon_soup soup;
  soup.points.reserve(points.size());
  for (const Point& p : points) soup.points.emplace_back(p.x(), p.y(), p.z());
  soup.polygons.reserve(polygons.size());
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    std::vector<index_t> poly;
    poly.reserve(polygons[f].size());
    for (std::size_t i : polygons[f]) {
      if (i >= points.size())
        throw Invalid_input("'" + path + "': face " + std::to_string(f) + " refers to vertex " +
                            std::to_string(i) + ", but the file has " + std::to_string(points.size()) + " vertices");
      poly.push_back(static_cast<index_t>(i));
    }
    soup.polygons.push_back(std::move(poly));
  }
  return soup;
}

} // namespace quadpart

#endif
