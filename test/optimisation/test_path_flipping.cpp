// Path flipping pipeline (thesis 4.2; issue 4): feature curves, PF operations and
// searches, flat-path removal, the pf pipeline.
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_path_flipping.h>

#include "common/mesh_types.h"
#include "layout/independent_checks.h"

#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace quadpart;

namespace {

// Splits every quad into four (edge midpoints and face centre): flat faces stay flat.
Polygon_soup subdivide_linear(const Polygon_soup& s, int steps) {
  Polygon_soup cur = s;
  for (int step = 0; step < steps; ++step) {
    Polygon_soup out;
    out.points = cur.points;
    std::map<std::pair<index_t, index_t>, index_t> mid;
    auto midpoint = [&](index_t a, index_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      out.points.push_back((cur.points[a] + cur.points[b]) * 0.5);
      return mid[key] = static_cast<index_t>(out.points.size() - 1);
    };
    for (const auto& f : cur.polygons) {
      Vec3 c = (cur.points[f[0]] + cur.points[f[1]] + cur.points[f[2]] + cur.points[f[3]]) * 0.25;
      out.points.push_back(c);
      const index_t ci = static_cast<index_t>(out.points.size() - 1);
      index_t m[4];
      for (int k = 0; k < 4; ++k) m[k] = midpoint(f[k], f[(k + 1) % 4]);
      for (int k = 0; k < 4; ++k) out.polygons.push_back({f[k], m[k], ci, m[(k + 3) % 4]});
    }
    cur = std::move(out);
  }
  return cur;
}

index_t pf_vertex_at(const Polygon_soup& s, Vec3 p) {
  for (std::size_t v = 0; v < s.points.size(); ++v)
    if (norm(s.points[v] - p) < 1e-9) return static_cast<index_t>(v);
  BOOST_FAIL("no vertex at " << p.x << " " << p.y << " " << p.z);
  return null_index;
}

// Every patch is a structured disk by the test's own check (test/layout/independent_checks.h).
void check_pf_independent(const Quad_mesh& m, const Patch_layout& L) {
  BOOST_TEST(L.checks.all());
  for (std::size_t p = 0; p < L.patches.size(); ++p) {
    auto d = quadpart_test::independent_disk_shape(m.topology, L.patches[p].faces, L.edge_is_patch_boundary);
    BOOST_TEST(d.ok, "patch " << p << ": " << d.why);
    if (!d.ok) break;
  }
}

void check_curves_on_boundaries(const Quad_mesh& m, const Path_flipping_partition& r) {
  for (const Feature_curve& c : r.feature_curves)
    for (index_t h : c.halfedges) BOOST_TEST(r.layout.edge_is_patch_boundary[m.topology.edge(h)] == 1);
}

std::size_t count_type(const std::vector<Feature_curve>& cs, Feature_curve_type ty) {
  std::size_t n = 0;
  for (const auto& c : cs) n += c.type == ty;
  return n;
}

} // namespace

BOOST_AUTO_TEST_SUITE(optimisation)

BOOST_AUTO_TEST_CASE(feature_curves_type1_on_a_box) {
  Quad_mesh m = make_quad_mesh(make_subdivided_box(6));
  auto theta = dihedral_angles(m);
  auto curves = extract_feature_curves(m.topology, theta, {23.0, 3, true});
  BOOST_TEST(curves.size() == 12u); // the twelve cube edges, corner to corner
  BOOST_TEST(count_type(curves, Feature_curve_type::type1) == 12u);
  Path_flipping_partition r = partition_path_flipping(m);
  check_pf_independent(m, r.layout);
  check_curves_on_boundaries(m, r);
  BOOST_TEST(feature_coverage(m.topology, r.theta, r.layout) == 1.0);
}

BOOST_AUTO_TEST_CASE(feature_curve_type2_from_an_extraordinary_vertex) {
  // L-shape, each voxel face a 4x4 grid; a tent ridge from the inner top corner (valence 5)
  // into the top face along y = 1, ending at a regular vertex.
  Polygon_soup s = subdivide_linear(make_l_shape(0), 2);
  for (double x : {0.75, 0.5}) s.points[pf_vertex_at(s, {x, 1, 1})].z += 0.25;
  Quad_mesh m = make_quad_mesh(s);
  BOOST_TEST(m.topology.is_extraordinary(pf_vertex_at(s, {1, 1, 1})));
  Path_flipping_partition_options o;
  o.features.curves.min_length = 2;
  Path_flipping_partition r = partition_path_flipping(m, o);
  BOOST_TEST(count_type(r.feature_curves, Feature_curve_type::type2) >= 1u);
  BOOST_TEST(r.feature_curves_dropped == 0u);
  check_pf_independent(m, r.layout);
  check_curves_on_boundaries(m, r);
}

BOOST_AUTO_TEST_CASE(feature_curve_type3_ridge_through_regular_vertices) {
  // Open 16x16 grid (no extraordinary vertex: one patch for MCG); a tent ridge along the
  // grid line i = 8 for j = 4..12, regular vertices only.
  const int n = 16;
  Polygon_soup s = make_open_grid(n, n);
  for (int j = 4; j <= 12; ++j) s.points[8 + j * (n + 1)].z = 1.0;
  Quad_mesh m = make_quad_mesh(s);
  Path_flipping_partition r = partition_path_flipping(m);
  BOOST_TEST(r.reference_patches == 1u);
  BOOST_TEST(count_type(r.feature_curves, Feature_curve_type::type3) >= 1u);
  for (const auto& c : r.feature_curves) {
    BOOST_TEST(!m.topology.is_extraordinary(c.vertices.front()));
    BOOST_TEST(!m.topology.is_extraordinary(c.vertices.back()));
  }
  check_pf_independent(m, r.layout);
  check_curves_on_boundaries(m, r);
  // The ridge's two outward seeds run to the mesh boundary: two patches.
  BOOST_TEST(r.layout.num_patches() >= 2u);
  for (index_t e = 0; e < m.topology.num_edges(); ++e)
    if (r.theta[e] > 80.0) BOOST_TEST(r.layout.edge_is_patch_boundary[e] == 1);
}

BOOST_AUTO_TEST_CASE(feature_curve_closed_ring_around_a_box) {
  // A ring around the box at mid height pushed outwards: a closed ridge.
  const int k = 8;
  Polygon_soup s = make_subdivided_box(k);
  for (auto& p : s.points)
    if (std::abs(p.z) < 1e-9) { p.x *= 1.2; p.y *= 1.2; }
  Quad_mesh m = make_quad_mesh(s);
  auto theta = dihedral_angles(m);
  auto curves = extract_feature_curves(m.topology, theta, {23.0, 8, true});
  // The ridge, not the two valleys beside it (tagged); the 12 cube edges stay whole.
  BOOST_TEST(count_type(curves, Feature_curve_type::closed) == 1u);
  BOOST_TEST(count_type(curves, Feature_curve_type::type1) == 12u);
  Tracing_options to;
  integrate_feature_curves(m.topology, curves, to);
  Motorcycle_graph g = trace_motorcycle_graph(m, to, Speed_control(theta));
  Patch_layout L = compute_patch_layout(m, g);
  check_pf_independent(m, L);
  for (const auto& c : curves)
    for (index_t h : c.halfedges) BOOST_TEST(L.edge_is_patch_boundary[m.topology.edge(h)] == 1);
  // The whole pipeline keeps every feature edge of the ring on the graph too, with
  // tagging (the default) and without.
  for (bool tag : {true, false}) {
    Path_flipping_partition_options o;
    o.features.curves.tag_neighbours = tag;
    Path_flipping_partition r = partition_path_flipping(m, o);
    check_pf_independent(m, r.layout);
    check_curves_on_boundaries(m, r);
    BOOST_TEST(r.feature_curves_dropped == 0u);
  }
}

// Issue 4's aims on the CAD meshes: feature coverage (θ > 45°) at least MCG's, patch
// count at most twice MCG's; untagged feature curves (thesis 4.2.3, Fig. 4.14
// discussion) reach 0.95 on each, and on drillhole, where a crease runs over two
// parallel edge lines, cover more than the tagged default.
BOOST_AUTO_TEST_CASE(feature_coverage_on_the_cad_meshes) {
  for (const char* file : {"fandisk_pmp.off", "fandisk_qex.obj", "drillhole.off", "joint.obj", "bolt.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
      const Patch_layout mcg = compute_patch_layout(m, trace_motorcycle_graph(m));
      Path_flipping_partition_options ot;
      ot.features.curves.tag_neighbours = true;
      Path_flipping_partition tagged = partition_path_flipping(m, ot);
      Path_flipping_partition_options o;
      o.features.curves.tag_neighbours = false;
      Path_flipping_partition untagged = partition_path_flipping(m, o);
      const double cov_mcg = feature_coverage(m.topology, tagged.theta, mcg);
      const double cov_tagged = feature_coverage(m.topology, tagged.theta, tagged.layout);
      const double cov_untagged = feature_coverage(m.topology, tagged.theta, untagged.layout);
      BOOST_TEST(cov_tagged >= cov_mcg);
      BOOST_TEST(cov_untagged >= cov_tagged);
      BOOST_TEST(cov_untagged >= 0.95);
      BOOST_TEST(tagged.layout.num_patches() <= 2 * mcg.num_patches());
      BOOST_TEST(untagged.layout.num_patches() <= 2 * mcg.num_patches());
      if (std::string(file) == "drillhole.off") BOOST_TEST(cov_untagged > cov_tagged);
    }
  }
}

BOOST_AUTO_TEST_CASE(user_feature_edges_are_integrated) {
  const int n = 12;
  Quad_mesh m = make_quad_mesh(make_open_grid(n, n));
  Path_flipping_partition_options o;
  for (int j = 3; j < 9; ++j) o.features.feature_edges.push_back({5 + j * (n + 1), 5 + (j + 1) * (n + 1)});
  Path_flipping_partition r = partition_path_flipping(m, o);
  BOOST_TEST(r.feature_curves.size() == 1u);
  BOOST_TEST(r.feature_curves[0].from_user);
  check_pf_independent(m, r.layout);
  check_curves_on_boundaries(m, r);
  o.features.feature_edges = {{0, 14}};
  BOOST_CHECK_THROW(partition_path_flipping(m, o), Invalid_parameter);
}

// The incremental re-tracing gives exactly what the tracer gives for the same
// configuration (other paths fixed, released particles as extra seeds).
BOOST_AUTO_TEST_CASE(pf_operation_equals_a_full_retrace) {
  std::size_t compared = 0;
  for (const char* file : {"fandisk_pmp.off", "drillhole.off"}) {
    Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
    const Quad_topology& t = m.topology;
    auto theta = dihedral_angles(m);
    Speed_control sc(theta);
    Motorcycle_graph g = trace_motorcycle_graph(m, {}, sc);
    internal::Path_set_editor<Speed_control> ed(m, theta, sc, g, {}, Right_hand_rule::from_right_continues);
    auto ops = internal::pf_operations(ed);
    BOOST_TEST(!ops.empty());
    for (std::size_t i = 0; i < ops.size(); i += 3) {
      internal::Edit_result r;
      internal::evaluate_pf(ed, ops[i], r);
      // Build the same configuration for the tracer.
      Tracing_options to;
      to.extraordinary_seeds = false;
      std::vector<char> released(g.paths.size(), 0);
      bool from_ev = false;
      for (const auto& x : r.extensions) {
        released[x.path] = 1;
        const auto& p = g.paths[x.path];
        index_t h0 = p.mid_edge_halfedge != null_index ? p.mid_edge_halfedge : t.straight(p.halfedges.back());
        from_ev = from_ev || t.is_extraordinary(t.origin(h0));
      }
      if (from_ev) continue;
      for (index_t p = 0; p < static_cast<index_t>(g.paths.size()); ++p) {
        std::vector<index_t> hs = g.paths[p].halfedges;
        if (p == ops[i].path && ops[i].k < static_cast<index_t>(hs.size())) {
          hs.resize(ops[i].k);
        } else if (!released[p] && g.paths[p].mid_edge_halfedge != null_index) {
          const Motorcycle_path& w = g.paths[ops[i].path];
          const bool partner_of_cut = released[p] || (ops[i].k < static_cast<index_t>(w.halfedges.size()) &&
                                                      w.mid_edge_halfedge != null_index &&
                                                      t.edge(w.mid_edge_halfedge) == t.edge(g.paths[p].mid_edge_halfedge));
          if (!partner_of_cut) hs.push_back(g.paths[p].mid_edge_halfedge);
        }
        if (!hs.empty()) to.fixed_paths.push_back(hs);
      }
      std::map<index_t, index_t> seed_of;
      for (const auto& x : r.extensions) {
        const auto& p = g.paths[x.path];
        index_t h0 = p.mid_edge_halfedge != null_index ? p.mid_edge_halfedge : t.straight(p.halfedges.back());
        to.extra_seeds.push_back(h0);
        seed_of[h0] = x.path;
      }
      Motorcycle_graph full = trace_motorcycle_graph(m, to, sc);
      std::map<index_t, const Motorcycle_path*> traced;
      for (const auto& p : full.paths)
        if (p.kind == Seed_kind::extra_seed) traced[p.seed_halfedge] = &p;
      for (const auto& x : r.extensions) {
        const auto& p = g.paths[x.path];
        index_t h0 = p.mid_edge_halfedge != null_index ? p.mid_edge_halfedge : t.straight(p.halfedges.back());
        BOOST_REQUIRE(traced.count(h0));
        BOOST_TEST(traced[h0]->halfedges == x.halfedges);
        BOOST_TEST(traced[h0]->mid_edge_halfedge == x.mid_edge_halfedge);
        BOOST_TEST((traced[h0]->end == x.end));
        ++compared;
      }
    }
  }
  BOOST_TEST(compared > 0u);
}

BOOST_AUTO_TEST_CASE(greedy_never_raises_cost_and_random_is_reproducible) {
  for (const char* file : {"fandisk_pmp.off", "botijo_miq.obj", "halftunnel.off"}) {
    BOOST_TEST_CONTEXT(file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
      auto theta = dihedral_angles(m);
      Speed_control sc(theta);
      Motorcycle_graph g = trace_motorcycle_graph(m, {}, sc);
      const double before = global_path_cost(g, m.topology, theta);
      // Each single greedy step: bound the search to n operations and check monotony.
      double last = before;
      for (std::size_t n = 1; n <= 4; ++n) {
        Path_flipping_options o;
        o.max_operations = n;
        auto r = flip_paths(m, theta, sc, g, o);
        BOOST_TEST(r.final_cost <= last + 1e-9);
        BOOST_TEST(std::abs(r.final_cost - global_path_cost(r.graph, m.topology, theta)) < 1e-6);
        check_pf_independent(m, compute_patch_layout(m, r.graph));
        last = r.final_cost;
      }
      Path_flipping_options o;
      auto full = flip_paths(m, theta, sc, g, o);
      BOOST_TEST(full.final_cost <= before + 1e-9);
      BOOST_TEST(full.final_cost <= last + 1e-9);
      o.search = Pf_search::random;
      o.seed = 7;
      auto r1 = flip_paths(m, theta, sc, g, o);
      auto r2 = flip_paths(m, theta, sc, g, o);
      BOOST_TEST(r1.final_cost <= before + 1e-9);
      BOOST_TEST(r1.final_cost == r2.final_cost);
      BOOST_TEST(r1.operations == r2.operations);
      BOOST_TEST(r1.graph.edge_on_graph == r2.graph.edge_on_graph);
      check_pf_independent(m, compute_patch_layout(m, r1.graph));
    }
  }
}

BOOST_AUTO_TEST_CASE(pf_pipeline_on_every_real_mesh) {
  for (const auto& rm : quadpart_test::real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
      auto t0 = std::chrono::steady_clock::now();
      Path_flipping_partition r = partition_path_flipping(m);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      check_pf_independent(m, r.layout);
      check_curves_on_boundaries(m, r);
      BOOST_TEST(r.stages.size() == 3u);
      for (std::size_t s = 1; s < r.stages.size(); ++s)
        BOOST_TEST(r.stages[s].global_cost <= r.stages[s - 1].global_cost + 1e-9);
      Motorcycle_graph mcg = trace_motorcycle_graph(m);
      const double cov_mcg = feature_coverage(m.topology, r.theta, compute_patch_layout(m, mcg));
      const double cov_pf = feature_coverage(m.topology, r.theta, r.layout);
      BOOST_TEST_MESSAGE(rm.file << " faces " << m.topology.num_faces() << " mcg G_W " << r.reference_cost << " paths "
                                 << r.reference_paths << " patches " << r.reference_patches << " | "
                                 << r.stages[0].name << " " << r.stages[0].global_cost << "/" << r.stages[0].paths << "/"
                                 << r.stages[0].patches << " | pf " << r.stages[1].global_cost << "/"
                                 << r.stages[1].paths << "/" << r.stages[1].patches << " ops " << r.pf_operations
                                 << " | flat " << r.stages[2].global_cost << "/" << r.stages[2].paths << "/"
                                 << r.stages[2].patches << " removed " << r.removed_paths << " | curves "
                                 << r.feature_curves.size() << " dropped " << r.feature_curves_dropped
                                 << " | coverage45 mcg " << cov_mcg << " pf " << cov_pf << " | ms " << ms
                                 << " (stages " << r.stages[0].milliseconds << " " << r.stages[1].milliseconds << " "
                                 << r.stages[2].milliseconds << ")");
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
