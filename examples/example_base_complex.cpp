// Validates a quad mesh held in a CGAL Surface_mesh and computes its base complex
// (thesis 4.3.1), writing the results into property maps of the mesh.
//
//   example_base_complex [MESH]   (default: a generated 6x6-subdivided box)
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/structure/base_complex.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

int main(int argc, char** argv) {
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  try {
    quadpart::Polygon_soup soup = argc > 1 ? quadpart::read_polygon_soup(argv[1]) : quadpart::make_subdivided_box(6);
    quadpart::require_quad_mesh(soup);  // a Surface_mesh cannot hold every bad input
    Mesh mesh;
    quadpart::soup_to_face_graph(soup, mesh);

    quadpart::Quad_mesh_report report = quadpart::check_quad_mesh(mesh);
    std::cout << report.faces << " faces, " << report.extraordinary_vertices << " extraordinary vertices\n";

    auto on_complex = mesh.add_property_map<Mesh::Edge_index, bool>("e:on_base_complex", false).first;
    auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:base_complex_patch", 0).first;
    std::size_t n = quadpart::compute_base_complex(mesh, on_complex, patch);
    std::size_t traced = 0;
    for (auto e : edges(mesh)) traced += on_complex[e] ? 1 : 0;
    std::cout << n << " base-complex patches, " << traced << " edges on the complex\n";
    return 0;
  } catch (const quadpart::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 2;
  }
}
