//! \file io/write_iges.h
//! `write_iges`: `Bspline_surface`s as IGES 5.3 entity 128 (rational B-spline surface,
//! all weights 1, flagged polynomial), one independent entity per patch, in the fixed
//! 80-column format: Start, Global, Directory Entry, Parameter Data and Terminate
//! sections. Written atomically (temporary name, then rename).
#ifndef QUADPART_IO_WRITE_IGES_H
#define QUADPART_IO_WRITE_IGES_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/io/internal/atomic_file.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace quadpart {

struct Iges_options {
  //! Knots written: `clamped` (default; converted exactly, what CAD systems expect) or
  //! `uniform` (the surfaces' own knots t_k = k − 3, unclamped, same domain).
  Knot_form knot_form = Knot_form::clamped;
  //! Global section, parameters 18 and 25 (format YYYYMMDD.HHNNSS). Fixed by default so
  //! that identical surfaces give identical files.
  std::string timestamp = "19700101.000000";
  std::string author, organisation;  //!< parameters 21 and 22 (blank when empty)
  std::string file_name = "surfaces.igs";  //!< parameter 4 (the path's file name when written to a path)
};

namespace internal {

//! Shortest round-trip decimal with a decimal point and an upper-case exponent, as IGES
//! and STEP reals need ("1." not "1", "1.5E-07").
inline std::string cad_real(double x) {
  if (!std::isfinite(x)) throw Error("CAD export: non-finite coordinate");
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  const std::size_t e = s.find_first_of("eE");
  std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e + 1);
  if (mantissa.find('.') == std::string::npos) mantissa += '.';
  return exponent.empty() ? mantissa : mantissa + "E" + exponent;
}

inline std::string iges_string(const std::string& s) { return s.empty() ? std::string() : std::to_string(s.size()) + "H" + s; }

//! One 80-column line: data in columns 1–72, section letter in 73, sequence in 74–80.
inline void iges_line(std::ostream& out, const std::string& data, char section, int seq) {
  char tail[9];
  std::snprintf(tail, sizeof tail, "%c%7d", section, seq);
  out << data << std::string(72 - data.size(), ' ') << tail << '\n';
}

//! Splits delimited tokens into lines of at most `width` columns, never inside a token.
inline std::vector<std::string> iges_wrap(const std::vector<std::string>& tokens, std::size_t width) {
  std::vector<std::string> lines(1);
  for (const std::string& t : tokens) {
    if (t.size() > width) throw Error("IGES export: parameter longer than a line: " + t);
    if (lines.back().size() + t.size() > width) lines.emplace_back();
    lines.back() += t;
  }
  return lines;
}

//! Parameters of one entity 128, each token ending with its delimiter.
inline std::vector<std::string> iges_entity_128(const Bspline_surface& s) {
  const int nu = s.num_control_points_u(), nv = s.num_control_points_v();
  std::vector<std::string> t;
  auto add = [&](const std::string& v) { t.push_back(v + ","); };
  add("128");
  add(std::to_string(nu - 1));  // K1: upper index of the u sum
  add(std::to_string(nv - 1));  // K2
  add("3");                     // M1: degree in u
  add("3");                     // M2
  add("0");                     // PROP1: not closed in u
  add("0");                     // PROP2: not closed in v
  add("1");                     // PROP3: polynomial (all weights equal)
  add("0");                     // PROP4: not periodic in u
  add("0");                     // PROP5: not periodic in v
  for (double k : s.knots_u()) add(cad_real(k));
  for (double k : s.knots_v()) add(cad_real(k));
  for (int i = 0; i < nu * nv; ++i) add("1.");
  for (const Vec3& p : s.control_points()) {  // u index fastest, as IGES orders them
    add(cad_real(p.x));
    add(cad_real(p.y));
    add(cad_real(p.z));
  }
  add("0.");
  add(cad_real(s.u_max()));
  add("0.");
  t.push_back(cad_real(s.v_max()) + ";");
  return t;
}

} // namespace internal

//! Writes the IGES file to `out`: one entity 128 per surface, in order (entity k has
//! the Directory Entry lines 2k+1, 2k+2 and label "PATCH", subscript k). Units: mm.
inline void write_iges(std::ostream& out, const std::vector<Bspline_surface>& surfaces, const Iges_options& options = {}) {
  std::vector<Bspline_surface> export_form;
  export_form.reserve(surfaces.size());
  double max_coord = 0;
  for (const Bspline_surface& s : surfaces) {
    export_form.push_back(options.knot_form == Knot_form::clamped ? s.to_clamped() : s);
    for (const Vec3& p : s.control_points())
      max_coord = std::max({max_coord, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  }
  if (options.knot_form == Knot_form::uniform)
    for (std::size_t k = 0; k < surfaces.size(); ++k)
      if (surfaces[k].knot_form() != Knot_form::uniform)
        throw Invalid_parameter("write_iges: surface " + std::to_string(k) + " is clamped and cannot be written with uniform knots");
  using internal::cad_real;
  using internal::iges_string;
  int seq = 0;
  // Start section.
  internal::iges_line(out, "quadpart: uniform bicubic B-spline surfaces, one entity 128 per patch", 'S', ++seq);
  const int s_lines = seq;
  // Global section.
  std::vector<std::string> g = {
      "1H,,", "1H;,", iges_string("quadpart") + ",", iges_string(options.file_name) + ",",
      iges_string("quadpart") + ",", iges_string("0.1.0") + ",", "32,", "38,", "6,", "308,", "15,",
      iges_string("quadpart") + ",", "1.,", "2,", iges_string("MM") + ",", "1,", "1.,",
      iges_string(options.timestamp) + ",", cad_real(std::max(1e-10, 1e-9 * max_coord)) + ",",
      cad_real(max_coord) + ",", iges_string(options.author) + ",", iges_string(options.organisation) + ",",
      "11,", "0,", iges_string(options.timestamp) + ";"};
  seq = 0;
  for (const std::string& line : internal::iges_wrap(g, 72)) internal::iges_line(out, line, 'G', ++seq);
  const int g_lines = seq;
  // Parameter data first (the directory needs its line numbers), then the directory.
  std::vector<std::vector<std::string>> params;
  params.reserve(export_form.size());
  for (const Bspline_surface& s : export_form) params.push_back(internal::iges_wrap(internal::iges_entity_128(s), 64));
  int p_start = 1;
  seq = 0;
  for (std::size_t k = 0; k < params.size(); ++k) {
    char line[160];
    std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8d%8d%8d%8s", 128, p_start, 0, 0, 0, 0, 0, 0, "00000000");
    internal::iges_line(out, line, 'D', ++seq);
    std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8s%8s%8s%8d", 128, 0, 0, static_cast<int>(params[k].size()), 0,
                  "", "", "PATCH", static_cast<int>(k));
    internal::iges_line(out, line, 'D', ++seq);
    p_start += static_cast<int>(params[k].size());
  }
  const int d_lines = seq;
  seq = 0;
  for (std::size_t k = 0; k < params.size(); ++k)
    for (const std::string& data : params[k]) {
      char ptr[16];
      std::snprintf(ptr, sizeof ptr, " %7d", static_cast<int>(2 * k + 1));
      internal::iges_line(out, data + std::string(64 - data.size(), ' ') + ptr, 'P', ++seq);
    }
  const int p_lines = seq;
  char t[64];
  std::snprintf(t, sizeof t, "S%7dG%7dD%7dP%7d", s_lines, g_lines, d_lines, p_lines);
  internal::iges_line(out, t, 'T', 1);
}

//! Writes `path` atomically; see the stream overload.
inline void write_iges(const std::string& path, const std::vector<Bspline_surface>& surfaces, Iges_options options = {}) {
  const std::size_t slash = path.find_last_of('/');
  options.file_name = slash == std::string::npos ? path : path.substr(slash + 1);
  internal::write_file_atomically(path, [&](std::ostream& out) { write_iges(out, surfaces, options); });
}

} // namespace quadpart

#endif
