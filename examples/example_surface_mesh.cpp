// The three thesis pipelines on a CGAL::Surface_mesh; patch ids go into the mesh's own
// property maps.   example_surface_mesh [MESH]   (default: a generated L-shaped block)
#include "example_pipelines.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/face_graph_soup.h>
#include <quadpart/mesh/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

int main(int argc, char** argv) {
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  try {
    quadpart::Polygon_soup soup = argc > 1 ? quadpart::read_polygon_soup(argv[1]) : example_mesh();
    quadpart::require_quad_mesh(soup);  // a Surface_mesh cannot hold every bad input
    Mesh mesh;
    quadpart::soup_to_face_graph(soup, mesh);
    return run_thesis_pipelines(mesh, "Surface_mesh");
  } catch (const quadpart::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 2;
  }
}
