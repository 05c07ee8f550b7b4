// Cut-and-merge enumeration (thesis 4.3.2 "Extended Enumeration Algorithm", "Merging
// Motorcycle Graphs"; 4.3.3 feature-curve particles): sub-mesh base complexes on the
// input mesh restricted to a vertex set, initial lower bounds in the enumerator,
// PMG/CMG ending in a valid whole-mesh graph, the honest pf fallback, and the real meshes.
#include <quadpart/cut/internal/whole_tracks.h>
#include <quadpart/cut/merge_motorcycle_graphs.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/feature_curve_particles.h>
#include <quadpart/mesh/creased_catmull_clark.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>

#include "common/mesh_types.h"
#include "enumeration/enumeration_fixtures.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

struct Named_mesh {
  std::string name;
  Quad_mesh mesh;
};

std::vector<Named_mesh> generated_meshes() {
  std::vector<Named_mesh> out;
  out.push_back({"box4", make_quad_mesh(make_subdivided_box(4))});
  out.push_back({"l_shape2", make_quad_mesh(make_l_shape(2))});
  out.push_back({"stair1", make_quad_mesh(make_stair(1))});
  out.push_back({"two_boxes3", make_quad_mesh(make_two_boxes(3))});
  return out;
}

// Every A1–A4 and layout property the merge promises, checked independently of the
// merge's own verdict: the graph's tracks re-read as coordinates of the whole mesh's
// base complex (with the entry vertices as extra candidate positions).
void check_whole_graph(const Quad_mesh& m, const Particle_set& particles, const Merged_motorcycle_graph& r) {
  const Quad_topology& t = m.topology;
  const Base_complex whole = compute_sub_mesh_base_complex(m, {}, 0, particles.seeds, particles.stop_vertex);
  const Separatrix_coordinates c = compute_separatrix_coordinates(m, whole, &r.entry_vertex);
  std::vector<index_t> x(particles.seeds.size(), 0);
  for (const Motorcycle_path& w : r.graph.paths) {
    const auto it = std::find(particles.seeds.begin(), particles.seeds.end(), w.seed_halfedge);
    BOOST_TEST_REQUIRE((it != particles.seeds.end()));
    const index_t i = static_cast<index_t>(it - particles.seeds.begin());
    const index_t len = static_cast<index_t>(w.halfedges.size());
    index_t j = 0;
    while (j < c.length(i) && c.position(i, j) < len) ++j;
    BOOST_TEST_REQUIRE(c.position(i, j) == len);  // a track ends at a candidate position
    for (index_t q = 0; q < len; ++q) BOOST_TEST_REQUIRE(w.halfedges[q] == whole.separatrices[i].halfedges[q]);
    x[i] = j;
  }
  BOOST_TEST((x == r.whole_coordinates));
  BOOST_TEST(is_valid_motorcycle_tracks(c, x));
  BOOST_TEST(compute_patch_layout(m, r.graph).checks.all());
  // No track goes beyond the end of the mesh: every graph edge is traced once (A1).
  std::vector<int> uses(t.num_edges(), 0);
  for (const Motorcycle_path& w : r.graph.paths)
    for (index_t h : w.halfedges) ++uses[t.edge(h)];
  BOOST_TEST(*std::max_element(uses.begin(), uses.end()) <= 1);
}

// The particles of the merged graph (the seed's removed ones left out).
Particle_set merged_particles(const Cut_and_merge_partition& r) {
  Particle_set p = r.particles;
  p.seeds = r.merge.seeds;
  return p;
}

} // namespace

BOOST_AUTO_TEST_SUITE(cut)
BOOST_AUTO_TEST_SUITE(cut_and_merge)

BOOST_AUTO_TEST_CASE(whole_mesh_restriction_is_the_base_complex) {
  // With every vertex in the set and only the extraordinary vertices' particles, the
  // sub-mesh base complex is the base complex of 4.3.1 (same separatrices, opposites, n_j).
  for (const Named_mesh& nm : generated_meshes()) {
    const Base_complex a = compute_base_complex(nm.mesh);
    const Particle_set p = make_particle_set(nm.mesh);
    const Base_complex b = compute_sub_mesh_base_complex(nm.mesh, {}, 0, p.seeds, p.stop_vertex);
    BOOST_TEST_REQUIRE(a.separatrices.size() == b.separatrices.size(), nm.name);
    for (std::size_t i = 0; i < a.separatrices.size(); ++i) {
      BOOST_TEST((a.separatrices[i].halfedges == b.separatrices[i].halfedges), nm.name << " separatrix " << i);
      BOOST_TEST(a.separatrices[i].opposite == b.separatrices[i].opposite, nm.name << " separatrix " << i);
    }
    BOOST_TEST((a.junctions == b.junctions), nm.name);
  }
}

BOOST_AUTO_TEST_CASE(restriction_stops_at_neighbouring_vertices) {
  // Split a box by the sign of x: separatrices of one half start only at its own
  // extraordinary vertices (no cut corner starts one) and end at the first vertex of
  // the other half, or at an extraordinary vertex.
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(4));
  const Quad_topology& t = m.topology;
  std::vector<index_t> part(t.num_vertices());
  for (index_t v = 0; v < t.num_vertices(); ++v) part[v] = m.point(v)[0] < 0 ? 0 : 1;
  const Particle_set p = make_particle_set(m);
  std::size_t nj = 0;
  for (index_t k = 0; k < 2; ++k) {
    const std::vector<index_t> seeds = seeds_in_part(t, p, part, k);
    BOOST_TEST(seeds.size() == 12u);  // 4 corners x 3 edges per half
    const Base_complex bc = compute_sub_mesh_base_complex(m, part, k, seeds, p.stop_vertex);
    for (const Separatrix& s : bc.separatrices) {
      BOOST_TEST(part[s.start_vertex(t)] == k);
      for (index_t q = 0; q + 1 < s.length(); ++q) BOOST_TEST(part[t.target(s.halfedges[q])] == k);
      const index_t e = s.end_vertex(t);
      BOOST_TEST((part[e] != k || t.is_extraordinary(e)));
      BOOST_TEST((s.end == (part[e] != k ? Separatrix_end::boundary : Separatrix_end::extraordinary_vertex)));
    }
    nj += bc.junctions.size();
  }
  BOOST_TEST(nj == 0u);
}

BOOST_AUTO_TEST_CASE(cutting_never_raises_the_junction_count) {
  // Each local separatrix is a piece of a whole-mesh separatrix and each vertex lies in
  // one sub-mesh, so Σ n_j(B_k) ≤ n_j(whole) (thesis 4.3.2 table: n_j falls).
  std::vector<Named_mesh> meshes = generated_meshes();
  meshes.push_back({"drillhole", make_quad_mesh(quadpart_test::read_real_mesh("drillhole.off"))});
  for (const Named_mesh& nm : meshes) {
    const Particle_set p = make_particle_set(nm.mesh);
    const std::size_t before = compute_sub_mesh_base_complex(nm.mesh, {}, 0, p.seeds, p.stop_vertex).junctions.size();
    for (double chi : {2.0, 6.0, 20.0}) {
      Recursive_cut_options o;
      o.chi = chi;
      o.complexity = Sub_mesh_complexity::restricted;
      const Recursive_cut_result r = cut_mesh_recursively(nm.mesh, o);
      std::size_t after = 0;
      for (index_t k = 0; k < static_cast<index_t>(r.sub_meshes.size()); ++k) {
        const Base_complex bc = compute_sub_mesh_base_complex(
            nm.mesh, r.vertex_sub_mesh, k, seeds_in_part(nm.mesh.topology, p, r.vertex_sub_mesh, k), p.stop_vertex);
        after += bc.junctions.size();
        // U as recorded, below chi where the recursion says so
        BOOST_TEST(r.sub_meshes[k].quasi_complexity == quasi_complexity(nm.mesh, bc), boost::test_tools::tolerance(1e-12));
        if (r.sub_meshes[k].stop == Cut_stop::simple_enough) BOOST_TEST(r.sub_meshes[k].quasi_complexity < chi);
      }
      BOOST_TEST(after <= before, nm.name << " chi " << chi);
      if (nm.name == "drillhole" && chi == 20.0) BOOST_TEST(after < before / 2);  // 207 -> 35 measured
    }
  }
}

BOOST_AUTO_TEST_CASE(vertex_sets_partition_the_vertices) {
  for (const Named_mesh& nm : generated_meshes()) {
    const Quad_topology& t = nm.mesh.topology;
    Recursive_cut_options o;
    o.chi = 4;
    o.complexity = Sub_mesh_complexity::restricted;
    const Recursive_cut_result r = cut_mesh_recursively(nm.mesh, o);
    std::vector<int> seen(t.num_vertices(), 0);
    for (index_t k = 0; k < static_cast<index_t>(r.sub_meshes.size()); ++k) {
      const Cut_sub_mesh& s = r.sub_meshes[k];
      BOOST_TEST(std::is_sorted(s.vertices.begin(), s.vertices.end()));
      std::vector<char> has_face(t.num_vertices(), 0);
      for (index_t f : s.face_to_parent)
        for (int c = 0; c < 4; ++c) has_face[t.face_vertex(f, c)] = 1;
      for (index_t v : s.vertices) {
        ++seen[v];
        BOOST_TEST(r.vertex_sub_mesh[v] == k);
        BOOST_TEST(has_face[v] == 1);  // a vertex belongs to a sub-mesh holding one of its faces
      }
    }
    for (index_t v = 0; v < t.num_vertices(); ++v) BOOST_TEST(seen[v] == 1, nm.name << " vertex " << v);
  }
}

BOOST_AUTO_TEST_CASE(lower_bounds_match_the_naive_filter) {
  // The bounds enumerator with initial lower bounds enumerates (B4) exactly the vectors
  // the naive enumerator keeps, and its optimum (B4′ with the crack branch kept for
  // pairs bounded on both sides) is the naive optimum.
  // A plus-shaped polyomino: its reflex corners' separatrices meet head-on (opposite
  // pairs) and cross each other.
  const Quad_mesh m = make_quad_mesh(quadpart_test::make_polyomino({{1, 0}, {0, 1}, {1, 1}, {2, 1}, {1, 2}}, 2));
  Motorcycle_graph_enumerator probe(m);
  const Separatrix_coordinates& c = probe.coordinates();
  BOOST_TEST_REQUIRE(c.naive_space() < 3e6);
  std::size_t pairs = 0, feasible = 0;
  for (index_t i = 0; i < c.size(); ++i) {
    const index_t o = c.opp(i);
    if (o == null_index || o < i) continue;
    ++pairs;
    for (int both = 0; both < 2; ++both) {
    Enumeration_options eo;
    eo.lower_bounds.assign(c.size(), 0);
    eo.lower_bounds[i] = 1;
    if (both) eo.lower_bounds[o] = 1;
    eo.rule = Enumeration_rule::b4;
    Motorcycle_graph_enumerator e(m, eo);
    struct Min {
      double* best;
      bool tracks(const std::vector<index_t>&, double g) {
        *best = std::min(*best, g);
        return true;
      }
    };
    double naive_best = 1e300;
    const Enumeration_result naive = e.enumerate_naive(Min{&naive_best});
    const Enumeration_result b4 = e.count();
    BOOST_TEST(b4.graphs == naive.graphs, "pair " << i << "/" << o);
    eo.rule = Enumeration_rule::b4_prime;
    Motorcycle_graph_enumerator ep(m, eo);
    const Enumeration_result best = ep.optimum();
    BOOST_TEST(best.best.empty() == (naive.graphs == 0), "pair " << i << "/" << o);
    if (best.best.empty()) continue;
    ++feasible;
    BOOST_TEST(best.best_cost == naive_best, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(best.best[i] >= 1);
    if (both) BOOST_TEST(best.best[o] >= 1);
    }
  }
  BOOST_TEST(pairs > 0u);
  BOOST_TEST(feasible > 0u);
}

BOOST_AUTO_TEST_CASE(pmg_and_cmg_end_in_a_valid_graph_on_generated_meshes) {
  for (const Named_mesh& nm : generated_meshes()) {
    for (double chi : {2.0, 4.0}) {
      Cut_and_merge_options o;
      o.cut.chi = chi;
      o.merge.enumeration.time_limit_s = 60;  // a blow-up fails the test (converged false) instead of hanging
      const Cut_and_merge_partition r = partition_cut_and_merge(nm.mesh, o);
      BOOST_TEST_MESSAGE(nm.name << " chi=" << chi << ": sub-meshes " << r.sub_meshes.size() << ", iterations "
                                 << r.merge.iterations << ", graphs " << r.merge.graphs << ", t_enum " << r.t_enum_ms
                                 << " ms, " << (r.converged ? "converged" : r.reason));
      BOOST_TEST_REQUIRE(r.converged, nm.name << " chi " << chi << ": " << r.reason);
      BOOST_TEST(r.fallback.empty());
      BOOST_TEST(r.merge.converged());
      if (r.merge.cmg_settled) BOOST_TEST(r.merge.free_particles == 0);
      BOOST_TEST(r.layout.checks.all());
      check_whole_graph(nm.mesh, merged_particles(r), r.merge);
      // G_W never rises with the flat-boundary removal; the reported G_W is the graph's.
      BOOST_TEST(r.global_cost <= r.enumeration_cost + 1e-9);
      BOOST_TEST(r.global_cost == global_path_cost(r.graph, nm.mesh.topology, r.theta, o.cost),
                 boost::test_tools::tolerance(1e-9));
      BOOST_TEST(r.junctions_after <= r.junctions_before);
      if (chi == 2.0 && nm.name != "box4" && nm.name != "two_boxes3") BOOST_TEST(r.sub_meshes.size() > 1u, nm.name);
      BOOST_TEST(r.merge.iterations >= 1);
      for (const Sub_mesh_enumeration& e : r.merge.enumerations) BOOST_TEST((e.iteration >= 1 && e.iteration <= r.merge.iterations));
    }
  }
}

BOOST_AUTO_TEST_CASE(cut_and_merge_is_deterministic) {
  const Quad_mesh m = make_quad_mesh(make_l_shape(2));
  Cut_and_merge_options o;
  o.cut.chi = 2;
  const Cut_and_merge_partition a = partition_cut_and_merge(m, o);
  const Cut_and_merge_partition b = partition_cut_and_merge(m, o);
  BOOST_TEST((a.layout.face_patch == b.layout.face_patch));
  BOOST_TEST(a.global_cost == b.global_cost);
  BOOST_TEST(a.merge.graphs == b.merge.graphs);
  BOOST_TEST(a.merge.enumerations.size() == b.merge.enumerations.size());
}

BOOST_AUTO_TEST_CASE(whole_mesh_enumeration_when_nothing_is_cut) {
  // chi above the whole mesh's U: one sub-mesh, one enumeration, and the optimum of
  // the whole-mesh enumerator of 4.3.1 (box: the 12 cube edges).
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(3));
  Cut_and_merge_options o;
  o.cut.chi = 64;
  o.flat_path_removal = false;
  o.seed.seed = Enumeration_seed::none;  // the thesis' particles, those of the whole-mesh enumerator
  const Cut_and_merge_partition r = partition_cut_and_merge(m, o);
  BOOST_TEST_REQUIRE(r.converged);
  BOOST_TEST(r.sub_meshes.size() == 1u);
  BOOST_TEST(r.merge.enumerations.size() == 1u);
  const Optimal_motorcycle_graph whole = find_optimal_motorcycle_graph(m);
  BOOST_TEST(r.global_cost == whole.global_cost, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.layout.num_patches() == 6u);
}

BOOST_AUTO_TEST_CASE(fallback_is_reported_honestly) {
  // A limit stops the merge: the layout is the pf pipeline's (same α, ε, η), valid, and
  // flagged converged = false, fallback = "pf", with the limit named.
  // max_graphs ends only an unseeded merge so (seeded: seeded_merge_lives_within_max_graphs).
  const Quad_mesh m = make_quad_mesh(make_l_shape(2));
  const Path_flipping_partition pf = partition_path_flipping(m);
  for (int which = 0; which < 2; ++which) {
    Cut_and_merge_options o;
    o.cut.chi = 2;
    if (which == 0) o.seed.seed = Enumeration_seed::none;
    if (which == 0) o.merge.enumeration.max_graphs = 1;
    else o.merge.enumeration.time_limit_s = 1e-9;
    const Cut_and_merge_partition r = partition_cut_and_merge(m, o);
    BOOST_TEST(!r.converged);
    BOOST_TEST(r.fallback == "pf");
    BOOST_TEST(r.reason.find(which == 0 ? "max_graphs" : "time_limit_s") != std::string::npos, r.reason);
    BOOST_TEST((r.layout.face_patch == pf.layout.face_patch));
    BOOST_TEST(r.layout.checks.all() == pf.layout.checks.all());
    BOOST_TEST(r.global_cost == global_path_cost(pf.graph, m.topology, pf.theta), boost::test_tools::tolerance(1e-12));
  }
  // A CMG bound of one iteration on a mesh whose free particles need a second one
  // (the thesis' enumeration: a seeded one goes on from the seed).
  Cut_and_merge_options o;
  o.seed.seed = Enumeration_seed::none;
  o.cut.chi = 2;
  o.merge.max_iterations = 1;
  o.merge.enumeration.time_limit_s = 60;
  const Cut_and_merge_partition r = partition_cut_and_merge(m, o);
  if (!r.converged) {
    // Unsettled within one sweep, or an enumeration at the bound 2^(chi+2) = 16 graphs.
    BOOST_TEST(r.fallback == "pf");
    const bool iterations = r.reason.find("max_iterations") != std::string::npos;
    BOOST_TEST((iterations || r.reason.find("2^(chi+2)") != std::string::npos), r.reason);
    if (iterations) BOOST_TEST(r.merge.free_particles > 0);
  } else {
    BOOST_TEST(r.merge.iterations == 1);
  }
}

BOOST_AUTO_TEST_CASE(seeded_merge_lives_within_max_graphs) {
  // Issue 18: with a seed, max_graphs does not end the merge in the fallback. PMG/CMG leave
  // an enumeration whose graphs could pass half of what is left to the descent; a descent
  // enumeration gets half of what is left and, cut short, runs again held until its
  // coordinate vectors fit in what is left.
  // One sub-mesh per component (χ = 64), small budgets (1: only the seed): converged, no
  // fallback, G_W never above pf, the budget never passed, and some enumeration retried.
  std::size_t retried = 0, runs = 0;
  for (const Named_mesh& nm : generated_meshes())
    for (std::uint64_t budget : {1u, 16u, 64u, 256u, 4096u}) {
      Cut_and_merge_options o;
      o.cut.chi = 64;
      o.merge.enumeration.max_graphs = budget;
      const Cut_and_merge_partition r = partition_cut_and_merge(nm.mesh, o);
      const std::string name = nm.name + " max_graphs " + std::to_string(budget);
      ++runs;
      BOOST_TEST(r.converged, name << ": " << r.reason);
      BOOST_TEST(r.fallback.empty(), name);
      BOOST_TEST(r.layout.checks.all(), name);
      BOOST_TEST(r.global_cost <= r.pf_cost + 1e-6, name);
      BOOST_TEST(r.merge.graphs <= budget, name);
      std::uint64_t sum = 0;
      for (const Sub_mesh_enumeration& e : r.merge.enumerations) {
        sum += e.graphs;
        retried += e.retried;
        if (e.retried) BOOST_TEST(e.held > 0u, name);
      }
      BOOST_TEST(sum == r.merge.graphs, name);
    }
  BOOST_TEST(runs == 20u);
  BOOST_TEST(retried > 0u);
}

BOOST_AUTO_TEST_CASE(feature_curve_particles_follow_rho_tau_zeta) {
  // Thesis 4.3.3: θ > ρ on every curve edge, length ≥ τ, both ends more than ζ edges from
  // an extraordinary vertex along the curve's direction, two opposite particles at the
  // middle vertex.
  for (const std::string file : {"drillhole.off", "lamp.obj", "bolt.obj"}) {
    const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
    const Quad_topology& t = m.topology;
    const std::vector<double> theta = dihedral_angles(m);
    Feature_particle_parameters p;
    const Feature_curve_particles fc = place_feature_curve_particles(t, theta, p);
    BOOST_TEST(fc.seeds.size() == 2 * fc.curves.size());
    BOOST_TEST(fc.curves.size() + fc.left_out == fc.extracted);
    for (std::size_t k = 0; k < fc.curves.size(); ++k) {
      const Feature_curve& c = fc.curves[k];
      BOOST_TEST(c.length() >= p.min_length);
      for (index_t h : c.halfedges) BOOST_TEST(theta[t.edge(h)] > p.angle);
      BOOST_TEST(edges_to_extraordinary_vertex(t, c.halfedges.back(), p.ev_clearance) > p.ev_clearance);
      BOOST_TEST(edges_to_extraordinary_vertex(t, t.twin(c.halfedges.front()), p.ev_clearance) > p.ev_clearance);
      const index_t a = fc.seeds[2 * k], b = fc.seeds[2 * k + 1];
      BOOST_TEST(t.origin(a) == t.origin(b));
      BOOST_TEST(t.origin(a) == c.vertices[c.length() / 2]);
      BOOST_TEST(t.straight(t.twin(b)) == a);  // opposite directions on one line
    }
    const Particle_set ps = make_particle_set(m, fc.seeds);
    for (index_t h : fc.seeds) BOOST_TEST(ps.stop_vertex[t.origin(h)] == 1);
  }
  // A larger ζ keeps no more curves, a zero ζ at least as many.
  const Quad_mesh d = make_quad_mesh(quadpart_test::read_real_mesh("drillhole.off"));
  const std::vector<double> theta = dihedral_angles(d);
  Feature_particle_parameters far, near;
  far.ev_clearance = 1000;
  near.ev_clearance = 0;
  const std::size_t n_far = place_feature_curve_particles(d.topology, theta, far).curves.size();
  const std::size_t n_default = place_feature_curve_particles(d.topology, theta, {}).curves.size();
  const std::size_t n_near = place_feature_curve_particles(d.topology, theta, near).curves.size();
  BOOST_TEST(n_far <= n_default);
  BOOST_TEST(n_default <= n_near);
  BOOST_TEST(n_near > 0u);
}

BOOST_AUTO_TEST_CASE(real_meshes_enumerate_without_fallback) {
  // Issue 6, "Done when": chi = 20 and 40 on the CAD and designed meshes, a valid
  // whole-mesh motorcycle graph found by enumeration (no fallback). Prints G_W(enum)
  // against G_W(pf) and n_j before/after cutting.
  // Each run is repeated with `reuse_unchanged_sub_meshes` off: the same graph.
  std::size_t reused = 0, fewer = 0;
  for (const std::string file :
       {"fandisk_pmp.off", "fandisk_qex.obj", "drillhole.off", "joint.obj", "bolt.obj", "chair.obj", "lamp.obj"}) {
    const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
    const Path_flipping_partition pf = partition_path_flipping(m);
    const double pf_cost = global_path_cost(pf.graph, m.topology, pf.theta);
    for (double chi : {20.0, 40.0}) {
      Cut_and_merge_options o;
      o.cut.chi = chi;
      const Cut_and_merge_partition r = partition_cut_and_merge(m, o);
      BOOST_TEST_REQUIRE(r.converged, file << " chi " << chi << ": " << r.reason);
      BOOST_TEST(r.fallback.empty());
      BOOST_TEST(r.layout.checks.all(), file << " chi " << chi);
      BOOST_TEST(r.global_cost <= pf_cost + 1e-6, file << " chi " << chi);  // the search space holds pf's graph
      check_whole_graph(m, merged_particles(r), r.merge);
      BOOST_TEST(r.junctions_after <= r.junctions_before);
      for (const Cut_and_merge_sub_mesh& s : r.sub_meshes)
        if (s.stop == Cut_stop::simple_enough) BOOST_TEST(s.quasi_complexity < chi);
      // The descent's reuse of unchanged sub-meshes changes nothing but the graphs counted.
      Cut_and_merge_options every = o;
      every.merge.reuse_unchanged_sub_meshes = false;
      const Cut_and_merge_partition a = partition_cut_and_merge(m, every);
      BOOST_TEST((a.graph.edge_on_graph == r.graph.edge_on_graph), file << " chi " << chi);
      BOOST_TEST(a.global_cost == r.global_cost);
      BOOST_TEST(a.merge.descent_moves == r.merge.descent_moves);
      BOOST_TEST(a.merge.enumerations.size() == r.merge.enumerations.size());
      BOOST_TEST(r.merge.graphs <= a.merge.graphs);
      std::size_t cached = 0;
      for (const Sub_mesh_enumeration& e : r.merge.enumerations) cached += e.cached;
      for (const Sub_mesh_enumeration& e : a.merge.enumerations) BOOST_TEST(!e.cached);
      reused += cached;
      fewer += r.merge.graphs < a.merge.graphs;
      BOOST_TEST_MESSAGE(file << " chi=" << chi << ": G_W(enum) " << r.global_cost << " (before flat removal "
                              << r.enumeration_cost << "), G_W(pf) " << pf_cost << ", n_j " << r.junctions_before
                              << " -> " << r.junctions_after << ", sub-meshes " << r.sub_meshes.size()
                              << ", iterations " << r.merge.iterations << ", graphs " << r.merge.graphs
                              << ", patches " << r.layout.num_patches() << " (pf " << pf.layout.num_patches()
                              << "), feature curves " << r.feature_particles.curves.size() << ", t_cut "
                              << r.t_cut_ms << " ms, t_enum " << r.t_enum_ms << " ms, cached " << cached << ", graphs without reuse "
                              << a.merge.graphs);
    }
  }
  BOOST_TEST(reused > 0u);
  BOOST_TEST(fewer > 0u);
}


BOOST_AUTO_TEST_CASE(pf_graph_lies_in_the_search_space) {
  // enum_seed = pf: pf's graph is a set of tracks of the enumeration's particles (its
  // edges are exactly the union of those tracks, valid A1–A4 on the whole mesh without
  // the particles pf's removal left without a track), and the result is never above it.
  std::vector<Named_mesh> meshes = generated_meshes();
  meshes.push_back({"fandisk_pmp", make_quad_mesh(quadpart_test::read_real_mesh("fandisk_pmp.off"))});
  meshes.push_back({"drillhole", make_quad_mesh(quadpart_test::read_real_mesh("drillhole.off"))});
  for (const Named_mesh& nm : meshes) {
    const Quad_topology& t = nm.mesh.topology;
    const Path_flipping_partition pf = partition_path_flipping(nm.mesh);
    const double pf_cost = global_path_cost(pf.graph, t, pf.theta);
    const Cut_and_merge_partition r = partition_cut_and_merge(nm.mesh);
    BOOST_TEST_REQUIRE(r.converged, nm.name << ": " << r.reason);
    BOOST_TEST(r.seeded);
    BOOST_TEST(r.merge.seed_in_search_space, nm.name);
    BOOST_TEST(r.global_cost <= pf_cost + 1e-6, nm.name);
    BOOST_TEST(r.pf_cost == pf_cost, boost::test_tools::tolerance(1e-9));
    // Independently: pf's paths as tracks of the particles give pf's edges.
    const Base_complex whole = compute_sub_mesh_base_complex(nm.mesh, {}, 0, r.particles.seeds, r.particles.stop_vertex);
    std::vector<index_t> length;
    BOOST_TEST_REQUIRE(internal::whole_tracks_of_graph(t, r.particles, whole, pf.graph, length), nm.name);
    const Motorcycle_graph g = internal::whole_tracks_graph(nm.mesh, r.particles, whole, length);
    BOOST_TEST((g.edge_on_graph == pf.graph.edge_on_graph), nm.name);
    BOOST_TEST(global_path_cost(g, t, pf.theta) == pf_cost, boost::test_tools::tolerance(1e-9));
    // The thesis' enumeration stays available.
    Cut_and_merge_options none;
    none.seed.seed = Enumeration_seed::none;
    const Cut_and_merge_partition n = partition_cut_and_merge(nm.mesh, none);
    BOOST_TEST(!n.seeded);
    BOOST_TEST(n.particles.seeds.size() <= r.particles.seeds.size());
  }
}

BOOST_AUTO_TEST_CASE(seeded_enumeration_is_never_above_pf_on_real_meshes) {
  // Default limits, χ = 20: converged without fallback, G_W(enum) ≤ G_W(pf) + 1e-6, no
  // enumeration cut short by the bound 2^(χ+2). (neptune: in the CLI runs of the note.)
  // Also χ = 40 (issue 18): 3holes' one sub-mesh (87 separatrices, U = 29.9) used to
  // spend max_graphs = 10^9 graphs unseeded in PMG and fall back; PMG/CMG now leave an
  // enumeration whose graphs could pass half of max_graphs to the descent.
  std::size_t better = 0;
  for (const auto& rm : quadpart_test::real_meshes()) {
    if (rm.file == "neptune.obj") continue;
    const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
    const Motorcycle_graph pf = partition_path_flipping(m).graph;
    for (double chi : {20.0, 40.0}) {
      Cut_and_merge_options o;
      o.cut.chi = chi;
      const Cut_and_merge_partition r = partition_cut_and_merge(m, o);
      BOOST_TEST_REQUIRE(r.converged, rm.file << ": " << r.reason);
      BOOST_TEST(r.fallback.empty());
      BOOST_TEST(r.layout.checks.all(), rm.file);
      BOOST_TEST(r.global_cost <= r.pf_cost + 1e-6, rm.file);
      BOOST_TEST(r.merge.most_graphs < r.merge.graph_bound, rm.file);
      if (chi == 20.0 && r.global_cost < r.pf_cost - 1e-6) ++better;
      BOOST_TEST(r.equals_pf == (r.graph.edge_on_graph == pf.edge_on_graph), rm.file);
      BOOST_TEST_MESSAGE(rm.file << " chi=" << chi << ": G_W(enum) " << r.global_cost << ", G_W(pf) " << r.pf_cost << (r.equals_pf ? " (pf's graph)" : "")
                                 << ", CMG " << (r.merge.cmg_settled ? "settled" : r.merge.cmg_message) << ", descent steps "
                                 << r.merge.descent_moves << ", most graphs " << r.merge.most_graphs << ", t_enum " << r.t_enum_ms << " ms");
    }
  }
  BOOST_TEST(better >= 5u);  // 7 of 13 at the time of writing
}

// The smallest creased voxel union found whose PMG/CMG union passes A1–A4 on the whole
// mesh and yet is no valid layout (seed 641, p = 0.5: 352 faces, two components, no free
// particle): A1–A4 are local, and a band around a tunnel crossed by a single track makes
// one patch glued to itself along it. That union once displaced the valid pf seed (it
// has the lower G_W) and the merge then failed at the end (pf fallback). Now CMG counts
// as unsettled there, the descent starts from the seed: no fallback, a valid layout, and
// G_W within pf's. Without the seed (the thesis alone) the merge has nothing valid and
// still falls back, saying why.
BOOST_AUTO_TEST_CASE(voxel_band_crossed_by_one_track_is_no_settled_union) {
  const Creased_soup c = make_random_creased_voxel_union(641, 4, 2, 3, 0.5);
  BOOST_TEST_REQUIRE(c.soup.polygons.size() == 352u);
  const Quad_mesh m = make_quad_mesh(c.soup);
  for (double chi : {12.0, 20.0}) {
    Cut_and_merge_options o;
    o.cut.chi = chi;
    const Cut_and_merge_partition r = partition_cut_and_merge(m, o);
    BOOST_TEST_CONTEXT("chi " << chi) {
      BOOST_TEST(r.converged);
      BOOST_TEST(r.fallback.empty(), r.reason);
      BOOST_TEST(!r.merge.cmg_settled);
      BOOST_TEST(r.merge.cmg_message == "the merged tracks are not a valid patch layout");
      BOOST_TEST(r.merge.started_from_seed);
      BOOST_TEST(r.merge.whole_validity.valid());
      BOOST_TEST(r.merge.layout_valid);
      BOOST_TEST(compute_patch_layout(m, r.merge.graph).checks.all());
      BOOST_TEST(r.layout.checks.all());
      BOOST_TEST(r.global_cost <= r.pf_cost + 1e-6);
    }
    o.seed.seed = Enumeration_seed::none;
    const Cut_and_merge_partition thesis = partition_cut_and_merge(m, o);
    BOOST_TEST(!thesis.converged);
    BOOST_TEST(thesis.fallback == "pf");
    BOOST_TEST(thesis.reason == "invalid_whole_graph: the merged tracks are not a valid patch layout");
    BOOST_TEST(thesis.layout.checks.all());
  }
}

BOOST_AUTO_TEST_CASE(random_voxel_unions_stay_within_chi) {
  // 50 seeded voxel unions (random boxes with holes, tunnels and removed faces; each
  // interior edge a sharp crease with probability 0.3, then two creased Catmull–Clark
  // steps: mesh/creased_catmull_clark.h), kept when they have 500–1,500 faces: χ = 12 here
  // for time (the bound is 2^14 graphs per enumeration). No enumeration beyond the
  // bound, a valid layout, never above pf, no fallback (seeds 20 and 29 fell back before
  // the union's layout was checked: voxel_band_crossed_by_one_track_is_no_settled_union).
  const double chi = 12;
  double slowest = 0;
  std::string slowest_name;
  std::size_t meshes = 0, capped = 0, fallbacks = 0, creased = 0;
  for (std::uint32_t seed = 1; meshes < 50 && seed < 400; ++seed) {
    const Creased_soup c = make_random_creased_voxel_union(seed, 4, 2, 3, 0.3);
    const Polygon_soup& soup = c.soup;
    if (soup.polygons.size() < 500 || soup.polygons.size() > 1500) continue;
    ++meshes;
    creased += !c.creases.empty();
    const Quad_mesh m = make_quad_mesh(soup);
    Cut_and_merge_options o;
    o.cut.chi = chi;
    const Cut_and_merge_partition r = partition_cut_and_merge(m, o);
    const std::string name = "voxel seed " + std::to_string(seed) + " (" + std::to_string(soup.polygons.size()) + " faces)";
    BOOST_TEST(r.converged == r.fallback.empty(), name << ": " << r.reason);
    fallbacks += !r.fallback.empty();
    BOOST_TEST(r.layout.checks.all(), name);
    BOOST_TEST(r.merge.graph_bound == std::uint64_t(1) << 14);
    BOOST_TEST(r.merge.most_graphs <= r.merge.graph_bound, name);
    for (const Sub_mesh_enumeration& e : r.merge.enumerations) BOOST_TEST(e.graphs <= r.merge.graph_bound, name);
    capped += r.merge.most_graphs == r.merge.graph_bound;
    BOOST_TEST(r.global_cost <= r.pf_cost + 1e-6, name);
    const double t = r.t_cut_ms + r.t_enum_ms;
    if (t > slowest) slowest = t, slowest_name = name;
  }
  BOOST_TEST(meshes == 50u);
  BOOST_TEST(creased == meshes);
  BOOST_TEST(fallbacks == 0u);
  BOOST_TEST_MESSAGE("random creased voxel unions: slowest cut + merge " << slowest << " ms (" << slowest_name << "), "
                                                                          << capped << " with an enumeration stopped at the bound, "
                                                                          << fallbacks << " pf fallbacks");
}

// Creased Catmull–Clark keeps a crease sharp: on a box whose 12 edges are creases, two
// steps leave the dihedral angle along them at 90° (smooth Catmull–Clark rounds them);
// counts follow F' = 4F, V' = V + E + F.
BOOST_AUTO_TEST_CASE(creased_catmull_clark_keeps_creases_sharp) {
  Creased_soup box;
  box.soup = make_subdivided_box(1);
  for (const auto& p : box.soup.polygons)
    for (std::size_t k = 0; k < 4; ++k) {
      const index_t a = p[k], b = p[(k + 1) % 4];
      box.creases.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(box.creases.begin(), box.creases.end());
  box.creases.erase(std::unique(box.creases.begin(), box.creases.end()), box.creases.end());
  BOOST_TEST_REQUIRE(box.creases.size() == 12u);
  const Creased_soup r = catmull_clark_with_creases(box, 2);
  BOOST_TEST(r.soup.polygons.size() == 96u);
  BOOST_TEST(r.soup.points.size() == 98u);
  BOOST_TEST(r.creases.size() == 48u);
  // Every point stays on the cube's surface (all edges sharp: each face subdivides flat).
  for (const Vec3& p : r.soup.points) {
    const double far = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});  // the box is [-1/2, 1/2]³
    BOOST_TEST(far == 0.5, boost::test_tools::tolerance(1e-12));
  }
  BOOST_CHECK_THROW(catmull_clark_with_creases(box, -1), Invalid_parameter);
  Creased_soup bad = box;
  bad.creases.push_back({0, 6});  // a diagonal: no edge
  BOOST_CHECK_THROW(catmull_clark_with_creases(bad, 1), Invalid_parameter);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
