//! \file io/internal/parse_ply.h
//! PLY (ASCII, binary little and big endian) into a polygon soup: the `vertex`
//! element's `x`, `y`, `z` and the `face` element's `vertex_indices` (or
//! `vertex_index`) list; every other property and element, of any type and in any
//! order, is read past. A value is read in its declared type and then converted to
//! double (a `float` coordinate is the float, as CGAL's PLY reader gives it).
#ifndef QUADPART_IO_INTERNAL_PARSE_PLY_H
#define QUADPART_IO_INTERNAL_PARSE_PLY_H

#include <quadpart/io/internal/mesh_file.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_soup.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace quadpart {
namespace internal {

enum class Ply_type { i8, u8, i16, u16, i32, u32, f32, f64 };

inline bool ply_type_from_name(const std::string& s, Ply_type& t) {
  static const struct { const char* a; const char* b; Ply_type t; } names[] = {
      {"char", "int8", Ply_type::i8},      {"uchar", "uint8", Ply_type::u8},     {"short", "int16", Ply_type::i16},
      {"ushort", "uint16", Ply_type::u16}, {"int", "int32", Ply_type::i32},      {"uint", "uint32", Ply_type::u32},
      {"float", "float32", Ply_type::f32}, {"double", "float64", Ply_type::f64}};
  for (const auto& n : names)
    if (s == n.a || s == n.b) { t = n.t; return true; }
  return false;
}
inline std::size_t ply_size(Ply_type t) {
  switch (t) {
    case Ply_type::i8: case Ply_type::u8: return 1;
    case Ply_type::i16: case Ply_type::u16: return 2;
    case Ply_type::i32: case Ply_type::u32: case Ply_type::f32: return 4;
    default: return 8;
  }
}
inline bool ply_integral(Ply_type t) { return t != Ply_type::f32 && t != Ply_type::f64; }

struct Ply_property {
  std::string name;
  bool list = false;
  Ply_type count_type = Ply_type::u8, type = Ply_type::f32;
  int role = -1;  // 0, 1, 2: x, y, z of `vertex`; 3: the index list of `face`; -1: skipped
};
struct Ply_element {
  std::string name;
  long long count = 0;
  std::vector<Ply_property> properties;
  const char* declared_at = nullptr;
};

//! Reads one binary value of type `t` at `p` (`swap`: the file's byte order is not the machine's).
inline double ply_binary_value(const char* p, Ply_type t, bool swap) {
  unsigned char b[8];
  const std::size_t n = ply_size(t);
  std::memcpy(b, p, n);
  if (swap)
    for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
  switch (t) {
    case Ply_type::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case Ply_type::u8: return b[0];
    case Ply_type::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case Ply_type::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case Ply_type::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case Ply_type::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case Ply_type::f32: { float v; std::memcpy(&v, b, 4); return v; }
    default: { double v; std::memcpy(&v, b, 8); return v; }
  }
}

//! `Soup`: Polygon_soup, or Quad_soup when `allow_polygons` is false.
template <typename Soup>
void parse_ply(const Mesh_file& file, bool allow_polygons, Soup& soup) {
  // Header: line by line, ASCII.
  Text_cursor h(file, false);
  auto line_words = [&h]() {
    std::vector<std::string> w;
    for (;;) {
      h.skip_blanks();
      if (h.at_eol()) break;
      w.push_back(h.word());
      if (w.back().empty()) h.fail("expected a header word, found " + h.found(h.pos()));
    }
    h.skip_line();
    return w;
  };
  if (line_words() != std::vector<std::string>{"ply"}) h.fail_at(h.begin(), "expected the PLY magic line 'ply'");
  enum { ascii, little, big } format = ascii;
  bool have_format = false;
  std::vector<Ply_element> elements;
  for (;;) {
    if (h.at_end()) h.fail("the header has no 'end_header' line");
    const char* at = h.pos();
    std::vector<std::string> w = line_words();
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() < 2 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        h.fail_at(at, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      format = w[1] == "ascii" ? ascii : (w[1] == "binary_little_endian" ? little : big);
      have_format = true;
    } else if (w[0] == "element") {
      if (w.size() != 3) h.fail_at(at, "expected 'element NAME COUNT'");
      Ply_element e;
      e.name = w[1];
      e.declared_at = at;
      long long count = 0;
      auto r = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
      if (r.ec != std::errc() || r.ptr != w[2].data() + w[2].size())
        h.fail_at(at, "expected the count of element '" + e.name + "', found '" + w[2] + "'");
      if (count < 0) h.fail_at(at, "negative count " + w[2] + " of element '" + e.name + "'");
      e.count = count;
      elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (elements.empty()) h.fail_at(at, "a property before any element");
      Ply_property p;
      if (w.size() == 5 && w[1] == "list") {
        p.list = true;
        if (!ply_type_from_name(w[2], p.count_type) || !ply_type_from_name(w[3], p.type) || !ply_integral(p.count_type))
          h.fail_at(at, "expected 'property list COUNT_TYPE TYPE NAME' with PLY types, found '" + w[2] + " " + w[3] + "'");
        p.name = w[4];
      } else if (w.size() == 3) {
        if (!ply_type_from_name(w[1], p.type)) h.fail_at(at, "unknown PLY type '" + w[1] + "'");
        p.name = w[2];
      } else {
        h.fail_at(at, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      elements.back().properties.push_back(p);
    } else {
      h.fail_at(at, "expected a PLY header line (format, element, property, comment, end_header), found '" + w[0] + "'");
    }
  }
  if (!have_format) h.fail("the header has no 'format' line");

  // Which element and property hold what we read.
  long long nv = 0;
  for (Ply_element& e : elements)
    if (e.name == "vertex") {
      int found = 0;
      for (Ply_property& p : e.properties)
        if (!p.list && (p.name == "x" || p.name == "y" || p.name == "z")) {
          p.role = p.name[0] - 'x';
          ++found;
        }
      if (found != 3) h.fail_at(e.declared_at, "element 'vertex' lacks one of the properties x, y, z");
      nv = e.count;
    }
  for (Ply_element& e : elements)
    if (e.name == "face") {
      bool found = false;
      for (Ply_property& p : e.properties)
        if (!found && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
          p.role = 3;
          found = true;
        }
      if (!found) h.fail_at(e.declared_at, "element 'face' has no list property 'vertex_indices'");
    }

  // Counts against the bytes left, before allocating: a binary instance takes the sum
  // of its scalar and list-count sizes, an ASCII one two bytes a value.
  const std::size_t body = h.remaining();
  {
    unsigned long long needed = 0;
    for (const Ply_element& e : elements) {
      std::size_t min_bytes = 0;
      for (const Ply_property& p : e.properties)
        min_bytes += format == ascii ? 2 : ply_size(p.list ? p.count_type : p.type);
      if (e.count > static_cast<long long>(std::numeric_limits<index_t>::max()) && (e.name == "vertex" || e.name == "face"))
        h.fail_at(e.declared_at, "element '" + e.name + "' count " + std::to_string(e.count) + " exceeds the largest supported");
      if (min_bytes > 0 && static_cast<unsigned long long>(e.count) > (body + 1) / min_bytes)
        h.fail_at(e.declared_at, "declares " + std::to_string(e.count) + " '" + e.name + "' elements, but the " +
                                     std::to_string(body) + " bytes after the header can hold at most " +
                                     std::to_string((body + 1) / min_bytes));
      needed += static_cast<unsigned long long>(e.count) * min_bytes;
      if (needed > body + 1)
        h.fail_at(e.declared_at, "the element counts need at least " + std::to_string(needed) + " bytes, but only " +
                                     std::to_string(body) + " follow the header");
    }
  }

  const bool binary = format != ascii;
  const bool swap = binary && ((format == big) != (__BYTE_ORDER__ == __ORDER_BIG_ENDIAN__));
  Text_cursor c(file, !binary);
  c.set_pos(h.pos());
  const char* const base = file.data();
  const char* const end = base + file.size();

  std::size_t element_index = 0;
  long long instance = 0;
  auto where = [&]() {
    return "element '" + elements[element_index].name + "' " + std::to_string(instance);
  };
  // One value of type `t`; integers are checked to be whole.
  auto value = [&](Ply_type t) -> double {
    if (binary) {
      const std::size_t n = ply_size(t);
      if (static_cast<std::size_t>(end - c.pos()) < n)
        c.fail_byte(static_cast<std::size_t>(c.pos() - base), "the file ends inside " + where() + " (truncated binary PLY)");
      double v = ply_binary_value(c.pos(), t, swap);
      c.set_pos(c.pos() + n);
      return v;
    }
    c.skip_space(false);
    if (c.at_end()) c.fail("the file ends inside " + where());
    if (t == Ply_type::f32) {
      float f;
      if (!c.try_real(f)) c.fail(where() + ": expected a float, found " + c.found(c.pos()));
      return f;
    }
    if (t == Ply_type::f64) {
      double d;
      if (!c.try_real(d)) c.fail(where() + ": expected a double, found " + c.found(c.pos()));
      return d;
    }
    long long i;
    if (!c.try_integer(i) || (c.pos() < c.end() && *c.pos() == '/'))
      c.fail(where() + ": expected an integer, found " + c.found(c.pos()));
    return static_cast<double>(i);
  };

  std::vector<index_t> poly;
  for (element_index = 0; element_index < elements.size(); ++element_index) {
    const Ply_element& e = elements[element_index];
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    // A face element's instances are faces (several face elements append).
    if (is_vertex) soup.points.resize(static_cast<std::size_t>(e.count));
    if (is_face) reserve_soup_faces(soup, static_cast<std::size_t>(e.count));
    for (instance = 0; instance < e.count; ++instance) {
      double xyz[3] = {0, 0, 0};
      if (!binary) c.skip_space(false);
      const char* instance_at = c.pos();
      for (const Ply_property& p : e.properties) {
        if (!p.list) {
          const double v = value(p.type);
          if (p.role >= 0) xyz[p.role] = v;
          continue;
        }
        const char* count_at = c.pos();
        const double nd = value(p.count_type);
        if (nd < 0) c.fail_at(count_at, where() + ": negative list length " + std::to_string(static_cast<long long>(nd)));
        const long long n = static_cast<long long>(nd);
        const std::size_t left = static_cast<std::size_t>(end - c.pos());
        if (binary && static_cast<unsigned long long>(n) > left / ply_size(p.type))
          c.fail_byte(static_cast<std::size_t>(count_at - base),
                      "the file ends inside " + where() + ": its list of " + std::to_string(n) + " values needs " +
                          std::to_string(static_cast<unsigned long long>(n) * ply_size(p.type)) + " bytes, " +
                          std::to_string(left) + " are left (truncated binary PLY)");
        if (!binary && static_cast<unsigned long long>(n) > left / 2 + 1)
          c.fail_at(count_at, where() + ": a list of " + std::to_string(n) + " values, more than the rest of the file holds");
        if (p.role == 3) {
          const std::size_t f = static_cast<std::size_t>(instance);
          if (!allow_polygons && n != 4) {
            if (binary) c.fail_byte(static_cast<std::size_t>(count_at - base), non_quad_message(f, n));
            c.fail_at(count_at, non_quad_message(f, n));
          }
          poly.resize(static_cast<std::size_t>(n));
          for (long long k = 0; k < n; ++k) {
            const char* idx_at = c.pos();
            const double i = value(p.type);
            if (!(i >= 0 && i < static_cast<double>(nv)) || i != static_cast<double>(static_cast<long long>(i))) {
              const bool whole = std::abs(i) < 9e18 && i == static_cast<double>(static_cast<long long>(i));
              const std::string msg = "face " + std::to_string(f) + " refers to vertex " +
                                      (whole ? std::to_string(static_cast<long long>(i)) : std::to_string(i)) +
                                      ", but the file has " +
                                      std::to_string(nv) + " vertices";
              if (binary) c.fail_byte(static_cast<std::size_t>(idx_at - base), msg);
              c.fail_at(idx_at, msg);
            }
            poly[k] = static_cast<index_t>(i);
          }
          add_soup_face(soup, poly.data(), poly.data() + poly.size());
        } else {
          for (long long k = 0; k < n; ++k) value(p.type);
        }
      }
      if (is_vertex) {
        soup.points[static_cast<std::size_t>(instance)] = {xyz[0], xyz[1], xyz[2]};
        if (!is_finite(soup.points[static_cast<std::size_t>(instance)])) {
          const std::string msg = "vertex " + std::to_string(instance) + " has a non-finite coordinate (NaN or infinity)";
          if (binary) c.fail_byte(static_cast<std::size_t>(instance_at - base), msg);
          c.fail_at(instance_at, msg);
        }
      }
    }
  }
}

} // namespace internal
} // namespace quadpart

#endif
