// The three thesis pipelines on a CGAL::Polyhedron_3 (through CGAL's graph traits).
//   example_polyhedron [MESH]   (default: a generated L-shaped block)
#include "example_pipelines.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/face_graph_soup.h>
#include <quadpart/mesh/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

int main(int argc, char** argv) {
  using Mesh = CGAL::Polyhedron_3<CGAL::Exact_predicates_inexact_constructions_kernel>;
  try {
    quadpart::Polygon_soup soup = argc > 1 ? quadpart::read_polygon_soup(argv[1]) : example_mesh();
    quadpart::require_quad_mesh(soup);
    Mesh mesh;
    quadpart::soup_to_face_graph(soup, mesh);
    return run_thesis_pipelines(mesh, "Polyhedron_3");
  } catch (const quadpart::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 2;
  }
}
