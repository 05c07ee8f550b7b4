// Layout completion (layout/complete_layout.h): every pipeline gives embedded disks on
// every topology, checked independently from the face -> patch ids alone.
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/layout/complete_layout.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/crease_branching.h>
#include <quadpart/tracing/speed_policies.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include "layout/independent_checks.h"

#include <boost/test/unit_test.hpp>

#include <chrono>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

// The cut given by face -> patch ids alone: mesh boundary edges and edges between two
// different patches. A patch glued to itself along an edge is then no disk.
std::vector<std::uint8_t> cut_from_ids(const Quad_topology& t, const std::vector<index_t>& face_patch) {
  std::vector<std::uint8_t> cut(t.num_edges(), 0);
  for (index_t e = 0; e < t.num_edges(); ++e) {
    const index_t h = t.edge_halfedge(e);
    const index_t f = t.face(h), g = t.face(t.twin(h));
    cut[e] = (f == null_index || g == null_index || face_patch[f] != face_patch[g]) ? 1 : 0;
  }
  return cut;
}

std::map<index_t, std::vector<index_t>> patches_of(const std::vector<index_t>& face_patch) {
  std::map<index_t, std::vector<index_t>> p;
  for (index_t f = 0; f < static_cast<index_t>(face_patch.size()); ++f) p[face_patch[f]].push_back(f);
  return p;
}

// Every patch a structured a x b disk (independent_disk_shape), from the ids alone.
std::string first_bad_quad_patch(const Quad_topology& t, const std::vector<index_t>& face_patch) {
  const std::vector<std::uint8_t> cut = cut_from_ids(t, face_patch);
  for (const auto& kv : patches_of(face_patch)) {
    quadpart_test::Disk_shape d = quadpart_test::independent_disk_shape(t, kv.second, cut);
    if (!d.ok) return "patch " + std::to_string(kv.first) + " (face " + std::to_string(kv.second.front()) + "): " + d.why;
  }
  return "";
}

// Every partition an embedded topological disk (one boundary loop, chi 1) with regular
// interior vertices, from the ids alone (bi-monotone partitions need not be rectangles).
std::string first_bad_disk(const Quad_topology& t, const std::vector<index_t>& face_patch) {
  const std::vector<std::uint8_t> cut = cut_from_ids(t, face_patch);
  for (const auto& kv : patches_of(face_patch)) {
    const std::vector<index_t>& faces = kv.second;
    std::set<index_t> bv, iv;
    long B = 0, inner = 0;
    std::vector<index_t> bh;
    for (index_t f : faces)
      for (int k = 0; k < 4; ++k) {
        const index_t h = 4 * f + k;
        if (cut[t.edge(h)]) ++B, bv.insert(t.origin(h)), bh.push_back(h);
        else ++inner;
      }
    for (index_t f : faces)
      for (int k = 0; k < 4; ++k)
        if (!bv.count(t.face_vertex(f, k))) iv.insert(t.face_vertex(f, k));
    const long chi = static_cast<long>(iv.size()) - inner / 2 + static_cast<long>(faces.size());
    std::set<index_t> seen;
    int loops = 0;
    for (index_t s : bh) {
      if (seen.count(s)) continue;
      ++loops;
      for (index_t h = s; !seen.count(h);) {
        seen.insert(h);
        index_t g = t.next(h);
        while (!cut[t.edge(g)]) g = t.next(t.twin(g));
        h = g;
      }
    }
    if (chi != 1 || loops != 1)
      return "partition " + std::to_string(kv.first) + " (face " + std::to_string(faces.front()) + "): chi " +
             std::to_string(chi) + ", " + std::to_string(loops) + " loops";
    for (index_t v : iv)
      if (t.is_boundary_vertex(v) || t.valence(v) != 4)
        return "partition " + std::to_string(kv.first) + ": extraordinary vertex " + std::to_string(v) + " inside";
  }
  return "";
}

struct Pipeline_run {
  std::string name;
  std::function<std::vector<index_t>(const Quad_mesh&, bool&)> run;  // face ids; sets `valid`
};

Patch_layout traced_layout(const Quad_mesh& m, Motorcycle_graph g, const std::vector<double>& theta) {
  Patch_layout L = compute_patch_layout(m, g);
  complete_layout(m, g, L, theta);
  return L;
}

std::vector<Pipeline_run> six_pipelines(bool with_enum = true) {
  std::vector<Pipeline_run> p;
  p.push_back({"mcg", [](const Quad_mesh& m, bool& ok) {
                 Patch_layout L = traced_layout(m, trace_motorcycle_graph(m), dihedral_angles(m));
                 ok = L.checks.all();
                 return L.face_patch;
               }});
  p.push_back({"emg", [](const Quad_mesh& m, bool& ok) {
                 Patch_layout L = traced_layout(
                     m, trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40.0)), dihedral_angles(m));
                 ok = L.checks.all();
                 return L.face_patch;
               }});
  p.push_back({"sc", [](const Quad_mesh& m, bool& ok) {
                 const std::vector<double> theta = dihedral_angles(m);
                 Patch_layout L = traced_layout(m, trace_motorcycle_graph(m, {}, Speed_control(theta, 0.01)), theta);
                 ok = L.checks.all();
                 return L.face_patch;
               }});
  p.push_back({"pf", [](const Quad_mesh& m, bool& ok) {
                 Path_flipping_partition r = partition_path_flipping(m);
                 ok = r.layout.checks.all();
                 // G_W never rises from stage to stage.
                 for (std::size_t k = 1; k < r.stages.size(); ++k)
                   if (r.stages[k].global_cost > r.stages[k - 1].global_cost + 1e-9) ok = false;
                 return r.layout.face_patch;
               }});
  if (with_enum)
    p.push_back({"enum", [](const Quad_mesh& m, bool& ok) {
                   Cut_and_merge_options o;
                   o.merge.enumeration.time_limit_s = 30;
                   Cut_and_merge_partition r = partition_cut_and_merge(m, o);
                   ok = r.layout.checks.all();
                   return r.layout.face_patch;
                 }});
  p.push_back({"bimonotone", [](const Quad_mesh& m, bool& ok) {
                 Bimonotone_partitioning r = partition_bimonotone(m, Bimonotone_partition_options{});
                 ok = r.layout.checks.all();
                 return r.layout.face_patch;
               }});
  return p;
}

void require_all_pipelines_valid(const Quad_mesh& m, const std::string& what, bool with_enum = true) {
  for (const Pipeline_run& p : six_pipelines(with_enum)) {
    BOOST_TEST_CONTEXT(what << ", pipeline " << p.name) {
      bool ok = false;
      std::vector<index_t> ids;
      try {
        ids = p.run(m, ok);
      } catch (const std::exception& e) {
        BOOST_ERROR("threw: " << e.what());
        continue;
      }
      BOOST_TEST(ok);
      const std::string bad = p.name == "bimonotone" ? first_bad_disk(m.topology, ids) : first_bad_quad_patch(m.topology, ids);
      BOOST_TEST(bad.empty(), bad);
    }
  }
}

Polygon_soup add_soup(Polygon_soup a, const Polygon_soup& b, Vec3 offset) {
  const index_t off = static_cast<index_t>(a.points.size());
  for (const Vec3& p : b.points) a.points.push_back(p + offset);
  for (auto poly : b.polygons) {
    for (auto& v : poly) v += off;
    a.polygons.push_back(poly);
  }
  return a;
}

} // namespace

BOOST_AUTO_TEST_SUITE(layout_completion)

BOOST_AUTO_TEST_CASE(nothing_to_do_leaves_layout_and_graph_alone) {
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(3));
  Motorcycle_graph g = trace_motorcycle_graph(m);
  Patch_layout L = compute_patch_layout(m, g);
  const std::vector<index_t> ids = L.face_patch;
  const std::size_t paths = g.num_paths();
  const Layout_completion c = complete_layout(m, g, L);
  BOOST_TEST(c.regions_cut() == 0u);
  BOOST_TEST(c.paths_added == 0u);
  BOOST_TEST(g.num_paths() == paths);
  BOOST_TEST(L.face_patch == ids, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(structured_torus_gets_disks) {
  const Quad_mesh m = make_quad_mesh(make_structured_torus(12, 8));
  Motorcycle_graph g = trace_motorcycle_graph(m);
  BOOST_TEST(g.num_paths() == 0u);
  Patch_layout L = compute_patch_layout(m, g);
  BOOST_TEST(!L.checks.structured_disks);  // no track: one region, the whole torus
  const Layout_completion c = complete_layout(m, g, L);
  BOOST_TEST(c.closed == 1u);
  BOOST_TEST(c.failed == 0u);
  BOOST_TEST(c.paths_added >= 2u);  // a loop and a transversal at least
  BOOST_TEST(L.checks.all());
  BOOST_TEST(L.num_patches() >= 2u);
  BOOST_TEST(first_bad_quad_patch(m.topology, L.face_patch).empty(), first_bad_quad_patch(m.topology, L.face_patch));
  BOOST_TEST(L.completion.paths_added == c.paths_added);
  // The cuts are fixed paths of the graph, on graph edges.
  for (std::size_t p = g.num_paths() - c.paths_added; p < g.num_paths(); ++p) {
    BOOST_TEST((g.paths[p].kind == Seed_kind::fixed));
    for (index_t h : g.paths[p].halfedges) BOOST_TEST(g.edge_on_graph[m.topology.edge(h)] == 1);
  }
  require_all_pipelines_valid(m, "structured torus 12x8");
  // A torus next to a box, several sizes.
  for (auto nm : {std::pair<int, int>{5, 3}, {3, 3}, {16, 5}}) {
    const Quad_mesh two = make_quad_mesh(add_soup(make_subdivided_box(2), make_structured_torus(nm.first, nm.second), {5, 0, 0}));
    require_all_pipelines_valid(two, "box + torus " + std::to_string(nm.first) + "x" + std::to_string(nm.second));
  }
}

BOOST_AUTO_TEST_CASE(completion_prefers_a_cut_along_a_crease) {
  // A torus of square cross-section (4 quads around the minor circle): no extraordinary
  // vertex, four creases of 90 degrees running around the major circle, 22.5 degrees
  // between neighbouring quads along it. The first cut, a closed loop, runs along a
  // crease, where F(W) is lowest; the layout is valid.
  const Quad_mesh m = make_quad_mesh(make_structured_torus(16, 4));
  const std::vector<double> theta = dihedral_angles(m);
  Motorcycle_graph g = trace_motorcycle_graph(m);
  Patch_layout L = compute_patch_layout(m, g);
  const Layout_completion c = complete_layout(m, g, L, theta);
  BOOST_TEST(c.closed == 1u);
  BOOST_TEST(L.checks.all());
  BOOST_REQUIRE(c.paths_added >= 2u);
  BOOST_TEST(g.paths.front().halfedges.size() == 16u);
  for (index_t h : g.paths.front().halfedges) BOOST_TEST(theta[m.topology.edge(h)] > 80.0);
  // Without the angles (all edges flat) the first loop is the shortest: 4 edges.
  Motorcycle_graph g2 = trace_motorcycle_graph(m);
  Patch_layout L2 = compute_patch_layout(m, g2);
  complete_layout(m, g2, L2, std::vector<double>(theta.size(), 0.0));
  BOOST_TEST(g2.paths.front().halfedges.size() == 4u);
  BOOST_TEST(L2.checks.all());
  BOOST_TEST(first_bad_quad_patch(m.topology, L2.face_patch).empty());
}

BOOST_AUTO_TEST_CASE(generated_topologies_all_pipelines) {
  const std::vector<std::pair<std::string, std::function<Polygon_soup()>>> meshes = {
      {"open tube", [] { return make_open_tube(12, 5); }},
      {"flat ring", [] { return make_flat_ring(16, 3); }},
      {"plate with round hole", [] { return make_plate_with_round_hole(3, 3); }},
      {"plate with square holes", [] { return make_plate_with_square_holes(12, 9, {{2, 2, 4, 4}, {6, 3, 9, 7}}); }},
      {"sheet with two through-holes", [] { return make_plate_with_square_holes(10, 4, {{2, 1, 4, 3}, {6, 1, 8, 3}}); }},
      {"sphere with three holes", [] { return make_box_with_holes(5, 3, 1); }},
      {"sphere with six holes", [] { return make_box_with_holes(4, 6, 2); }},
      {"structured torus", [] { return make_structured_torus(10, 6); }},
      {"twisted small torus", [] { return make_structured_torus(3, 4); }},
      {"torus with extraordinary vertices", [] { return make_voxel_ring(1); }},
      {"genus-5 voxel union", [] { return make_voxel_plate_with_tunnels(5); }},
      {"genus-2 voxel union, refined", [] { return make_voxel_plate_with_tunnels(2, 1); }},
  };
  for (const auto& nm : meshes) {
    const Polygon_soup s = nm.second();
    BOOST_TEST_CONTEXT(nm.first) { BOOST_REQUIRE(check_quad_mesh(s).valid); }
    require_all_pipelines_valid(make_quad_mesh(s), nm.first);
  }
}

BOOST_AUTO_TEST_CASE(a_track_closing_on_itself) {
  // On the voxel ring, tracks of the corners run around the ring and stop on their
  // own track: the region beside such a loop is an annulus or worse.
  const Quad_mesh m = make_quad_mesh(make_voxel_ring(0));
  const Motorcycle_graph g = trace_motorcycle_graph(m);
  bool self = false;
  for (std::size_t p = 0; p < g.num_paths(); ++p)
    self = self || g.paths[p].blocking_path == static_cast<index_t>(p);
  // Whether or not the tracer closes one here, the layout must be valid.
  require_all_pipelines_valid(m, "voxel ring");
  (void)self;
}

// Random topologies: voxel unions with tunnels and removed faces (holes), fixed seeds
// 1..500, in two halves (two CTest tests that run side by side under `ctest -j2`).
void random_topologies_all_pipelines(std::uint32_t first, std::uint32_t last) {
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t completed = 0;
  for (std::uint32_t seed = first; seed <= last; ++seed) {
    const Polygon_soup s = make_random_voxel_topology(seed, 3, 0, 3);
    const Quad_mesh m = make_quad_mesh(s);
    // enum on every fifth mesh (its enumeration dominates the time).
    require_all_pipelines_valid(m, "random seed " + std::to_string(seed), seed % 5 == 0);
    Motorcycle_graph g = trace_motorcycle_graph(m);
    Patch_layout L = compute_patch_layout(m, g);
    completed += L.checks.structured_disks ? 0 : 1;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_MESSAGE("random topologies " << first << ".." << last << ": " << completed
                     << " needed completion (mcg), " << s << " s");
  BOOST_TEST(completed > 0u);  // the property test must exercise completion
}

BOOST_AUTO_TEST_CASE(random_topologies_all_pipelines_seeds_1_to_250) { random_topologies_all_pipelines(1, 250); }

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(layout_completion_random)
BOOST_AUTO_TEST_CASE(random_topologies_all_pipelines_seeds_251_to_500) { layout_completion::random_topologies_all_pipelines(251, 500); }
BOOST_AUTO_TEST_SUITE_END()
