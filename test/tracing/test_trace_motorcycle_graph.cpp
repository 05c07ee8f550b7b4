// Motorcycle tracing (thesis 2.2.1, 3.3, 4.2.2.1; DESIGN.md "Motorcycle rules").
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include "common/mesh_types.h"

#include <CGAL/boost/graph/properties.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace quadpart;

namespace {

// The open grid of make_open_grid(n, n): vertex (i, j) has index i + j (n + 1).
index_t trace_gv(int n, int i, int j) { return static_cast<index_t>(i + j * (n + 1)); }

// The halfedge from vertex u to its neighbour w.
index_t halfedge_between(const Quad_topology& t, index_t u, index_t w) {
  index_t o = t.vertex_halfedge(u);
  for (int k = 0; k < t.valence(u); ++k, o = t.rotate_ccw(o))
    if (t.target(o) == w) return o;
  BOOST_FAIL("no edge " << u << "-" << w);
  return null_index;
}

Quad_mesh grid_mesh(int n) { return make_quad_mesh(make_open_grid(n, n)); }

// A seed at grid vertex (i, j) heading one step (di, dj).
index_t grid_seed(const Quad_topology& t, int n, int i, int j, int di, int dj) {
  return halfedge_between(t, trace_gv(n, i, j), trace_gv(n, i + di, j + dj));
}

Tracing_options seeds_only(std::vector<index_t> seeds) {
  Tracing_options o;
  o.extra_seeds = std::move(seeds);
  o.extraordinary_seeds = false;
  return o;
}

void require_same(const Motorcycle_graph& a, const Motorcycle_graph& b) {
  BOOST_TEST(a.edge_on_graph == b.edge_on_graph);
  BOOST_TEST(a.edge_path == b.edge_path);
  BOOST_REQUIRE_EQUAL(a.paths.size(), b.paths.size());
  for (std::size_t p = 0; p < a.paths.size(); ++p) {
    BOOST_TEST(a.paths[p].vertices == b.paths[p].vertices);
    BOOST_TEST(a.paths[p].halfedges == b.paths[p].halfedges);
    BOOST_TEST((a.paths[p].end == b.paths[p].end));
    BOOST_TEST(a.paths[p].blocking_path == b.paths[p].blocking_path);
    BOOST_TEST(a.paths[p].mid_edge_halfedge == b.paths[p].mid_edge_halfedge);
    BOOST_TEST(a.paths[p].end_time == b.paths[p].end_time);
  }
}

// Traced edges as sorted vertex pairs.
std::set<std::pair<index_t, index_t>> traced_pairs(const Quad_mesh& m, const Motorcycle_graph& g,
                                                   const std::vector<index_t>& to_original) {
  std::set<std::pair<index_t, index_t>> s;
  for (index_t e = 0; e < m.topology.num_edges(); ++e)
    if (g.edge_on_graph[e]) {
      index_t a = to_original[m.topology.edge_vertex(e, 0)], b = to_original[m.topology.edge_vertex(e, 1)];
      s.emplace(std::min(a, b), std::max(a, b));
    }
  return s;
}

void check_path_shape(const Quad_mesh& m, const Motorcycle_graph& g) {
  const Quad_topology& t = m.topology;
  for (index_t e = 0; e < t.num_edges(); ++e) {
    // Traced edges name their path; graph edges are the traced and the boundary ones.
    if (g.edge_path[e] != null_index) BOOST_TEST(g.edge_on_graph[e] == 1);
    if (g.edge_on_graph[e] && !t.is_boundary_edge(e)) BOOST_TEST(g.edge_path[e] != null_index);
    if (t.is_boundary_edge(e)) BOOST_TEST(g.edge_on_graph[e] == 1);
  }
  for (const Motorcycle_path& p : g.paths) {
    BOOST_REQUIRE_EQUAL(p.vertices.size(), p.halfedges.size() + 1);
    BOOST_TEST(p.vertices.front() == p.seed_vertex);
    for (std::size_t k = 0; k < p.halfedges.size(); ++k) {
      BOOST_TEST(t.origin(p.halfedges[k]) == p.vertices[k]);
      BOOST_TEST(t.target(p.halfedges[k]) == p.vertices[k + 1]);
      BOOST_TEST(g.edge_on_graph[t.edge(p.halfedges[k])] == 1);
      if (k > 0 && p.kind != Seed_kind::fixed) BOOST_TEST(t.straight(p.halfedges[k - 1]) == p.halfedges[k]);
    }
    if (!p.halfedges.empty()) BOOST_TEST(p.halfedges.front() == p.seed_halfedge);
    if (p.mid_edge_halfedge != null_index) {
      BOOST_TEST((p.end == Path_end::head_on_mid_edge));
      BOOST_TEST(t.origin(p.mid_edge_halfedge) == p.vertices.back());
      BOOST_TEST(g.edge_on_graph[t.edge(p.mid_edge_halfedge)] == 1);
    }
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(tracing)

BOOST_AUTO_TEST_CASE(no_extraordinary_vertex_no_path) {
  Quad_mesh m = grid_mesh(5);
  Motorcycle_graph g = trace_motorcycle_graph(m);
  BOOST_TEST(g.num_paths() == 0u);
  for (index_t e = 0; e < m.topology.num_edges(); ++e)
    BOOST_TEST(g.edge_on_graph[e] == (m.topology.is_boundary_edge(e) ? 1 : 0));
}

BOOST_AUTO_TEST_CASE(box_tracks_run_along_the_cube_edges) {
  for (int k : {2, 3, 4, 7}) {
    Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
    Motorcycle_graph g = trace_motorcycle_graph(m);
    check_path_shape(m, g);
    BOOST_TEST(g.num_paths() == 24u);
    std::size_t traced = 0;
    for (auto f : g.edge_on_graph) traced += f;
    BOOST_TEST(traced == 12u * k); // the twelve cube edges, k mesh edges each
    for (const Motorcycle_path& p : g.paths) {
      BOOST_TEST((p.kind == Seed_kind::extraordinary_vertex));
      BOOST_TEST(p.halfedges.size() == std::size_t(k / 2));
      // Particles from the two ends of a cube edge meet at its middle.
      BOOST_TEST((p.end == (k % 2 ? Path_end::head_on_mid_edge : Path_end::opposite_meeting)));
      BOOST_TEST(p.blocking_path != null_index);
      BOOST_TEST(g.paths[p.blocking_path].blocking_path == static_cast<index_t>(&p - g.paths.data()));
      BOOST_TEST(p.end_time == (k % 2 ? std::int64_t(k / 2) : std::int64_t(k / 2)));
    }
  }
}

BOOST_AUTO_TEST_CASE(right_hand_rule_both_readings) {
  const int n = 8;
  Quad_mesh m = grid_mesh(n);
  const Quad_topology& t = m.topology;
  // A from (1,4) towards +x, B from (4,1) towards +y: both reach (4,4) at time 3.
  // The grid's normals are +z, so looking along +x the right is -y: B comes from the right.
  const index_t a = grid_seed(t, n, 1, 4, 1, 0), b = grid_seed(t, n, 4, 1, 0, 1);
  Tracing_options o = seeds_only({a, b});
  Motorcycle_graph g = trace_motorcycle_graph(m, o);
  check_path_shape(m, g);
  BOOST_TEST((g.paths[0].end == Path_end::right_hand_rule));
  BOOST_TEST(g.paths[0].blocking_path == 1);
  BOOST_TEST(g.paths[0].vertices.back() == trace_gv(n, 4, 4));
  BOOST_TEST((g.paths[1].end == Path_end::boundary));
  BOOST_TEST(g.paths[1].vertices.back() == trace_gv(n, 4, n));
  o.right_hand_rule = Right_hand_rule::from_left_continues;
  Motorcycle_graph h = trace_motorcycle_graph(m, o);
  BOOST_TEST((h.paths[1].end == Path_end::right_hand_rule));
  BOOST_TEST(h.paths[1].blocking_path == 0);
  BOOST_TEST((h.paths[0].end == Path_end::boundary));
  BOOST_TEST(h.paths[0].vertices.back() == trace_gv(n, n, 4));
  // The rule does not depend on seed order (ids), only on geometry.
  Motorcycle_graph r = trace_motorcycle_graph(m, seeds_only({b, a}));
  BOOST_TEST((r.paths[1].end == Path_end::right_hand_rule));
  BOOST_TEST((r.paths[0].end == Path_end::boundary));
}

BOOST_AUTO_TEST_CASE(opposite_and_multiple_meetings) {
  const int n = 8;
  Quad_mesh m = grid_mesh(n);
  const Quad_topology& t = m.topology;
  const index_t a = grid_seed(t, n, 1, 4, 1, 0), c = grid_seed(t, n, 7, 4, -1, 0), b = grid_seed(t, n, 4, 1, 0, 1);
  Motorcycle_graph g2 = trace_motorcycle_graph(m, seeds_only({a, c}));
  BOOST_TEST((g2.paths[0].end == Path_end::opposite_meeting));
  BOOST_TEST((g2.paths[1].end == Path_end::opposite_meeting));
  BOOST_TEST(g2.paths[0].blocking_path == 1);
  BOOST_TEST(g2.paths[0].vertices.back() == trace_gv(n, 4, 4));
  Motorcycle_graph g3 = trace_motorcycle_graph(m, seeds_only({a, b, c}));
  for (int p = 0; p < 3; ++p) {
    BOOST_TEST((g3.paths[p].end == Path_end::multiple_meeting));
    BOOST_TEST(g3.paths[p].vertices.back() == trace_gv(n, 4, 4));
    BOOST_TEST(g3.paths[p].blocking_path == null_index);
  }
}

BOOST_AUTO_TEST_CASE(head_on_in_the_middle_of_an_edge) {
  const int n = 8;
  Quad_mesh m = grid_mesh(n);
  const Quad_topology& t = m.topology;
  // (1,4) and (6,4) are 5 edges apart: they meet in the middle of (3,4)-(4,4).
  Motorcycle_graph g = trace_motorcycle_graph(m, seeds_only({grid_seed(t, n, 1, 4, 1, 0), grid_seed(t, n, 6, 4, -1, 0)}));
  check_path_shape(m, g);
  for (int p = 0; p < 2; ++p) {
    BOOST_TEST((g.paths[p].end == Path_end::head_on_mid_edge));
    BOOST_TEST(g.paths[p].blocking_path == 1 - p);
    BOOST_TEST(g.paths[p].halfedges.size() == 2u);
  }
  BOOST_TEST(g.paths[0].mid_edge_halfedge == halfedge_between(t, trace_gv(n, 3, 4), trace_gv(n, 4, 4)));
  BOOST_TEST(g.paths[1].mid_edge_halfedge == halfedge_between(t, trace_gv(n, 4, 4), trace_gv(n, 3, 4)));
  BOOST_TEST(g.edge_on_graph[t.edge(g.paths[0].mid_edge_halfedge)] == 1);
}

BOOST_AUTO_TEST_CASE(stops_on_a_vertex_traced_before) {
  const int n = 8;
  Quad_mesh m = grid_mesh(n);
  const Quad_topology& t = m.topology;
  // A passes (4,4) at time 2, B gets there at time 3 and stops: a T-junction.
  Motorcycle_graph g = trace_motorcycle_graph(m, seeds_only({grid_seed(t, n, 2, 4, 1, 0), grid_seed(t, n, 4, 1, 0, 1)}));
  BOOST_TEST((g.paths[0].end == Path_end::boundary));
  BOOST_TEST((g.paths[1].end == Path_end::traced_vertex));
  BOOST_TEST(g.paths[1].blocking_path == 0);
  BOOST_TEST(g.paths[1].vertices.back() == trace_gv(n, 4, 4));
  BOOST_TEST(g.paths[1].end_time == 3);
}

BOOST_AUTO_TEST_CASE(a_vertex_being_left_at_the_same_time_is_traced) {
  const int n = 8;
  Quad_mesh m = grid_mesh(n);
  const Quad_topology& t = m.topology;
  // A reaches (4,4) at time 2 and leaves it; B reaches it at time 3: traced. And a
  // particle aiming at a vertex another reaches first does not block it.
  Motorcycle_graph g = trace_motorcycle_graph(m, seeds_only({grid_seed(t, n, 2, 4, 1, 0), grid_seed(t, n, 4, 7, 0, -1)}));
  BOOST_TEST((g.paths[1].end == Path_end::traced_vertex));
  BOOST_TEST(g.paths[1].vertices.back() == trace_gv(n, 4, 4));
  BOOST_TEST(g.paths[0].vertices.back() == trace_gv(n, n, 4));
}

BOOST_AUTO_TEST_CASE(own_track_stops_a_particle) {
  // On a box without its corner particles, a seed in the middle of a face runs round
  // the cube and comes back to its own seed vertex.
  Quad_mesh m = make_quad_mesh(make_subdivided_box(4));
  const Quad_topology& t = m.topology;
  index_t seed = null_index;
  for (index_t h = 0; h < t.num_halfedges() && seed == null_index; ++h) {
    const Vec3 p = m.point(t.origin(h)), q = m.point(t.target(h));
    if (p.x == 0 && p.y == 0 && p.z == 0.5 && q.x > 0) seed = h;
  }
  BOOST_REQUIRE(seed != null_index);
  Motorcycle_graph g = trace_motorcycle_graph(m, seeds_only({seed}));
  BOOST_REQUIRE_EQUAL(g.num_paths(), 1u);
  BOOST_TEST((g.paths[0].end == Path_end::traced_vertex));
  BOOST_TEST(g.paths[0].blocking_path == 0);
  BOOST_TEST(g.paths[0].vertices.back() == t.origin(seed));
  BOOST_TEST(g.paths[0].halfedges.size() == 16u);
}

BOOST_AUTO_TEST_CASE(crease_branching) {
  Quad_mesh m = make_quad_mesh(make_subdivided_box(4));
  const Quad_topology& t = m.topology;
  index_t seed = null_index;
  for (index_t h = 0; h < t.num_halfedges() && seed == null_index; ++h) {
    const Vec3 p = m.point(t.origin(h)), q = m.point(t.target(h));
    if (p.x == 0 && p.y == 0 && p.z == 0.5 && q.x > 0) seed = h;
  }
  Tracing_options o = seeds_only({seed});
  // The cube edge turns the path by 90 degrees: above 40, the particle branches.
  Motorcycle_graph g = trace_motorcycle_graph(m, o, Constant_speed{}, Crease_branching(40));
  check_path_shape(m, g);
  BOOST_REQUIRE_EQUAL(g.num_paths(), 3u);
  BOOST_TEST((g.paths[0].end == Path_end::crease));
  BOOST_TEST(g.paths[0].halfedges.size() == 2u);
  for (int p = 1; p < 3; ++p) {
    BOOST_TEST((g.paths[p].kind == Seed_kind::crease_branch));
    BOOST_TEST(g.paths[p].parent == 0);
    BOOST_TEST(g.paths[p].seed_vertex == g.paths[0].vertices.back());
    BOOST_TEST((g.paths[p].end == Path_end::extraordinary_vertex)); // a cube corner
    BOOST_TEST(g.paths[p].halfedges.size() == 2u);
  }
  // Below the threshold nothing branches.
  Motorcycle_graph s = trace_motorcycle_graph(m, o, Constant_speed{}, Crease_branching(95));
  BOOST_TEST(s.num_paths() == 1u);
  BOOST_CHECK_THROW(Crease_branching(-1), Invalid_parameter);
  BOOST_CHECK_THROW(Crease_branching(180), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(speed_control_meets_near_the_later_vertex) {
  const int n = 8;
  Quad_mesh m = grid_mesh(n);
  const Quad_topology& t = m.topology;
  // Edge (1,4)-(2,4) at speed 1, the rest at speed 1/2: A reaches (3,4) at time 3 and
  // leaves towards (4,4), which C left at time 2 towards A: they meet nearer (3,4).
  std::vector<double> theta(t.num_edges(), 45.0);
  theta[t.edge(halfedge_between(t, trace_gv(n, 1, 4), trace_gv(n, 2, 4)))] = 90.0;
  const index_t a = grid_seed(t, n, 1, 4, 1, 0), c = grid_seed(t, n, 5, 4, -1, 0);
  Speed_control sc(theta);
  BOOST_TEST(sc.duration(t.edge(a)) == Speed_control::unit);
  BOOST_TEST(sc.duration(t.edge(c)) == 2 * Speed_control::unit);
  Motorcycle_graph g = trace_motorcycle_graph(m, seeds_only({a, c}), sc);
  check_path_shape(m, g);
  for (int p = 0; p < 2; ++p) {
    BOOST_TEST((g.paths[p].end == Path_end::head_on_near_vertex));
    BOOST_TEST(g.paths[p].vertices.back() == trace_gv(n, 3, 4));
    BOOST_TEST(g.paths[p].blocking_path == 1 - p);
  }
  BOOST_TEST(g.paths[0].halfedges.size() == 2u);
  BOOST_TEST(g.paths[1].halfedges.size() == 2u);
  // Equal speeds everywhere: SC is the MCG.
  Quad_mesh fan = make_quad_mesh(quadpart_test::read_real_mesh("fandisk_pmp.off"));
  Motorcycle_graph mcg = trace_motorcycle_graph(fan);
  Motorcycle_graph flat = trace_motorcycle_graph(fan, {}, Speed_control(std::vector<double>(fan.topology.num_edges(), 0.0)));
  BOOST_TEST(mcg.edge_on_graph == flat.edge_on_graph);
  BOOST_CHECK_THROW(Speed_control(theta, 0.0), Invalid_parameter);
  BOOST_CHECK_THROW(Speed_control(theta, 1.5), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(bad_seeds_are_refused) {
  Quad_mesh box = make_quad_mesh(make_subdivided_box(3));
  const Quad_topology& t = box.topology;
  index_t at_ev = null_index;
  for (index_t h = 0; h < 4 * t.num_faces(); ++h)
    if (t.is_extraordinary(t.origin(h))) { at_ev = h; break; }
  Tracing_options o;
  o.extra_seeds = {at_ev};
  BOOST_CHECK_THROW(trace_motorcycle_graph(box, o), Invalid_parameter);
  o.extra_seeds = {t.num_halfedges()};
  BOOST_CHECK_THROW(trace_motorcycle_graph(box, o), Invalid_parameter);
  Quad_mesh grid = grid_mesh(4);
  Tracing_options b;
  b.extra_seeds = {halfedge_between(grid.topology, trace_gv(4, 0, 0), trace_gv(4, 1, 0))};
  BOOST_CHECK_THROW(trace_motorcycle_graph(grid, b), Invalid_parameter); // along the boundary
  b.extra_seeds = {grid_seed(grid.topology, 4, 1, 1, 1, 0), grid_seed(grid.topology, 4, 1, 1, 1, 0)};
  BOOST_CHECK_THROW(trace_motorcycle_graph(grid, b), Invalid_parameter); // twice
  Tracing_options f;
  f.fixed_paths = {{grid_seed(grid.topology, 4, 1, 1, 1, 0), grid_seed(grid.topology, 4, 1, 2, 1, 0)}};
  BOOST_CHECK_THROW(trace_motorcycle_graph(grid, f), Invalid_parameter); // not a chain
}

BOOST_AUTO_TEST_CASE(fixed_paths_block_particles) {
  const int n = 8;
  Quad_mesh m = grid_mesh(n);
  const Quad_topology& t = m.topology;
  Tracing_options o = seeds_only({grid_seed(t, n, 4, 1, 0, 1)});
  std::vector<index_t> line;
  for (int i = 0; i < n; ++i) line.push_back(grid_seed(t, n, i, 4, 1, 0));
  o.fixed_paths = {line};
  Motorcycle_graph g = trace_motorcycle_graph(m, o);
  BOOST_REQUIRE_EQUAL(g.num_paths(), 2u);
  BOOST_TEST((g.paths[0].kind == Seed_kind::fixed));
  BOOST_TEST((g.paths[1].end == Path_end::traced_vertex));
  BOOST_TEST(g.paths[1].blocking_path == 0);
  BOOST_TEST(g.paths[1].end_time == 3);
}

BOOST_AUTO_TEST_CASE(real_meshes_particles_and_determinism) {
  for (const auto& rm : quadpart_test::real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
      const Quad_topology& t = m.topology;
      std::size_t expected = 0;
      for (index_t v = 0; v < t.num_vertices(); ++v)
        if (t.is_extraordinary(v)) expected += t.valence(v) - (t.is_boundary_vertex(v) ? 2 : 0);
      Motorcycle_graph g = trace_motorcycle_graph(m);
      check_path_shape(m, g);
      BOOST_TEST(g.num_paths() == expected);
      require_same(g, trace_motorcycle_graph(m));
      auto theta = dihedral_angles(m);
      Motorcycle_graph sc = trace_motorcycle_graph(m, {}, Speed_control(theta));
      check_path_shape(m, sc);
      require_same(sc, trace_motorcycle_graph(m, {}, Speed_control(theta)));
      Motorcycle_graph emg = trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40));
      check_path_shape(m, emg);
      require_same(emg, trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40)));
      // Every path stops, and none leaves an edge half traced except head-on meetings.
      for (const auto& p : g.paths) BOOST_TEST((p.end != Path_end::fixed));
    }
  }
}

BOOST_AUTO_TEST_CASE(canonical_under_relabelling) {
  // Eppstein's MCG does not depend on how vertices and faces are numbered, nor on
  // where each face starts: relabel at random and compare the traced edges.
  std::mt19937 rng(1);
  for (const auto& rm : quadpart_test::real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Polygon_soup soup = quadpart_test::read_real_mesh(rm.file);
      Quad_mesh m = make_quad_mesh(soup);
      std::vector<index_t> identity(soup.points.size());
      std::iota(identity.begin(), identity.end(), 0);
      const auto reference = traced_pairs(m, trace_motorcycle_graph(m), identity);
      const auto reference_sc =
          traced_pairs(m, trace_motorcycle_graph(m, {}, Speed_control(dihedral_angles(m))), identity);
      for (int trial = 0; trial < 2; ++trial) {
        std::vector<index_t> perm = identity; // new index -> old index
        std::shuffle(perm.begin(), perm.end(), rng);
        std::vector<index_t> inverse(perm.size());
        for (std::size_t k = 0; k < perm.size(); ++k) inverse[perm[k]] = static_cast<index_t>(k);
        Polygon_soup r;
        for (index_t old : perm) r.points.push_back(soup.points[old]);
        std::vector<std::size_t> forder(soup.polygons.size());
        std::iota(forder.begin(), forder.end(), 0);
        std::shuffle(forder.begin(), forder.end(), rng);
        for (std::size_t f : forder) {
          std::vector<index_t> poly;
          for (index_t v : soup.polygons[f]) poly.push_back(inverse[v]);
          std::rotate(poly.begin(), poly.begin() + rng() % poly.size(), poly.end());
          r.polygons.push_back(poly);
        }
        Quad_mesh mr = make_quad_mesh(r);
        BOOST_TEST((traced_pairs(mr, trace_motorcycle_graph(mr), perm) == reference));
        BOOST_TEST((traced_pairs(mr, trace_motorcycle_graph(mr, {}, Speed_control(dihedral_angles(mr))), perm) ==
                    reference_sc));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(face_graph_overload_agrees, Mesh, quadpart_test::Mesh_types) {
  for (const char* file : {"fandisk_pmp.off", "halftunnel.off", "botijo_miq.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Polygon_soup soup = quadpart_test::read_real_mesh(file);
      Mesh mesh;
      quadpart_test::build(soup, mesh);
      auto on_graph = get(CGAL::dynamic_edge_property_t<int>(), mesh);
      Motorcycle_tracing_options<Mesh> o;
      std::size_t paths = trace_motorcycle_graph(mesh, on_graph, o);
      auto im = make_quad_mesh(mesh);
      Motorcycle_graph g = trace_motorcycle_graph(make_quad_mesh(soup));
      BOOST_TEST(paths == g.num_paths());
      for (index_t e = 0; e < im.mesh.topology.num_edges(); ++e)
        BOOST_TEST((get(on_graph, im.edge(e, mesh)) != 0) == (g.edge_on_graph[e] != 0));
    }
  }
}

BOOST_AUTO_TEST_CASE(million_faces_timing) {
  // Goal (issue 3): 10^6 faces traced and partitioned in at most 0.2 s; measured and
  // reported here, not asserted (machines and their load differ; benchmark/bench_tracing
  // measures it as ratios against a baseline in the same process).
  Quad_mesh m = make_quad_mesh(make_voxel_cross(7)); // 30 * 4^7 = 491,520 faces
  auto t0 = std::chrono::steady_clock::now();
  Motorcycle_graph g = trace_motorcycle_graph(m);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_MESSAGE("MCG tracing of " << m.topology.num_faces() << " faces: " << ms << " ms, " << g.num_paths()
                                       << " paths");
  BOOST_TEST(g.num_paths() == 24u * 3 + 8u * 6);
}

BOOST_AUTO_TEST_SUITE_END()
