//! \file io/internal/parse_off.h
//! OFF (Geomview's Object File Format) into a polygon soup: the header keyword
//! `[ST][C][N][4]OFF`, the counts (on the keyword's line or after it), one vertex a
//! line (x y z [w], then normals, colours or texture coordinates, which are skipped),
//! one face a line (degree, indices, then an optional colour, skipped); `#` comments
//! anywhere; `OFF BINARY` (big-endian int32 and float32). Homogeneous coordinates are
//! divided by w. Line by line as CGAL's OFF scanner reads it, so the soup is the same.
#ifndef QUADPART_IO_INTERNAL_PARSE_OFF_H
#define QUADPART_IO_INTERNAL_PARSE_OFF_H

#include <quadpart/io/internal/mesh_file.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_soup.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <future>
#include <string>
#include <vector>

namespace quadpart {
namespace internal {

inline std::uint32_t read_be32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return (std::uint32_t(u[0]) << 24) | (std::uint32_t(u[1]) << 16) | (std::uint32_t(u[2]) << 8) | std::uint32_t(u[3]);
}

template <typename Soup>
void parse_off_binary(const Mesh_file& file, Text_cursor& c, bool homogeneous, bool allow_polygons, Soup& soup) {
  const char* const base = file.data();
  const std::size_t size = file.size();
  std::size_t at = static_cast<std::size_t>(c.pos() - base);
  auto need = [&](std::size_t bytes, const std::string& what) {
    if (size - at < bytes) c.fail_byte(at, "the file ends inside " + what + " (truncated binary OFF)");
  };
  auto i32 = [&](const std::string& what) {
    need(4, what);
    std::int32_t v = static_cast<std::int32_t>(read_be32(base + at));
    at += 4;
    return v;
  };
  auto f32 = [&](const std::string& what) {
    need(4, what);
    std::uint32_t bits = read_be32(base + at);
    float f;
    std::memcpy(&f, &bits, 4);
    at += 4;
    return f;
  };
  const std::size_t header_at = at;
  const long long nv = i32("the header"), nf = i32("the header");
  (void)i32("the header");  // edge count, unused
  const std::size_t left = size - at;
  auto fits = [&](long long n, const char* what, const char* plural, std::size_t bytes) {
    if (n < 0) c.fail_byte(header_at, "negative " + std::string(what) + " count " + std::to_string(n));
    if (static_cast<unsigned long long>(n) > left / bytes)
      c.fail_byte(header_at, "declares " + std::to_string(n) + " " + plural + ", but the " + std::to_string(left) +
                                 " bytes left in the file can hold at most " + std::to_string(left / bytes));
  };
  fits(nv, "vertex", "vertices", homogeneous ? 16 : 12);
  fits(nf, "face", "faces", 8);
  fits(nv * (homogeneous ? 16 : 12) + nf * 8, "byte", "bytes", 1);
  soup.points.resize(static_cast<std::size_t>(nv));
  for (long long v = 0; v < nv; ++v) {
    const std::string what = "vertex " + std::to_string(v);
    double x = f32(what), y = f32(what), z = f32(what), w = homogeneous ? f32(what) : 1.0;
    soup.points[v] = {x / w, y / w, z / w};
    if (!is_finite(soup.points[v]))
      c.fail_byte(at - (homogeneous ? 16 : 12), what + " has a non-finite coordinate (NaN or infinity)");
  }
  reserve_soup_faces(soup, static_cast<std::size_t>(nf));
  std::vector<index_t> poly;
  for (long long f = 0; f < nf; ++f) {
    const std::string what = "face " + std::to_string(f);
    const std::size_t face_at = at;
    const long long n = i32(what);
    if (n < 0) c.fail_byte(face_at, what + ": negative vertex count " + std::to_string(n));
    if (!allow_polygons && n != 4) c.fail_byte(face_at, non_quad_message(static_cast<std::size_t>(f), n));
    need(static_cast<std::size_t>(n) * 4, what);
    poly.resize(static_cast<std::size_t>(n));
    for (long long k = 0; k < n; ++k) {
      const std::size_t idx_at = at;
      const long long i = i32(what);
      if (i < 0 || i >= nv)
        c.fail_byte(idx_at, what + " refers to vertex " + std::to_string(i) + ", but the file has " +
                                std::to_string(nv) + " vertices");
      poly[k] = static_cast<index_t>(i);
    }
    add_soup_face(soup, poly.data(), poly.data() + n);
    const std::size_t colour_at = at;
    const long long k = i32(what + " (its colour count)");
    if (k < 0 || k > 4) c.fail_byte(colour_at, what + ": a face colour has 0 to 4 components, not " + std::to_string(k));
    need(static_cast<std::size_t>(k) * 4, what);
    at += static_cast<std::size_t>(k) * 4;
  }
}

//! The vertex lines of a text OFF file, from `c` on (after the counts).
template <typename Soup>
void parse_off_vertices(Text_cursor& c, long long nv, bool homogeneous, Soup& soup) {
  const int coords = homogeneous ? 4 : 3;
  soup.points.resize(static_cast<std::size_t>(nv));
  for (long long v = 0; v < nv; ++v) {
    c.skip_space(true);
    if (c.at_end()) c.fail("expected vertex " + std::to_string(v) + " of " + std::to_string(nv) + ", found the end of the file");
    double x[4] = {0, 0, 0, 1};
    for (int i = 0; i < coords; ++i) {
      if (i > 0) c.skip_blanks();
      if (c.at_eol() || *c.pos() == '#')
        c.fail("vertex " + std::to_string(v) + ": expected " + std::to_string(coords) + " coordinates, found " +
               std::to_string(i));
      if (!c.try_real(x[i])) c.fail("vertex " + std::to_string(v) + ": expected a coordinate, found " + c.found(c.pos()));
    }
    soup.points[v] = {x[0] / x[3], x[1] / x[3], x[2] / x[3]};
    if (!is_finite(soup.points[v]))
      c.fail("vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
    c.skip_line();  // normals, colours, texture coordinates
  }
}

//! The face lines of a text OFF file, from `c` on (after the last vertex line). Writes only
//! the faces of `soup`, so that it may run beside `parse_off_vertices`.
template <typename Soup>
void parse_off_faces(Text_cursor& c, long long nf, long long nv, bool allow_polygons, Soup& soup) {
  reserve_soup_faces(soup, static_cast<std::size_t>(nf));
  std::vector<index_t> poly;
  for (long long f = 0; f < nf; ++f) {
    c.skip_space(true);
    if (c.at_end()) c.fail("expected face " + std::to_string(f) + " of " + std::to_string(nf) + ", found the end of the file");
    const char* face_at = c.pos();
    const long long n = c.integer("the vertex count of a face");
    if (n < 0) c.fail_at(face_at, "face " + std::to_string(f) + ": negative vertex count " + std::to_string(n));
    if (!allow_polygons && n != 4) c.fail_at(face_at, non_quad_message(static_cast<std::size_t>(f), n));
    // Each index takes at least 2 bytes: a lying degree is refused before allocating.
    if (static_cast<unsigned long long>(n) > c.remaining() / 2 + 1)
      c.fail_at(face_at, "face " + std::to_string(f) + " declares " + std::to_string(n) +
                             " vertices, more than the rest of the file can hold");
    poly.resize(static_cast<std::size_t>(n));
    for (long long k = 0; k < n; ++k) {
      c.skip_blanks();
      if (c.at_eol() || *c.pos() == '#')
        c.fail("face " + std::to_string(f) + ": expected " + std::to_string(n) + " vertex indices, found " +
               std::to_string(k));
      const char* idx_at = c.pos();
      const long long i = c.integer("a vertex index");
      if (i < 0 || i >= nv)
        c.fail_at(idx_at, "face " + std::to_string(f) + " refers to vertex " + std::to_string(i) +
                              ", but the file has " + std::to_string(nv) + " vertices");
      poly[k] = static_cast<index_t>(i);
    }
    add_soup_face(soup, poly.data(), poly.data() + n);
    c.skip_line();  // a face colour
  }
}

//! `Soup`: Polygon_soup, or Quad_soup when `allow_polygons` is false. `threads` >= 2: a
//! large file's faces are parsed on a second thread (the same soup, the same messages).
template <typename Soup>
void parse_off(const Mesh_file& file, bool allow_polygons, Soup& soup, unsigned threads = 1) {
  Text_cursor c(file, true);
  c.skip_space(true);
  const char* kw_at = c.pos();
  std::string kw = c.word();
  std::size_t j = 0;
  bool homogeneous = false;
  if (kw.compare(j, 2, "ST") == 0) j += 2;
  if (j < kw.size() && kw[j] == 'C') ++j;
  if (j < kw.size() && kw[j] == 'N') ++j;
  if (j < kw.size() && kw[j] == '4') { homogeneous = true; ++j; }
  if (j < kw.size() && kw[j] == 'n') c.fail_at(kw_at, "n-dimensional OFF ('" + kw + "') is not a surface mesh");
  if (kw.substr(j) != "OFF") {
    if (kw.substr(j) == "SKEL") c.fail_at(kw_at, "a SKEL file holds no faces");
    c.fail_at(kw_at, "expected the OFF header keyword (OFF, COFF, NOFF, STOFF, 4OFF), found " + c.found(kw_at));
  }
  c.skip_blanks();
  if (c.pos() + 6 <= c.end() && std::strncmp(c.pos(), "BINARY", 6) == 0 && c.token_ends(c.pos() + 6)) {
    if (kw.size() != 3 + (homogeneous ? 1 : 0))
      c.fail_at(kw_at, "binary OFF with normals, colours or texture coordinates ('" + kw + " BINARY') is not read");
    c.skip_line();
    parse_off_binary(file, c, homogeneous, allow_polygons, soup);
    return;
  }
  c.skip_space(true);
  const char* counts_at = c.pos();
  const long long nv = c.integer("the vertex count");
  c.skip_space(true);
  const char* nf_at = c.pos();
  const long long nf = c.integer("the face count");
  c.skip_blanks();
  if (!c.at_eol() && *c.pos() != '#') c.integer("the edge count");  // unused, may be absent
  c.skip_line();
  // A vertex takes at least 6 bytes ("0 0 0\n"), a face at least 2 ("0\n").
  check_count_fits(c, counts_at, nv, "vertex", "vertices", 6, c.remaining());
  check_count_fits(c, nf_at, nf, "face", "faces", 2, c.remaining() - std::min<std::size_t>(c.remaining(), 6 * nv));

  if (threads < 2 || nv + nf < (1 << 16)) {
    parse_off_vertices(c, nv, homogeneous, soup);
    parse_off_faces(c, nf, nv, allow_polygons, soup);
    return;
  }
  // A large file: the faces are parsed on a second thread while this one parses the
  // vertices. Where the faces begin is found by skipping exactly what the vertex parser
  // skips on a valid file (per vertex: blanks, empty and comment lines, then its line).
  // The soup and every message are those of the parse in sequence: a refusal among the
  // vertices comes first, as in the file; if the vertex parser ends elsewhere than the
  // scan (it then has refused the file), the faces' result is never used.
  Text_cursor d = c;
  for (long long v = 0; v < nv && !d.at_end(); ++v) {
    d.skip_space(true);
    d.skip_line();
  }
  const char* const faces_at = d.pos();
  auto faces = std::async(std::launch::async, [&soup, d, nf, nv, allow_polygons]() mutable {
    parse_off_faces(d, nf, nv, allow_polygons, soup);
  });
  try {
    parse_off_vertices(c, nv, homogeneous, soup);
  } catch (...) {
    faces.wait();
    throw;
  }
  if (c.pos() == faces_at) {
    faces.get();  // its refusal, if any
    return;
  }
  faces.wait();  // cannot happen on a file the vertex parser accepted; kept as the guarantee
  release_soup_faces(soup);
  parse_off_faces(c, nf, nv, allow_polygons, soup);
}

} // namespace internal
} // namespace quadpart

#endif
