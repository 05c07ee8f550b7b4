// IGES (entity 128) and STEP AP214 export. The files are checked for their format here
// and, when the build found OpenCASCADE (QUADPART_HAVE_OCCT), read back with its
// IGESControl_Reader / STEPControl_Reader: one B-spline face per patch, evaluating like
// ours within 1e-9 of the bounding-box diagonal. OCCT headers appear in this file only.
#include "fitting/bimonotone_fixtures.h"
#include "fitting/fitting_fixtures.h"

#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/io/write_iges.h>
#include <quadpart/io/write_step.h>

#include <boost/test/unit_test.hpp>

#include <fstream>
#include <map>
#include <sstream>

#ifdef QUADPART_HAVE_OCCT
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Pnt.hxx>
#endif

using namespace quadpart;
using namespace quadpart_test;

namespace {

// Interpolated (uniform form) and approximated (clamped form, integer and general knots)
// patches of a wavy sheet.
std::vector<Bspline_surface> test_surfaces(bool include_clamped) {
  std::vector<Bspline_surface> out;
  for (int p = 0; p < 3; ++p) {
    Point_grid g;
    g.m = 5 + 3 * p;
    g.n = 4 + p;
    for (int j = 0; j <= g.n; ++j)
      for (int i = 0; i <= g.m; ++i)
        g.points.push_back({10.0 * p + i, 1.5 * j, std::sin(0.5 * i + p) * std::cos(0.4 * j) * 2 + 0.1 * i * j});
    out.push_back(interpolate_patch(g));
    if (include_clamped) {
      Approximation_options o;
      o.control_points_u = 4 + p;
      o.control_points_v = 5;
      out.push_back(approximate_patch(g, o));
      // general clamped knots (fit_boundaries=shared): uneven spacing and a C0 joint
      Approximation_options k;
      const double e = 3.0 + p;
      k.knots_u = {0, 0, 0, 0, 0.7 + 0.1 * p, 1.9, 1.9, 1.9, 2.4, e, e, e, e};
      k.knots_v = {0, 0, 0, 0, 1.25, 1.5, 2, 2, 2, 2};
      out.push_back(approximate_patch(g, k));
    }
  }
  return out;
}

double control_diagonal(const std::vector<Bspline_surface>& s) {
  std::vector<Vec3> all;
  for (const Bspline_surface& x : s) all.insert(all.end(), x.control_points().begin(), x.control_points().end());
  return diagonal(all);
}

// The three trimmed partitions of the bi-monotone fixture on a known bicubic surface.
Partition_surfaces trimmed_partitions(Bimonotone_grid_case& c) {
  const Bspline_surface truth = known_surface();
  c = make_bimonotone_grid_case(1, [&](int i, int j) { return truth.evaluate(3.0 * i / 12, 2.0 * j / 9); });
  return fit_bimonotone_partitions(c.mesh, c.layout);
}

std::string output(const std::string& name) { return std::string(QUADPART_TEST_OUTPUT_DIR) + "/" + name; }

#ifdef QUADPART_HAVE_OCCT
// Every face of `shape` as a B-spline surface, in exploration order.
std::vector<Handle(Geom_BSplineSurface)> bspline_faces(const TopoDS_Shape& shape, int& other_faces) {
  std::vector<Handle(Geom_BSplineSurface)> out;
  other_faces = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    TopLoc_Location loc;
    Handle(Geom_Surface) s = BRep_Tool::Surface(TopoDS::Face(ex.Current()), loc);
    if (auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(s)) s = t->BasisSurface();
    Handle(Geom_BSplineSurface) b = Handle(Geom_BSplineSurface)::DownCast(s);
    if (b.IsNull() || !loc.IsIdentity()) ++other_faces;
    else out.push_back(b);
  }
  return out;
}

// Largest distance between OCCT's and our evaluation, each OCCT face matched to the
// surface it evaluates like (the readers need not keep the file order).
void check_occt_evaluation(const std::vector<Handle(Geom_BSplineSurface)>& faces, const std::vector<Bspline_surface>& ours,
                           double diag) {
  BOOST_TEST_REQUIRE(faces.size() == ours.size());
  std::vector<bool> used(ours.size(), false);
  for (const Handle(Geom_BSplineSurface)& f : faces) {
    double u1, u2, v1, v2;
    f->Bounds(u1, u2, v1, v2);
    std::size_t best = ours.size();
    double best_err = 1e300;
    for (std::size_t k = 0; k < ours.size(); ++k) {
      if (used[k]) continue;
      const Bspline_surface& s = ours[k];
      if (std::abs(u1) > 1e-12 || std::abs(v1) > 1e-12 || std::abs(u2 - s.u_max()) > 1e-12 || std::abs(v2 - s.v_max()) > 1e-12)
        continue;
      double err = 0;
      for (double a : {0.0, 0.137, 0.5, 0.77, 1.0})
        for (double b : {0.0, 0.29, 0.61, 1.0}) {
          const double u = a * s.u_max(), v = b * s.v_max();
          gp_Pnt p = f->Value(u, v);
          err = std::max(err, norm(Vec3(p.X(), p.Y(), p.Z()) - s.evaluate(u, v)));
        }
      if (err < best_err) best_err = err, best = k;
    }
    BOOST_TEST_REQUIRE(best < ours.size());
    used[best] = true;
    BOOST_TEST(f->UDegree() == 3);
    BOOST_TEST(f->VDegree() == 3);
    BOOST_TEST(f->NbUPoles() == ours[best].num_control_points_u());
    BOOST_TEST(f->NbVPoles() == ours[best].num_control_points_v());
    BOOST_TEST(best_err <= 1e-9 * diag);
  }
}
// OCCT's trimming curves (the pcurves of each face's edges) enclose exactly the
// partition's cells: centres of the partition's cells inside, of the other cells of its
// bounding rectangle outside (even-odd rule on the sampled pcurves; TKTopAlgo's
// BRepClass_FaceClassifier is not linked).
void check_trims(const TopoDS_Shape& shape, const Partition_surfaces& r, const Bimonotone_grid_case& c) {
  int classified = 0;
  for (TopExp_Explorer fx(shape, TopAbs_FACE); fx.More(); fx.Next()) {
    const TopoDS_Face face = TopoDS::Face(fx.Current());
    TopLoc_Location loc;
    Handle(Geom_Surface) gs = BRep_Tool::Surface(face, loc);
    // which partition: the surface that evaluates like this face
    std::size_t best = 0;
    double best_err = 1e300;
    for (std::size_t p = 0; p < r.surfaces.size(); ++p) {
      gp_Pnt q;
      gs->D0(0.3 * r.surfaces[p].u_max(), 0.6 * r.surfaces[p].v_max(), q);
      const double err = norm(Vec3(q.X(), q.Y(), q.Z()) - r.surfaces[p].evaluate(0.3 * r.surfaces[p].u_max(), 0.6 * r.surfaces[p].v_max()));
      if (err < best_err) best_err = err, best = p;
    }
    std::vector<std::pair<gp_Pnt2d, gp_Pnt2d>> segments;
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
      Standard_Real first = 0, last = 0;
      Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(TopoDS::Edge(ex.Current()), face, first, last);
      BOOST_TEST_REQUIRE(!pc.IsNull());
      gp_Pnt2d prev;
      pc->D0(first, prev);
      for (int k = 1; k <= 64; ++k) {
        gp_Pnt2d cur;
        pc->D0(first + (last - first) * k / 64, cur);
        segments.emplace_back(prev, cur);
        prev = cur;
      }
    }
    auto inside = [&](double u, double v) {
      bool in = false;
      for (const auto& sg : segments) {
        const gp_Pnt2d& a = sg.first;
        const gp_Pnt2d& b = sg.second;
        if ((a.Y() > v) != (b.Y() > v) && u < a.X() + (v - a.Y()) * (b.X() - a.X()) / (b.Y() - a.Y())) in = !in;
      }
      return in;
    };
    const Bimonotone_partition& P = c.layout.partitions[best];
    const double su = r.surfaces[best].u_max() / P.width, sv = r.surfaces[best].v_max() / P.height;
    std::vector<char> cell(static_cast<std::size_t>(P.width) * P.height, 0);
    for (std::size_t q = 0; q < P.faces.size(); ++q) cell[P.face_j[q] * P.width + P.face_i[q]] = 1;
    int wrong = 0;
    for (int j = 0; j < P.height; ++j)
      for (int i = 0; i < P.width; ++i) wrong += inside((i + 0.5) * su, (j + 0.5) * sv) != (cell[j * P.width + i] != 0);
    BOOST_TEST(wrong == 0);
    ++classified;
  }
  BOOST_TEST(classified == 3);
}

#endif

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(cad_export)

BOOST_AUTO_TEST_CASE(iges_fixed_column_format) {
  const std::vector<Bspline_surface> surfaces = test_surfaces(true);
  std::ostringstream out;
  write_iges(out, surfaces);
  std::istringstream in(out.str());
  std::string line;
  std::map<char, int> count;
  int bad_width = 0, bad_sequence = 0, entities = 0;
  char last = 'S';
  std::string order = "SGDPT";
  while (std::getline(in, line)) {
    if (line.size() != 80) ++bad_width;
    const char section = line[72];
    if (order.find(section) < order.find(last)) ++bad_sequence;
    last = section;
    if (std::stoi(line.substr(73)) != ++count[section]) ++bad_sequence;
    if (section == 'D' && count['D'] % 2 == 1 && std::stoi(line.substr(0, 8)) == 128) ++entities;
    if (section == 'P') {  // DE pointer of a parameter line points at an odd DE line
      int de = std::stoi(line.substr(65, 7));
      if (de % 2 != 1) ++bad_sequence;
    }
    if (section == 'T') {
      char expect[40];
      std::snprintf(expect, sizeof expect, "S%7dG%7dD%7dP%7d", count['S'], count['G'], count['D'], count['P']);
      BOOST_TEST(line.substr(0, 32) == std::string(expect));
    }
  }
  BOOST_TEST(bad_width == 0);
  BOOST_TEST(bad_sequence == 0);
  BOOST_TEST(count['T'] == 1);
  BOOST_TEST(entities == static_cast<int>(surfaces.size()));
  BOOST_TEST(count['D'] == 2 * static_cast<int>(surfaces.size()));
  // writing a clamped surface with uniform knots is refused
  Iges_options uniform;
  uniform.knot_form = Knot_form::uniform;
  std::ostringstream sink;
  BOOST_CHECK_THROW(write_iges(sink, surfaces, uniform), Invalid_parameter);
  BOOST_TEST(internal::cad_real(1) == "1.");
  BOOST_TEST(internal::cad_real(-2.5e-20) == "-2.5E-20");
  BOOST_TEST(std::stod(internal::cad_real(0.1)) == 0.1);
}

BOOST_AUTO_TEST_CASE(step_structure) {
  const std::vector<Bspline_surface> surfaces = test_surfaces(true);
  std::ostringstream out;
  write_step(out, surfaces);
  const std::string s = out.str();
  auto occurrences = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
  };
  BOOST_TEST(s.rfind("ISO-10303-21;", 0) == 0);
  BOOST_TEST(occurrences("B_SPLINE_SURFACE_WITH_KNOTS(") == surfaces.size());
  BOOST_TEST(occurrences("ADVANCED_FACE(") == surfaces.size());
  BOOST_TEST(occurrences("OPEN_SHELL(") == surfaces.size());
  BOOST_TEST(occurrences("EDGE_CURVE(") == 4 * surfaces.size());
  BOOST_TEST(occurrences("AUTOMOTIVE_DESIGN") == 1);
  BOOST_TEST(s.find("END-ISO-10303-21;") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(opencascade_reads_what_we_write) {
#ifndef QUADPART_HAVE_OCCT
  BOOST_TEST_MESSAGE("OpenCASCADE not found at configure time: exported files not read back");
#else
  for (Knot_form form : {Knot_form::clamped, Knot_form::uniform}) {
    // uniform knots can be written for uniform-form surfaces only (the interpolants)
    const std::vector<Bspline_surface> surfaces = test_surfaces(form == Knot_form::clamped);
    const double diag = control_diagonal(surfaces);
    const std::string tag = form == Knot_form::clamped ? "clamped" : "uniform";

    Iges_options io;
    io.knot_form = form;
    write_iges(output("surfaces_" + tag + ".igs"), surfaces, io);
    IGESControl_Reader ir;
    BOOST_TEST_REQUIRE(ir.ReadFile(output("surfaces_" + tag + ".igs").c_str()) == IFSelect_RetDone);
    ir.TransferRoots();
    int other = 0;
    auto igs_faces = bspline_faces(ir.OneShape(), other);
    BOOST_TEST(other == 0);
    BOOST_TEST_MESSAGE("IGES (" << tag << "): " << igs_faces.size() << " B-spline faces");
    check_occt_evaluation(igs_faces, surfaces, diag);

    Step_options so;
    so.knot_form = form;
    write_step(output("surfaces_" + tag + ".step"), surfaces, so);
    STEPControl_Reader sr;
    BOOST_TEST_REQUIRE(sr.ReadFile(output("surfaces_" + tag + ".step").c_str()) == IFSelect_RetDone);
    BOOST_TEST(sr.NbRootsForTransfer() >= 1);
    sr.TransferRoots();
    auto stp_faces = bspline_faces(sr.OneShape(), other);
    BOOST_TEST(other == 0);
    BOOST_TEST_MESSAGE("STEP (" << tag << "): " << stp_faces.size() << " B-spline faces");
    check_occt_evaluation(stp_faces, surfaces, diag);
  }
#endif
}

BOOST_AUTO_TEST_CASE(iges_trimmed_surfaces_format) {
  Bimonotone_grid_case c;
  const Partition_surfaces r = trimmed_partitions(c);
  std::ostringstream out;
  write_iges(out, r.surfaces, r.trims);
  std::istringstream in(out.str());
  std::string line;
  std::map<int, int> type_count;
  std::map<int, std::string> status_of;
  int bad_width = 0, d_lines = 0;
  std::string first_p;
  while (std::getline(in, line)) {
    if (line.size() != 80) ++bad_width;
    if (line[72] == 'D' && ++d_lines % 2 == 1) {
      const int type = std::stoi(line.substr(0, 8));
      ++type_count[type];
      status_of[type] = line.substr(64, 8);
    }
    if (line[72] == 'P' && first_p.empty()) first_p = line;
  }
  BOOST_TEST(bad_width == 0);
  BOOST_TEST(type_count[144] == 3);
  BOOST_TEST(type_count[142] == 3);
  BOOST_TEST(type_count[128] == 3);
  BOOST_TEST(type_count[126] == 6);  // parameter-space and model-space trim per partition
  BOOST_TEST(status_of[144] == "00000000");  // the only independent entities
  BOOST_TEST(status_of[128] == "00010000");
  BOOST_TEST(status_of[142] == "00010000");
  BOOST_TEST(first_p.rfind("128,", 0) == 0);
  // the untrimmed writer's output is unchanged by the trimmed overload's existence
  std::ostringstream plain;
  write_iges(plain, r.surfaces);
  BOOST_TEST(plain.str().find("144,") == std::string::npos);
  // STEP: one trimmed face per partition, one edge per straight run of its boundary
  // (L: 6 corners, staircase: 8, inverted staircase: 6)
  std::ostringstream step;
  write_step(step, r.surfaces, r.trims);
  const std::string st = step.str();
  auto occurrences = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = st.find(what); p != std::string::npos; p = st.find(what, p + 1)) ++n;
    return n;
  };
  BOOST_TEST(occurrences("ADVANCED_FACE(") == 3u);
  BOOST_TEST(occurrences("EDGE_CURVE(") == 20u);
  BOOST_TEST(occurrences("VERTEX_POINT(") == 20u);
  BOOST_TEST(occurrences("B_SPLINE_SURFACE_WITH_KNOTS(") == 3u);
  std::vector<Trim_curve> open = r.trims;
  open[0].points.pop_back();
  std::ostringstream sink;
  BOOST_CHECK_THROW(write_iges(sink, r.surfaces, open), Invalid_parameter);
  BOOST_CHECK_THROW(write_iges(sink, r.surfaces, std::vector<Trim_curve>(2)), Invalid_parameter);
  BOOST_CHECK_THROW(write_step(sink, r.surfaces, open), Invalid_parameter);
  std::vector<Trim_curve> diagonal_cut = r.trims;  // a segment that is not isoparametric
  diagonal_cut[0].points.erase(diagonal_cut[0].points.begin() + 1, diagonal_cut[0].points.begin() + 13);
  BOOST_CHECK_THROW(write_step(sink, r.surfaces, diagonal_cut), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(opencascade_reads_trimmed_partitions) {
#ifndef QUADPART_HAVE_OCCT
  BOOST_TEST_MESSAGE("OpenCASCADE not found at configure time: trimmed IGES not read back");
#else
  Bimonotone_grid_case c;
  const Partition_surfaces r = trimmed_partitions(c);
  const double diag = control_diagonal(r.surfaces);
  write_iges(output("partitions_trimmed.igs"), r.surfaces, r.trims);
  IGESControl_Reader ir;
  BOOST_TEST_REQUIRE(ir.ReadFile(output("partitions_trimmed.igs").c_str()) == IFSelect_RetDone);
  ir.TransferRoots();
  const TopoDS_Shape shape = ir.OneShape();
  int other = 0;
  auto faces = bspline_faces(shape, other);
  BOOST_TEST(other == 0);
  BOOST_TEST(faces.size() == r.surfaces.size());  // one face per partition
  check_occt_evaluation(faces, r.surfaces, diag);
  check_trims(shape, r, c);
  // STEP: trimmed ADVANCED_FACEs bounded by isoparametric edges
  write_step(output("partitions_trimmed.step"), r.surfaces, r.trims);
  STEPControl_Reader sr;
  BOOST_TEST_REQUIRE(sr.ReadFile(output("partitions_trimmed.step").c_str()) == IFSelect_RetDone);
  sr.TransferRoots();
  const TopoDS_Shape step_shape = sr.OneShape();
  auto stp_faces = bspline_faces(step_shape, other);
  BOOST_TEST(other == 0);
  BOOST_TEST(stp_faces.size() == r.surfaces.size());
  check_occt_evaluation(stp_faces, r.surfaces, diag);
  check_trims(step_shape, r, c);
#endif
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
