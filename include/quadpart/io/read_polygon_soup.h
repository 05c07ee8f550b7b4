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
#include <quadpart/mesh/quad_soup.h>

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
  //! 2 or more: the faces of a large text OFF file are parsed on a second thread while
  //! the vertices are parsed (the same soup and the same messages at any value).
  unsigned threads = 1;
};

namespace internal {
template <typename Soup>
void read_soup(const std::string& path, bool allow_polygons, unsigned threads, Soup& soup) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.') + 1);
  if (ext.find('/') != std::string::npos) ext.clear();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  Mesh_file file(path);  // missing, directory, unreadable
  if (ext != "off" && ext != "obj" && ext != "ply")
    throw Invalid_input("'" + path + "': unknown mesh format '." + ext + "' (OFF, OBJ and PLY are read)");
  if (file.size() == 0) throw Invalid_input("'" + path + "' is empty");
  {
    Text_cursor all(file, true);
    if (all.remaining() == 0) throw Invalid_input("'" + path + "' is empty (only blanks or NUL bytes)");
  }

  if (ext == "off") parse_off(file, allow_polygons, soup, threads);
  else if (ext == "obj") parse_obj(file, allow_polygons, soup);
  else parse_ply(file, allow_polygons, soup);

  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Vec3& p = soup.points[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Invalid_input("'" + path + "': vertex " + std::to_string(v) +
                          " has a non-finite coordinate (NaN or infinity)");
  }
  if (num_soup_faces(soup) == 0) throw Invalid_input("'" + path + "' holds no face (empty mesh)");
}
} // namespace internal

//! Reads `path` (.off, .obj, .ply; the extension decides, in any case). Throws
//! `Invalid_input` naming the path when the file is missing, a directory, unreadable,
//! empty, of another format, malformed (with the line or byte offset and what was
//! expected), declares more than it holds, has a non-quad face (unless
//! `options.allow_polygons`), a vertex with a NaN or infinite coordinate, or no face.
inline Polygon_soup read_polygon_soup(const std::string& path, const Read_options& options = {}) {
  Polygon_soup soup;
  internal::read_soup(path, options.allow_polygons, options.threads, soup);
  return soup;
}

//! As `read_polygon_soup` without `allow_polygons` (a face of degree != 4 is refused at
//! once, naming it and its line), into the flat `Quad_soup` (mesh/quad_soup.h): the same
//! points and corners, without one allocation per face. What the command-line tool reads.
//! `threads`: as `Read_options::threads`.
inline Quad_soup read_quad_soup(const std::string& path, unsigned threads = 1) {
  Quad_soup soup;
  internal::read_soup(path, false, threads, soup);
  return soup;
}

} // namespace quadpart

#endif
