// Motorcycle-graph enumeration (thesis 4.3.1): naive vs bounds-propagating (B4, B4′),
// structure of every enumerated graph, G_W optimum with branch-and-bound, parallel
// search, limits, and Eppstein's MCG among the enumerated graphs.
#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include "enumeration/enumeration_fixtures.h"
#include "layout/independent_checks.h"

#include <boost/test/unit_test.hpp>

#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace quadpart;
using namespace quadpart_test;

namespace {

using Vector = std::vector<index_t>;
using Flags = std::vector<std::uint8_t>;

struct Enum_named_mesh {
  std::string name;
  Polygon_soup soup;
};

// Visitor collecting the vectors (state behind a pointer: visitors are copied).
struct Collect {
  std::vector<Vector>* out;
  bool tracks(const Vector& x, double) {
    out->push_back(x);
    return true;
  }
};

// Meshes whose naive enumeration is small enough (≤ 2·10^6 vectors): random
// polyominoes, connected pieces of the generated closed meshes, and the unit box.
const std::vector<Enum_named_mesh>& small_cases() {
  static const std::vector<Enum_named_mesh> cases = [] {
    std::vector<Enum_named_mesh> r;
    auto keep = [&r](std::string name, Polygon_soup s) {
      if (!check_quad_mesh(s).valid) return;
      Quad_mesh m = make_quad_mesh(s);
      Motorcycle_graph_enumerator e(m);
      if (e.coordinates().size() == 0 || e.coordinates().naive_space() > 2e6) return;
      r.push_back({std::move(name), std::move(s)});
    };
    std::mt19937 rng(11);
    for (int k = 0; k < 100; ++k) {
      const int s = 1 + (k % 3 == 0);
      keep("polyomino " + std::to_string(k), make_polyomino(random_polyomino(rng, 8 + k % 17, 8), s));
    }
    const std::vector<std::pair<std::string, Polygon_soup>> closed = {
        {"box2", make_subdivided_box(2)}, {"box234", make_subdivided_box(2, 3, 4, {1, 1, 1})},
        {"l1", make_l_shape(1)},          {"stair1", make_stair(1)},
        {"ring1", make_voxel_ring(1)},    {"cross1", make_voxel_cross(1)}};
    for (const auto& c : closed) {
      Quad_mesh full = make_quad_mesh(c.second);
      for (index_t f0 = 0; f0 < full.topology.num_faces(); f0 += 13)
        for (int k : {9, 16, 30, 45})
          keep(c.first + " piece " + std::to_string(f0) + "/" + std::to_string(k), sub_soup(c.second, grow_faces(full, f0, k)));
    }
    r.push_back({"box1", make_subdivided_box(1)});
    return r;
  }();
  return cases;
}

Enumeration_options with_rule(Enumeration_rule rule) {
  Enumeration_options o;
  o.rule = rule;
  return o;
}

// The layout of the graph is made of structured disks, by the layout's own checks and
// by the independent ones of test/layout.
void check_structured(const Quad_mesh& m, const Flags& flags, const std::string& what) {
  const Patch_layout L = compute_patch_layout(m, flags);
  BOOST_TEST(L.checks.all(), what);
  std::vector<std::vector<index_t>> faces(L.patches.size());
  for (index_t f = 0; f < m.topology.num_faces(); ++f) faces[L.face_patch[f]].push_back(f);
  for (std::size_t p = 0; p < faces.size(); ++p) {
    const Disk_shape s = independent_disk_shape(m.topology, faces[p], L.edge_is_patch_boundary);
    BOOST_TEST(s.ok, what << ", patch " << p << ": " << s.why);
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(enumeration)
BOOST_AUTO_TEST_SUITE(enumerate_motorcycle_graphs)

BOOST_AUTO_TEST_CASE(enough_small_cases) {
  std::size_t rich = 0;
  for (const Enum_named_mesh& c : small_cases()) {
    Quad_mesh m = make_quad_mesh(c.soup);
    rich += Motorcycle_graph_enumerator(m).coordinates().size() >= 8;
  }
  BOOST_TEST_MESSAGE(small_cases().size() << " small cases, " << rich << " with at least 8 separatrices");
  BOOST_TEST(small_cases().size() >= 100u);
  BOOST_TEST(rich >= 40u);
}

// With B4 the bounds enumerator produces exactly the valid vectors of the naive one,
// each once; with B4′ a subset of them that contains every distinct graph; every graph
// is made of structured disks and costs what layout/path_cost.h says.
BOOST_AUTO_TEST_CASE(bounds_enumerator_matches_naive) {
  std::size_t vectors = 0, graphs = 0, b4p_vectors = 0, max_graphs = 0;
  for (const Enum_named_mesh& c : small_cases()) {
    BOOST_TEST_CONTEXT(c.name) {
      Quad_mesh m = make_quad_mesh(c.soup);
      Motorcycle_graph_enumerator e4(m, with_rule(Enumeration_rule::b4));
      Motorcycle_graph_enumerator ep(m, with_rule(Enumeration_rule::b4_prime));
      const Separatrix_coordinates& sc = e4.coordinates();
      std::vector<Vector> naive, b4, b4p;
      Enumeration_result rn = e4.enumerate_naive(Collect{&naive});
      Enumeration_result r4 = e4.enumerate(Collect{&b4});
      Enumeration_result rp = ep.enumerate(Collect{&b4p});
      BOOST_TEST((rn.converged && r4.converged && rp.converged));
      BOOST_TEST(rn.graphs == naive.size());
      BOOST_TEST(r4.graphs == b4.size());
      BOOST_TEST(ep.count().graphs == b4p.size());
      BOOST_TEST(e4.count().graphs == b4.size());
      const std::set<Vector> sn(naive.begin(), naive.end()), s4(b4.begin(), b4.end()), sp(b4p.begin(), b4p.end());
      BOOST_TEST(s4.size() == b4.size(), "B4 produced a vector twice");
      BOOST_TEST((s4 == sn), "B4 and naive differ: " << s4.size() << " vs " << sn.size());
      BOOST_TEST(!naive.empty());
      std::set<Flags> gn, gp;
      for (const Vector& x : naive) gn.insert(e4.edge_flags(x));
      for (const Vector& x : b4p) {
        BOOST_TEST(is_valid_motorcycle_tracks(sc, x));
        BOOST_TEST(sn.count(x) == 1u);
        gp.insert(ep.edge_flags(x));
      }
      BOOST_TEST((gp == gn), "B4' graphs " << gp.size() << ", naive graphs " << gn.size());
      for (const Flags& f : gn) check_structured(m, f, c.name);
      // G_W: incremental fixed-point cost == path cost of the motorcycle graph.
      const std::vector<double> theta = dihedral_angles(m);
      for (std::size_t k = 0; k < naive.size(); k += 1 + naive.size() / 8) {
        const Motorcycle_graph g = e4.graph(naive[k]);
        BOOST_TEST(g.edge_on_graph == e4.edge_flags(naive[k]));
        BOOST_TEST(e4.cost(naive[k]) == global_path_cost(g, m.topology, theta), boost::test_tools::tolerance(1e-6));
      }
      vectors += naive.size();
      graphs += gn.size();
      b4p_vectors += b4p.size();
      max_graphs = std::max(max_graphs, gn.size());
    }
  }
  BOOST_TEST_MESSAGE("naive = B4: " << vectors << " vectors; B4': " << b4p_vectors << " vectors; " << graphs
                                    << " distinct graphs (at most " << max_graphs << " in one case)");
}

// The checker rejects what the rules forbid (one example per rule on the unit box,
// whose separatrices are the 12 box edges traced both ways, length 1).
BOOST_AUTO_TEST_CASE(validity_rules_on_the_box) {
  Quad_mesh m = make_quad_mesh(make_subdivided_box(1));
  Motorcycle_graph_enumerator e(m);
  const Separatrix_coordinates& c = e.coordinates();
  Vector x(c.size(), 0);
  for (index_t i = 0; i < c.size(); ++i) x[i] = i < c.opp(i) ? 1 : 0;  // one track per box edge
  BOOST_TEST(is_valid_motorcycle_tracks(c, x));
  Vector y = x;
  const index_t i = 0, o = c.opp(0);
  y[i] = y[o] = 1;
  BOOST_TEST((check_motorcycle_tracks(c, y).rule == Track_rule::overlapping));
  y[i] = y[o] = 0;
  BOOST_TEST((check_motorcycle_tracks(c, y).rule == Track_rule::inactive));
  y[i] = 2;
  BOOST_TEST((check_motorcycle_tracks(c, y).rule == Track_rule::out_of_range));
  BOOST_TEST((check_motorcycle_tracks(c, Vector(3, 0)).rule == Track_rule::out_of_range));
}

BOOST_AUTO_TEST_CASE(validity_rules_at_a_crossing) {
  // The polyomino of test_separatrix_coordinates.cpp: two horizontal and two vertical
  // boundary-ending separatrices crossing in a 2 x 2 pattern (length 3 each).
  std::set<std::pair<int, int>> cells;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) cells.insert({x, y});
  cells.insert({3, 1});
  cells.insert({1, 3});
  Quad_mesh m = make_quad_mesh(make_polyomino(cells, 1));
  Motorcycle_graph_enumerator e(m, with_rule(Enumeration_rule::b4));
  const Separatrix_coordinates& c = e.coordinates();
  Vector full(c.size());
  for (index_t i = 0; i < c.size(); ++i) full[i] = c.length(i);
  BOOST_TEST((check_motorcycle_tracks(c, full).rule == Track_rule::overlapping || check_motorcycle_tracks(c, full).rule == Track_rule::crossing));
  std::vector<Vector> all;
  e.enumerate(Collect{&all});
  BOOST_TEST(!all.empty());
  for (const Vector& x : all) {
    // Long separatrices have no opposite: their particles are never inactive (extended B3).
    for (index_t i = 0; i < c.size(); ++i)
      if (c.opp(i) == null_index) BOOST_TEST(x[i] > 0);
    // A track stopping at an internal junction ends on a crossing track there (A4 (2)/(3)).
    for (index_t i = 0; i < c.size(); ++i)
      if (c.opp(i) == null_index && x[i] < c.length(i)) {
        const Junction_crossing& l = c.left(i, x[i]);
        const Junction_crossing& r = c.right(i, x[i]);
        const Junction_crossing& k = l.exists() ? l : r;
        BOOST_TEST(x[k.separatrix] > k.phi);
      }
    check_structured(m, e.edge_flags(x), "crossing polyomino");
  }
  // x with one dangling track: the first long separatrix stops at its first junction
  // while its crossing separatrix stops before.
  for (const Vector& x : all) {
    for (index_t i = 0; i < c.size(); ++i) {
      if (c.opp(i) != null_index || x[i] != 1) continue;
      const Junction_crossing& l = c.left(i, 1);
      const Junction_crossing& k = l.exists() ? l : c.right(i, 1);
      Vector y = x;
      y[k.separatrix] = k.phi;
      const Track_rule rule = check_motorcycle_tracks(c, y).rule;
      BOOST_TEST((rule == Track_rule::dangling || rule == Track_rule::inactive), "rule " << int(rule));
      return;
    }
  }
}

BOOST_AUTO_TEST_CASE(search_order_does_not_change_the_set) {
  for (std::size_t k = 0; k < small_cases().size(); k += 5) {
    Quad_mesh m = make_quad_mesh(small_cases()[k].soup);
    for (Enumeration_rule rule : {Enumeration_rule::b4, Enumeration_rule::b4_prime}) {
      Enumeration_options a = with_rule(rule), b = with_rule(rule);
      b.order = Search_order::natural;
      std::vector<Vector> va, vb;
      Motorcycle_graph_enumerator(m, a).enumerate(Collect{&va});
      Motorcycle_graph_enumerator(m, b).enumerate(Collect{&vb});
      BOOST_TEST((std::set<Vector>(va.begin(), va.end()) == std::set<Vector>(vb.begin(), vb.end())));
    }
  }
}

// Eppstein's MCG (constant speed) is one of the enumerated graphs.
BOOST_AUTO_TEST_CASE(eppstein_mcg_is_enumerated) {
  std::size_t checked = 0;
  for (const Enum_named_mesh& c : small_cases()) {
    Quad_mesh m = make_quad_mesh(c.soup);
    Motorcycle_graph_enumerator e(m);
    const Flags mcg = trace_motorcycle_graph(m).edge_on_graph;
    auto found = std::make_shared<bool>(false);
    struct Find {
      const Motorcycle_graph_enumerator* e;
      const Flags* target;
      std::shared_ptr<bool> found;
      bool tracks(const Vector& x, double) {
        if (e->edge_flags(x) == *target) *found = true;
        return !*found;  // stop the search once found
      }
    };
    Enumeration_result r = e.enumerate(Find{&e, &mcg, found});
    BOOST_TEST(*found, c.name);
    if (*found) BOOST_TEST((r.stop == Enumeration_stop::visitor && !r.converged));
    ++checked;
  }
  // Whole closed meshes, too large to search for it: read the MCG's tracks as
  // coordinates (a crack off the junctions, or a head-on meeting mid-edge, is moved to
  // the end of the separatrix, which changes neither the graph nor, by B4's exactness,
  // membership) and check that they are valid, hence enumerated by B4.
  for (const Polygon_soup& s : {make_l_shape(0), make_l_shape(1), make_stair(0), make_voxel_ring(0), make_voxel_cross(0)}) {
    Quad_mesh m = make_quad_mesh(s);
    Motorcycle_graph_enumerator e(m);
    const Separatrix_coordinates& c = e.coordinates();
    const Motorcycle_graph mcg = trace_motorcycle_graph(m);
    std::map<index_t, const Motorcycle_path*> by_seed;
    for (const Motorcycle_path& w : mcg.paths) by_seed[w.seed_halfedge] = &w;
    Vector x(c.size(), 0);
    std::vector<char> crack(c.size(), 0);
    for (index_t i = 0; i < c.size(); ++i) {
      const Motorcycle_path* w = by_seed.at(e.base_complex().separatrices[i].halfedges.front());
      const index_t p = static_cast<index_t>(w->halfedges.size());
      index_t j = 0;
      while (j < c.length(i) && c.position(i, j) < p) ++j;
      if (c.position(i, j) == p && w->mid_edge_halfedge == null_index) x[i] = j;
      else crack[i] = 1;
    }
    for (index_t i = 0; i < c.size(); ++i)
      if (crack[i]) x[i] = i < c.opp(i) ? c.length(i) : 0;
    BOOST_TEST(check_motorcycle_tracks(c, x).valid(), "rule " << int(check_motorcycle_tracks(c, x).rule) << " at S_"
                                                             << check_motorcycle_tracks(c, x).separatrix);
    BOOST_TEST(e.edge_flags(x) == mcg.edge_on_graph);
    check_structured(m, mcg.edge_on_graph, "mcg");
    ++checked;
  }
  BOOST_TEST_MESSAGE("MCG found among the enumerated graphs on " << checked << " meshes");
}

// Branch-and-bound returns the exhaustive optimum (same cost, same x), and so does the
// naive enumerator, on random perturbations of small cases.
BOOST_AUTO_TEST_CASE(branch_and_bound_equals_exhaustive) {
  std::mt19937 rng(5);
  int cases = 0, differing_costs = 0;
  for (int k = 0; k < 60; ++k) {
    const Enum_named_mesh& base = small_cases()[(k * 7) % small_cases().size()];
    Polygon_soup s = base.soup;
    perturb(s, rng, 0.15);
    if (!check_quad_mesh(s).valid) continue;
    Quad_mesh m = make_quad_mesh(s);
    for (Enumeration_rule rule : {Enumeration_rule::b4, Enumeration_rule::b4_prime}) {
      Enumeration_options ex = with_rule(rule), bb = with_rule(rule);
      ex.branch_and_bound = false;
      ex.cost.alpha = bb.cost.alpha = 0.1 + 0.1 * (k % 5);
      Motorcycle_graph_enumerator eex(m, ex), ebb(m, bb);
      const Enumeration_result rex = eex.optimum(), rbb = ebb.optimum();
      BOOST_TEST_REQUIRE(!rex.best.empty());
      BOOST_TEST(rbb.best == rex.best, base.name);
      BOOST_TEST(rbb.best_cost_fixed == rex.best_cost_fixed);
      BOOST_TEST(rbb.nodes <= rex.nodes);
      BOOST_TEST(rex.graphs == eex.count().graphs);
      // The same by brute force over the naive set: min of (cost, x).
      std::vector<Vector> naive;
      eex.enumerate_naive(Collect{&naive});
      Vector best;
      std::int64_t best_cost = 0;
      std::set<std::int64_t> costs;
      internal::Track_costs tc(m, eex.base_complex(), eex.coordinates(), dihedral_angles(m), ex.cost);
      for (const Vector& x : naive) {
        const std::int64_t cx = tc.total(x);
        costs.insert(cx);
        if (best.empty() || cx < best_cost || (cx == best_cost && x < best)) best = x, best_cost = cx;
      }
      BOOST_TEST(best_cost == rex.best_cost_fixed);
      if (rule == Enumeration_rule::b4) BOOST_TEST(best == rex.best);
      // B4′ reaches the same optimal graph cost (maybe through other coordinates).
      differing_costs += costs.size() > 1;
      check_structured(m, eex.edge_flags(rex.best), base.name + " optimum");
    }
    ++cases;
  }
  BOOST_TEST(cases >= 50);
  BOOST_TEST(differing_costs >= 50, "cases whose graphs have different costs: " << differing_costs);
  BOOST_TEST_MESSAGE("branch-and-bound == exhaustive == naive optimum on " << cases << " perturbed cases x 2 rules");
}

BOOST_AUTO_TEST_CASE(branch_and_bound_on_closed_meshes) {
  std::mt19937 rng(9);
  for (const Polygon_soup& s0 : {make_l_shape(0), make_l_shape(1), make_subdivided_box(1)}) {
    Polygon_soup s = s0;
    perturb(s, rng, 0.1);
    Quad_mesh m = make_quad_mesh(s);
    Enumeration_options ex, bb;
    ex.branch_and_bound = false;
    const Enumeration_result a = Motorcycle_graph_enumerator(m, ex).optimum();
    const Enumeration_result b = Motorcycle_graph_enumerator(m, bb).optimum();
    BOOST_TEST(a.best == b.best);
    BOOST_TEST(a.best_cost_fixed == b.best_cost_fixed);
    BOOST_TEST_MESSAGE("exhaustive " << a.graphs << " graphs, " << a.nodes << " nodes; branch-and-bound " << b.nodes
                                     << " nodes; G_W " << a.best_cost);
  }
}

// Counting and optimum on 2, 3, 4 threads give the serial results.
BOOST_AUTO_TEST_CASE(parallel_equals_serial) {
  std::mt19937 rng(13);
  std::vector<Polygon_soup> meshes = {make_l_shape(0), make_subdivided_box(1)};
  for (std::size_t k = 0; k < small_cases().size(); k += 9) meshes.push_back(small_cases()[k].soup);
  for (Polygon_soup& s : meshes) perturb(s, rng, 0.1);
  for (const Polygon_soup& s : meshes) {
    Quad_mesh m = make_quad_mesh(s);
    for (Enumeration_rule rule : {Enumeration_rule::b4, Enumeration_rule::b4_prime})
      for (bool bnb : {false, true}) {
        Enumeration_options o = with_rule(rule);
        o.branch_and_bound = bnb;
        const Enumeration_result c1 = Motorcycle_graph_enumerator(m, o).count();
        const Enumeration_result b1 = Motorcycle_graph_enumerator(m, o).optimum();
        for (unsigned t : {2u, 3u, 4u}) {
          o.threads = t;
          Motorcycle_graph_enumerator e(m, o);
          const Enumeration_result ct = e.count(), bt = e.optimum();
          BOOST_TEST(ct.graphs == c1.graphs);
          BOOST_TEST(ct.converged);
          BOOST_TEST(bt.best == b1.best);
          BOOST_TEST(bt.best_cost_fixed == b1.best_cost_fixed);
          if (!bnb) BOOST_TEST(bt.graphs == b1.graphs);
        }
      }
  }
}

BOOST_AUTO_TEST_CASE(limits_stop_the_search) {
  Quad_mesh m = make_quad_mesh(make_l_shape(0));
  Enumeration_options o;
  o.max_graphs = 1000;
  Motorcycle_graph_enumerator e(m, o);
  const Enumeration_result r = e.count();
  BOOST_TEST(r.graphs == 1000u);
  BOOST_TEST(!r.converged);
  BOOST_TEST((r.stop == Enumeration_stop::max_graphs));
  BOOST_CHECK_THROW(find_optimal_motorcycle_graph(m, o), Not_available);
  o.threads = 2;
  const Enumeration_result r2 = Motorcycle_graph_enumerator(m, o).count();
  BOOST_TEST(!r2.converged);
  // Exactly max_graphs graphs: converged.
  o.threads = 1;
  o.max_graphs = Motorcycle_graph_enumerator(make_quad_mesh(make_subdivided_box(1))).count().graphs;
  Quad_mesh box = make_quad_mesh(make_subdivided_box(1));
  BOOST_TEST(Motorcycle_graph_enumerator(box, o).count().converged);
  // Time limit on a mesh too large to finish.
  Quad_mesh stair = make_quad_mesh(make_stair(0));
  Enumeration_options t;
  t.time_limit_s = 0.05;
  const Enumeration_result rt = Motorcycle_graph_enumerator(stair, t).count();
  BOOST_TEST(!rt.converged);
  BOOST_TEST((rt.stop == Enumeration_stop::time_limit));
  BOOST_TEST(rt.seconds >= t.time_limit_s);  // it ran until the limit (how soon after it stopped is machine load)
  Enumeration_options bad;
  bad.threads = 0;
  BOOST_CHECK_THROW(Motorcycle_graph_enumerator(box, bad), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(optimal_graph_of_a_small_mesh) {
  std::mt19937 rng(2);
  Polygon_soup s = make_l_shape(1);
  perturb(s, rng, 0.05);
  Quad_mesh m = make_quad_mesh(s);
  const Optimal_motorcycle_graph o = find_optimal_motorcycle_graph(m);
  BOOST_TEST(o.search.converged);
  check_structured(m, o.graph.edge_on_graph, "optimum");
  const std::vector<double> theta = dihedral_angles(m);
  BOOST_TEST(o.global_cost == global_path_cost(o.graph, m.topology, theta), boost::test_tools::tolerance(1e-6));
  // Not worse than Eppstein's MCG, which is one of the enumerated graphs.
  const Motorcycle_graph mcg = trace_motorcycle_graph(m);
  BOOST_TEST(o.global_cost <= global_path_cost(mcg, m.topology, theta) + 1e-9);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
