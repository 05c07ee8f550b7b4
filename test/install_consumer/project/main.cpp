// An outside project: find_package(quadpart), include a header, check a Surface_mesh.
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

int main() {
  CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> mesh;
  quadpart::soup_to_face_graph(quadpart::make_subdivided_box(3), mesh);
  quadpart::Quad_mesh_report r = quadpart::check_quad_mesh(mesh);
  std::cout << r.faces << " faces, " << r.extraordinary_vertices << " extraordinary vertices\n";
  return (r.valid && r.faces == 54 && r.extraordinary_vertices == 8) ? 0 : 1;
}
