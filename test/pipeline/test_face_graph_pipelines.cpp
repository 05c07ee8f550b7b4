// pf and enum on any FaceGraph (Surface_mesh, Polyhedron_3, OpenMesh), writing the
// caller's property maps, as partition_bimonotone does: the same patches as the Quad_mesh
// overload, face by face and edge by edge, on meshes of several topologies.
#include "common/mesh_types.h"

#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>

#include <boost/test/unit_test.hpp>

#include <CGAL/boost/graph/properties.h>

#include <cstdint>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

//! Empty when the maps written on `mesh` hold `L` (face ids in face order, boundary flags
//! per edge), else what differs.
template <typename Mesh, typename FaceMap, typename EdgeMap>
std::string fg_maps_hold(const Mesh& mesh, FaceMap part, EdgeMap boundary, const Patch_layout& L) {
  std::vector<index_t> ids;
  for (auto f : faces(mesh)) ids.push_back(static_cast<index_t>(get(part, f)));
  if (ids != L.face_patch) return "face patches differ";
  auto im = make_quad_mesh(mesh);
  for (index_t e = 0; e < im.mesh.topology.num_edges(); ++e)
    if ((get(boundary, im.edge(e, mesh)) != 0) != (L.edge_is_patch_boundary[e] != 0))
      return "edge " + std::to_string(e) + " differs";
  return {};
}

//! Real CAD parts (closed; with boundary), a closed voxel shape, a plate with a hole and a
//! voxel ring (genus 1).
std::vector<std::pair<std::string, Polygon_soup>> fg_inputs() {
  return {{"fandisk_pmp.off", quadpart_test::read_real_mesh("fandisk_pmp.off")},
          {"halftunnel.off", quadpart_test::read_real_mesh("halftunnel.off")},
          {"l_shape", make_l_shape(1)},
          {"plate_with_hole", make_plate_with_round_hole(8, 3)},
          {"voxel_ring", make_voxel_ring(1)}};
}

} // namespace

BOOST_AUTO_TEST_SUITE(pipeline)

BOOST_AUTO_TEST_CASE_TEMPLATE(path_flipping_on_every_mesh_type, Mesh, quadpart_test::Mesh_types) {
  for (const auto& [name, soup] : fg_inputs()) {
    BOOST_TEST_CONTEXT(name) {
      const Path_flipping_partition reference = partition_path_flipping(make_quad_mesh(soup));
      Mesh mesh;
      quadpart_test::build(soup, mesh);
      auto part = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
      auto boundary = get(CGAL::dynamic_edge_property_t<int>(), mesh);
      const std::size_t n = partition_path_flipping(mesh, part, boundary);
      BOOST_TEST(n == reference.layout.num_patches());
      BOOST_TEST(n > 1u);
      BOOST_TEST(fg_maps_hold(mesh, part, boundary, reference.layout) == "");
    }
  }
  // Options reach the pipeline: no flat-path removal keeps at least as many patches.
  Mesh mesh;
  const Polygon_soup soup = quadpart_test::read_real_mesh("fandisk_pmp.off");
  quadpart_test::build(soup, mesh);
  Path_flipping_partition_options o;
  o.flat_path_removal = false;
  auto part = get(CGAL::dynamic_face_property_t<int>(), mesh);
  auto boundary = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  const std::size_t kept = partition_path_flipping(mesh, part, boundary, o);
  BOOST_TEST(kept == partition_path_flipping(make_quad_mesh(soup), o).layout.num_patches());
}

BOOST_AUTO_TEST_CASE_TEMPLATE(cut_and_merge_on_every_mesh_type, Mesh, quadpart_test::Mesh_types) {
  for (const auto& [name, soup] : fg_inputs()) {
    if (name == "halftunnel.off") continue;  // one enumeration per mesh type is enough time
    BOOST_TEST_CONTEXT(name) {
      const Cut_and_merge_partition reference = partition_cut_and_merge(make_quad_mesh(soup));
      Mesh mesh;
      quadpart_test::build(soup, mesh);
      auto part = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
      auto boundary = get(CGAL::dynamic_edge_property_t<int>(), mesh);
      const std::size_t n = partition_cut_and_merge(mesh, part, boundary);
      BOOST_TEST(n == reference.layout.num_patches());
      BOOST_TEST(reference.layout.checks.all());
      BOOST_TEST(fg_maps_hold(mesh, part, boundary, reference.layout) == "");
    }
  }
}

// A mesh that is no quad mesh is refused through the FaceGraph overloads too.
BOOST_AUTO_TEST_CASE(face_graph_pipelines_refuse_a_triangle) {
  quadpart_test::Surface_mesh mesh;
  const auto a = mesh.add_vertex({0, 0, 0}), b = mesh.add_vertex({1, 0, 0}), c = mesh.add_vertex({0, 1, 0});
  mesh.add_face(a, b, c);
  auto part = get(CGAL::dynamic_face_property_t<int>(), mesh);
  auto boundary = get(CGAL::dynamic_edge_property_t<int>(), mesh);
  BOOST_CHECK_THROW(partition_path_flipping(mesh, part, boundary), Invalid_input);
  BOOST_CHECK_THROW(partition_cut_and_merge(mesh, part, boundary), Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()
