// layout.json (doc/command_line.md), written compact and streamed: a 10^6-face layout
// is never held in memory as a JSON tree. Header-only, so that benchmark/ measures
// the same writer as the command-line tool.
#ifndef QUADPART_CLI_WRITE_LAYOUT_JSON_H
#define QUADPART_CLI_WRITE_LAYOUT_JSON_H

#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/layout/region_layout.h>

#include <nlohmann/json.hpp>

#include <charconv>
#include <cstddef>
#include <ostream>
#include <string>
#include <type_traits>

namespace cli {

//! Compact JSON text (no spaces or newlines, as nlohmann's `dump()` writes it) streamed
//! to `out` through a one-megabyte buffer, so that a large file (layout.json) is never
//! held in memory as a tree. The caller writes the structure: `raw` for punctuation
//! and keys it knows to need no escaping, `number`, `boolean`, `string` for values.
class Compact_json_writer {
public:
  explicit Compact_json_writer(std::ostream& out) : out_(out) { buffer_.reserve(chunk + 64); }
  Compact_json_writer& raw(const char* text) {
    buffer_ += text;
    return spill();
  }
  template <typename Integer, typename = std::enable_if_t<std::is_integral<Integer>::value>>
  Compact_json_writer& number(Integer value) {
    char digits[24];
    const std::to_chars_result r = std::to_chars(digits, digits + sizeof digits, value);
    buffer_.append(digits, r.ptr);
    return spill();
  }
  Compact_json_writer& boolean(bool value) { return raw(value ? "true" : "false"); }
  Compact_json_writer& string(const std::string& value) {
    buffer_ += nlohmann::json(value).dump();
    return spill();
  }
  //! Writes what is buffered; call once at the end.
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

private:
  static constexpr std::size_t chunk = std::size_t(1) << 20;
  Compact_json_writer& spill() {
    if (buffer_.size() >= chunk) flush();
    return *this;
  }
  std::ostream& out_;
  std::string buffer_;
};

//! layout.json (doc/command_line.md), compact and streamed, for either kind of layout:
//! every region's corners, its size a×b and the [face, i, j] of its faces. Quad patches
//! list their four grid corners and `from_annulus`; bi-monotone partitions their turning
//! corners, `bimonotone` and `planar`.
inline void write_layout_json(const std::string& path, const quadpart::Patch_layout& L) {
  const bool partitions = L.kind == quadpart::Layout_kind::bimonotone_partitions;
  quadpart::internal::write_file_atomically(path, [&](std::ostream& out) {
    Compact_json_writer w(out);
    w.raw("{\"schema_version\":1,\"face_fields\":[\"face\",\"i\",\"j\"],\"corner_order\":");
    if (partitions)
      w.string("grid points where the partition boundary turns, sorted by (j, i)")
          .raw(",\"size\":")
          .string("a x b is the extent of the partition's grid; its faces fill one segment of every row and column");
    else
      w.string("grid points (0,0), (a,0), (a,b), (0,b)");
    w.raw(",\"patches\":[");
    for (std::size_t p = 0; p < L.patches.size(); ++p) {
      const quadpart::Patch& P = L.patches[p];
      w.raw(p ? ",{\"id\":" : "{\"id\":").number(p).raw(",\"structured\":").boolean(P.structured);
      if (partitions) w.raw(",\"bimonotone\":true,\"planar\":").boolean(P.planar);
      w.raw(",\"a\":").number(P.a).raw(",\"b\":").number(P.b).raw(",\"corners\":[");
      for (std::size_t c = 0; c < P.corners.size(); ++c) w.raw(c ? "," : "").number(P.corners[c]);
      w.raw("]");
      if (!partitions) w.raw(",\"from_annulus\":").boolean(P.from_annulus);
      w.raw(",\"faces\":[");
      for (std::size_t k = 0; k < P.faces.size(); ++k) {
        const quadpart::index_t f = P.faces[k];
        w.raw(k ? ",[" : "[").number(f).raw(",").number(L.face_i[f]).raw(",").number(L.face_j[f]).raw("]");
      }
      w.raw("]}");
    }
    w.raw("]}\n");
    w.flush();
  });
}

//! report.json's `checks` of either kind of layout (doc/command_line.md).
inline nlohmann::ordered_json layout_checks_json(const quadpart::Patch_layout& L) {
  const quadpart::Patch_layout_checks& c = L.checks;
  if (L.kind == quadpart::Layout_kind::bimonotone_partitions)
    return {{"bimonotone", c.bimonotone},
            {"no_interior_extraordinary_vertex", c.no_interior_extraordinary_vertex},
            {"no_feature_edge_inside", c.no_feature_edge_inside}};
  return {{"structured_disks", c.structured_disks},
          {"no_interior_extraordinary_vertex", c.no_interior_extraordinary_vertex},
          {"no_dangling_track", c.no_dangling_track}};
}

} // namespace cli

#endif
