//! \file io/internal/parse_obj.h
//! Wavefront OBJ into a polygon soup: `v x y z [w] [r g b]` (the first three numbers
//! are the point), `f` with `v`, `v/vt`, `v//vn` or `v/vt/vn` tokens, 1-based or
//! negative (relative to the vertices read so far) indices; `vt`, `vn`, `vp`, `g`,
//! `o`, `s`, `usemtl`, `mtllib`, `l`, `p`, the free-form statements and `#` comments
//! are skipped. Another statement is refused, naming its line (as CGAL's reader does).
#ifndef QUADPART_IO_INTERNAL_PARSE_OBJ_H
#define QUADPART_IO_INTERNAL_PARSE_OBJ_H

#include <quadpart/io/internal/mesh_file.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_soup.h>

#include <cstring>
#include <string>
#include <vector>

namespace quadpart {
namespace internal {

inline bool obj_skipped_statement(const char* s, std::size_t n) {
  static const char* const skipped[] = {
      "vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib", "l", "p", "bevel", "lod", "ctech", "c_interp",
      "usemap", "stech", "d_interp", "shadow_obj", "trace_obj", "maplib", "cstype", "deg", "step", "bmat",
      "con", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "surf_1", "q0_1", "q1_1",
      "curv2d_1", "surf_2", "q0_2", "q1_2", "curv2d_2", "bsp", "bzp", "cdc", "cdp", "res"};
  for (const char* k : skipped)
    if (std::strlen(k) == n && std::memcmp(k, s, n) == 0) return true;
  return false;
}

//! `Soup`: Polygon_soup, or Quad_soup when `allow_polygons` is false.
template <typename Soup>
void parse_obj(const Mesh_file& file, bool allow_polygons, Soup& soup) {
  Text_cursor c(file, true);
  // The face with the largest forward index, checked once all vertices are known
  // (a face may name a vertex that a later line defines).
  long long max_index = -1;
  std::size_t max_face = 0;
  const char* max_at = nullptr;
  std::vector<index_t> poly;
  while (!c.at_end()) {
    c.skip_blanks();
    if (c.at_end()) break;
    const char ch = *c.pos();
    if (ch == '\n') { c.set_pos(c.pos() + 1); continue; }
    if (ch == '#') { c.skip_line(); continue; }
    const char* kw = c.pos();
    const char* e = kw;
    while (e < c.end() && !is_space(*e) && *e != '\0' && *e != '#') ++e;
    const std::size_t n = static_cast<std::size_t>(e - kw);
    c.set_pos(e);
    if (n == 1 && *kw == 'v') {
      double x[3];
      for (int i = 0; i < 3; ++i) {
        c.skip_blanks();
        if (!c.try_real(x[i]))
          c.fail("vertex " + std::to_string(soup.points.size()) + ": expected 3 coordinates, found " + c.found(c.pos()));
      }
      soup.points.push_back({x[0], x[1], x[2]});
      if (!is_finite(soup.points.back()))
        c.fail_at(kw, "vertex " + std::to_string(soup.points.size() - 1) + " has a non-finite coordinate (NaN or infinity)");
      c.skip_line();  // w, colours
    } else if (n == 1 && *kw == 'f') {
      const std::size_t f = num_soup_faces(soup);
      poly.clear();
      for (;;) {
        c.skip_blanks();
        if (c.at_eol() || *c.pos() == '#') break;
        const char* idx_at = c.pos();
        long long i = 0;
        if (!c.try_integer(i)) c.fail("face " + std::to_string(f) + ": expected a vertex index, found " + c.found(idx_at));
        while (!c.at_end() && !is_space(*c.pos()) && *c.pos() != '#') c.set_pos(c.pos() + 1);  // "/vt/vn"
        if (i == 0) c.fail_at(idx_at, "face " + std::to_string(f) + ": vertex index 0 (OBJ indices start at 1)");
        long long v;
        if (i < 0) {
          v = static_cast<long long>(soup.points.size()) + i;
          if (v < 0)
            c.fail_at(idx_at, "face " + std::to_string(f) + ": relative vertex index " + std::to_string(i) +
                                  " reaches before the first vertex (" + std::to_string(soup.points.size()) +
                                  " read so far)");
        } else {
          v = i - 1;
          if (v > max_index) { max_index = v; max_face = f; max_at = idx_at; }
        }
        if (v > static_cast<long long>(std::numeric_limits<index_t>::max()))
          c.fail_at(idx_at, "face " + std::to_string(f) + ": vertex index " + std::to_string(i) + " is too large");
        poly.push_back(static_cast<index_t>(v));
      }
      if (!allow_polygons && poly.size() != 4) c.fail_at(kw, non_quad_message(f, static_cast<long long>(poly.size())));
      add_soup_face(soup, poly.data(), poly.data() + poly.size());
      c.skip_line();
    } else if (obj_skipped_statement(kw, n)) {
      c.skip_line();
    } else {
      c.fail_at(kw, "expected an OBJ statement (v, f, vt, vn, g, o, s, usemtl, mtllib, ...), found " + c.found(kw));
    }
  }
  if (max_index >= static_cast<long long>(soup.points.size()))
    c.fail_at(max_at, "face " + std::to_string(max_face) + " refers to vertex " + std::to_string(max_index + 1) +
                          ", but the file has " + std::to_string(soup.points.size()) + " vertices");
}

} // namespace internal
} // namespace quadpart

#endif
