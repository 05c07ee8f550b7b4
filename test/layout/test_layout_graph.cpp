// The node/chain graph of a layout (layout/layout_graph.h), on quad patches (pf, MCG) and
// bi-monotone partitions, on every topology: each region-boundary edge in exactly one
// chain, chains running node to node through non-nodes, the patch corners and T-junctions
// among the nodes, and nodes - chains + regions = Euler characteristic for disk regions.
#include "common/mesh_types.h"

#include <quadpart/layout/layout_graph.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <cstdint>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

//! Empty when `g` is a consistent node/chain graph of (face_region, edge_is_boundary),
//! else what is wrong.
std::string lg_consistent(const Quad_topology& t, const Layout_graph& g, const std::vector<index_t>& face_region,
                          const std::vector<std::uint8_t>& edge_is_boundary) {
  std::vector<int> seen(t.num_edges(), 0);
  for (std::size_t k = 0; k < g.chains.size(); ++k) {
    const Layout_chain& c = g.chains[k];
    if (c.halfedges.empty()) return "chain " + std::to_string(k) + " is empty";
    if (c.first_node == null_index || c.last_node == null_index) return "chain " + std::to_string(k) + " has no end";
    if (t.origin(c.halfedges.front()) != g.node_vertex[c.first_node] ||
        t.target(c.halfedges.back()) != g.node_vertex[c.last_node])
      return "chain " + std::to_string(k) + " does not run between its nodes";
    for (std::size_t i = 0; i < c.halfedges.size(); ++i) {
      const index_t h = c.halfedges[i];
      ++seen[t.edge(h)];
      if (g.edge_chain[t.edge(h)] != static_cast<index_t>(k)) return "edge_chain disagrees on chain " + std::to_string(k);
      if (i + 1 < c.halfedges.size()) {
        if (t.target(h) != t.origin(c.halfedges[i + 1])) return "chain " + std::to_string(k) + " is not connected";
        if (g.vertex_node[t.target(h)] != null_index) return "chain " + std::to_string(k) + " runs through a node";
      }
      const index_t fl = t.face(h), fr = t.face(t.twin(h));
      if ((fl == null_index ? null_index : face_region[fl]) != c.left_region ||
          (fr == null_index ? null_index : face_region[fr]) != c.right_region)
        return "chain " + std::to_string(k) + " changes region along the way";
    }
  }
  for (index_t e = 0; e < t.num_edges(); ++e)
    if (seen[e] != (edge_is_boundary[e] ? 1 : 0))
      return "edge " + std::to_string(e) + " is in " + std::to_string(seen[e]) + " chains";
  for (std::size_t n = 0; n < g.node_vertex.size(); ++n)
    if (g.vertex_node[g.node_vertex[n]] != static_cast<index_t>(n)) return "node ids disagree";
  return {};
}

//! Checks of a patch layout's graph: consistency, corners and T-junctions among the nodes,
//! and the Euler characteristic of the mesh when every patch is a structured disk.
void check_patch_layout_graph(const Quad_mesh& m, const Patch_layout& L, long euler, const std::string& what) {
  const Quad_topology& t = m.topology;
  const Layout_graph g = compute_layout_graph(t, L);
  BOOST_TEST_CONTEXT(what) {
    BOOST_TEST(lg_consistent(t, g, L.face_patch, L.edge_is_patch_boundary) == "");
    bool corners = true;
    for (const Patch& p : L.patches)
      if (p.structured)
        for (index_t c : p.corners) corners = corners && g.vertex_node[c] != null_index;
    BOOST_TEST(corners);
    std::size_t t_junctions = 0, t_nodes = 0;
    for (index_t v = 0; v < t.num_vertices(); ++v) {
      if (t.is_isolated(v) || t.is_boundary_vertex(v) || t.valence(v) != 4) continue;
      int bd = 0;
      index_t o = t.vertex_halfedge(v);
      for (int k = 0; k < 4; ++k, o = t.rotate_ccw(o)) bd += L.edge_is_patch_boundary[t.edge(o)] ? 1 : 0;
      if (bd == 3) {
        ++t_junctions;
        t_nodes += g.vertex_node[v] != null_index ? 1 : 0;
      }
    }
    BOOST_TEST(t_junctions == L.t_junctions);
    BOOST_TEST(t_nodes == t_junctions);
    if (L.checks.structured_disks)
      BOOST_TEST(static_cast<long>(g.num_nodes()) - static_cast<long>(g.num_chains()) +
                     static_cast<long>(L.num_patches()) == euler);
  }
}

std::vector<std::pair<std::string, Polygon_soup>> lg_generated() {
  std::vector<std::pair<std::string, Polygon_soup>> v = {
      {"box", make_subdivided_box(4)},           {"open grid", make_open_grid(6, 4)},
      {"torus", make_structured_torus(12, 8)},  {"l_shape", make_l_shape(1)},
      {"voxel ring", make_voxel_ring(1)},       {"plate with hole", make_plate_with_round_hole(8, 3)},
      {"box with holes", make_box_with_holes(6, 2)}, {"open tube", make_open_tube(12, 4)}};
  for (std::uint32_t seed = 1; seed <= 40; ++seed)
    v.push_back({"random topology " + std::to_string(seed), make_random_voxel_topology(seed, 3, 0, 3)});
  return v;
}

} // namespace

BOOST_AUTO_TEST_SUITE(layout)

BOOST_AUTO_TEST_CASE(layout_graph_of_patch_layouts_on_every_topology) {
  for (const auto& [name, soup] : lg_generated()) {
    Quad_mesh_report r;
    const Quad_mesh m = make_quad_mesh(soup, &r);
    check_patch_layout_graph(m, compute_patch_layout(m, trace_motorcycle_graph(m)), r.euler_characteristic, name + ", mcg");
    check_patch_layout_graph(m, partition_path_flipping(m).layout, r.euler_characteristic, name + ", pf");
  }
}

BOOST_AUTO_TEST_CASE(layout_graph_of_the_shared_meshes) {
  for (const quadpart_test::Real_mesh& rm : quadpart_test::real_meshes()) {
    Quad_mesh_report r;
    const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file), &r);
    const Path_flipping_partition pf = partition_path_flipping(m);
    BOOST_TEST_REQUIRE(pf.layout.checks.all());
    check_patch_layout_graph(m, pf.layout, r.euler_characteristic, rm.file + ", pf");
    // Bi-monotone partitions: the same graph from their ids and flags (four meshes: the
    // pipeline's own suite runs it on all of them).
    if (rm.file != "fandisk_pmp.off" && rm.file != "drillhole.off" && rm.file != "halftunnel.off" &&
        rm.file != "3holes.obj")
      continue;
    const Bimonotone_partitioning b = partition_bimonotone(m, {});
    const Layout_graph g =
        compute_layout_graph(m.topology, b.layout.face_patch, b.layout.edge_is_patch_boundary, b.layout.num_patches());
    BOOST_TEST_CONTEXT(rm.file << ", bimonotone") {
      BOOST_TEST(lg_consistent(m.topology, g, b.layout.face_patch, b.layout.edge_is_patch_boundary) == "");
      if (b.layout.checks.all())
        BOOST_TEST(static_cast<long>(g.num_nodes()) - static_cast<long>(g.num_chains()) +
                       static_cast<long>(b.layout.num_patches()) == r.euler_characteristic);
    }
  }
}

BOOST_AUTO_TEST_CASE(layout_graph_of_a_single_patch_and_bad_layouts) {
  // One open 3 x 2 grid as one patch: the 4 mesh corners are the nodes, the 4 sides the chains.
  const Quad_mesh m = make_quad_mesh(make_open_grid(3, 2));
  const Quad_topology& t = m.topology;
  std::vector<index_t> one(t.num_faces(), 0);
  std::vector<std::uint8_t> flags(t.num_edges(), 0);
  for (index_t e = 0; e < t.num_edges(); ++e) flags[e] = t.is_boundary_edge(e) ? 1 : 0;
  const Layout_graph g = compute_layout_graph(t, one, flags, 1);
  BOOST_TEST(g.num_nodes() == 4u);
  BOOST_TEST(g.num_chains() == 4u);
  BOOST_TEST(g.region_chains[0].size() == 4u);
  std::size_t long_sides = 0;
  for (const Layout_chain& c : g.chains) {
    // The mesh boundary on one side (which one: the direction the chain was walked).
    BOOST_TEST(((c.left_region == 0 && c.right_region == null_index) || (c.left_region == null_index && c.right_region == 0)));
    long_sides += c.halfedges.size() == 3 ? 1 : 0;
  }
  BOOST_TEST(long_sides == 2u);
  // A closed structured torus as one region: no node on any loop, no chain.
  const Quad_mesh torus = make_quad_mesh(make_structured_torus(8, 6));
  const Layout_graph none = compute_layout_graph(torus.topology, std::vector<index_t>(torus.topology.num_faces(), 0),
                                                 std::vector<std::uint8_t>(torus.topology.num_edges(), 0), 1);
  BOOST_TEST(none.num_nodes() == 0u);
  BOOST_TEST(none.num_chains() == 0u);
  // One boundary loop around the torus (a meridian): its smallest vertex becomes the node.
  std::vector<std::uint8_t> meridian(torus.topology.num_edges(), 0);
  {
    index_t h = torus.topology.vertex_halfedge(0);
    const index_t start = torus.topology.origin(h);
    do {
      meridian[torus.topology.edge(h)] = 1;
      h = torus.topology.straight(h);
    } while (torus.topology.origin(h) != start);
  }
  const Layout_graph loop = compute_layout_graph(torus.topology, std::vector<index_t>(torus.topology.num_faces(), 0),
                                                 meridian, 1);
  BOOST_TEST(loop.num_nodes() == 1u);
  BOOST_TEST(loop.num_chains() == 1u);
  BOOST_TEST(loop.node_vertex[0] == 0);
  BOOST_TEST(loop.chains[0].first_node == loop.chains[0].last_node);
  BOOST_TEST(loop.region_chains[0].size() == 1u);  // a seam inside one region: listed once
  // Refusals name what is wrong.
  BOOST_CHECK_THROW(compute_layout_graph(t, std::vector<index_t>(2, 0), flags, 1), Invalid_parameter);
  std::vector<index_t> bad = one;
  bad[3] = 7;
  BOOST_CHECK_THROW(compute_layout_graph(t, bad, flags, 1), Invalid_parameter);
  std::vector<std::uint8_t> unflagged(t.num_edges(), 0);
  BOOST_CHECK_THROW(compute_layout_graph(t, one, unflagged, 1), Invalid_parameter);
}

BOOST_AUTO_TEST_SUITE_END()
