// quadpart_occt_check --generate DIR: writes the generated meshes of the CAD matrix
// (include/quadpart/mesh/generators.h; closed, open and mixed) into DIR as OFF files.
// quadpart_occt_check --tessellate FILE OUT: the shape OCCT reads from FILE, every face
// meshed (BRepMesh) and every edge sampled, as text for doc/render_cad.py ("v x y z",
// "g face", "f a b c" 0-based, "l a b ..." per edge).
// quadpart_occt_check --free-edges FILE: one line per edge of the shape OCCT reads from
// FILE that a single face uses ("edge K face F degenerated 0|1 length L tolerance T: x y z
// -> x y z", 1-based indices of TopExp::MapShapes, faces in the file's order, i.e. the
// patch id + 1), to match a failing free-edge check to the B-rep's chains and layout nodes.
// quadpart_occt_check FILE [MESH [REPORT]]: reads a STEP or IGES file with OpenCASCADE
// as a CAD system does (no sewing) and prints one JSON object: what the reader made of it
// (test/fitting/occt_brep_checks.h) and, with MESH, the mesh's bounding-box diagonal,
// enclosed volume, boundary edges and loops, for the scripts that check the CAD export on
// many meshes (test/tools/cad_matrix.py). With REPORT (the run's report.json) it checks
// the file against it: one valid solid per closed shell and one shell per component,
// faces and edges as in `fit.brep`, free edges = `fit.brep.boundary_edges` forming the
// mesh's boundary loops, volume within 1 % of the mesh's when every shell is closed, and
// edge and vertex tolerances <= 1e-7 of the diagonal, or, on layouts with T-junctions
// whose G0 gap `fit.continuity.g0_gap.max` exceeds 1e-9 of the diagonal (sides fitted
// apart), <= 1.01 times that gap. Exit 0 when read (and every check holds), 1 when not
// read, 3 when a check fails (each failure named on stderr).
// quadpart_occt_check FILE MESH REPORT --relaxed: for the trimmed B-rep of bi-monotone
// partitions, whose least-squares faces leave gaps along their shared edges that a reader
// may close by splitting or adding edges: valid, one solid per closed shell and one shell
// per component, no edge of more than two faces, tolerances <= 1.01 times the largest of
// `fit.brep.max_edge_gap`, `max_vertex_gap` (or 1e-7 of the diagonal); faces, edges,
// free edges and volume are printed, not checked.
// quadpart (CGAL) before OpenCASCADE, whose Handle macro CGAL's headers cannot take.
#include <quadpart/fitting/deviation.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/io/write_polygon_soup.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include "fitting/occt_brep_checks.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <Bnd_Box.hxx>
#include <Geom_Curve.hxx>
#include <Message.hxx>
#include <Poly_Triangulation.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

namespace {
void write_generated(const std::string& dir) {
  using namespace quadpart;
  write_off(dir + "/gen_box.off", make_subdivided_box(6, Vec3(2, 2, 2)));
  write_off(dir + "/gen_l_shape.off", make_l_shape(2));
  write_off(dir + "/gen_stair.off", make_stair(2));
  write_off(dir + "/gen_voxel_cross.off", make_voxel_cross(2));
  write_off(dir + "/gen_voxel_ring.off", make_voxel_ring(2));
  write_off(dir + "/gen_torus.off", make_structured_torus(24, 12));
  write_off(dir + "/gen_two_boxes.off", make_two_boxes(4));
  write_off(dir + "/gen_plate_with_tunnels.off", make_voxel_plate_with_tunnels(2, 1));
  write_off(dir + "/open_box_with_holes.off", make_box_with_holes(6, 2));
  write_off(dir + "/open_grid.off", make_open_grid(8, 6));
  write_off(dir + "/open_tube.off", make_open_tube(16, 6));
  write_off(dir + "/open_plate_with_hole.off", make_plate_with_round_hole(8, 4));
  Polygon_soup mixed = make_subdivided_box(4, Vec3(2, 2, 2));
  internal::append_soup(mixed, make_open_grid(6, 4, 0.5, 0.5), Vec3(3, 0, 0));
  write_off(dir + "/mixed_box_and_grid.off", mixed);
}
void write_tessellation(const TopoDS_Shape& shape, const std::string& path) {
  TopTools_IndexedMapOfShape faces, edges;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  Bnd_Box box;
  double diag = 0;
  for (TopExp_Explorer ex(shape, TopAbs_VERTEX); ex.More(); ex.Next()) {
    const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(ex.Current()));
    box.Add(p);
  }
  if (!box.IsVoid()) diag = std::sqrt(box.SquareExtent());
  BRepMesh_IncrementalMesh mesher(shape, 0.002 * diag, Standard_False, 0.25);
  std::ofstream out(path);
  out.precision(9);
  std::size_t base = 0;
  for (int k = 1; k <= faces.Extent(); ++k) {
    const TopoDS_Face& f = TopoDS::Face(faces(k));
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(f, loc);
    if (tri.IsNull()) continue;
    out << "g " << k - 1 << "\n";
    for (int n = 1; n <= tri->NbNodes(); ++n) {
      const gp_Pnt p = tri->Node(n).Transformed(loc.Transformation());
      out << "v " << p.X() << ' ' << p.Y() << ' ' << p.Z() << "\n";
    }
    const bool reversed = f.Orientation() == TopAbs_REVERSED;
    for (int t = 1; t <= tri->NbTriangles(); ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      if (reversed) std::swap(b, c);
      out << "f " << base + a - 1 << ' ' << base + b - 1 << ' ' << base + c - 1 << "\n";
    }
    base += static_cast<std::size_t>(tri->NbNodes());
  }
  for (int k = 1; k <= edges.Extent(); ++k) {
    double first = 0, last = 0;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(edges(k)), first, last);
    if (c.IsNull()) continue;
    out << "l";
    for (int s = 0; s <= 48; ++s) out << ' ' << base + static_cast<std::size_t>(s);
    out << "\n";
    for (int s = 0; s <= 48; ++s) {
      const gp_Pnt p = c->Value(first + (last - first) * s / 48);
      out << "v " << p.X() << ' ' << p.Y() << ' ' << p.Z() << "\n";
    }
    base += 49;
  }
}
void write_free_edges(const TopoDS_Shape& shape) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  std::cout.precision(12);
  for (int k = 1; k <= edge_faces.Extent(); ++k) {
    TopTools_IndexedMapOfShape distinct;
    for (TopTools_ListOfShape::Iterator it(edge_faces(k)); it.More(); it.Next()) distinct.Add(it.Value());
    if (distinct.Extent() != 1) continue;
    const TopoDS_Edge& e = TopoDS::Edge(edge_faces.FindKey(k));
    TopoDS_Vertex a, b;
    TopExp::Vertices(e, a, b);
    const gp_Pnt pa = BRep_Tool::Pnt(a), pb = BRep_Tool::Pnt(b);
    double length = 0;
    if (!BRep_Tool::Degenerated(e)) {
      double first = 0, last = 0;
      const Handle(Geom_Curve) c = BRep_Tool::Curve(e, first, last);
      for (int s = 0; !c.IsNull() && s < 64; ++s) length += c->Value(first + (last - first) * s / 64).Distance(c->Value(first + (last - first) * (s + 1) / 64));
    }
    std::cout << "edge " << k << " face " << faces.FindIndex(distinct(1)) << " degenerated " << BRep_Tool::Degenerated(e)
              << " length " << length << " tolerance " << BRep_Tool::Tolerance(e) << ": " << pa.X() << ' ' << pa.Y() << ' '
              << pa.Z() << " -> " << pb.X() << ' ' << pb.Y() << ' ' << pb.Z() << "\n";
  }
}
} // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--tessellate") {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    const TopoDS_Shape shape = quadpart_test::read_cad_file(argv[2]);
    if (shape.IsNull()) return 1;
    write_tessellation(shape, argv[3]);
    return 0;
  }
  if (argc == 3 && std::string(argv[1]) == "--free-edges") {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    const TopoDS_Shape shape = quadpart_test::read_cad_file(argv[2]);
    if (shape.IsNull()) return 1;
    write_free_edges(shape);
    return 0;
  }
  if (argc == 3 && std::string(argv[1]) == "--generate") {
    write_generated(argv[2]);
    return 0;
  }
  const bool relaxed = argc == 5 && std::string(argv[4]) == "--relaxed";
  if (argc < 2 || argc > 5 || (argc == 5 && !relaxed)) {
    std::cerr << "usage: quadpart_occt_check FILE.step|FILE.igs [MESH [REPORT]]\n";
    return 2;
  }
  // OCCT's readers report to stdout; the JSON object is all this tool prints there.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  try {
    const quadpart_test::Occt_brep_summary s = quadpart_test::summarise_occt_shape(quadpart_test::read_cad_file(argv[1]));
    std::cout.precision(17);
    std::cout << "{\"file\": \"" << argv[1] << "\", \"occt\": " << s.json();
    int failures = 0;
    if (argc >= 3) {
      quadpart::Quad_mesh_report report;
      const quadpart::Quad_mesh m = quadpart::make_quad_mesh(quadpart::read_polygon_soup(argv[2]), &report);
      const quadpart::Quad_topology& t = m.topology;
      double volume = 0;
      std::size_t boundary_edges = 0;
      for (quadpart::index_t f = 0; f < t.num_faces(); ++f) {
        const quadpart::Vec3 &a = m.points[t.face_vertex(f, 0)], &b = m.points[t.face_vertex(f, 1)],
                             &c = m.points[t.face_vertex(f, 2)], &d = m.points[t.face_vertex(f, 3)];
        volume += (quadpart::dot(a, quadpart::cross(b, c)) + quadpart::dot(a, quadpart::cross(c, d))) / 6;
      }
      for (quadpart::index_t e = 0; e < t.num_edges(); ++e) boundary_edges += t.is_boundary_edge(e) ? 1 : 0;
      std::cout << ", \"mesh\": {\"diagonal\": " << quadpart::internal::bbox_diagonal(m.points) << ", \"volume\": " << volume
                << ", \"boundary_edges\": " << boundary_edges << ", \"boundary_loops\": " << report.boundary_loops
                << ", \"components\": " << t.num_components() << "}";
      if (argc >= 4) {
        std::ifstream in(argv[3]);
        const nlohmann::json r = nlohmann::json::parse(in);
        const nlohmann::json& b = r.at("fit").at("brep");
        const double diag = r.at("fit").at("bbox_diagonal").get<double>();
        const double g0 = r.at("fit").at("continuity").at("g0_gap").at("max").get<double>();
        const int closed = b.at("closed_shells").get<int>(), open = b.at("open_shells").get<int>();
        const double tolerance = std::max(s.max_edge_tolerance, s.max_vertex_tolerance);
        const bool strict = !relaxed && (r.at("t_junctions").get<int>() == 0 || g0 <= 1e-9 * diag);
        const double gap = relaxed ? std::max(b.at("max_edge_gap").get<double>(), b.at("max_vertex_gap").get<double>()) : g0;
        const double bound = strict ? 1e-7 * diag : std::max(1e-7 * diag, 1.01 * gap);
        auto expect = [&](bool ok, const std::string& what) {
          if (!ok) std::cerr << argv[1] << ": " << what << "\n";
          failures += ok ? 0 : 1;
        };
        expect(s.read, "not read");
        expect(s.valid, "BRepCheck_Analyzer: not valid");
        expect(s.solids == closed, std::to_string(s.solids) + " solids, " + std::to_string(closed) + " closed shells written");
        expect(s.shells == closed + open, std::to_string(s.shells) + " shells read");
        expect(s.other_edges == 0, std::to_string(s.other_edges) + " edges with more than two faces");
        expect(tolerance <= bound, "tolerance " + std::to_string(tolerance / diag) + " of the diagonal");
        if (!relaxed) {
          expect(s.faces == b.at("faces").get<int>(), std::to_string(s.faces) + " faces read");
          expect(s.edges == b.at("edges").get<int>(), std::to_string(s.edges) + " edges read");
          expect(s.free_edges == b.at("boundary_edges").get<int>(), std::to_string(s.free_edges) + " free edges");
          expect(s.free_wires == static_cast<int>(report.boundary_loops), std::to_string(s.free_wires) + " free wires");
        }
        if (open == 0 && !relaxed)
          expect(volume != 0 && s.volume > 0 && std::abs(s.volume / std::abs(volume) - 1) <= 0.01,
                 "volume " + std::to_string(s.volume) + ", mesh " + std::to_string(volume));
        std::cout << ", \"checks\": {\"strict_tolerance\": " << (strict ? "true" : "false") << ", \"failures\": " << failures
                  << "}";
      }
    }
    std::cout << "}\n";
    return !s.read ? 1 : failures ? 3 : 0;
  } catch (const std::exception& e) {
    std::cerr << "quadpart_occt_check: " << e.what() << "\n";
    return 2;
  }
}
