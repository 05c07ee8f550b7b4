// IGES (entity 128) and STEP AP214 export. The files are checked for their format here
// and, when the build found OpenCASCADE (QUADPART_HAVE_OCCT), read back with its
// IGESControl_Reader / STEPControl_Reader: one B-spline face per patch, evaluating like
// ours within 1e-9 of the bounding-box diagonal. The B-rep export (io/patch_brep.h) is
// read back as a CAD system reads it, without sewing: one valid solid per closed
// component, no free edge, tolerances, volume; one open shell per component with
// boundary. OCCT headers appear in this file and test/fitting/occt_brep_checks.h only.
#include "common/mesh_types.h"
#include "fitting/bimonotone_fixtures.h"
#include "fitting/fitting_fixtures.h"

#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/io/partition_brep.h>
#include <quadpart/io/patch_brep.h>
#include <quadpart/io/write_iges.h>
#include <quadpart/io/write_step.h>
#include <quadpart/layout/complete_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <cctype>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#ifdef QUADPART_HAVE_OCCT
#include "fitting/occt_brep_checks.h"

#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Curve.hxx>
#include <gp_Pnt2d.hxx>
#include <TopLoc_Location.hxx>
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


// --- B-rep export -------------------------------------------------------------------

// A point of the clamped cubic (knots, ctrl) by de Boor's algorithm, independent of the
// library's evaluation.
Vec3 brep_test_de_boor(const std::vector<double>& knots, const std::vector<Vec3>& ctrl, double x) {
  const int n = static_cast<int>(ctrl.size());
  int s = 3;
  while (s < n - 1 && knots[s + 1] <= x) ++s;
  Vec3 d[4];
  for (int j = 0; j < 4; ++j) d[j] = ctrl[s - 3 + j];
  for (int r = 1; r <= 3; ++r)
    for (int j = 3; j >= r; --j) {
      const int i = s - 3 + j;
      const double a = (x - knots[i]) / (knots[i + 4 - r] - knots[i]);
      d[j] = (1 - a) * d[j - 1] + a * d[j];
    }
  return d[3];
}

// The volume the faces of `b`'s closed shells enclose, by the divergence theorem on the
// surfaces themselves: (1/3) sum of the integrals of S . (S_u x S_v), negated on reversed
// faces, 5-point Gauss-Legendre in every knot span (exact: the integrand has degree 8).
double brep_test_surface_volume(const Patch_brep& b) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
  double volume = 0;
  for (const Brep_shell& sh : b.shells) {
    if (!sh.closed) continue;
    for (index_t fi : sh.faces) {
      const Brep_face& f = b.faces[fi];
      const Bspline_surface& s = b.surfaces[f.patch];
      std::vector<double> ku = s.knots_u(), kv = s.knots_v();
      ku.erase(std::unique(ku.begin(), ku.end()), ku.end());
      kv.erase(std::unique(kv.begin(), kv.end()), kv.end());
      double face = 0;
      for (std::size_t i = 0; i + 1 < ku.size(); ++i)
        for (std::size_t j = 0; j + 1 < kv.size(); ++j) {
          const double hu = (ku[i + 1] - ku[i]) / 2, hv = (kv[j + 1] - kv[j]) / 2;
          for (int a = 0; a < 5; ++a)
            for (int c = 0; c < 5; ++c) {
              const Surface_derivatives d = s.derivatives(ku[i] + hu * (1 + x[a]), kv[j] + hv * (1 + x[c]));
              face += w[a] * w[c] * hu * hv * dot(d.S, cross(d.Su, d.Sv));
            }
        }
      volume += (f.same_sense ? face : -face) / 3;
    }
  }
  return volume;
}

// A fitted layout of a mesh, its B-rep and what the tests compare with.
struct Brep_test_case {
  std::string name;
  Quad_mesh mesh;
  Patch_layout layout;
  Patch_surfaces fitted;
  Patch_brep brep;
  Patch_continuity continuity;
  double mesh_volume = 0;
  std::size_t boundary_loops = 0;
  //! The solids' volume must be within 1 % of the mesh's: on meshes fine enough for the
  //! surfaces to enclose nearly the polyhedron's volume (a coarse curved mesh's smooth
  //! interpolant bulges out of its flat faces by more).
  bool compare_mesh_volume = false;
};

Brep_test_case brep_test_fit(const std::string& name, Quad_mesh m, Patch_layout L, Fit_method method) {
  Brep_test_case c;
  c.name = name + (method == Fit_method::interpolate ? " interpolate" : " approximate");
  BOOST_TEST_REQUIRE(L.checks.all(), c.name);
  Fit_options o;
  o.method = method;
  c.fitted = fit_bspline_patches(m, L, o);
  c.brep = make_patch_brep(m, L, c.fitted);
  c.continuity = measure_patch_continuity(m, L, c.fitted.grids, c.fitted.surfaces);
  for (index_t f = 0; f < m.topology.num_faces(); ++f) {
    const Vec3 &a = m.points[m.topology.face_vertex(f, 0)], &b = m.points[m.topology.face_vertex(f, 1)],
               &cc = m.points[m.topology.face_vertex(f, 2)], &d = m.points[m.topology.face_vertex(f, 3)];
    c.mesh_volume += (dot(a, cross(b, cc)) + dot(a, cross(cc, d))) / 6;
  }
  std::vector<char> seen(m.topology.num_halfedges(), 0);
  for (index_t h = 0; h < m.topology.num_halfedges(); ++h) {
    if (!m.topology.is_boundary_halfedge(h) || seen[h]) continue;
    ++c.boundary_loops;
    for (index_t g = h; !seen[g]; g = m.topology.next(g)) seen[g] = 1;
  }
  c.mesh = std::move(m);
  c.layout = std::move(L);
  return c;
}

// The MCG layout (completed where a region is no disk) of a generated mesh.
Brep_test_case brep_test_mcg(const std::string& name, const Polygon_soup& soup, Fit_method method) {
  Quad_mesh m = make_quad_mesh(soup);
  Motorcycle_graph g = trace_motorcycle_graph(m);
  Patch_layout L = compute_patch_layout(m, g);
  if (!L.checks.all()) complete_layout(m, g, L, dihedral_angles(m));
  return brep_test_fit(name, std::move(m), std::move(L), method);
}

Brep_test_case brep_test_pf(const std::string& file, Fit_method method) {
  Quad_mesh m = make_quad_mesh(read_real_mesh(file));
  Path_flipping_partition r = partition_path_flipping(m);
  return brep_test_fit(file + " pf", std::move(m), std::move(r.layout), method);
}

// Every edge of a quad-patch B-rep carries a pcurve on each of its faces, straight (a
// patch side is an iso-line), which each loop use names; on the owner its image is the
// edge's 3D curve to 1e-12 of the diagonal, on the other face to the surfaces' gap there
// (1e-12 of the diagonal where they share their boundary curves).
void check_brep_pcurves(const Brep_test_case& c) {
  const Patch_brep& b = c.brep;
  const double diag = b.diagonal;
  for (const Brep_face& f : b.faces)
    for (const Brep_oriented_edge& o : f.loop) BOOST_TEST(b.edges[o.edge].faces[o.pcurve] == f.patch);
  double owner_error = 0, other_error = 0;
  for (const Brep_edge& e : b.edges) {
    BOOST_TEST_REQUIRE(e.parameters.size() == e.mesh_vertices.size());
    for (int s = 0; s < 2; ++s) {
      if (e.faces[s] == null_index) {
        BOOST_TEST(e.pcurves[s].empty());
        continue;
      }
      BOOST_TEST_REQUIRE(e.pcurves[s].size() == e.parameters.size());
      const bool u_fixed = e.pcurves[s].front().u == e.pcurves[s].back().u;
      for (const Parameter_point& q : e.pcurves[s])
        BOOST_TEST((u_fixed ? q.u == e.pcurves[s].front().u : q.v == e.pcurves[s].front().v));
      const Bspline_surface& S = b.surfaces[e.faces[s]];
      for (std::size_t q = 0; q + 1 < e.parameters.size(); ++q)
        for (double x : {0.0, 0.25, 0.5, 0.75}) {
          const double t = e.parameters[q] + x * (e.parameters[q + 1] - e.parameters[q]);
          const Parameter_point a = internal::pcurve_point(e.parameters, e.pcurves[s], t);
          const double d = norm(brep_test_de_boor(e.curve.knots(), e.curve.control_points(), t) - S.evaluate(a.u, a.v));
          (e.faces[s] == e.owner ? owner_error : other_error) = std::max(e.faces[s] == e.owner ? owner_error : other_error, d);
        }
    }
  }
  BOOST_TEST_MESSAGE(c.name << ": pcurve image vs 3D curve / diag: owner " << owner_error / diag << ", other " << other_error / diag
                            << ", G0 max / diag " << c.continuity.g0.max / diag);
  BOOST_TEST(owner_error <= 1e-12 * diag);
  BOOST_TEST(other_error <= std::max(1e-12 * diag, 1.01 * c.continuity.g0.max));
  BOOST_TEST(b.max_edge_gap() <= std::max(1e-12 * diag, 1.01 * c.continuity.g0.max));
}

// Topology of the B-rep against the layout: every loop closed and listing one edge per
// chain of the patch's boundary (4 plus the T-junctions and boundary ends on its sides),
// every edge used by two faces in opposite directions seen from outside (once on the mesh
// boundary), Euler's formula per closed component.
void check_brep_topology(const Brep_test_case& c) {
  BOOST_TEST_CONTEXT(c.name) {
    const Patch_brep& b = c.brep;
    const Quad_topology& t = c.mesh.topology;
    BOOST_TEST_REQUIRE(b.faces.size() == c.layout.num_patches());
    const Layout_graph g = compute_layout_graph(t, c.layout);
    BOOST_TEST(b.vertices.size() == g.num_nodes());
    BOOST_TEST(b.edges.size() == g.num_chains());
    std::vector<int> forward(b.edges.size(), 0), backward(b.edges.size(), 0);
    for (const Brep_face& f : b.faces) {
      const Patch& p = c.layout.patches[f.patch];
      std::size_t nodes = 0;  // grid boundary vertices of the patch that are nodes
      for (int j = 0; j <= static_cast<int>(p.b); ++j)
        for (int i = 0; i <= static_cast<int>(p.a); ++i)
          if (i == 0 || j == 0 || i == static_cast<int>(p.a) || j == static_cast<int>(p.b))
            nodes += g.vertex_node[p.vertices[static_cast<std::size_t>(j) * (p.a + 1) + i]] != null_index ? 1 : 0;
      BOOST_TEST(f.loop.size() == nodes);
      for (std::size_t k = 0; k < f.loop.size(); ++k) {
        const Brep_oriented_edge &o = f.loop[k], &next = f.loop[(k + 1) % f.loop.size()];
        const Brep_edge &e = b.edges[o.edge], &en = b.edges[next.edge];
        BOOST_TEST((o.forward ? e.end : e.start) == (next.forward ? en.start : en.end));
        // seen from outside: reversed faces traverse their loop backwards
        (o.forward == f.same_sense ? forward : backward)[o.edge] += 1;
      }
    }
    std::size_t boundary = 0;
    for (std::size_t k = 0; k < b.edges.size(); ++k) {
      const bool on_mesh_boundary = g.chains[k].left_region == null_index || g.chains[k].right_region == null_index;
      boundary += on_mesh_boundary ? 1 : 0;
      // once on the mesh boundary (either way: an edge runs along its curve's parameter),
      // else once each way
      BOOST_TEST(forward[k] + backward[k] == (on_mesh_boundary ? 1 : 2));
      if (!on_mesh_boundary) BOOST_TEST(forward[k] == 1);
    }
    BOOST_TEST(b.num_boundary_edges() == boundary);
    check_brep_pcurves(c);
    BOOST_TEST(b.shells.size() == static_cast<std::size_t>(t.num_components()));
    for (const Brep_shell& sh : b.shells) {
      std::set<index_t> vertices, edges;
      for (index_t f : sh.faces)
        for (const Brep_oriented_edge& o : b.faces[f].loop) {
          edges.insert(o.edge);
          vertices.insert(b.edges[o.edge].start);
          vertices.insert(b.edges[o.edge].end);
        }
      if (sh.closed) {  // V - E + F = 2 - 2 genus, even
        const long chi = static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) + static_cast<long>(sh.faces.size());
        BOOST_TEST(chi <= 2);
        BOOST_TEST(chi % 2 == 0);
      }
      for (index_t f : sh.faces) BOOST_TEST(b.faces[f].same_sense == b.faces[sh.faces.front()].same_sense);
    }
  }
}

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
    const Bimonotone_partition& P = c.layout.patches[best];
    const double su = r.surfaces[best].u_max() / P.a, sv = r.surfaces[best].v_max() / P.b;
    std::vector<char> cell(static_cast<std::size_t>(P.a) * P.b, 0);
    for (index_t f : P.faces) cell[c.layout.face_j[f] * P.a + c.layout.face_i[f]] = 1;
    int wrong = 0;
    for (int j = 0; j < P.b; ++j)
      for (int i = 0; i < P.a; ++i) wrong += inside((i + 0.5) * su, (j + 0.5) * sv) != (cell[j * P.a + i] != 0);
    BOOST_TEST(wrong == 0);
    ++classified;
  }
  BOOST_TEST(classified == 3);
}


// The largest distance between S_f(pcurve(t)) and C(t) over the edges of every face f of
// `shape` (BRep_Tool::CurveOnSurface, 9 samples each; infinite where one is missing or an
// edge is degenerated: the B-rep has none).
double brep_test_occt_pcurve_error(const TopoDS_Shape& shape) {
  double worst = 0;
  for (TopExp_Explorer fx(shape, TopAbs_FACE); fx.More(); fx.Next()) {
    const TopoDS_Face& face = TopoDS::Face(fx.Current());
    TopLoc_Location loc;
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(face, loc);
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(ex.Current());
      double f = 0, l = 0, f3 = 0, l3 = 0;
      const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, f, l);
      TopLoc_Location eloc;
      const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, eloc, f3, l3);
      if (BRep_Tool::Degenerated(edge) || pcurve.IsNull() || curve.IsNull() || !loc.IsIdentity() || !eloc.IsIdentity())
        return std::numeric_limits<double>::infinity();
      for (int q = 0; q <= 8; ++q) {
        const double t = f + (l - f) * q / 8;
        const gp_Pnt2d uv = pcurve->Value(t);
        worst = std::max(worst, surface->Value(uv.X(), uv.Y()).Distance(curve->Value(t)));
      }
    }
  }
  return worst;
}

// `c`'s B-rep written as STEP and IGES and read back without sewing; `strict_tolerance`
// requires edge and vertex tolerances <= 1e-7 of the diagonal, otherwise they may reach
// the G0 gap of the fit (sides with T-junctions whose surfaces were fitted apart).
void check_brep_read_back(const Brep_test_case& c, bool strict_tolerance) {
  const double diag = c.brep.diagonal;
  const std::size_t closed = c.brep.num_closed_shells(), open = c.brep.shells.size() - closed;
  std::string file = c.name;
  for (char& ch : file)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  write_step(output("brep_" + file + ".step"), c.brep);
  write_iges(output("brep_" + file + ".igs"), c.brep);
  for (const std::string ext : {".step", ".igs"}) {
    BOOST_TEST_CONTEXT(c.name << ext) {
      const Occt_brep_summary s = summarise_occt_shape(read_cad_file(output("brep_" + file + ext)));
      BOOST_TEST_MESSAGE(c.name << ext << ": " << s.json() << " t_junctions " << c.layout.t_junctions << " G0 max/diag "
                                << c.continuity.g0.max / diag);
      BOOST_TEST_REQUIRE(s.read);
      BOOST_TEST(s.valid);
      BOOST_TEST(s.solids == static_cast<int>(closed));
      BOOST_TEST(s.shells == static_cast<int>(closed + open));
      BOOST_TEST(s.closed_shells == static_cast<int>(closed));
      BOOST_TEST(s.faces == static_cast<int>(c.brep.faces.size()));
      BOOST_TEST(s.edges == static_cast<int>(c.brep.edges.size()));
      BOOST_TEST(s.vertices == static_cast<int>(c.brep.vertices.size()));
      BOOST_TEST(s.other_edges == 0);
      // free edges: the chains on the mesh boundary, forming its boundary loops
      BOOST_TEST(s.free_edges == static_cast<int>(c.brep.num_boundary_edges()));
      BOOST_TEST(s.free_wires == static_cast<int>(c.boundary_loops));
      const double tolerance = std::max(s.max_edge_tolerance, s.max_vertex_tolerance);
      BOOST_TEST(tolerance <= (strict_tolerance ? 1e-7 * diag : std::max(1e-7 * diag, 1.01 * c.continuity.g0.max)));
      // every edge has a curve on each of its faces whose image is the edge's 3D curve:
      // the file's exact pcurves (a reader's projection misses by far more)
      const double pcurve_error = brep_test_occt_pcurve_error(read_cad_file(output("brep_" + file + ext)));
      BOOST_TEST_MESSAGE(c.name << ext << ": OCCT pcurve image vs 3D curve / diag " << pcurve_error / diag);
      BOOST_TEST(pcurve_error <= (strict_tolerance ? 1e-12 * diag : std::max(1e-12 * diag, 1.01 * c.continuity.g0.max)));
      if (open == 0) {
        // the reader's solids enclose what our surfaces enclose, with outward normals; where
        // surfaces leave gaps (T-junction sides fitted apart) that volume depends on the
        // origin of the divergence theorem, so it is compared on gap-free layouts only
        const double ours = brep_test_surface_volume(c.brep);
        BOOST_TEST_MESSAGE(c.name << ext << ": volume " << s.volume << ", of the surfaces " << ours << ", of the mesh "
                                  << c.mesh_volume);
        BOOST_TEST(s.volume > 0);
        if (strict_tolerance) BOOST_TEST(std::abs(s.volume / ours - 1) <= 1e-6);
        if (c.compare_mesh_volume) BOOST_TEST(std::abs(s.volume / std::abs(c.mesh_volume) - 1) <= 0.01);
      }
    }
  }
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
  // (entity types in the directory entries: "144," also occurs inside reals of general knots)
  BOOST_TEST(plain.str().find("     144") == std::string::npos);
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


// The trimmed B-rep of bi-monotone partitions (io/partition_brep.h) on a closed mesh:
// every edge used by its two faces, once forward and once reversed; loops closed; the 3D
// curve the owner surface's image of its pcurve; on planar partitions no gap. Read back
// by OpenCASCADE: one valid solid, no free edge, tolerances 1e-7, the box's volume.
void check_partition_brep(const Quad_mesh& m, const Partition_brep& b, const Partition_surfaces& fitted, bool planar) {
  const double diag = b.diagonal;
  std::vector<int> forward(b.edges.size(), 0), backward(b.edges.size(), 0);
  for (const Brep_face& f : b.faces) {
    BOOST_TEST_REQUIRE(!f.loop.empty());
    for (std::size_t k = 0; k < f.loop.size(); ++k) {
      const Brep_oriented_edge &o = f.loop[k], &n = f.loop[(k + 1) % f.loop.size()];
      const Partition_brep_edge &e = b.edges[o.edge], &en = b.edges[n.edge];
      BOOST_TEST((o.forward ? e.end : e.start) == (n.forward ? en.start : en.end));  // the loop is closed
      (o.forward ? forward : backward)[o.edge] += 1;
      BOOST_TEST(e.faces[o.forward ? 0 : 1] == f.patch);  // forward on its left face
    }
  }
  for (std::size_t k = 0; k < b.edges.size(); ++k) {
    const Partition_brep_edge& e = b.edges[k];
    BOOST_TEST(forward[k] == 1);
    BOOST_TEST(backward[k] == 1);
    BOOST_TEST(e.parameters.size() == e.mesh_vertices.size());
    // the curve through the exact surface points of the owner, and through the mesh's vertices on planes
    const int os = e.faces[0] == e.owner ? 0 : 1;
    for (std::size_t q = 0; q + 1 < e.parameters.size(); ++q)
      for (double x : {0.0, 0.3, 0.5}) {
        const double t = e.parameters[q] + x * (e.parameters[q + 1] - e.parameters[q]);
        const Parameter_point a = internal::pcurve_point(e.parameters, e.pcurves[os], t);
        const Vec3 c = brep_test_de_boor(e.curve.knots(), e.curve.control_points(), t);
        BOOST_TEST(norm(c - b.surfaces[e.owner].evaluate(a.u, a.v)) <= 1e-12 * diag);
      }
    if (planar) {
      BOOST_TEST(e.gap <= 1e-9 * diag);
      BOOST_TEST(norm(e.curve.control_points().front() - m.points[e.mesh_vertices.front()]) <= 1e-9 * diag);
    }
  }
  BOOST_TEST(b.faces.size() == fitted.surfaces.size());
  BOOST_TEST(b.num_boundary_edges() == 0u);
  if (planar) BOOST_TEST(b.max_vertex_gap() <= 1e-9 * diag);
}

BOOST_AUTO_TEST_CASE(trimmed_partitions_as_one_brep) {
  for (const bool two : {false, true}) {
    const Polygon_soup soup = two ? make_two_boxes(4) : make_subdivided_box(6, Vec3(2, 2, 2));
    const Quad_mesh m = make_quad_mesh(soup);
    const Bimonotone_partitioning r = partition_bimonotone(m, Bimonotone_partition_options{});
    BOOST_TEST_REQUIRE(r.layout.checks.all());
    const Partition_surfaces fitted = fit_bimonotone_partitions(m, r.layout);
    const Partition_brep b = make_partition_brep(m, r.layout, fitted);
    BOOST_TEST(b.shells.size() == (two ? 2u : 1u));
    BOOST_TEST(b.num_closed_shells() == b.shells.size());
    check_partition_brep(m, b, fitted, true);
    if (!two) {  // Euler: a box has V − E + F = 2
      BOOST_TEST(static_cast<long>(b.vertices.size()) - static_cast<long>(b.edges.size()) + static_cast<long>(b.faces.size()) == 2);
    }
#ifdef QUADPART_HAVE_OCCT
    const std::string file = two ? "partition_brep_two_boxes" : "partition_brep_box";
    write_step(output(file + ".step"), b);
    write_iges(output(file + ".igs"), b);
    for (const std::string ext : {".step", ".igs"}) {
      BOOST_TEST_CONTEXT(file + ext) {
        const Occt_brep_summary s = summarise_occt_shape(read_cad_file(output(file + ext)));
        BOOST_TEST_REQUIRE(s.read);
        BOOST_TEST(s.valid);
        BOOST_TEST(s.solids == static_cast<int>(b.shells.size()));
        BOOST_TEST(s.faces == static_cast<int>(b.faces.size()));
        BOOST_TEST(s.edges == static_cast<int>(b.edges.size()));
        BOOST_TEST(s.free_edges == 0);
        BOOST_TEST(std::max(s.max_edge_tolerance, s.max_vertex_tolerance) <= 1e-7 * b.diagonal * 1.000001);
        BOOST_TEST(std::abs(s.volume - (two ? 2.0 : 8.0)) <= 1e-6 * (two ? 2.0 : 8.0));
      }
    }
#endif
  }
  // a curved closed mesh: the gap measured, the same as the continuity measure's
  const Quad_mesh m = make_quad_mesh(make_structured_torus(24, 12));
  const Bimonotone_partitioning r = partition_bimonotone(m, Bimonotone_partition_options{});
  if (r.layout.checks.all()) {
    const Partition_surfaces fitted = fit_bimonotone_partitions(m, r.layout);
    const Partition_brep b = make_partition_brep(m, r.layout, fitted);
    check_partition_brep(m, b, fitted, false);
    BOOST_TEST(b.max_edge_gap() > 0);
    BOOST_TEST(b.max_edge_gap() <= fitted.deviation.both.max * 4 + 1e-12);
  }
  // a layout that is not the fit's
  const Quad_mesh box = make_quad_mesh(make_subdivided_box(6, Vec3(2, 2, 2)));
  const Bimonotone_partitioning rb = partition_bimonotone(box, Bimonotone_partition_options{});
  Partition_surfaces fitted = fit_bimonotone_partitions(box, rb.layout);
  fitted.trims.pop_back();
  BOOST_CHECK_THROW(make_partition_brep(box, rb.layout, fitted), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(snapped_piece_is_the_curve_on_its_range) {
  // A clamped cubic with non-uniform knots (a double knot at 4); pieces over ranges that
  // start and end on knots, between knots and at the ends evaluate like the whole curve;
  // an end within a rounding slip of a knot is that knot.
  const std::vector<double> knots = {0, 0, 0, 0, 1, 2.5, 4, 4, 5.5, 7, 7, 7, 7};
  std::vector<Vec3> ctrl;
  for (int k = 0; k < 9; ++k) ctrl.push_back({k * 1.0, std::sin(1.3 * k), std::cos(0.7 * k) * k});
  const Bspline_curve curve(knots, ctrl);
  for (auto range : std::vector<std::pair<double, double>>{{0, 7}, {0.3, 6.2}, {1, 2.5}, {2.2, 2.3}, {4, 7}, {0, 4}, {3.9, 4.1}}) {
    const Bspline_curve seg = snapped_piece(curve, range.first, range.second);
    BOOST_TEST_REQUIRE(seg.knots().size() == seg.control_points().size() + 4);
    BOOST_TEST(seg.knots().front() == range.first);
    BOOST_TEST(seg.knots().back() == range.second);
    BOOST_TEST(norm(seg.control_points().front() - brep_test_de_boor(knots, ctrl, range.first)) <= 1e-13);
    BOOST_TEST(norm(seg.control_points().back() - brep_test_de_boor(knots, ctrl, range.second)) <= 1e-13);
    double err = 0;
    for (int k = 0; k <= 40; ++k) {
      const double x = range.first + (range.second - range.first) * k / 40;
      err = std::max(err, norm(brep_test_de_boor(seg.knots(), seg.control_points(), x) - brep_test_de_boor(knots, ctrl, x)));
    }
    BOOST_TEST(err <= 1e-13);
  }
  const Bspline_curve slip = snapped_piece(curve, 2.5 * (1 + 1e-15), 4 * (1 - 2e-16));
  BOOST_TEST(slip.knots().front() == 2.5);
  BOOST_TEST(slip.knots().back() == 4.0);
  BOOST_CHECK_THROW(snapped_piece(curve, 3, 2), Invalid_parameter);
  BOOST_CHECK_THROW(snapped_piece(curve, -1, 2), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(brep_of_a_box) {
  // The MCG of a box: 6 faces, 12 edges, 8 vertices, one closed shell, every face on its
  // 4 edges; inward-oriented faces give reversed faces (same_sense false), not a solid
  // turned inside out.
  for (bool inward : {false, true}) {
    Polygon_soup soup = make_subdivided_box(4, Vec3(2, 2, 2));
    if (inward)
      for (auto& q : soup.polygons) std::reverse(q.begin(), q.end());
    const Brep_test_case c = brep_test_mcg(inward ? "inward box" : "box", soup, Fit_method::interpolate);
    BOOST_TEST(c.brep.vertices.size() == 8u);
    BOOST_TEST(c.brep.edges.size() == 12u);
    BOOST_TEST(c.brep.faces.size() == 6u);
    BOOST_TEST_REQUIRE(c.brep.shells.size() == 1u);
    BOOST_TEST(c.brep.shells[0].closed);
    for (const Brep_face& f : c.brep.faces) {
      BOOST_TEST(f.loop.size() == 4u);
      BOOST_TEST(f.same_sense == !inward);
    }
    check_brep_topology(c);
    // vertices are the box corners (interpolation passes through the corner vertices)
    for (std::size_t k = 0; k < c.brep.vertices.size(); ++k)
      BOOST_TEST(norm(c.brep.vertices[k] - c.mesh.points[c.brep.vertex_mesh_vertex[k]]) <= 1e-12);
    std::ostringstream step, iges;
    write_step(step, c.brep);
    write_iges(iges, c.brep);
    const std::string st = step.str();
    auto count = [&st](const std::string& what) {
      std::size_t n = 0;
      for (std::size_t p = st.find(what); p != std::string::npos; p = st.find(what, p + 1)) ++n;
      return n;
    };
    BOOST_TEST(count("VERTEX_POINT(") == 8u);
    BOOST_TEST(count("EDGE_CURVE(") == 12u);
    BOOST_TEST(count("ORIENTED_EDGE(") == 24u);
    BOOST_TEST(count("ADVANCED_FACE(") == 6u);
    BOOST_TEST(count("CLOSED_SHELL(") == 1u);
    BOOST_TEST(count("MANIFOLD_SOLID_BREP(") == 1u);
    BOOST_TEST(count("OPEN_SHELL(") == 0u);
    std::istringstream lines(st);
    std::size_t reversed_faces = 0;
    for (std::string line; std::getline(lines, line);)
      if (line.find("=ADVANCED_FACE(") != std::string::npos) reversed_faces += line.rfind(",.F.);") == line.size() - 6 ? 1 : 0;
    BOOST_TEST(reversed_faces == (inward ? 6u : 0u));
    // the length uncertainty is the measured gap (the surfaces share their sides: rounding),
    // at least 1e-12 and at most 1e-7 of the diagonal
    const double gap = std::max(c.brep.max_edge_gap(), c.brep.max_vertex_gap());
    BOOST_TEST(gap <= 1e-12 * c.brep.diagonal);
    BOOST_TEST(st.find("LENGTH_MEASURE(" + internal::cad_real(1e-12 * c.brep.diagonal) + ")") != std::string::npos);
    BOOST_TEST(internal::brep_uncertainty(c.brep, 1e-7) == 1e-12 * c.brep.diagonal);
    Patch_brep wide = c.brep;
    wide.edges[0].gap = 1e-3 * c.brep.diagonal;
    BOOST_TEST(internal::brep_uncertainty(wide, 1e-7) == 1e-7 * c.brep.diagonal);
    wide.edges[0].gap = 1e-9 * c.brep.diagonal;
    BOOST_TEST(internal::brep_uncertainty(wide, 1e-7) == 1e-9 * c.brep.diagonal);
    // same input, same bytes
    std::ostringstream again;
    write_step(again, make_patch_brep(c.mesh, c.layout, c.fitted));
    BOOST_TEST(again.str() == st);
    Step_options uniform;
    uniform.knot_form = Knot_form::uniform;
    std::ostringstream sink;
    BOOST_CHECK_THROW(write_step(sink, c.brep, uniform), Invalid_parameter);
  }
}

BOOST_AUTO_TEST_CASE(brep_topology_on_generated_and_real_layouts) {
  // Loops, edge uses and Euler's formula on closed, multi-component, open and T-junction
  // layouts; a face whose sides carry T-junctions lists more than four edges.
  std::vector<Brep_test_case> cases;
  for (Fit_method method : {Fit_method::interpolate, Fit_method::approximate}) {
    cases.push_back(brep_test_mcg("l_shape(2)", make_l_shape(2), method));
    cases.push_back(brep_test_mcg("two_boxes(3)", make_two_boxes(3), method));
    cases.push_back(brep_test_mcg("voxel_ring(1)", make_voxel_ring(1), method));
    cases.push_back(brep_test_mcg("plate_with_round_hole", make_plate_with_round_hole(8, 4), method));
    cases.push_back(brep_test_pf("fandisk_pmp.off", method));
  }
  std::size_t many_sided = 0;
  for (const Brep_test_case& c : cases) {
    check_brep_topology(c);
    for (const Brep_face& f : c.brep.faces) many_sided += f.loop.size() > 4 ? 1 : 0;
  }
  BOOST_TEST(many_sided > 0u);
  BOOST_TEST(cases[1].brep.shells.size() == 2u);
  BOOST_TEST(!cases[3].brep.shells[0].closed);
}

BOOST_AUTO_TEST_CASE(opencascade_reads_brep_solids_without_t_junctions) {
#ifndef QUADPART_HAVE_OCCT
  BOOST_TEST_MESSAGE("OpenCASCADE not found at configure time: B-rep files not read back");
#else
  // Layouts without T-junctions: every side is shared whole, the surfaces meet to
  // ~1e-14, so tolerances stay at the file's precision (<= 1e-7 of the diagonal).
  std::size_t checked = 0;
  for (Fit_method method : {Fit_method::interpolate, Fit_method::approximate})
    for (const auto& named : std::vector<std::pair<std::string, Polygon_soup>>{
             {"box(5)", make_subdivided_box(5, Vec3(2, 2, 2))},
             {"two_boxes(3)", make_two_boxes(3)},
             {"catmull_clark(box 3, 2)", catmull_clark(make_subdivided_box(3, Vec3(3, 3, 3)), 2)},
             {"l_shape(2)", make_l_shape(2)},
             {"voxel_ring(2)", make_voxel_ring(2)},
             {"stair(2)", make_stair(2)}}) {
      Brep_test_case c = brep_test_mcg(named.first, named.second, method);
      if (c.layout.t_junctions != 0) continue;
      c.compare_mesh_volume = named.first.find("box") != std::string::npos && named.first.find("catmull") == std::string::npos;
      check_brep_read_back(c, true);
      ++checked;
    }
  BOOST_TEST(checked >= 6u);
#endif
}

BOOST_AUTO_TEST_CASE(opencascade_reads_brep_solids_with_t_junctions) {
#ifndef QUADPART_HAVE_OCCT
  BOOST_TEST_MESSAGE("OpenCASCADE not found at configure time: B-rep files not read back");
#else
  // fandisk with pf (T-junctions): one valid solid, no free edge, volume within 1 %.
  // The tolerance a reader gives an edge on a side with T-junctions is the gap between
  // the surfaces there, which independent fits leave (fit.continuity); the bound below is
  // 1e-7 of the diagonal once such sides share their boundary curves (issue 17 item 1,
  // G0 <= 1e-9 of the diagonal), the measured gap until then.
  for (Fit_method method : {Fit_method::interpolate, Fit_method::approximate}) {
    Brep_test_case c = brep_test_pf("fandisk_pmp.off", method);
    BOOST_TEST(c.layout.t_junctions > 0u);
    c.compare_mesh_volume = method == Fit_method::interpolate;  // least squares: 1.3 %
    check_brep_read_back(c, c.continuity.g0.max <= 1e-9 * c.brep.diagonal);
  }
#endif
}

BOOST_AUTO_TEST_CASE(opencascade_reads_brep_open_shells) {
#ifndef QUADPART_HAVE_OCCT
  BOOST_TEST_MESSAGE("OpenCASCADE not found at configure time: B-rep files not read back");
#else
  // Components with boundary: one open shell each, its free edges the mesh boundary
  // (halftunnel: 3 loops); a box and an open grid side by side give a solid and a shell.
  Quad_mesh halftunnel = make_quad_mesh(read_real_mesh("halftunnel.off"));
  Motorcycle_graph g = trace_motorcycle_graph(halftunnel);
  Patch_layout L = compute_patch_layout(halftunnel, g);
  if (!L.checks.all()) complete_layout(halftunnel, g, L, dihedral_angles(halftunnel));
  const Brep_test_case c = brep_test_fit("halftunnel.off mcg", std::move(halftunnel), std::move(L), Fit_method::interpolate);
  BOOST_TEST(c.boundary_loops == 3u);
  check_brep_read_back(c, c.layout.t_junctions == 0 || c.continuity.g0.max <= 1e-9 * c.brep.diagonal);
  Polygon_soup mixed = make_subdivided_box(3, Vec3(2, 2, 2));
  internal::append_soup(mixed, make_open_grid(6, 4, 0.5, 0.5), Vec3(3, 0, 0));
  for (Fit_method method : {Fit_method::interpolate, Fit_method::approximate}) {
    const Brep_test_case m = brep_test_mcg("box and grid", mixed, method);
    BOOST_TEST(m.brep.num_closed_shells() == 1u);
    BOOST_TEST(m.brep.shells.size() == 2u);
    check_brep_read_back(m, m.layout.t_junctions == 0);
  }
#endif
}

BOOST_AUTO_TEST_CASE(brep_with_a_folded_corner) {
  // A surface folded at a corner (S_u = -S_v there, as the interpolant of a thin patch
  // of neptune is): a reader that projects the edges onto it misses the corner and adds
  // a degenerated edge; with the file's exact pcurves the shell stays closed and valid.
  // The box's patch 0 gets its corner control point P_10 moved to P_00 - (t_u / t_v)
  // (P_01 - P_00) (t: the first knot spans), and so does the neighbour that shares it.
  const Brep_test_case c = brep_test_mcg("box", make_subdivided_box(4, Vec3(2, 2, 2)), Fit_method::approximate);
  std::vector<Bspline_surface> surfaces;
  for (const Bspline_surface& x : c.fitted.surfaces) surfaces.push_back(x.to_clamped());
  Bspline_surface& s0 = surfaces[0];
  const int nu = s0.num_control_points_u();
  std::vector<Vec3> p0 = s0.control_points();
  const Vec3 corner = p0[0], old = p0[1], along_v = p0[static_cast<std::size_t>(nu)];
  const Vec3 folded = corner - (s0.knots_u()[4] / s0.knots_v()[4]) * (along_v - corner);
  std::size_t moved = 0;
  for (Bspline_surface& x : surfaces) {
    std::vector<Vec3> p = x.control_points();
    for (Vec3& q : p)
      if (norm(q - old) <= 1e-12 * c.brep.diagonal) q = folded, ++moved;
    x = Bspline_surface(x.knots_u(), x.knots_v(), std::move(p));
  }
  BOOST_TEST_REQUIRE(moved == 2u);
  const Surface_derivatives d = surfaces[0].derivatives(0, 0);
  BOOST_TEST(norm(d.Su + d.Sv) <= 1e-12 * norm(d.Su));
  BOOST_TEST(norm(d.Su) > 0);
  Brep_test_case f = c;
  f.name = "box with a folded corner";
  f.fitted.surfaces = surfaces;
  f.brep = make_patch_brep(f.mesh, f.layout, f.fitted.grids, surfaces);
  f.continuity = measure_patch_continuity(f.mesh, f.layout, f.fitted.grids, surfaces);
  check_brep_topology(f);
  BOOST_TEST(f.brep.max_edge_gap() <= 1e-12 * f.brep.diagonal);
#ifdef QUADPART_HAVE_OCCT
  check_brep_read_back(f, true);
#endif
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
