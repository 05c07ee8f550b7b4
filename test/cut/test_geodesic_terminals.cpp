// Geodesic distances (Dijkstra against Floyd-Warshall) and terminal selection
// (thesis 4.3.2, "Selection of Terminals"; ERRATA: group centre).
#include <quadpart/cut/geodesic_distances.h>
#include <quadpart/cut/cut_mesh.h>
#include <quadpart/cut/select_terminals.h>
#include <quadpart/cut/sub_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include "common/mesh_types.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <cstdint>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

// All-pairs shortest paths over the edges, written independently of the library.
std::vector<std::vector<double>> floyd_warshall(const Quad_mesh& m) {
  const Quad_topology& t = m.topology;
  const index_t n = t.num_vertices();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (index_t v = 0; v < n; ++v) d[v][v] = 0;
  for (index_t f = 0; f < t.num_faces(); ++f)
    for (int k = 0; k < 4; ++k) {
      const index_t a = t.face_vertex(f, k), b = t.face_vertex(f, (k + 1) % 4);
      const Vec3 p = m.point(a), q = m.point(b);
      const double l = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                 (p[2] - q[2]) * (p[2] - q[2]));
      d[a][b] = std::min(d[a][b], l);
      d[b][a] = std::min(d[b][a], l);
    }
  for (index_t k = 0; k < n; ++k)
    for (index_t i = 0; i < n; ++i)
      for (index_t j = 0; j < n; ++j)
        if (d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
  return d;
}

std::vector<Quad_mesh> small_meshes() {
  std::vector<Quad_mesh> out;
  out.push_back(make_quad_mesh(make_subdivided_box(2, 3, 1, {1, 2, 0.5})));
  out.push_back(make_quad_mesh(make_open_grid(4, 3, 1.0, 0.7)));
  out.push_back(make_quad_mesh(make_l_shape(1)));
  out.push_back(make_quad_mesh(make_voxel_cross(0)));
  out.push_back(make_quad_mesh(make_two_boxes(1)));  // two components: unreachable vertices
  return out;
}

// The terminals of thesis 4.3.2 as the plain definition: one full Dijkstra (a binary
// heap, written here) from every vertex of `ev` over select_terminals' integer edge
// lengths, all k² distances, the farthest pair first in (i, j) order, groups by the
// nearer of p1, p2 (ties to p1), centres by the least sum (ties to the smaller vertex).
Cut_terminals terminals_by_full_runs(const Quad_mesh& m, std::vector<index_t> ev = {}) {
  const Quad_topology& t = m.topology;
  if (ev.empty())
    for (index_t v = 0; v < t.num_vertices(); ++v)
      if (t.is_extraordinary(v)) ev.push_back(v);
  std::sort(ev.begin(), ev.end());
  ev.erase(std::unique(ev.begin(), ev.end()), ev.end());
  Cut_terminals out;
  const std::size_t k = ev.size();
  if (k < 2) return out;
  double quantum = 1, unit = 1;
  const std::vector<std::uint64_t> length = internal::terminal_edge_lengths(m, k, quantum, unit);
  using D = std::uint64_t;
  const D inf = std::numeric_limits<D>::max();
  std::vector<std::vector<D>> d(k, std::vector<D>(k, inf));
  for (std::size_t i = 0; i < k; ++i) {
    std::vector<D> dist(t.num_vertices(), inf);
    std::priority_queue<std::pair<D, index_t>, std::vector<std::pair<D, index_t>>, std::greater<>> q;
    dist[ev[i]] = 0;
    q.push({0, ev[i]});
    while (!q.empty()) {
      const auto [dv, v] = q.top();
      q.pop();
      if (dv > dist[v]) continue;
      const index_t o0 = t.vertex_halfedge(v);
      if (o0 == null_index) continue;
      index_t o = o0;
      do {
        const index_t w = t.target(o);
        if (dv + length[t.edge(o)] < dist[w]) dist[w] = dv + length[t.edge(o)], q.push({dist[w], w});
        o = t.rotate_ccw(o);
      } while (o != o0);
    }
    for (std::size_t j = 0; j < k; ++j) d[i][j] = dist[ev[j]];
  }
  std::size_t a = 0, b = 1;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) {
      BOOST_TEST_REQUIRE(d[i][j] == d[j][i]);  // integer lengths: symmetric, whichever run
      if (d[i][j] > d[a][b]) a = i, b = j;
    }
  out.p1 = ev[a], out.p2 = ev[b], out.farthest_distance = static_cast<double>(d[a][b]) * quantum / unit;
  std::vector<std::size_t> g[2];
  for (std::size_t i = 0; i < k; ++i) g[i == b || (i != a && d[i][b] < d[i][a])].push_back(i);
  index_t c[2] = {null_index, null_index};
  for (int s = 0; s < 2; ++s) {
    D best = inf;
    for (std::size_t i : g[s]) {
      D sum = 0;
      for (std::size_t j : g[s]) sum += d[i][j];
      if (sum < best) best = sum, c[s] = ev[i];
      (s == 0 ? out.source_group : out.sink_group).push_back(ev[i]);
    }
  }
  out.source = c[0], out.sink = c[1];
  return out;
}

void check_same_terminals(const Cut_terminals& fast, const Cut_terminals& full, const std::string& what) {
  BOOST_TEST_CONTEXT(what) {
    BOOST_TEST(fast.source == full.source);
    BOOST_TEST(fast.sink == full.sink);
    BOOST_TEST(fast.p1 == full.p1);
    BOOST_TEST(fast.p2 == full.p2);
    BOOST_TEST(fast.farthest_distance == full.farthest_distance);  // bit for bit
    BOOST_TEST(fast.source_group == full.source_group);
    BOOST_TEST(fast.sink_group == full.sink_group);
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(cut)
BOOST_AUTO_TEST_SUITE(geodesic_distances)

BOOST_AUTO_TEST_CASE(dijkstra_equals_floyd_warshall) {
  for (const Quad_mesh& m : small_meshes()) {
    const auto fw = floyd_warshall(m);
    const auto length = compute_edge_lengths(m);
    const index_t n = m.topology.num_vertices();
    for (index_t s = 0; s < n; ++s) {
      const auto d = compute_geodesic_distances(m, length, {s});
      for (index_t v = 0; v < n; ++v) {
        if (fw[s][v] == std::numeric_limits<double>::infinity()) {
          BOOST_TEST(d[v] == unreachable_distance);
        } else {
          BOOST_TEST(d[v] == fw[s][v], boost::test_tools::tolerance(1e-12));
        }
      }
    }
    // Several sources: the minimum over them, and nearest_source names one that attains it.
    const std::vector<index_t> sources = {0, n / 2, n - 1};
    std::vector<index_t> nearest;
    const auto d = compute_geodesic_distances(m, length, sources, &nearest);
    for (index_t v = 0; v < n; ++v) {
      double best = std::numeric_limits<double>::infinity();
      for (index_t s : sources) best = std::min(best, fw[s][v]);
      if (best == std::numeric_limits<double>::infinity()) {
        BOOST_TEST(nearest[v] == null_index);
        continue;
      }
      BOOST_TEST(d[v] == best, boost::test_tools::tolerance(1e-12));
      BOOST_TEST_REQUIRE(nearest[v] != null_index);
      BOOST_TEST(fw[sources[nearest[v]]][v] == best, boost::test_tools::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(early_stop_keeps_targets_exact) {
  const Quad_mesh m = make_quad_mesh(make_voxel_cross(1));
  const auto length = compute_edge_lengths(m);
  const auto full = compute_geodesic_distances(m, length, {3});
  Geodesic_distance_options o;
  o.targets = {0, 10, 20};
  const auto part = compute_geodesic_distances(m, length, {3}, nullptr, o);
  for (index_t v : o.targets) BOOST_TEST(part[v] == full[v]);
  BOOST_CHECK_THROW(compute_geodesic_distances(m, length, {m.topology.num_vertices()}), Invalid_parameter);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(terminals)

BOOST_AUTO_TEST_CASE(box_corners_split_four_and_four) {
  // A k x k x k box centred at the origin: the 8 corners are its extraordinary vertices.
  // The farthest pair is antipodal (3 along the edges of a unit box); each group is
  // one corner and its three neighbours, whose centre is that corner (sum 3 < 5).
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(3));
  const Cut_terminals c = select_terminals(m);
  BOOST_TEST_REQUIRE(c.found());
  BOOST_TEST(c.farthest_distance == 3.0, boost::test_tools::tolerance(1e-9));  // edge lengths in integer quanta
  BOOST_TEST(c.source_group.size() == 4u);
  BOOST_TEST(c.sink_group.size() == 4u);
  BOOST_TEST(c.source == c.p1);
  BOOST_TEST(c.sink == c.p2);
  for (int k = 0; k < 3; ++k) BOOST_TEST(m.point(c.source)[k] == -m.point(c.sink)[k]);
  // Deterministic: the first antipodal pair in vertex order.
  std::vector<index_t> ev;
  for (index_t v = 0; v < m.topology.num_vertices(); ++v)
    if (m.topology.is_extraordinary(v)) ev.push_back(v);
  BOOST_TEST(c.p1 == ev.front());
}

BOOST_AUTO_TEST_CASE(symmetric_cross_balances_groups) {
  // The voxel cross is symmetric under the swaps of axes: the two groups have equal
  // size, and source and sink mirror each other through the centre of the cross.
  const Quad_mesh m = make_quad_mesh(make_voxel_cross(0));
  const Cut_terminals c = select_terminals(m);
  BOOST_TEST_REQUIRE(c.found());
  BOOST_TEST(c.source_group.size() == c.sink_group.size());
  BOOST_TEST(c.source != c.sink);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Vec3& p : m.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  for (int k = 0; k < 3; ++k)
    BOOST_TEST(m.point(c.source)[k] + m.point(c.sink)[k] == lo[k] + hi[k], boost::test_tools::tolerance(1e-12));
  // Group membership: every vertex is in the group of the nearer of p1, p2.
  const auto d1 = compute_geodesic_distances(m, c.p1), d2 = compute_geodesic_distances(m, c.p2);
  for (index_t v : c.source_group) BOOST_TEST(d1[v] <= d2[v] + 1e-12);
  for (index_t v : c.sink_group) BOOST_TEST(d2[v] <= d1[v] + 1e-12);
  // The centre minimises the sum of distances within its group.
  for (const auto* g : {&c.source_group, &c.sink_group}) {
    const index_t centre = g == &c.source_group ? c.source : c.sink;
    auto sum = [&](index_t a) {
      const auto da = compute_geodesic_distances(m, a);
      double s = 0;
      for (index_t b : *g) s += da[b];
      return s;
    };
    const double best = sum(centre);
    for (index_t v : *g) BOOST_TEST(sum(v) >= best - 1e-9);
  }
}

// select_terminals' bounded search (farthest pair by bounding diameters, centres by lower
// bounds of their sums, runs stopped once the wanted vertices are settled) gives exactly
// the terminals of the plain definition, all k² distances: on the real meshes but neptune
// and on the sub-meshes of their first cut, whose cut boundaries add extraordinary
// vertices; with far fewer Dijkstra runs than vertices where there are many.
BOOST_AUTO_TEST_CASE(terminals_equal_those_of_full_dijkstra_runs) {
  std::size_t checked = 0, runs_total = 0, k_total = 0;
  auto same = [&](const Quad_mesh& m, const std::string& what) {
    std::vector<index_t> ev;
    for (index_t v = 0; v < m.topology.num_vertices(); ++v)
      if (m.topology.is_extraordinary(v)) ev.push_back(v);
    std::size_t runs = 0;
    const Cut_terminals fast = select_terminals(m, ev, &runs);
    check_same_terminals(fast, terminals_by_full_runs(m), what);
    BOOST_TEST(runs <= ev.size());
    if (ev.size() >= 50) runs_total += runs, k_total += ev.size();
    return fast;
  };
  for (const quadpart_test::Real_mesh& rm : quadpart_test::real_meshes()) {
    if (rm.file == "neptune.obj") continue;
    const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
    const Cut_terminals terms = same(m, rm.file);
    if (!terms.found()) continue;
    ++checked;
    const Mesh_cut cut = cut_mesh(m, terms);
    for (Cut_label side : {Cut_label::source, Cut_label::sink}) {
      std::vector<char> selected(m.topology.num_faces());
      for (index_t f = 0; f < m.topology.num_faces(); ++f) selected[f] = cut.face_label[f] == side;
      for (const Sub_mesh& part : extract_sub_meshes(m, selected)) same(part.mesh, rm.file + " (a side of its cut)"), ++checked;
    }
  }
  BOOST_TEST(checked >= 30u);
  // The point of the bounds: on the meshes with ≥ 50 extraordinary vertices, together
  // fewer than half the runs of the plain definition.
  BOOST_TEST(2 * runs_total < k_total);
}

// Random vertex sets on generated meshes, symmetric ones among them (equal distances
// everywhere: every tie rule is exercised), fixed seeds.
BOOST_AUTO_TEST_CASE(random_vertex_sets_equal_the_plain_definition) {
  std::vector<std::pair<std::string, Quad_mesh>> meshes;
  meshes.push_back({"box 4", make_quad_mesh(make_subdivided_box(4))});
  meshes.push_back({"grid 9x7", make_quad_mesh(make_open_grid(9, 7, 1.0, 1.0))});
  meshes.push_back({"torus", make_quad_mesh(make_structured_torus(12, 8, 2.0, 0.7))});
  meshes.push_back({"voxel cross", make_quad_mesh(make_voxel_cross(1))});
  meshes.push_back({"l-shape", make_quad_mesh(make_l_shape(2))});
  meshes.push_back({"voxel ring", make_quad_mesh(make_voxel_ring(1))});
  std::uint64_t state = 20261220;
  auto next = [&state]() { state = state * 6364136223846793005ull + 1442695040888963407ull; return state >> 33; };
  std::size_t cases = 0;
  for (const auto& [name, m] : meshes)
    for (int trial = 0; trial < 12; ++trial) {
      const index_t nv = m.topology.num_vertices();
      const std::size_t want = 2 + next() % std::min<std::uint64_t>(40, nv - 1);
      std::vector<index_t> set;
      for (std::size_t i = 0; i < want; ++i) set.push_back(static_cast<index_t>(next() % nv));
      if (trial % 3 == 0)  // all vertices: the most ties
        for (index_t v = 0; v < std::min<index_t>(nv, 60); ++v) set.push_back(v);
      check_same_terminals(select_terminals(m, set), terminals_by_full_runs(m, set),
                           name + " trial " + std::to_string(trial));
      ++cases;
    }
  BOOST_TEST(cases == 72u);
}

// The per-run lower bound of the centres' sums in groups above 2,048 members:
// internal::sum_of_differences(v, values, prefix) is Σ_j |v − values_j| over a sorted
// `values` with prefix sums. Against the sum itself on random inputs (fixed seed): empty,
// one value, many equal values, v below, between, on and above the values, large ones.
BOOST_AUTO_TEST_CASE(sum_of_differences_equals_the_brute_force_sum) {
  std::uint64_t state = 4242;
  auto next = [&state]() { state = state * 6364136223846793005ull + 1442695040888963407ull; return state >> 33; };
  std::size_t cases = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = trial == 0 ? 0 : next() % 60;
    const std::uint64_t range = trial % 4 == 0 ? 3 : trial % 4 == 1 ? 1000 : std::uint64_t(1) << (20 + next() % 20);
    std::vector<std::uint64_t> values(n);
    for (auto& x : values) x = next() % range;
    std::sort(values.begin(), values.end());
    std::vector<std::uint64_t> prefix(n + 1, 0);
    for (std::size_t j = 0; j < n; ++j) prefix[j + 1] = prefix[j] + values[j];
    std::vector<std::uint64_t> probes = {0, range, range + 7};
    for (std::uint64_t x : values) probes.push_back(x), probes.push_back(x + 1);
    for (int q = 0; q < 5; ++q) probes.push_back(next() % (range + 1));
    for (std::uint64_t v : probes) {
      std::uint64_t brute = 0;
      for (std::uint64_t x : values) brute += v > x ? v - x : x - v;
      BOOST_TEST(internal::sum_of_differences(v, values, prefix) == brute, "trial " << trial << ", v = " << v);
      ++cases;
    }
  }
  BOOST_TEST(cases > 10000u);
}

// The branch for large groups end to end: with the group size above which the per-run
// bound replaces the pairwise one lowered (0: every group; 16: groups on both sides of
// it), select_terminals' search gives the terminals of the plain definition on random
// vertex sets and on all extraordinary vertices of generated and creased voxel meshes.
BOOST_AUTO_TEST_CASE(per_run_bounds_of_large_groups_give_the_plain_terminals) {
  std::vector<std::pair<std::string, Quad_mesh>> meshes;
  meshes.push_back({"box 4", make_quad_mesh(make_subdivided_box(4))});
  meshes.push_back({"grid 9x7", make_quad_mesh(make_open_grid(9, 7, 1.0, 1.0))});
  meshes.push_back({"torus", make_quad_mesh(make_structured_torus(12, 8, 2.0, 0.7))});
  meshes.push_back({"voxel cross", make_quad_mesh(make_voxel_cross(1))});
  meshes.push_back({"voxel ring", make_quad_mesh(make_voxel_ring(1))});
  std::uint64_t state = 777;
  auto next = [&state]() { state = state * 6364136223846793005ull + 1442695040888963407ull; return state >> 33; };
  std::size_t cases = 0;
  for (std::size_t limit : {std::size_t(0), std::size_t(16)})
    for (const auto& [name, m] : meshes)
      for (int trial = 0; trial < 8; ++trial) {
        const index_t nv = m.topology.num_vertices();
        std::vector<index_t> set;
        if (trial == 0) {
          for (index_t v = 0; v < nv; ++v)
            if (m.topology.is_extraordinary(v)) set.push_back(v);
        } else {
          const std::size_t want = 2 + next() % std::min<std::uint64_t>(70, nv - 1);
          for (std::size_t i = 0; i < want; ++i) set.push_back(static_cast<index_t>(next() % nv));
        }
        if (set.size() < 2) continue;
        std::size_t runs = 0;
        const Cut_terminals fast = internal::select_terminals_bounded(m, set, &runs, limit);
        check_same_terminals(fast, terminals_by_full_runs(m, set),
                             name + " trial " + std::to_string(trial) + ", groups above " + std::to_string(limit));
        // The same terminals as with the pairwise bound (the public function's 2,048).
        check_same_terminals(fast, select_terminals(m, set), name + " trial " + std::to_string(trial) + ", public");
        ++cases;
      }
  BOOST_TEST(cases >= 70u);
}

BOOST_AUTO_TEST_CASE(fewer_than_two_extraordinary_vertices) {
  const Quad_mesh grid = make_quad_mesh(make_open_grid(3, 3));
  BOOST_TEST(!select_terminals(grid).found());
  BOOST_CHECK_THROW(select_terminals(make_quad_mesh(make_two_boxes(1))), Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
