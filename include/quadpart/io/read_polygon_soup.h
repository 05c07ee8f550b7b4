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
#include <fstream>
#include <string>
#include <vector>

namespace quadpart {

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
  if (!ok) throw Invalid_input("cannot read '" + path + "': not a valid ." + ext + " file");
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
