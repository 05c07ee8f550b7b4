//! \file io/read_polygon_soup.h
//! Reading OFF, OBJ and PLY files as a polygon soup, keeping the file's vertex and
//! face order and orientation (never repair, merge or reorient). Building the mesh is
//! `soup_to_face_graph` or `make_quad_mesh`.
//!
//! The parsers are our own (io/internal/parse_off.h, parse_obj.h, parse_ply.h), not
//! CGAL's `read_polygon_soup`, for three reasons measured on this project:
//! - speed: CGAL's readers go through iostreams and one `sscanf` per number (about
//!   25 MB/s); ours read the mapped file once with `std::from_chars` (several times
//!   faster, see benchmark/bench_read.cpp);
//! - bounds: CGAL allocates what a header or a face line declares before reading it
//!   (a face line declaring 2^31 vertices runs for minutes); ours check every count
//!   against the bytes left in the file first;
//! - messages: CGAL answers only true or false; ours name the file, the line (or the
//!   byte offset in binary files) and what was expected.
//! On every file CGAL reads, the soup is the same bit for bit (both parse numbers
//! correctly rounded: `sscanf` there, `std::from_chars` here), which
//! test/io/test_reader_matches_cgal.cpp checks on real and generated files.
#ifndef QUADPART_IO_READ_POLYGON_SOUP_H
#define QUADPART_IO_READ_POLYGON_SOUP_H

#include <quadpart/exceptions.h>
#include <quadpart/io/internal/mesh_file.h>
#include <quadpart/io/internal/parse_obj.h>
#include <quadpart/io/internal/parse_off.h>
#include <quadpart/io/internal/parse_ply.h>
#include <quadpart/mesh/polygon_soup.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace quadpart {

//! How `read_polygon_soup` reads.
struct Read_options {
  //! false (the default): a face of degree != 4 is refused at once, naming the face and
  //! its line. true: faces of any degree are read (for the quad-dominant refinement and
  //! for diagnostics such as `quadpart check`).
  bool allow_polygons = false;
};

//! Reads `path` (.off, .obj, .ply; the extension decides, in any case). Throws
//! `Invalid_input` naming the path when the file is missing, a directory, unreadable,
//! empty, of another format, malformed (with the line or byte offset and what was
//! expected), declares more than it holds, has a non-quad face (unless
//! `options.allow_polygons`), a vertex with a NaN or infinite coordinate, or no face.
inline Polygon_soup read_polygon_soup(const std::string& path, const Read_options& options = {}) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.') + 1);
  if (ext.find('/') != std::string::npos) ext.clear();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  internal::Mesh_file file(path);  // missing, directory, unreadable
  if (ext != "off" && ext != "obj" && ext != "ply")
    throw Invalid_input("'" + path + "': unknown mesh format '." + ext + "' (OFF, OBJ and PLY are read)");
  if (file.size() == 0) throw Invalid_input("'" + path + "' is empty");
  {
    internal::Text_cursor all(file, true);
    if (all.remaining() == 0) throw Invalid_input("'" + path + "' is empty (only blanks or NUL bytes)");
  }

  Polygon_soup soup;
  if (ext == "off") internal::parse_off(file, options.allow_polygons, soup);
  else if (ext == "obj") internal::parse_obj(file, options.allow_polygons, soup);
  else internal::parse_ply(file, options.allow_polygons, soup);

  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Vec3& p = soup.points[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Invalid_input("'" + path + "': vertex " + std::to_string(v) +
                          " has a non-finite coordinate (NaN or infinity)");
  }
  if (soup.polygons.empty()) throw Invalid_input("'" + path + "' holds no face (empty mesh)");
  return soup;
}

} // namespace quadpart

#endif
