// Patch layout (thesis 3.3, 4.1): structured a x b disks, checked independently.
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include "common/mesh_types.h"
#include "layout/independent_checks.h"

#include <CGAL/boost/graph/properties.h>

#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

// The layout's own grid, checked against the mesh: unique (i, j) filling [0,a)x[0,b),
// neighbours across non-boundary edges one step apart, vertices where the faces put them.
void check_grid(const Quad_mesh& m, const Patch_layout& L) {
  const Quad_topology& t = m.topology;
  for (std::size_t p = 0; p < L.patches.size(); ++p) {
    const Patch& patch = L.patches[p];
    BOOST_TEST_CONTEXT("patch " << p) {
      BOOST_REQUIRE(patch.structured);
      BOOST_REQUIRE_EQUAL(patch.faces.size(), std::size_t(patch.a) * patch.b);
      BOOST_REQUIRE_EQUAL(patch.vertices.size(), std::size_t(patch.a + 1) * (patch.b + 1));
      std::set<std::pair<index_t, index_t>> cells;
      for (index_t f : patch.faces) {
        BOOST_TEST(L.face_patch[f] == static_cast<index_t>(p));
        BOOST_TEST(L.face_i[f] >= 0);
        BOOST_TEST(L.face_i[f] < patch.a);
        BOOST_TEST(L.face_j[f] >= 0);
        BOOST_TEST(L.face_j[f] < patch.b);
        BOOST_TEST(cells.emplace(L.face_i[f], L.face_j[f]).second);
        BOOST_TEST(patch.faces[std::size_t(L.face_j[f]) * patch.a + L.face_i[f]] == f);
        for (int k = 0; k < 4; ++k) {
          index_t h = 4 * f + k;
          if (L.edge_is_patch_boundary[t.edge(h)]) continue;
          index_t g = t.face(t.twin(h));
          BOOST_TEST(L.face_patch[g] == static_cast<index_t>(p));
          BOOST_TEST(std::abs(L.face_i[g] - L.face_i[f]) + std::abs(L.face_j[g] - L.face_j[f]) == 1);
        }
        static const int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
        for (int c = 0; c < 4; ++c)
          BOOST_TEST(patch.vertices[std::size_t(L.face_j[f] + cj[c]) * (patch.a + 1) + L.face_i[f] + ci[c]] ==
                     t.face_vertex(f, (L.face_frame[f] + c) & 3));
      }
      std::set<index_t> distinct(patch.vertices.begin(), patch.vertices.end());
      BOOST_TEST(distinct.size() == patch.vertices.size());
      BOOST_TEST(patch.corners[0] == patch.vertices[0]);
      BOOST_TEST(patch.corners[2] == patch.vertices.back());
    }
  }
}

// Independent structure checks (test/layout/independent_checks.h) plus the layout's
// own flags; returns the number of flood-filled patches.
void check_layout(const Quad_mesh& m, const Patch_layout& L) {
  const Quad_topology& t = m.topology;
  BOOST_TEST(L.checks.structured_disks);
  BOOST_TEST(L.checks.no_interior_extraordinary_vertex);
  BOOST_TEST(L.checks.no_dangling_track);
  std::vector<std::vector<index_t>> faces(L.patches.size());
  for (index_t f = 0; f < t.num_faces(); ++f) faces[L.face_patch[f]].push_back(f);
  for (std::size_t p = 0; p < faces.size(); ++p) {
    quadpart_test::Disk_shape s = quadpart_test::independent_disk_shape(t, faces[p], L.edge_is_patch_boundary);
    BOOST_TEST(s.ok, "patch " << p << ": " << s.why);
    if (!s.ok) continue;
    const Patch& patch = L.patches[p];
    BOOST_TEST(((s.a == patch.a && s.b == patch.b) || (s.a == patch.b && s.b == patch.a)));
    // No extraordinary vertex strictly inside: every vertex of the patch with no
    // patch-boundary edge is regular.
    for (index_t f : faces[p])
      for (int k = 0; k < 4; ++k) {
        index_t v = t.face_vertex(f, k), o = t.vertex_halfedge(v);
        bool on_boundary = false;
        for (int r = 0; r < t.valence(v); ++r, o = t.rotate_ccw(o)) on_boundary |= L.edge_is_patch_boundary[t.edge(o)] != 0;
        if (!on_boundary) BOOST_TEST(!t.is_extraordinary(v));
      }
  }
  check_grid(m, L);
}

Patch_layout mcg_layout(const Quad_mesh& m, Right_hand_rule rule = Right_hand_rule::from_right_continues) {
  Tracing_options o;
  o.right_hand_rule = rule;
  return compute_patch_layout(m, trace_motorcycle_graph(m, o));
}

// An open tube: nu quads around, nv along; no extraordinary vertex, two boundary loops.
Polygon_soup make_tube(int nu, int nv) {
  Polygon_soup s;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      double a = 2 * M_PI * i / nu;
      s.points.emplace_back(std::cos(a), std::sin(a), double(j));
    }
  auto id = [nu](int i, int j) { return static_cast<index_t>(i % nu + j * nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) s.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return s;
}

} // namespace

BOOST_AUTO_TEST_SUITE(layout)

BOOST_AUTO_TEST_CASE(box_gives_six_square_patches) {
  for (int k : {1, 2, 3, 5}) {
    Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
    Patch_layout L = mcg_layout(m);
    check_layout(m, L);
    BOOST_TEST(L.num_patches() == 6u);
    for (const Patch& p : L.patches) {
      BOOST_TEST(p.a == k);
      BOOST_TEST(p.b == k);
      for (index_t c : p.corners) BOOST_TEST(m.topology.is_extraordinary(c));
    }
    BOOST_TEST(L.t_junctions == 0u);
  }
}

BOOST_AUTO_TEST_CASE(open_grid_is_one_patch) {
  Quad_mesh m = make_quad_mesh(make_open_grid(5, 3));
  Patch_layout L = mcg_layout(m);
  check_layout(m, L);
  BOOST_REQUIRE_EQUAL(L.num_patches(), 1u);
  BOOST_TEST(L.patches[0].a * L.patches[0].b == 15);
  BOOST_TEST(std::min(L.patches[0].a, L.patches[0].b) == 3);
  std::set<index_t> corners(L.patches[0].corners.begin(), L.patches[0].corners.end());
  BOOST_TEST((corners == std::set<index_t>{0, 5, 18, 23}));
}

BOOST_AUTO_TEST_CASE(annulus_is_split_into_two_disks) {
  for (int nu : {4, 5, 8}) {
    Quad_mesh m = make_quad_mesh(make_tube(nu, 3));
    Patch_layout L = mcg_layout(m);
    check_layout(m, L);
    BOOST_TEST(L.annuli_split == 1u);
    BOOST_REQUIRE_EQUAL(L.num_patches(), 2u);
    BOOST_TEST(L.patches[0].a * L.patches[0].b + L.patches[1].a * L.patches[1].b == 3 * nu);
    BOOST_TEST(L.patches[0].from_annulus);
    BOOST_TEST(L.patches[1].from_annulus);
    BOOST_TEST(L.boundary_t_junctions == 4u); // the ends of the two cuts
  }
}

BOOST_AUTO_TEST_CASE(structured_torus_is_reported_not_refused) {
  // No track reaches a structured torus: its one region is no disk, which the layout
  // reports (layout/complete_layout.h then cuts it; test_layout_completion.cpp).
  Quad_mesh m = make_quad_mesh(make_structured_torus(6, 4));
  Patch_layout L = mcg_layout(m);
  BOOST_TEST(!L.checks.structured_disks);
  BOOST_TEST(L.num_patches() == 1u);
  // A torus next to a box: the box's patches are disks, the torus one region.
  Polygon_soup two = make_subdivided_box(2);
  Polygon_soup torus = make_structured_torus(6, 4);
  const index_t off = static_cast<index_t>(two.points.size());
  for (auto& p : torus.points) two.points.push_back(p + Vec3(5, 0, 0));
  for (auto poly : torus.polygons) {
    for (auto& v : poly) v += off;
    two.polygons.push_back(poly);
  }
  Patch_layout L2 = mcg_layout(make_quad_mesh(two));
  BOOST_TEST(!L2.checks.structured_disks);
  BOOST_TEST(L2.num_patches() == 7u);
}

BOOST_AUTO_TEST_CASE(components_are_partitioned_each_on_its_own) {
  Quad_mesh m = make_quad_mesh(make_two_boxes(3));
  Patch_layout L = mcg_layout(m);
  check_layout(m, L);
  BOOST_TEST(L.num_patches() == 12u);
  for (const Patch& p : L.patches) BOOST_TEST(p.component == (L.face_patch[p.faces[0]] < 6 ? 0 : 1));
}

BOOST_AUTO_TEST_CASE(voxel_shapes_all_pipelines) {
  std::vector<Polygon_soup> shapes = {make_l_shape(2), make_stair(1), make_voxel_cross(2), make_voxel_ring(2)};
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    BOOST_TEST_CONTEXT("shape " << s) {
      Quad_mesh m = make_quad_mesh(shapes[s]);
      check_layout(m, mcg_layout(m));
      auto theta = dihedral_angles(m);
      check_layout(m, compute_patch_layout(m, trace_motorcycle_graph(m, {}, Speed_control(theta))));
      check_layout(m, compute_patch_layout(m, trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40))));
    }
  }
}

BOOST_AUTO_TEST_CASE(real_meshes_mcg_cross_check) {
  // Patch counts of an independent implementation of DESIGN.md's rules (issue 3).
  const std::map<std::string, std::size_t> expected = {
      {"fandisk_pmp.off", 54}, {"fandisk_qex.obj", 48}, {"drillhole.off", 46}, {"chair.obj", 6},  {"lamp.obj", 30},
      {"bolt.obj", 38},        {"joint.obj", 95},       {"3holes.obj", 50},    {"olympic.obj", 80}};
  const std::map<std::string, std::size_t> other_reading = {
      {"fandisk_pmp.off", 53}, {"fandisk_qex.obj", 47}, {"drillhole.off", 45}};
  for (const auto& rm : quadpart_test::real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
      Patch_layout L = mcg_layout(m);
      check_layout(m, L);
      const std::size_t filled = L.num_patches() - L.annuli_split;
      BOOST_TEST_MESSAGE(rm.file << ": mcg " << L.num_patches() << " patches, " << L.t_junctions << " T-junctions");
      if (expected.count(rm.file)) BOOST_TEST(filled == expected.at(rm.file));
      if (other_reading.count(rm.file)) {
        Patch_layout o = mcg_layout(m, Right_hand_rule::from_left_continues);
        check_layout(m, o);
        BOOST_TEST(o.num_patches() - o.annuli_split == other_reading.at(rm.file));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(real_meshes_sc_and_emg_are_structured) {
  for (const auto& rm : quadpart_test::real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
      auto theta = dihedral_angles(m);
      Patch_layout sc = compute_patch_layout(m, trace_motorcycle_graph(m, {}, Speed_control(theta)));
      check_layout(m, sc);
      Patch_layout emg = compute_patch_layout(m, trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40)));
      check_layout(m, emg);
      BOOST_TEST_MESSAGE(rm.file << ": sc " << sc.num_patches() << ", emg " << emg.num_patches() << " patches");
    }
  }
}

BOOST_AUTO_TEST_CASE(layout_is_deterministic) {
  for (const char* file : {"neptune.obj", "halftunnel.off", "joint.obj"}) {
    Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
    Patch_layout a = mcg_layout(m), b = mcg_layout(m);
    BOOST_TEST(a.face_patch == b.face_patch);
    BOOST_TEST(a.face_i == b.face_i);
    BOOST_TEST(a.face_j == b.face_j);
    BOOST_TEST(a.edge_is_patch_boundary == b.edge_is_patch_boundary);
  }
}

BOOST_AUTO_TEST_CASE(canonical_partition_under_relabelling) {
  std::mt19937 rng(7);
  for (const char* file : {"fandisk_pmp.off", "drillhole.off", "3holes.obj", "botijo_miq.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Polygon_soup soup = quadpart_test::read_real_mesh(file);
      Quad_mesh m = make_quad_mesh(soup);
      const auto reference = quadpart_test::canonical_partition(mcg_layout(m).face_patch);
      std::vector<index_t> vperm(soup.points.size()), fperm(soup.polygons.size());
      std::iota(vperm.begin(), vperm.end(), 0);
      std::iota(fperm.begin(), fperm.end(), 0);
      std::shuffle(vperm.begin(), vperm.end(), rng); // new -> old
      std::shuffle(fperm.begin(), fperm.end(), rng);
      std::vector<index_t> vinv(vperm.size());
      for (std::size_t k = 0; k < vperm.size(); ++k) vinv[vperm[k]] = static_cast<index_t>(k);
      Polygon_soup r;
      for (index_t old : vperm) r.points.push_back(soup.points[old]);
      for (index_t f : fperm) {
        auto poly = soup.polygons[f];
        for (auto& v : poly) v = vinv[v];
        r.polygons.push_back(poly);
      }
      Patch_layout L = mcg_layout(make_quad_mesh(r));
      std::vector<index_t> back(soup.polygons.size());
      for (std::size_t k = 0; k < fperm.size(); ++k) back[fperm[k]] = L.face_patch[k];
      BOOST_TEST(quadpart_test::canonical_partition(back) == reference);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(same_patch_ids_on_every_mesh_type, Mesh, quadpart_test::Mesh_types) {
  for (const char* file : {"fandisk_pmp.off", "halftunnel.off", "botijo_miq.obj", "olympic.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Polygon_soup soup = quadpart_test::read_real_mesh(file);
      Quad_mesh m = make_quad_mesh(soup);
      Patch_layout reference = mcg_layout(m);
      Mesh mesh;
      quadpart_test::build(soup, mesh);
      auto on_graph = get(CGAL::dynamic_edge_property_t<int>(), mesh);
      auto boundary = get(CGAL::dynamic_edge_property_t<int>(), mesh);
      auto patch_id = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
      trace_motorcycle_graph(mesh, on_graph);
      std::size_t n = compute_patch_layout(mesh, on_graph, patch_id, boundary);
      BOOST_TEST(n == reference.num_patches());
      std::vector<index_t> ids;
      for (auto f : faces(mesh)) ids.push_back(static_cast<index_t>(get(patch_id, f)));
      BOOST_TEST(ids == reference.face_patch);
      auto im = make_quad_mesh(mesh);
      for (index_t e = 0; e < im.mesh.topology.num_edges(); ++e)
        BOOST_TEST((get(boundary, im.edge(e, mesh)) != 0) == (reference.edge_is_patch_boundary[e] != 0));
    }
  }
}

BOOST_AUTO_TEST_CASE(boundary_and_odd_valences) {
  // Outside programs break on these: boundaries (halftunnel, neptune), interior
  // valence 2 (botijo_miq, neptune), valence 9 (neptune).
  for (const char* file : {"halftunnel.off", "neptune.obj", "botijo_miq.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
      Motorcycle_graph g = trace_motorcycle_graph(m);
      Patch_layout L = compute_patch_layout(m, g);
      check_layout(m, L);
      const Quad_topology& t = m.topology;
      for (index_t v = 0; v < t.num_vertices(); ++v) {
        if (!t.is_extraordinary(v)) continue;
        // Every interior edge at an extraordinary vertex is on the graph: it is a corner.
        index_t o = t.vertex_halfedge(v);
        for (int k = 0; k < t.valence(v); ++k, o = t.rotate_ccw(o)) BOOST_TEST(g.edge_on_graph[t.edge(o)] == 1);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(tracing_and_layout_timing) {
  // Issue 3 goal: 10^6 faces traced and partitioned in at most 0.2 s (reported here;
  // the benchmark has the table). make_subdivided_box(408): 998,784 faces.
  for (int k : {41, 129, 408}) {
    Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
    auto t0 = std::chrono::steady_clock::now();
    Motorcycle_graph g = trace_motorcycle_graph(m);
    auto t1 = std::chrono::steady_clock::now();
    Patch_layout L = compute_patch_layout(m, g);
    auto t2 = std::chrono::steady_clock::now();
    BOOST_TEST(L.num_patches() == 6u);
    BOOST_TEST(L.checks.all());
    using ms = std::chrono::duration<double, std::milli>;
    const double trace_ms = ms(t1 - t0).count(), layout_ms = ms(t2 - t1).count();
    BOOST_TEST_MESSAGE("box " << m.topology.num_faces() << " faces: tracing " << trace_ms << " ms, layout "
                              << layout_ms << " ms");
  }
}

BOOST_AUTO_TEST_SUITE_END()
