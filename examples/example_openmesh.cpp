// The three thesis pipelines on an OpenMesh PolyMesh (through CGAL's graph traits for
// OpenMesh; double-precision points, doc/mesh_layer.md).
//   example_openmesh [MESH]   (default: a generated L-shaped block)
#include "example_pipelines.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/face_graph_soup.h>
#include <quadpart/mesh/generators.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>

struct Double_traits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using Mesh = OpenMesh::PolyMesh_ArrayKernelT<Double_traits>;

int main(int argc, char** argv) {
  try {
    quadpart::Polygon_soup soup = argc > 1 ? quadpart::read_polygon_soup(argv[1]) : example_mesh();
    quadpart::require_quad_mesh(soup);
    Mesh mesh;
    quadpart::soup_to_face_graph(soup, mesh);
    return run_thesis_pipelines(mesh, "OpenMesh");
  } catch (const quadpart::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 2;
  }
}
