// The mesh cut (thesis 4.3.2, "Energy Function"): the Boykov-Kolmogorov cut value
// against an independent max flow (push-relabel) and an independently recomputed
// energy, and its optimality by brute force on tiny meshes; sub-mesh extraction.
#include <quadpart/cut/cut_mesh.h>
#include <quadpart/cut/sub_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include "common/mesh_types.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/push_relabel_max_flow.hpp>
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace quadpart;

namespace {

// The thesis' data penalty and energy, written out again from the text (l. 1058-1066).
double thesis_g(double D) {
  const double wh = 80, wl = 1, m1 = 0.4, m2 = 0.5, nu = (wh - wl) / (m2 - m1);
  if (D <= m1) return wh;
  if (D <= m2) return wl + nu * (m2 - D);
  return wl;
}

struct Independent_energy {
  std::vector<double> cost_s, cost_t;  // G_p(S), G_p(T)
  std::vector<std::pair<index_t, index_t>> edges;
};

Independent_energy independent_energy(const Quad_mesh& m, const Cut_terminals& c) {
  const Quad_topology& t = m.topology;
  const auto ds = compute_geodesic_distances(m, c.source), dt = compute_geodesic_distances(m, c.sink);
  Independent_energy e;
  for (index_t p = 0; p < t.num_vertices(); ++p) {
    double dS = 1 - ds[p] / (ds[p] + dt[p]), dT = 1 - dt[p] / (ds[p] + dt[p]);
    for (index_t v : c.source_group) if (v == p) dS = 1;
    for (index_t v : c.sink_group) if (v == p) dT = 1;
    e.cost_s.push_back(thesis_g(dS));
    e.cost_t.push_back(thesis_g(dT));
  }
  for (index_t f = 0; f < t.num_faces(); ++f)
    for (int k = 0; k < 4; ++k) {
      index_t a = t.face_vertex(f, k), b = t.face_vertex(f, (k + 1) % 4);
      if (a < b || t.is_boundary_halfedge(t.twin(t.face_halfedge(f, k)))) e.edges.push_back({a, b});
    }
  return e;
}

double energy(const Independent_energy& e, const std::vector<bool>& is_source) {
  double E = 0;
  for (std::size_t p = 0; p < is_source.size(); ++p) E += is_source[p] ? e.cost_s[p] : e.cost_t[p];
  for (auto [a, b] : e.edges) E += is_source[a] != is_source[b] ? 1.0 : 0.0;
  return E;
}

std::vector<bool> as_source(const std::vector<Cut_label>& l) {
  std::vector<bool> s(l.size());
  for (std::size_t i = 0; i < l.size(); ++i) s[i] = l[i] == Cut_label::source;
  return s;
}

// The same network, solved by push-relabel (a different max-flow algorithm).
double push_relabel_value(const Independent_energy& e, const Cut_terminals& c) {
  using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
  using Graph = boost::adjacency_list<
      boost::vecS, boost::vecS, boost::directedS, boost::no_property,
      boost::property<boost::edge_capacity_t, double,
                      boost::property<boost::edge_residual_capacity_t, double,
                                      boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;
  const std::size_t n = e.cost_s.size(), s = n, t = n + 1;
  Graph g(n + 2);
  auto cap = get(boost::edge_capacity, g);
  auto rev = get(boost::edge_reverse, g);
  auto arc = [&](std::size_t a, std::size_t b, double ab, double ba) {
    auto x = add_edge(a, b, g).first, y = add_edge(b, a, g).first;
    cap[x] = ab; cap[y] = ba; rev[x] = y; rev[y] = x;
  };
  const double big = 1e9;  // push-relabel wants finite capacities
  for (std::size_t p = 0; p < n; ++p) {
    arc(s, p, index_t(p) == c.source ? big : e.cost_t[p], 0);
    arc(p, t, index_t(p) == c.sink ? big : e.cost_s[p], 0);
  }
  for (auto [a, b] : e.edges) arc(a, b, 1, 1);
  return boost::push_relabel_max_flow(g, s, t);
}

void check_cut(const Quad_mesh& m, const Mesh_cut& cut) {
  const Independent_energy e = independent_energy(m, cut.terminals);
  const double E = energy(e, as_source(cut.vertex_label));
  BOOST_TEST(cut.value == E, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(cut.value == push_relabel_value(e, cut.terminals), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(cut.value == cut_energy(m, compute_cut_data_term(m, cut.terminals), cut.vertex_label),
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST((cut.vertex_label[cut.terminals.source] == Cut_label::source));
  BOOST_TEST((cut.vertex_label[cut.terminals.sink] == Cut_label::sink));
  index_t crossing = 0;
  for (auto [a, b] : e.edges) crossing += cut.vertex_label[a] != cut.vertex_label[b];
  BOOST_TEST(cut.cut_edges == crossing);
}

} // namespace

BOOST_AUTO_TEST_SUITE(cut)
BOOST_AUTO_TEST_SUITE(mesh_cut)

BOOST_AUTO_TEST_CASE(data_penalty_matches_the_thesis) {
  BOOST_TEST(cut_data_penalty(0.0) == 80.0);
  BOOST_TEST(cut_data_penalty(0.4) == 80.0);
  BOOST_TEST(cut_data_penalty(0.45) == 40.5, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(cut_data_penalty(0.5) == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(cut_data_penalty(0.51) == 1.0);
  BOOST_TEST(cut_data_penalty(1.0) == 1.0);
  BOOST_TEST(Mesh_cut_options{}.nu() == 790.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(value_is_max_flow_and_energy) {
  std::vector<Quad_mesh> meshes;
  meshes.push_back(make_quad_mesh(make_subdivided_box(3)));
  meshes.push_back(make_quad_mesh(make_subdivided_box(2, 2, 6, {1, 1, 3})));
  meshes.push_back(make_quad_mesh(make_l_shape(1)));
  meshes.push_back(make_quad_mesh(make_voxel_cross(1)));
  meshes.push_back(make_quad_mesh(make_stair(1)));
  meshes.push_back(make_quad_mesh(quadpart_test::read_real_mesh("drillhole.off")));
  for (const Quad_mesh& m : meshes) {
    const Mesh_cut cut = cut_mesh(m);
    BOOST_TEST_REQUIRE(cut.terminals.found());
    check_cut(m, cut);
    BOOST_TEST(cut.divides());
  }
}

BOOST_AUTO_TEST_CASE(optimal_by_brute_force) {
  // Every labelling with the terminals on their sides, against the max-flow value.
  struct Case {
    Quad_mesh mesh;
    Cut_terminals terminals;
  };
  std::vector<Case> cases;
  {
    Quad_mesh box = make_quad_mesh(make_subdivided_box(1, 1, 2, {1, 1, 2}));  // 12 vertices
    cases.push_back({box, select_terminals(box)});
    Quad_mesh grid = make_quad_mesh(make_open_grid(4, 2, 1.0, 0.6));  // 15 vertices, no EV
    Cut_terminals c;
    c.source = 0;
    c.sink = 14;
    cases.push_back({grid, c});
    c.source_group = {4};  // an opposite corner pulled to the source side
    c.sink_group = {10};
    cases.push_back({grid, c});
  }
  for (const Case& k : cases) {
    const Mesh_cut cut = cut_mesh(k.mesh, k.terminals);
    check_cut(k.mesh, cut);
    const Independent_energy e = independent_energy(k.mesh, k.terminals);
    const std::size_t n = e.cost_s.size();
    BOOST_TEST_REQUIRE(n <= 20u);
    double best = std::numeric_limits<double>::infinity();
    for (unsigned long bits = 0; bits < (1ul << n); ++bits) {
      std::vector<bool> s(n);
      for (std::size_t p = 0; p < n; ++p) s[p] = (bits >> p) & 1;
      if (!s[k.terminals.source] || s[k.terminals.sink]) continue;
      best = std::min(best, energy(e, s));
    }
    BOOST_TEST(cut.value == best, boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(faces_by_majority_ties_to_source) {
  const Quad_mesh grid = make_quad_mesh(make_open_grid(2, 1));  // vertices 0 1 2 / 3 4 5
  using L = Cut_label;
  const auto side = assign_faces_to_sides(grid.topology, {L::source, L::sink, L::sink, L::source, L::sink, L::sink});
  BOOST_TEST((side[0] == L::source));  // 2-2 tie
  BOOST_TEST((side[1] == L::sink));    // 0 of 4
  const auto side2 = assign_faces_to_sides(grid.topology, {L::sink, L::source, L::source, L::sink, L::source, L::sink});
  BOOST_TEST((side2[0] == L::source));  // tie
  BOOST_TEST((side2[1] == L::source));  // 3 of 4
}

BOOST_AUTO_TEST_CASE(bad_terminals_throw) {
  const Quad_mesh grid = make_quad_mesh(make_open_grid(2, 2));
  Cut_terminals c;
  BOOST_CHECK_THROW(cut_mesh(grid, c), Invalid_parameter);
  c.source = c.sink = 0;
  BOOST_CHECK_THROW(cut_mesh(grid, c), Invalid_parameter);
  // No extraordinary vertex: nothing to cut.
  const Mesh_cut none = cut_mesh(grid);
  BOOST_TEST(!none.terminals.found());
  BOOST_TEST(!none.divides());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(sub_meshes)

BOOST_AUTO_TEST_CASE(components_and_pinched_vertices) {
  // A 3 x 3 grid: face i + 3j is cell (i, j), vertex i + 4j is lattice point (i, j).
  const Quad_mesh grid = make_quad_mesh(make_open_grid(3, 3));
  {
    // The diagonal cells touch only at vertices: three sub-meshes of one face each.
    std::vector<char> sel(9, 0);
    sel[0] = sel[4] = sel[8] = 1;
    const auto parts = extract_sub_meshes(grid, sel);
    BOOST_TEST_REQUIRE(parts.size() == 3u);
    for (const auto& p : parts) BOOST_TEST(p.mesh.topology.num_faces() == 1);
  }
  {
    // All cells but (1, 1) and (0, 2): one component (a ring through the bottom row
    // and the right column), pinched at vertex 9 = (1, 2), where cells (0, 1) and
    // (1, 2) meet only diagonally. Vertex 12 lies in cell (0, 2) alone and drops out;
    // vertex 9 is split in two: 15 + 1 sub-mesh vertices.
    std::vector<char> sel = {1, 1, 1, 1, 0, 1, 0, 1, 1};
    const auto parts = extract_sub_meshes(grid, sel);
    BOOST_TEST_REQUIRE(parts.size() == 1u);
    const Sub_mesh& s = parts[0];
    BOOST_TEST(s.mesh.topology.num_faces() == 7);
    BOOST_TEST(s.mesh.topology.num_components() == 1);
    BOOST_TEST(s.vertex_to_parent.size() == 16u);
    BOOST_TEST(std::count(s.vertex_to_parent.begin(), s.vertex_to_parent.end(), 9) == 2);
    BOOST_TEST(std::count(s.vertex_to_parent.begin(), s.vertex_to_parent.end(), 12) == 0);
    BOOST_TEST((s.face_to_parent == std::vector<index_t>{0, 1, 2, 3, 5, 7, 8}));
    for (std::size_t v = 0; v < s.vertex_to_parent.size(); ++v)
      for (int k = 0; k < 3; ++k) BOOST_TEST(s.mesh.point(index_t(v))[k] == grid.point(s.vertex_to_parent[v])[k]);
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
