// The three mesh types every typed test runs on (DESIGN.md: double-precision points),
// and helpers to build them from a soup and to find the real meshes.
#ifndef QUADPART_TEST_COMMON_MESH_TYPES_H
#define QUADPART_TEST_COMMON_MESH_TYPES_H

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/face_graph_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>

#include <boost/mpl/list.hpp>

#include <string>
#include <vector>

namespace quadpart_test {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface_mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
struct Double_traits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using Open_mesh = OpenMesh::PolyMesh_ArrayKernelT<Double_traits>;

using Mesh_types = boost::mpl::list<Surface_mesh, Polyhedron, Open_mesh>;

template <typename Mesh>
struct Built {
  Mesh mesh;
  quadpart::Indexed_face_graph<Mesh> index;
};

template <typename Mesh>
inline void build(const quadpart::Polygon_soup& soup, Mesh& m) {
  quadpart::soup_to_face_graph(soup, m);
}

inline std::string data_dir() { return QUADPART_DATA_DIR; }
inline std::string output_dir() { return QUADPART_TEST_OUTPUT_DIR; }

//! Every real mesh of ../shared/meshes (README table), with its expected counts.
struct Real_mesh {
  std::string file;
  std::size_t vertices, faces, extraordinary_vertices, boundary_loops;
  long genus;
};
inline const std::vector<Real_mesh>& real_meshes() {
  static const std::vector<Real_mesh> list = {
      {"fandisk_pmp.off", 766, 764, 30, 0, 0},   {"fandisk_qex.obj", 899, 897, 28, 0, 0},
      {"drillhole.off", 1950, 1948, 26, 0, 0},   {"bolt.obj", 8870, 8868, 24, 0, 0},
      {"joint.obj", 5475, 5477, 44, 0, 2},       {"botijo_miq.obj", 1048, 1056, 74, 0, 5},
      {"chair.obj", 1602, 1600, 8, 0, 0},        {"lamp.obj", 2306, 2304, 20, 0, 0},
      {"bunny_qex.obj", 2073, 2071, 81, 0, 0},   {"gargoyle_quadriflow.obj", 4117, 4115, 180, 0, 0},
      {"halftunnel.off", 831, 784, 12, 3, 0},    {"olympic.obj", 5552, 5568, 64, 0, 9},
      {"3holes.obj", 933, 937, 32, 0, 3},        {"neptune.obj", 51119, 51121, 344, 2, 3}};
  return list;
}

//! Reads a real mesh; fails loudly (never skips) when the data folder is missing.
inline quadpart::Polygon_soup read_real_mesh(const std::string& file) {
  return quadpart::read_polygon_soup(data_dir() + "/" + file);
}

} // namespace quadpart_test

#endif
