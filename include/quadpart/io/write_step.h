//! \file io/write_step.h
//! `write_step`: `Bspline_surface`s as a STEP AP214 (ISO 10303-21, AUTOMOTIVE_DESIGN)
//! file: every surface a B_SPLINE_SURFACE_WITH_KNOTS carried by an ADVANCED_FACE whose
//! outer bound is its four boundary curves (B_SPLINE_CURVE_WITH_KNOTS, exact: the
//! boundary curves of the surface), one OPEN_SHELL per patch (patches are not sewn),
//! all in one SHELL_BASED_SURFACE_MODEL of a MANIFOLD_SURFACE_SHAPE_REPRESENTATION
//! attached to a product. Units: mm. Written atomically.
//!
//! B-rep (io/brep.h): `write_step(…, const Brep&)` writes the layout's topology instead:
//! shared VERTEX_POINTs and EDGE_CURVEs with a PCURVE on each face, faces bounded by one
//! edge per chain, a MANIFOLD_SOLID_BREP per closed component and an OPEN_SHELL per
//! component with boundary (see that overload). The CLI writes this form.
//!
//! Trimmed surfaces (bi-monotone partitions, fitting/fit_bimonotone_partitions.h):
//! `write_step(…, trims)` bounds each ADVANCED_FACE by its trimming polyline instead,
//! one EDGE_CURVE per maximal straight run; the runs are isoparametric (partitions are
//! bounded by grid lines), so each edge is the exact isoparametric B-spline curve of the
//! surface between two VERTEX_POINTs. No PCURVEs are written (a reader recomputes
//! them by projecting the isoparametric curves, which is exact).
#ifndef QUADPART_IO_WRITE_STEP_H
#define QUADPART_IO_WRITE_STEP_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/knot_form.h>
#include <quadpart/fitting/trim_curve.h>
#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/io/partition_brep.h>
#include <quadpart/io/patch_brep.h>
#include <quadpart/io/write_iges.h>  // internal::cad_real

#include <cmath>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

struct Step_options {
  //! Knots written: `clamped` (default, converted exactly) or `uniform` (t_k = k − 3).
  Knot_form knot_form = Knot_form::clamped;
  //! FILE_NAME time stamp (ISO 8601); fixed by default so that output is reproducible.
  std::string timestamp = "1970-01-01T00:00:00";
  std::string file_name = "surfaces.step";  //!< the path's file name when written to a path
  std::string product_name = "quadpart_surfaces";
  //! B-rep files (`write_step(…, const Brep&, …)`): the largest length uncertainty
  //! (UNCERTAINTY_MEASURE_WITH_UNIT) as a fraction of the mesh's bounding-box diagonal;
  //! the file states the B-rep's measured gap up to it (`internal::brep_uncertainty`).
  double brep_uncertainty = 1e-7;
};

namespace internal {

//! Distinct knots and their multiplicities of a flat knot vector.
inline std::pair<std::string, std::string> step_knots(const std::vector<double>& flat) {
  std::string mult = "(", knots = "(";
  for (std::size_t i = 0; i < flat.size();) {
    std::size_t j = i;
    while (j < flat.size() && flat[j] == flat[i]) ++j;
    if (i) {
      mult += ',';
      knots += ',';
    }
    mult += std::to_string(j - i);
    knots += cad_real(flat[i]);
    i = j;
  }
  return {mult + ")", knots + ")"};
}

//! Numbers and writes DATA-section instances.
class Step_data {
public:
  explicit Step_data(std::ostream& out) : out_(out) {}
  int add(const std::string& entity) {
    out_ << '#' << ++id_ << '=' << entity << ";\n";
    return id_;
  }
  int point(const Vec3& p) {
    return add("CARTESIAN_POINT('',(" + cad_real(p.x) + ',' + cad_real(p.y) + ',' + cad_real(p.z) + "))");
  }
  static std::string ref(int id) { return '#' + std::to_string(id); }

private:
  std::ostream& out_;
  int id_ = 0;
};

//! Boundary curve of `s` on `side` as a B_SPLINE_CURVE_WITH_KNOTS.
inline int step_boundary_curve(Step_data& d, const Bspline_surface& s, Side side) {
  const bool along_v = side == Side::u_min || side == Side::u_max;
  std::string pts = "(";
  for (const Vec3& p : s.boundary_control_points(side)) pts += (pts.size() > 1 ? "," : "") + Step_data::ref(d.point(p));
  auto k = step_knots(along_v ? s.knots_v() : s.knots_u());
  return d.add("B_SPLINE_CURVE_WITH_KNOTS('',3," + pts + "),.UNSPECIFIED.,.F.,.F.," + k.first + ',' + k.second +
               ",.UNSPECIFIED.)");
}

//! One ADVANCED_FACE (surface, four vertices, four edges, loop) in its OPEN_SHELL.
inline int step_surface(Step_data& d, const Bspline_surface& s, const std::string& name) {
  const int nu = s.num_control_points_u(), nv = s.num_control_points_v();
  std::vector<int> ids(s.control_points().size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = d.point(s.control_points()[i]);
  std::string rows = "(";
  for (int k = 0; k < nu; ++k) {  // control_points_list[u][v]
    rows += k ? ",\n(" : "(";
    for (int l = 0; l < nv; ++l) rows += (l ? "," : "") + Step_data::ref(ids[static_cast<std::size_t>(l) * nu + k]);
    rows += ')';
  }
  rows += ')';
  auto ku = step_knots(s.knots_u()), kv = step_knots(s.knots_v());
  return d.add("B_SPLINE_SURFACE_WITH_KNOTS(" + name + ",3,3," + rows + ",.UNSPECIFIED.,.F.,.F.,.F.," + ku.first + ',' +
               kv.first + ',' + ku.second + ',' + kv.second + ",.UNSPECIFIED.)");
}

inline int step_patch(Step_data& d, const Bspline_surface& s, int index) {
  const std::string name = "'patch " + std::to_string(index) + "'";
  const int surface = step_surface(d, s, name);
  const double U = s.u_max(), V = s.v_max();
  auto vertex = [&](double u, double v) { return d.add("VERTEX_POINT(''," + Step_data::ref(d.point(s.evaluate(u, v))) + ")"); };
  const int v00 = vertex(0, 0), v10 = vertex(U, 0), v11 = vertex(U, V), v01 = vertex(0, V);
  auto edge = [&](int from, int to, Side side) {
    const int c = step_boundary_curve(d, s, side);
    return d.add("EDGE_CURVE(''," + Step_data::ref(from) + ',' + Step_data::ref(to) + ',' + Step_data::ref(c) + ",.T.)");
  };
  const int e0 = edge(v00, v10, Side::v_min), e1 = edge(v10, v11, Side::u_max), e2 = edge(v01, v11, Side::v_max),
            e3 = edge(v00, v01, Side::u_min);
  auto oriented = [&](int e, bool same) { return d.add("ORIENTED_EDGE('',*,*," + Step_data::ref(e) + (same ? ",.T.)" : ",.F.)")); };
  // Counter-clockwise in (u, v): (0,0) → (U,0) → (U,V) → (0,V), so the face normal is S_u × S_v.
  const int o0 = oriented(e0, true), o1 = oriented(e1, true), o2 = oriented(e2, false), o3 = oriented(e3, false);
  const int loop = d.add("EDGE_LOOP('',(" + Step_data::ref(o0) + ',' + Step_data::ref(o1) + ',' + Step_data::ref(o2) + ',' +
                         Step_data::ref(o3) + "))");
  const int bound = d.add("FACE_OUTER_BOUND(''," + Step_data::ref(loop) + ",.T.)");
  const int face = d.add("ADVANCED_FACE(" + name + ",(" + Step_data::ref(bound) + ")," + Step_data::ref(surface) + ",.T.)");
  return d.add("OPEN_SHELL(" + name + ",(" + Step_data::ref(face) + "))");
}

//! The isoparametric curve of `s` at u = t (`along_v`) or v = t, exact: a cubic
//! B-spline in the other parameter with the surface's knots along it.
inline int step_iso_curve(Step_data& d, const Bspline_surface& s, bool along_v, double t) {
  const int nu = s.num_control_points_u(), nv = s.num_control_points_v();
  const std::vector<double>& knots = along_v ? s.knots_u() : s.knots_v();
  const int c = along_v ? nu : nv;
  const Cubic_basis b = s.has_general_knots()                ? clamped_cubic_basis(knots, t)
                        : s.knot_form() == Knot_form::uniform ? uniform_cubic_basis(t, c - 3)
                                                              : general_cubic_basis(knots.data(), t, c - 3);
  std::string pts = "(";
  for (int q = 0; q < (along_v ? nv : nu); ++q) {
    Vec3 p;
    for (int r = 0; r < 4; ++r) p += b.N[0][r] * (along_v ? s.control_point(b.first + r, q) : s.control_point(q, b.first + r));
    pts += (pts.size() > 1 ? "," : "") + Step_data::ref(d.point(p));
  }
  auto k = step_knots(along_v ? s.knots_v() : s.knots_u());
  return d.add("B_SPLINE_CURVE_WITH_KNOTS('',3," + pts + "),.UNSPECIFIED.,.F.,.F.," + k.first + ',' + k.second +
               ",.UNSPECIFIED.)");
}

//! One trimmed ADVANCED_FACE in its OPEN_SHELL: the outer bound is the trimming
//! polyline, its maximal straight runs as edges. Every run is isoparametric (bi-monotone
//! partitions are bounded by grid lines), so each edge is the exact isoparametric curve
//! of the surface between two vertices on it.
inline int step_trimmed_patch(Step_data& d, const Bspline_surface& s, const Trim_curve& trim, int index) {
  const std::string name = "'partition " + std::to_string(index) + "'";
  const std::vector<Parameter_point>& P = trim.points;
  const std::size_t n = P.size() - 1;  // closed: P[n] == P[0]
  auto same_line = [](const Parameter_point& a, const Parameter_point& b, const Parameter_point& c) {
    return (a.u == b.u && b.u == c.u) || (a.v == b.v && b.v == c.v);
  };
  std::vector<Parameter_point> corner;
  for (std::size_t k = 0; k < n; ++k)
    if (!same_line(P[(k + n - 1) % n], P[k], P[(k + 1) % n])) corner.push_back(P[k]);
  if (corner.size() < 4)
    throw Invalid_parameter("write_step: trimming curve " + std::to_string(index) + " has fewer than 4 corners");
  const int surface = step_surface(d, s, name);
  std::vector<int> vertex(corner.size());
  for (std::size_t k = 0; k < corner.size(); ++k)
    vertex[k] = d.add("VERTEX_POINT(''," + Step_data::ref(d.point(s.evaluate(corner[k].u, corner[k].v))) + ")");
  std::string loop = "(";
  for (std::size_t k = 0; k < corner.size(); ++k) {
    const Parameter_point a = corner[k], b = corner[(k + 1) % corner.size()];
    const bool along_v = a.u == b.u;
    if (!along_v && a.v != b.v)
      throw Invalid_parameter("write_step: trimming curve " + std::to_string(index) + " has a segment that is not isoparametric");
    const int curve = step_iso_curve(d, s, along_v, along_v ? a.u : a.v);
    const bool same_sense = along_v ? b.v > a.v : b.u > a.u;
    const int edge = d.add("EDGE_CURVE(''," + Step_data::ref(vertex[k]) + ',' + Step_data::ref(vertex[(k + 1) % corner.size()]) +
                           ',' + Step_data::ref(curve) + (same_sense ? ",.T.)" : ",.F.)"));
    loop += (k ? "," : "") + Step_data::ref(d.add("ORIENTED_EDGE('',*,*," + Step_data::ref(edge) + ",.T.)"));
  }
  const int edge_loop = d.add("EDGE_LOOP(''," + loop + "))");
  const int bound = d.add("FACE_OUTER_BOUND(''," + Step_data::ref(edge_loop) + ",.T.)");
  const int face = d.add("ADVANCED_FACE(" + name + ",(" + Step_data::ref(bound) + ")," + Step_data::ref(surface) + ",.T.)");
  return d.add("OPEN_SHELL(" + name + ",(" + Step_data::ref(face) + "))");
}

inline std::string step_string(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}



//! What the DATA section's preamble defines for the shapes that follow.
struct Step_context {
  int product_definition_shape = 0, context = 0, placement = 0;
  std::string product_name;
};

//! HEADER section, then product, units, uncertainty (`uncertainty` mm) and the geometric
//! context named `context_name`.
inline Step_context step_preamble(std::ostream& out, Step_data& d, const Step_options& options, const std::string& description,
                                  double uncertainty, const std::string& context_name) {
  out << "ISO-10303-21;\nHEADER;\n"
      << "FILE_DESCRIPTION((" << step_string(description) << "),'2;1');\n"
      << "FILE_NAME(" << step_string(options.file_name) << ',' << step_string(options.timestamp)
      << ",(''),(''),'quadpart 0.1.0','quadpart','');\n"
      << "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n";
  Step_context c;
  const int app = d.add("APPLICATION_CONTEXT('automotive design')");
  d.add("APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000," + Step_data::ref(app) + ")");
  const int pctx = d.add("PRODUCT_CONTEXT(''," + Step_data::ref(app) + ",'mechanical')");
  c.product_name = step_string(options.product_name);
  const int product = d.add("PRODUCT(" + c.product_name + ',' + c.product_name + ",'',(" + Step_data::ref(pctx) + "))");
  d.add("PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,(" + Step_data::ref(product) + "))");
  const int formation = d.add("PRODUCT_DEFINITION_FORMATION('',''," + Step_data::ref(product) + ")");
  const int pdctx = d.add("PRODUCT_DEFINITION_CONTEXT('part definition'," + Step_data::ref(app) + ",'design')");
  const int pdef = d.add("PRODUCT_DEFINITION('design',''," + Step_data::ref(formation) + ',' + Step_data::ref(pdctx) + ")");
  c.product_definition_shape = d.add("PRODUCT_DEFINITION_SHAPE(''," + std::string("''") + ',' + Step_data::ref(pdef) + ")");
  const int length = d.add("(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(.MILLI.,.METRE.))");
  const int angle = d.add("(NAMED_UNIT(*)PLANE_ANGLE_UNIT()SI_UNIT($,.RADIAN.))");
  const int solid = d.add("(NAMED_UNIT(*)SI_UNIT($,.STERADIAN.)SOLID_ANGLE_UNIT())");
  const int unc = d.add("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + cad_real(uncertainty) + ")," + Step_data::ref(length) +
                        ",'distance_accuracy_value','confusion accuracy')");
  c.context = d.add("(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((" + Step_data::ref(unc) +
                    "))GLOBAL_UNIT_ASSIGNED_CONTEXT((" + Step_data::ref(length) + ',' + Step_data::ref(angle) + ',' +
                    Step_data::ref(solid) + "))REPRESENTATION_CONTEXT('3D'," + step_string(context_name) + "))");
  const int origin = d.point({0, 0, 0});
  const int z = d.add("DIRECTION('',(0.,0.,1.))"), x = d.add("DIRECTION('',(1.,0.,0.))");
  c.placement = d.add("AXIS2_PLACEMENT_3D(''," + Step_data::ref(origin) + ',' + Step_data::ref(z) + ',' + Step_data::ref(x) + ")");
  return c;
}

//! The whole file; `trims` null for untrimmed four-sided faces.
inline void write_step_file(std::ostream& out, const std::vector<Bspline_surface>& surfaces, const std::vector<Trim_curve>* trims,
                            const Step_options& options) {
  for (std::size_t k = 0; k < surfaces.size(); ++k)
    if (options.knot_form == Knot_form::uniform && surfaces[k].knot_form() != Knot_form::uniform)
      throw Invalid_parameter("write_step: surface " + std::to_string(k) + " is clamped and cannot be written with uniform knots");
  Step_data d(out);
  const Step_context c = step_preamble(out, d, options, "quadpart: uniform bicubic B-spline surfaces, one face per patch", 1e-7,
                                       "quadpart surfaces");
  std::string shells = "(";
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const Bspline_surface s = options.knot_form == Knot_form::clamped ? surfaces[k].to_clamped() : surfaces[k];
    const int shell = trims ? step_trimmed_patch(d, s, (*trims)[k], static_cast<int>(k)) : step_patch(d, s, static_cast<int>(k));
    shells += (k ? "," : "") + Step_data::ref(shell);
  }
  shells += ')';
  const int model = d.add("SHELL_BASED_SURFACE_MODEL(''," + shells + ")");
  const int rep = d.add("MANIFOLD_SURFACE_SHAPE_REPRESENTATION(" + c.product_name + ",(" + Step_data::ref(c.placement) + ',' +
                        Step_data::ref(model) + ")," + Step_data::ref(c.context) + ")");
  d.add("SHAPE_DEFINITION_REPRESENTATION(" + Step_data::ref(c.product_definition_shape) + ',' + Step_data::ref(rep) + ")");
  out << "ENDSEC;\nEND-ISO-10303-21;\n";
}

//! A clamped cubic B-spline curve as a B_SPLINE_CURVE_WITH_KNOTS.
inline int step_curve(Step_data& d, const Bspline_curve& c) {
  std::string pts = "(";
  for (const Vec3& p : c.control_points()) pts += (pts.size() > 1 ? "," : "") + Step_data::ref(d.point(p));
  auto k = step_knots(c.knots());
  return d.add("B_SPLINE_CURVE_WITH_KNOTS('',3," + pts + "),.UNSPECIFIED.,.F.,.F.," + k.first + ',' + k.second +
               ",.UNSPECIFIED.)");
}

//! Shells as CLOSED_SHELL + MANIFOLD_SOLID_BREP or OPEN_SHELL, their representations and
//! the shape definition (shared by both B-rep forms; `face[k]` is face k's id).
inline void step_shells(Step_data& d, const Step_context& c, const std::vector<Brep_shell>& shells, const std::vector<int>& face) {
  std::string solids, open_shells;
  for (const Brep_shell& sh : shells) {
    const std::string name = "'component " + std::to_string(sh.component) + "'";
    std::string faces = "(";
    for (std::size_t k = 0; k < sh.faces.size(); ++k) faces += (k ? "," : "") + Step_data::ref(face[sh.faces[k]]);
    faces += ')';
    if (sh.closed) {
      const int shell = d.add("CLOSED_SHELL(" + name + ',' + faces + ")");
      solids += ',' + Step_data::ref(d.add("MANIFOLD_SOLID_BREP(" + name + ',' + Step_data::ref(shell) + ")"));
    } else {
      open_shells += (open_shells.empty() ? "" : ",") + Step_data::ref(d.add("OPEN_SHELL(" + name + ',' + faces + ")"));
    }
  }
  std::vector<int> reps;
  const std::string placement = Step_data::ref(c.placement), context = Step_data::ref(c.context);
  if (!solids.empty())
    reps.push_back(d.add("ADVANCED_BREP_SHAPE_REPRESENTATION(" + c.product_name + ",(" + placement + solids + ")," + context + ")"));
  if (!open_shells.empty()) {
    const int model = d.add("SHELL_BASED_SURFACE_MODEL('',(" + open_shells + "))");
    reps.push_back(d.add("MANIFOLD_SURFACE_SHAPE_REPRESENTATION(" + c.product_name + ",(" + placement + ',' +
                         Step_data::ref(model) + ")," + context + ")"));
  }
  if (reps.empty())
    reps.push_back(d.add("ADVANCED_BREP_SHAPE_REPRESENTATION(" + c.product_name + ",(" + placement + ")," + context + ")"));
  d.add("SHAPE_DEFINITION_REPRESENTATION(" + Step_data::ref(c.product_definition_shape) + ',' + Step_data::ref(reps[0]) + ")");
  if (reps.size() == 2)
    d.add("SHAPE_REPRESENTATION_RELATIONSHIP('','open shells'," + Step_data::ref(reps[0]) + ',' + Step_data::ref(reps[1]) + ")");
}

//! The B-rep file (see the public overload).
inline void write_step_brep(std::ostream& out, const Brep& brep, const Step_options& options) {
  if (options.knot_form != Knot_form::clamped)
    throw Invalid_parameter("write_step: a B-rep is written with clamped knots only");
  if (!(options.brep_uncertainty > 0) || !std::isfinite(options.brep_uncertainty))
    throw Invalid_parameter("write_step: brep_uncertainty must be a positive number");
  Step_data d(out);
  const double unc = internal::brep_uncertainty(brep, options.brep_uncertainty);
  const std::string kind = brep.trimmed ? "partition " : "patch ";
  const Step_context c =
      step_preamble(out, d, options,
                    brep.trimmed ? "quadpart: trimmed bicubic B-spline faces sharing their edges, one shell per component"
                                 : "quadpart: bicubic B-spline faces sharing their edges, one shell per component",
                    unc, brep.trimmed ? "quadpart trimmed B-rep" : "quadpart B-rep");
  const int context_2d = d.add("(GEOMETRIC_REPRESENTATION_CONTEXT(2)PARAMETRIC_REPRESENTATION_CONTEXT()"
                               "REPRESENTATION_CONTEXT('2D SPACE',''))");
  std::vector<int> surface(brep.faces.size());
  for (std::size_t k = 0; k < surface.size(); ++k)
    surface[k] = step_surface(d, brep.surfaces[brep.faces[k].patch], "'" + kind + std::to_string(brep.faces[k].patch) + "'");
  std::vector<int> vertex(brep.vertices.size()), edge(brep.edges.size());
  for (std::size_t k = 0; k < vertex.size(); ++k)
    vertex[k] = d.add("VERTEX_POINT(''," + Step_data::ref(d.point(brep.vertices[k])) + ")");
  for (std::size_t k = 0; k < edge.size(); ++k) {
    const Brep_edge& e = brep.edges[k];
    const int curve = step_curve(d, e.curve);
    // Degree-1 pcurves, knots at the chain's vertices (multiplicity 2 at the ends).
    std::string mult = "(", knots = "(";
    for (std::size_t q = 0; q < e.parameters.size(); ++q) {
      mult += (q ? "," : "") + std::string(q == 0 || q + 1 == e.parameters.size() ? "2" : "1");
      knots += (q ? "," : "") + cad_real(e.parameters[q]);
    }
    std::string pcurves;
    for (int s = 0; s < 2; ++s) {
      if (e.faces[s] == null_index) continue;
      std::string pts = "(";
      for (const Parameter_point& p : e.pcurves[s])
        pts += (pts.size() > 1 ? "," : "") + Step_data::ref(d.add("CARTESIAN_POINT('',(" + cad_real(p.u) + ',' + cad_real(p.v) + "))"));
      const int c2 = d.add("B_SPLINE_CURVE_WITH_KNOTS('',1," + pts + "),.POLYLINE_FORM.,.F.,.F.," + mult + ")," + knots +
                           "),.UNSPECIFIED.)");
      const int rep = d.add("DEFINITIONAL_REPRESENTATION('',(" + Step_data::ref(c2) + ")," + Step_data::ref(context_2d) + ")");
      pcurves += (pcurves.empty() ? "" : ",") + Step_data::ref(d.add("PCURVE(''," + Step_data::ref(surface[e.faces[s]]) + ',' +
                                                                   Step_data::ref(rep) + ")"));
    }
    const int sc = d.add("SURFACE_CURVE(''," + Step_data::ref(curve) + ",(" + pcurves + "),.CURVE_3D.)");
    edge[k] = d.add("EDGE_CURVE('edge " + std::to_string(k) + "'," + Step_data::ref(vertex[e.start]) + ',' +
                    Step_data::ref(vertex[e.end]) + ',' + Step_data::ref(sc) + ",.T.)");
  }
  std::vector<int> face(brep.faces.size());
  for (std::size_t k = 0; k < face.size(); ++k) {
    const Brep_face& f = brep.faces[k];
    // The loop runs counter-clockwise about the face normal: the surface's (u, v) order
    // when same_sense, reversed otherwise (ISO 10303-42, face_bound).
    std::string loop = "(";
    for (std::size_t r = 0; r < f.loop.size(); ++r) {
      const Brep_oriented_edge& o = f.same_sense ? f.loop[r] : f.loop[f.loop.size() - 1 - r];
      const bool forward = f.same_sense ? o.forward : !o.forward;
      loop += (r ? "," : "") + Step_data::ref(d.add("ORIENTED_EDGE('',*,*," + Step_data::ref(edge[o.edge]) + (forward ? ",.T.)" : ",.F.)")));
    }
    const int edge_loop = d.add("EDGE_LOOP(''," + loop + "))");
    const int bound = d.add("FACE_OUTER_BOUND(''," + Step_data::ref(edge_loop) + ",.T.)");
    face[k] = d.add("ADVANCED_FACE('" + kind + std::to_string(f.patch) + "',(" + Step_data::ref(bound) + ")," +
                    Step_data::ref(surface[k]) + (f.same_sense ? ",.T.)" : ",.F.)"));
  }
  step_shells(d, c, brep.shells, face);
  out << "ENDSEC;\nEND-ISO-10303-21;\n";
}
} // namespace internal

//! Writes the STEP file to `out`: patch k is the face named 'patch k'.
inline void write_step(std::ostream& out, const std::vector<Bspline_surface>& surfaces, const Step_options& options = {}) {
  internal::write_step_file(out, surfaces, nullptr, options);
}

//! Writes trimmed surfaces (bi-monotone partitions, thesis 3.7): surface k is the face
//! named 'partition k', bounded by `trims[k]` (see `internal::step_trimmed_patch`).
//! \throws Invalid_parameter when the counts differ or a trimming curve is not closed,
//!         has fewer than 4 corners or a segment that is not isoparametric
inline void write_step(std::ostream& out, const std::vector<Bspline_surface>& surfaces, const std::vector<Trim_curve>& trims,
                       const Step_options& options = {}) {
  if (trims.size() != surfaces.size())
    throw Invalid_parameter("write_step: " + std::to_string(surfaces.size()) + " surfaces but " + std::to_string(trims.size()) +
                            " trimming curves");
  for (std::size_t k = 0; k < trims.size(); ++k) {
    const auto& p = trims[k].points;
    if (p.size() < 5 || p.front().u != p.back().u || p.front().v != p.back().v)
      throw Invalid_parameter("write_step: trimming curve " + std::to_string(k) + " is not a closed polyline");
  }
  internal::write_step_file(out, surfaces, &trims, options);
}


//! Writes `path` atomically; see the stream overload.
inline void write_step(const std::string& path, const std::vector<Bspline_surface>& surfaces, Step_options options = {}) {
  const std::size_t slash = path.find_last_of('/');
  options.file_name = slash == std::string::npos ? path : path.substr(slash + 1);
  internal::write_file_atomically(path, [&](std::ostream& out) { write_step(out, surfaces, options); });
}

//! Writes trimmed surfaces to `path` atomically; see the stream overload.
inline void write_step(const std::string& path, const std::vector<Bspline_surface>& surfaces, const std::vector<Trim_curve>& trims,
                       Step_options options = {}) {
  const std::size_t slash = path.find_last_of('/');
  options.file_name = slash == std::string::npos ? path : path.substr(slash + 1);
  internal::write_file_atomically(path, [&](std::ostream& out) { write_step(out, surfaces, trims, options); });
}

//! Writes the B-rep `brep` (io/brep.h: quad patches from io/patch_brep.h, trimmed
//! bi-monotone partitions from io/partition_brep.h) to `out` as STEP AP214: each vertex a
//! VERTEX_POINT; each edge an EDGE_CURVE on a SURFACE_CURVE whose 3D curve is the edge's
//! B_SPLINE_CURVE_WITH_KNOTS and whose associated geometry is one PCURVE per face (a
//! degree-1 B_SPLINE_CURVE_WITH_KNOTS in the face surface's (u, v), in a
//! DEFINITIONAL_REPRESENTATION); each face an ADVANCED_FACE named 'patch k' (or
//! 'partition k' when `brep.trimmed`) on its B_SPLINE_SURFACE_WITH_KNOTS, bounded by one
//! oriented edge per chain of its boundary (same_sense: the surface normal is the outward
//! one); each closed shell a CLOSED_SHELL in a MANIFOLD_SOLID_BREP
//! (ADVANCED_BREP_SHAPE_REPRESENTATION), each open one an OPEN_SHELL of a
//! SHELL_BASED_SURFACE_MODEL (MANIFOLD_SURFACE_SHAPE_REPRESENTATION). Length uncertainty:
//! the largest measured gap (`Brep_edge::gap`, `Brep::vertex_gap`), at least 1e-12 and at
//! most `options.brep_uncertainty` of `brep.diagonal` (edges whose faces' surfaces do not
//! meet that closely get their gap as tolerance in a reader).
//! \throws Invalid_parameter for `Knot_form::uniform` or a non-positive uncertainty
inline void write_step(std::ostream& out, const Brep& brep, const Step_options& options = {}) {
  internal::write_step_brep(out, brep, options);
}

//! Writes the B-rep to `path` atomically; see the stream overload.
inline void write_step(const std::string& path, const Brep& brep, Step_options options = {}) {
  const std::size_t slash = path.find_last_of('/');
  options.file_name = slash == std::string::npos ? path : path.substr(slash + 1);
  internal::write_file_atomically(path, [&](std::ostream& out) { write_step(out, brep, options); });
}

} // namespace quadpart

#endif
