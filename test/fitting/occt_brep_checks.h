// What OpenCASCADE makes of a STEP or IGES file, read as a CAD system reads it (no
// sewing): solids, shells, faces, edges, free edges, validity, tolerances, volume. Used by
// test/fitting/test_cad_export.cpp and by the checker tool test/fitting/occt_check.cpp
// (the full pipeline × mesh matrix). Needs the OCCT include path (test/CMakeLists.txt).
#ifndef QUADPART_TEST_OCCT_BREP_CHECKS_H
#define QUADPART_TEST_OCCT_BREP_CHECKS_H

#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>

#include <algorithm>
#include <sstream>
#include <string>

namespace quadpart_test {

struct Occt_brep_summary {
  bool read = false;        //!< the reader accepted the file and gave a shape
  int solids = 0, shells = 0, closed_shells = 0, faces = 0, edges = 0, vertices = 0;
  int free_edges = 0;       //!< edges used by one face only
  int free_wires = 0;       //!< closed wires the free edges form (ShapeAnalysis_FreeBounds)
  int shared_edges = 0;     //!< edges used by exactly two faces
  int other_edges = 0;      //!< used by more than two faces
  bool valid = false;       //!< BRepCheck_Analyzer
  double max_edge_tolerance = 0, max_vertex_tolerance = 0, max_face_tolerance = 0;
  double volume = 0;        //!< sum over the solids (BRepGProp::VolumeProperties, adaptive)
  std::string json() const {
    std::ostringstream o;
    o.precision(17);
    o << "{\"read\": " << (read ? "true" : "false") << ", \"solids\": " << solids << ", \"shells\": " << shells
      << ", \"closed_shells\": " << closed_shells << ", \"faces\": " << faces << ", \"edges\": " << edges
      << ", \"vertices\": " << vertices << ", \"free_edges\": " << free_edges << ", \"free_wires\": " << free_wires
      << ", \"shared_edges\": " << shared_edges << ", \"other_edges\": " << other_edges
      << ", \"valid\": " << (valid ? "true" : "false") << ", \"max_edge_tolerance\": " << max_edge_tolerance
      << ", \"max_vertex_tolerance\": " << max_vertex_tolerance << ", \"max_face_tolerance\": " << max_face_tolerance
      << ", \"volume\": " << volume << "}";
    return o.str();
  }
};

inline Occt_brep_summary summarise_occt_shape(const TopoDS_Shape& shape) {
  Occt_brep_summary s;
  if (shape.IsNull()) return s;
  s.read = true;
  TopTools_IndexedMapOfShape solids, shells, faces, edges, vertices;
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  s.solids = solids.Extent();
  s.shells = shells.Extent();
  s.faces = faces.Extent();
  s.edges = edges.Extent();
  s.vertices = vertices.Extent();
  for (int k = 1; k <= shells.Extent(); ++k) s.closed_shells += BRep_Tool::IsClosed(shells(k)) ? 1 : 0;
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  for (int k = 1; k <= edge_faces.Extent(); ++k) {
    // a face that uses the edge twice (a seam) counts once
    TopTools_IndexedMapOfShape distinct;
    for (TopTools_ListOfShape::Iterator it(edge_faces(k)); it.More(); it.Next()) distinct.Add(it.Value());
    const int n = distinct.Extent();
    if (n == 1) ++s.free_edges;
    else if (n == 2) ++s.shared_edges;
    else if (n > 2) ++s.other_edges;
  }
  ShapeAnalysis_FreeBounds free_bounds(shape, Standard_False, Standard_True);
  TopTools_IndexedMapOfShape wires;
  TopExp::MapShapes(free_bounds.GetClosedWires(), TopAbs_WIRE, wires);
  s.free_wires = wires.Extent();
  for (int k = 1; k <= edges.Extent(); ++k) s.max_edge_tolerance = std::max(s.max_edge_tolerance, BRep_Tool::Tolerance(TopoDS::Edge(edges(k))));
  for (int k = 1; k <= vertices.Extent(); ++k)
    s.max_vertex_tolerance = std::max(s.max_vertex_tolerance, BRep_Tool::Tolerance(TopoDS::Vertex(vertices(k))));
  for (int k = 1; k <= faces.Extent(); ++k) s.max_face_tolerance = std::max(s.max_face_tolerance, BRep_Tool::Tolerance(TopoDS::Face(faces(k))));
  BRepCheck_Analyzer analyzer(shape);
  s.valid = analyzer.IsValid();
  for (int k = 1; k <= solids.Extent(); ++k) {
    // adaptive integration to a relative 1e-9: the fixed-order default integrates a
    // B-spline face of many knot spans to only ~1e-4
    GProp_GProps props;
    BRepGProp::VolumeProperties(solids(k), props, 1e-9);
    s.volume += props.Mass();
  }
  return s;
}

//! Reads `path` (.step/.stp or .igs/.iges by its extension) without sewing.
inline TopoDS_Shape read_cad_file(const std::string& path) {
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  if (ext == "igs" || ext == "iges") {
    IGESControl_Reader r;
    Interface_Static::SetIVal("read.iges.bspline.continuity", 0);  // keep our curves and surfaces as they are
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone) return {};
    r.TransferRoots();
    return r.NbShapes() ? r.OneShape() : TopoDS_Shape();
  }
  STEPControl_Reader r;
  if (r.ReadFile(path.c_str()) != IFSelect_RetDone) return {};
  r.TransferRoots();
  return r.NbShapes() ? r.OneShape() : TopoDS_Shape();
}

} // namespace quadpart_test

#endif
