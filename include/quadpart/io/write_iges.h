//! \file io/write_iges.h
//! `write_iges`: `Bspline_surface`s as IGES 5.3 entity 128 (rational B-spline surface,
//! all weights 1, flagged polynomial), one independent entity per patch, or as trimmed
//! surfaces (entity 144 with 142 and 126, one per bi-monotone partition), in the fixed
//! 80-column format: Start, Global, Directory Entry, Parameter Data and Terminate
//! sections. Written atomically (temporary name, then rename). A B-rep (io/brep.h) is
//! written with the IGES B-rep entities 186/514/510/508/504/502 (see that overload).
#ifndef QUADPART_IO_WRITE_IGES_H
#define QUADPART_IO_WRITE_IGES_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/knot_form.h>
#include <quadpart/fitting/trim_curve.h>
#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/io/partition_brep.h>
#include <quadpart/io/patch_brep.h>

#include <algorithm>
#include <charconv>
#include <array>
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
  //! B-rep files (`write_iges(…, const Brep&, …)`): the largest minimum resolution (Global
  //! parameter 19) as a fraction of the mesh's bounding-box diagonal; the file states the
  //! B-rep's measured gap up to it (`internal::brep_uncertainty`).
  double brep_resolution = 1e-7;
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

//! One entity of the Directory Entry and Parameter Data sections.
struct Iges_entity {
  int type = 0, form = 0;
  std::string status = "00000000";  //!< blank, subordinate, entity use, hierarchy (2 digits each)
  std::string label;
  int subscript = 0;
  std::vector<std::string> parameters;  //!< tokens, each ending with its delimiter
};

//! Parameters of an entity 126 of degree 1 (a polyline, polynomial): the control points
//! are `points`, knots (0, 0, 1, …, n − 1, n, n). `planar_z` marks a curve in the plane
//! z = 0 (a parameter-space curve, normal (0, 0, 1)).
inline std::vector<std::string> iges_entity_126_polyline(const std::vector<Vec3>& points, bool closed, bool planar_z) {
  const int n = static_cast<int>(points.size()) - 1;
  if (n < 1) throw Invalid_parameter("IGES export: a polyline needs at least two points");
  std::vector<std::string> t;
  auto add = [&](const std::string& v) { t.push_back(v + ","); };
  add("126");
  add(std::to_string(n));  // K: upper index of the sum
  add("1");                // M: degree
  add(planar_z ? "1" : "0");  // PROP1: planar
  add(closed ? "1" : "0");    // PROP2: closed
  add("1");                // PROP3: polynomial
  add("0");                // PROP4: not periodic
  add("0.");
  for (int k = 0; k <= n; ++k) add(cad_real(k));
  add(cad_real(n));
  for (int k = 0; k <= n; ++k) add("1.");
  for (const Vec3& p : points) {
    add(cad_real(p.x));
    add(cad_real(p.y));
    add(cad_real(p.z));
  }
  add("0.");
  add(cad_real(n));
  add("0.");
  add("0.");
  t.push_back(std::string(planar_z ? "1." : "0.") + ";");
  return t;
}

//! The five sections for `entities` (entity k gets the Directory Entry lines 2k+1, 2k+2).
inline void iges_write_file(std::ostream& out, const std::vector<Iges_entity>& entities, const std::string& description,
                            double max_coord, const Iges_options& options, double resolution = 0) {
  int seq = 0;
  // Start section.
  iges_line(out, description, 'S', ++seq);
  const int s_lines = seq;
  // Global section.
  std::vector<std::string> g = {
      "1H,,", "1H;,", iges_string("quadpart") + ",", iges_string(options.file_name) + ",",
      iges_string("quadpart") + ",", iges_string("0.1.0") + ",", "32,", "38,", "6,", "308,", "15,",
      iges_string("quadpart") + ",", "1.,", "2,", iges_string("MM") + ",", "1,", "1.,",
      iges_string(options.timestamp) + ",", cad_real(resolution > 0 ? resolution : std::max(1e-10, 1e-9 * max_coord)) + ",",
      cad_real(max_coord) + ",", iges_string(options.author) + ",", iges_string(options.organisation) + ",",
      "11,", "0,", iges_string(options.timestamp) + ";"};
  seq = 0;
  for (const std::string& line : iges_wrap(g, 72)) iges_line(out, line, 'G', ++seq);
  const int g_lines = seq;
  // Parameter data first (the directory needs its line numbers), then the directory.
  std::vector<std::vector<std::string>> params;
  params.reserve(entities.size());
  for (const Iges_entity& e : entities) params.push_back(iges_wrap(e.parameters, 64));
  int p_start = 1;
  seq = 0;
  for (std::size_t k = 0; k < params.size(); ++k) {
    const Iges_entity& e = entities[k];
    char line[160];
    std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8d%8d%8d%8s", e.type, p_start, 0, 0, 0, 0, 0, 0, e.status.c_str());
    iges_line(out, line, 'D', ++seq);
    std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8s%8s%8s%8d", e.type, 0, 0, static_cast<int>(params[k].size()), e.form,
                  "", "", e.label.c_str(), e.subscript);
    iges_line(out, line, 'D', ++seq);
    p_start += static_cast<int>(params[k].size());
  }
  const int d_lines = seq;
  seq = 0;
  for (std::size_t k = 0; k < params.size(); ++k)
    for (const std::string& data : params[k]) {
      char ptr[16];
      std::snprintf(ptr, sizeof ptr, " %7d", static_cast<int>(2 * k + 1));
      iges_line(out, data + std::string(64 - data.size(), ' ') + ptr, 'P', ++seq);
    }
  const int p_lines = seq;
  char t[64];
  std::snprintf(t, sizeof t, "S%7dG%7dD%7dP%7d", s_lines, g_lines, d_lines, p_lines);
  iges_line(out, t, 'T', 1);
}

//! The surfaces in the requested knot form, and the largest coordinate magnitude.
inline std::vector<Bspline_surface> iges_export_form(const std::vector<Bspline_surface>& surfaces, const Iges_options& options,
                                                     double& max_coord) {
  if (options.knot_form == Knot_form::uniform)
    for (std::size_t k = 0; k < surfaces.size(); ++k)
      if (surfaces[k].knot_form() != Knot_form::uniform)
        throw Invalid_parameter("write_iges: surface " + std::to_string(k) + " is clamped and cannot be written with uniform knots");
  std::vector<Bspline_surface> export_form;
  export_form.reserve(surfaces.size());
  max_coord = 0;
  for (const Bspline_surface& s : surfaces) {
    export_form.push_back(options.knot_form == Knot_form::clamped ? s.to_clamped() : s);
    for (const Vec3& p : s.control_points())
      max_coord = std::max({max_coord, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  }
  return export_form;
}

//! Parameters of an entity 126 for a clamped cubic curve (polynomial, not planar).
inline std::vector<std::string> iges_entity_126(const Bspline_curve& c) {
  const int n = c.num_control_points();
  std::vector<std::string> t;
  auto add = [&](const std::string& v) { t.push_back(v + ","); };
  add("126");
  add(std::to_string(n - 1));  // K: upper index of the sum
  add("3");                    // M: degree
  add("0");                    // PROP1: not planar
  add("0");                    // PROP2: open
  add("1");                    // PROP3: polynomial
  add("0");                    // PROP4: not periodic
  for (double k : c.knots()) add(cad_real(k));
  for (int k = 0; k < n; ++k) add("1.");
  for (const Vec3& p : c.control_points()) {
    add(cad_real(p.x));
    add(cad_real(p.y));
    add(cad_real(p.z));
  }
  add(cad_real(c.domain_min()));
  add(cad_real(c.domain_max()));
  add("0.");
  add("0.");
  t.push_back("0.;");
  return t;
}

//! Parameters of an entity 126 of degree 1 in the plane z = 0 through (u, v) `p` with
//! knots `t` (multiplicity 2 at the ends): a pcurve of io/brep.h.
inline std::vector<std::string> iges_entity_126_pcurve(const std::vector<Parameter_point>& p, const std::vector<double>& t) {
  const int n = static_cast<int>(p.size()) - 1;
  std::vector<std::string> r;
  auto add = [&](const std::string& v) { r.push_back(v + ","); };
  for (const char* x : {"126", "", "1", "1", "0", "1", "0"}) add(*x ? x : std::to_string(n));  // K, degree 1, planar, open, polynomial
  add(cad_real(t.front()));
  for (double x : t) add(cad_real(x));
  add(cad_real(t.back()));
  for (int k = 0; k <= n; ++k) add("1.");
  for (const Parameter_point& q : p) {
    add(cad_real(q.u));
    add(cad_real(q.v));
    add("0.");
  }
  add(cad_real(t.front()));
  add(cad_real(t.back()));
  add("0.");
  add("0.");
  r.push_back("1.;");
  return r;
}

//! The B-rep's entities (see the public overload), dependent ones first.
inline void write_iges_brep(std::ostream& out, const Brep& brep, const Iges_options& options) {
  if (options.knot_form != Knot_form::clamped)
    throw Invalid_parameter("write_iges: a B-rep is written with clamped knots only");
  if (!(options.brep_resolution > 0) || !std::isfinite(options.brep_resolution))
    throw Invalid_parameter("write_iges: brep_resolution must be a positive number");
  double max_coord = 0;
  for (const Bspline_surface& s : brep.surfaces)
    for (const Vec3& p : s.control_points()) max_coord = std::max({max_coord, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  std::vector<Iges_entity> entities;
  auto de = [](std::size_t entity) { return std::to_string(2 * entity + 1) + ","; };
  const std::string dependent = "00010000", independent = "00000000";
  const std::size_t vertex_list = entities.size();
  {
    std::vector<std::string> t = {"502,", std::to_string(brep.vertices.size()) + ","};
    for (const Vec3& p : brep.vertices)
      for (double x : {p.x, p.y, p.z}) t.push_back(cad_real(x) + ",");
    t.back().back() = ';';
    entities.push_back({502, 1, dependent, "VERTICES", 0, t});
  }
  // Per edge its 3D curve and one pcurve per face (entity use 05, parametric).
  std::vector<std::size_t> curve(brep.edges.size());
  std::vector<std::array<std::size_t, 2>> pcurve(brep.edges.size());
  for (std::size_t k = 0; k < brep.edges.size(); ++k) {
    const Brep_edge& e = brep.edges[k];
    curve[k] = entities.size();
    entities.push_back({126, 0, dependent, "EDGE", static_cast<int>(k), iges_entity_126(e.curve)});
    for (int s = 0; s < 2; ++s)
      if (e.faces[s] != null_index) {
        pcurve[k][s] = entities.size();
        entities.push_back({126, 0, "00010500", "PCURVE", static_cast<int>(k), iges_entity_126_pcurve(e.pcurves[s], e.parameters)});
      }
  }
  const std::size_t edge_list = entities.size();
  {
    std::vector<std::string> t = {"504,", std::to_string(brep.edges.size()) + ","};
    for (std::size_t k = 0; k < brep.edges.size(); ++k)
      for (const std::string& x : {de(curve[k]), de(vertex_list), std::to_string(brep.edges[k].start + 1) + ",", de(vertex_list),
                                   std::to_string(brep.edges[k].end + 1) + ","})
        t.push_back(x);
    t.back().back() = ';';
    entities.push_back({504, 1, dependent, "EDGES", 0, t});
  }
  std::vector<std::size_t> face(brep.faces.size());
  for (std::size_t k = 0; k < brep.faces.size(); ++k) {
    const Brep_face& f = brep.faces[k];
    const int sub = static_cast<int>(f.patch);
    const std::size_t surface = entities.size();
    entities.push_back({128, 0, dependent, "SURFACE", sub, iges_entity_128(brep.surfaces[f.patch])});
    std::vector<std::string> loop = {"508,", std::to_string(f.loop.size()) + ","};
    for (const Brep_oriented_edge& o : f.loop) {
      const int s = o.pcurve;
      for (const std::string& x : {std::string("0,"), de(edge_list), std::to_string(o.edge + 1) + ",", std::string(o.forward ? "1," : "0,"),
                                   std::string("1,"), std::string("0,"), de(pcurve[o.edge][s])})
        loop.push_back(x);  // an edge, its orientation, one pcurve (not isoparametric)
    }
    loop.back().back() = ';';
    const std::size_t loop_entity = entities.size();
    entities.push_back({508, 1, dependent, "LOOP", sub, loop});
    face[k] = entities.size();
    entities.push_back({510, 1, dependent, "PATCH", sub, {"510,", de(surface), "1,", "1,", std::to_string(2 * loop_entity + 1) + ";"}});
  }
  for (const Brep_shell& sh : brep.shells) {
    std::vector<std::string> t = {"514,", std::to_string(sh.faces.size()) + ","};
    for (index_t f : sh.faces) {
      t.push_back(de(face[f]));
      t.push_back(brep.faces[f].same_sense ? "1," : "0,");
    }
    t.back().back() = ';';
    const std::size_t shell = entities.size();
    const int sub = static_cast<int>(sh.component);
    entities.push_back({514, sh.closed ? 1 : 2, sh.closed ? dependent : independent, "SHELL", sub, t});
    if (sh.closed) entities.push_back({186, 0, independent, "SOLID", sub, {"186,", de(shell), "1,", "0;"}});
  }
  iges_write_file(out, entities,
                  brep.trimmed ? "quadpart: B-rep of trimmed bicubic B-spline faces"
                               : "quadpart: B-rep of bicubic B-spline faces, one shell per component",
                  max_coord, options, internal::brep_uncertainty(brep, options.brep_resolution));
}

} // namespace internal

//! Writes the IGES file to `out`: one entity 128 per surface, in order (entity k has
//! the Directory Entry lines 2k+1, 2k+2 and label "PATCH", subscript k). Units: mm.
inline void write_iges(std::ostream& out, const std::vector<Bspline_surface>& surfaces, const Iges_options& options = {}) {
  double max_coord = 0;
  const std::vector<Bspline_surface> export_form = internal::iges_export_form(surfaces, options, max_coord);
  std::vector<internal::Iges_entity> entities(export_form.size());
  for (std::size_t k = 0; k < export_form.size(); ++k) {
    entities[k].type = 128;
    entities[k].label = "PATCH";
    entities[k].subscript = static_cast<int>(k);
    entities[k].parameters = internal::iges_entity_128(export_form[k]);
  }
  internal::iges_write_file(out, entities, "quadpart: uniform bicubic B-spline surfaces, one entity 128 per patch", max_coord,
                            options);
}

//! Writes trimmed surfaces (bi-monotone partitions, thesis 3.7) to `out`: for surface k
//! with trimming curve `trims[k]` the five entities 5k … 5k+4:
//! - 128 the B-spline surface (physically dependent, label "SURFACE");
//! - 126 the trimming curve in parameter space, a closed planar degree-1 B-spline in
//!   (u, v, 0) (dependent, entity use 05 "2D parametric", label "TRIMUV");
//! - 126 a model-space polyline through the surface points of the trim's vertices
//!   (dependent, "TRIMXYZ"): an approximation of the exact image, so entity 142 says the
//!   parameter-space curve is preferred;
//! - 142 the curve on the surface (dependent, "TRIMLOOP"), preferred representation 1 (S∘B);
//! - 144 the trimmed surface, outer boundary that 142, no inner boundaries (independent,
//!   label "PATCH", subscript k): the only root entities, one face each for a CAD reader.
//! \throws Invalid_parameter when the counts differ, a trim has fewer than 4 points
//!         or is not closed
inline void write_iges(std::ostream& out, const std::vector<Bspline_surface>& surfaces, const std::vector<Trim_curve>& trims,
                       const Iges_options& options = {}) {
  if (trims.size() != surfaces.size())
    throw Invalid_parameter("write_iges: " + std::to_string(surfaces.size()) + " surfaces but " + std::to_string(trims.size()) +
                            " trimming curves");
  double max_coord = 0;
  const std::vector<Bspline_surface> export_form = internal::iges_export_form(surfaces, options, max_coord);
  std::vector<internal::Iges_entity> entities;
  entities.reserve(5 * surfaces.size());
  auto de = [](std::size_t entity) { return std::to_string(2 * entity + 1) + ","; };
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const Trim_curve& trim = trims[k];
    if (trim.points.size() < 4 || trim.points.front().u != trim.points.back().u || trim.points.front().v != trim.points.back().v)
      throw Invalid_parameter("write_iges: trimming curve " + std::to_string(k) + " is not a closed polyline of >= 3 segments");
    const std::size_t base = entities.size();
    std::vector<Vec3> uv, xyz;
    for (const Parameter_point& p : trim.points) {
      uv.push_back({p.u, p.v, 0.0});
      xyz.push_back(surfaces[k].evaluate(p.u, p.v));
    }
    const int sub = static_cast<int>(k);
    entities.push_back({128, 0, "00010000", "SURFACE", sub, internal::iges_entity_128(export_form[k])});
    entities.push_back({126, 0, "00010500", "TRIMUV", sub, internal::iges_entity_126_polyline(uv, true, true)});
    entities.push_back({126, 0, "00010000", "TRIMXYZ", sub, internal::iges_entity_126_polyline(xyz, true, false)});
    entities.push_back({142, 0, "00010000", "TRIMLOOP", sub, {"142,", "0,", de(base), de(base + 1), de(base + 2), "1;"}});
    entities.push_back({144, 0, "00000000", "PATCH", sub, {"144,", de(base), "1,", "0,", std::to_string(2 * (base + 3) + 1) + ";"}});
  }
  internal::iges_write_file(out, entities,
                            "quadpart: trimmed bicubic B-splines, one entity 144 per partition", max_coord,
                            options);
}

//! Writes `path` atomically; see the stream overload.
inline void write_iges(const std::string& path, const std::vector<Bspline_surface>& surfaces, Iges_options options = {}) {
  const std::size_t slash = path.find_last_of('/');
  options.file_name = slash == std::string::npos ? path : path.substr(slash + 1);
  internal::write_file_atomically(path, [&](std::ostream& out) { write_iges(out, surfaces, options); });
}

//! Writes trimmed surfaces to `path` atomically; see the stream overload.
inline void write_iges(const std::string& path, const std::vector<Bspline_surface>& surfaces, const std::vector<Trim_curve>& trims,
                       Iges_options options = {}) {
  const std::size_t slash = path.find_last_of('/');
  options.file_name = slash == std::string::npos ? path : path.substr(slash + 1);
  internal::write_file_atomically(path, [&](std::ostream& out) { write_iges(out, surfaces, trims, options); });
}

//! Writes the B-rep `brep` (io/brep.h: quad patches from io/patch_brep.h, trimmed
//! bi-monotone partitions from io/partition_brep.h) to `out` with the IGES B-rep entities:
//! one vertex list (502) for the whole model; per edge its exact 3D curve (126) and one
//! degree-1 pcurve (126 in the plane z = 0, entity use 05) per face; one edge list (504);
//! per face a surface (128), its loop (508: one edge per chain of its boundary,
//! counter-clockwise in (u, v), each with its pcurve on this face) and the face (510,
//! label "PATCH", subscript k); per component a shell (514, form 1 closed, form 2 open,
//! each face flagged when its surface normal is not the outward one) and, when closed, a
//! manifold solid (186). The solids and the open shells are the only independent
//! entities. Global parameter 19 (resolution): the largest measured gap, at least 1e-12 and
//! at most `options.brep_resolution` of `brep.diagonal`.
//! Units: mm.
//! \throws Invalid_parameter for `Knot_form::uniform` or a non-positive resolution
inline void write_iges(std::ostream& out, const Brep& brep, const Iges_options& options = {}) {
  internal::write_iges_brep(out, brep, options);
}

//! Writes the B-rep to `path` atomically; see the stream overload.
inline void write_iges(const std::string& path, const Brep& brep, Iges_options options = {}) {
  const std::size_t slash = path.find_last_of('/');
  options.file_name = slash == std::string::npos ? path : path.substr(slash + 1);
  internal::write_file_atomically(path, [&](std::ostream& out) { write_iges(out, brep, options); });
}

} // namespace quadpart

#endif
