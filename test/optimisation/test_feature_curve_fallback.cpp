// Tracing with feature curves and the fallback that drops curves whose integration gives
// an invalid layout (optimisation/trace_with_feature_curves.h; thesis 4.2.2.3, 4.2.3).
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/optimisation/trace_with_feature_curves.h>
#include <quadpart/partition_path_flipping.h>

#include "common/mesh_types.h"
#include "layout/independent_checks.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

// The box [-0.5, 0.5]² × [-1.5, 1.5], 4 × 4 × 12 quads per side, without its top face:
// four extraordinary corners (valence 3) at the bottom, one boundary loop at the top
// (its corners are regular boundary vertices of valence 3). Wall levels are z = -1.5 + j/4.
Polygon_soup open_box() {
  const Polygon_soup box = make_subdivided_box(4, 4, 12, {1, 1, 3});
  Polygon_soup s;
  std::vector<index_t> id(box.points.size(), null_index);
  for (const auto& f : box.polygons) {
    bool top = true;
    for (index_t v : f) top = top && std::abs(box.points[v].z - 1.5) < 1e-9;
    if (top) continue;
    std::vector<index_t> g;
    for (index_t v : f) {
      if (id[v] == null_index) {
        id[v] = static_cast<index_t>(s.points.size());
        s.points.push_back(box.points[v]);
      }
      g.push_back(id[v]);
    }
    s.polygons.push_back(g);
  }
  return s;
}

index_t vertex_at(const Polygon_soup& s, Vec3 p) {
  for (std::size_t v = 0; v < s.points.size(); ++v)
    if (norm(s.points[v] - p) < 1e-9) return static_cast<index_t>(v);
  BOOST_FAIL("no vertex at " << p.x << " " << p.y << " " << p.z);
  return null_index;
}

// The straight grid line of `edges` edges starting at a → b (a closed curve when it comes
// back to a).
Feature_curve grid_line(const Quad_topology& t, const Polygon_soup& s, Vec3 a, Vec3 b, int edges) {
  const index_t u = vertex_at(s, a), w = vertex_at(s, b);
  index_t h = null_index, o = t.vertex_halfedge(u);
  for (int k = 0; k < t.valence(u); ++k, o = t.rotate_ccw(o))
    if (t.target(o) == w) h = o;
  BOOST_REQUIRE(h != null_index);
  Feature_curve c;
  c.vertices.push_back(u);
  for (int i = 0; i < edges; ++i) {
    BOOST_REQUIRE(h != null_index);
    c.halfedges.push_back(h);
    c.vertices.push_back(t.target(h));
    h = t.straight(h);
  }
  c.type = internal::classify(t, c, c.vertices.back() == c.vertices.front());
  return c;
}

void check_independent(const Quad_mesh& m, const Patch_layout& L) {
  BOOST_TEST(L.checks.all());
  for (std::size_t p = 0; p < L.patches.size(); ++p) {
    auto d = quadpart_test::independent_disk_shape(m.topology, L.patches[p].faces, L.edge_is_patch_boundary);
    BOOST_TEST(d.ok, "patch " << p << ": " << d.why);
    if (!d.ok) break;
  }
}

bool valid_with(const Quad_mesh& m, const std::vector<Feature_curve>& cs, const Speed_control& sc) {
  Tracing_options o;
  integrate_feature_curves(m.topology, cs, o);
  return compute_patch_layout(m, trace_motorcycle_graph(m, o, sc)).checks.all();
}

// The result keeps exactly the curves not in `dropped`, in input order, all on the graph.
void check_partition_of_curves(const Quad_mesh& m, const std::vector<Feature_curve>& input,
                               const Feature_curve_tracing& r) {
  BOOST_TEST(r.curves.size() + r.dropped.size() == input.size());
  std::size_t k = 0, d = 0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    if (d < r.dropped.size() && r.dropped[d] == i) {
      ++d;
      continue;
    }
    BOOST_REQUIRE(k < r.curves.size());
    BOOST_TEST(r.curves[k].halfedges == input[i].halfedges);
    for (index_t h : r.curves[k].halfedges) BOOST_TEST(r.graph.edge_on_graph[m.topology.edge(h)] == 1);
    ++k;
  }
  BOOST_TEST(d == r.dropped.size());
}

const Feature_curve_fallback all_fallbacks[] = {Feature_curve_fallback::localised, Feature_curve_fallback::bisection,
                                                Feature_curve_fallback::one_by_one};

} // namespace

BOOST_AUTO_TEST_SUITE(optimisation)
BOOST_AUTO_TEST_SUITE(feature_curve_fallback)

// A ring closes off the band between itself and the top rim; the only path across that
// band is the one of a type-3 curve there, so the band is an annulus cut once (its grid
// wraps onto itself): no structured disk. Without the ring the curves give a valid
// layout, and so does the ring alone. Every fallback drops the ring and keeps the others.
BOOST_AUTO_TEST_CASE(a_ring_closing_an_annulus_is_dropped) {
  const Polygon_soup s = open_box();
  const Quad_mesh m = make_quad_mesh(s);
  const Quad_topology& t = m.topology;
  index_t evs = 0;
  for (index_t v = 0; v < t.num_vertices(); ++v) evs += t.is_extraordinary(v) ? 1 : 0;
  BOOST_TEST(evs == 4); // the bottom corners only
  const Speed_control sc(dihedral_angles(m));
  const Feature_curve upper = grid_line(t, s, {0.5, 0, 0.75}, {0.5, 0, 1.0}, 2);   // levels 9–11, wall x = 0.5
  const Feature_curve lower = grid_line(t, s, {0, 0.5, -1.0}, {0, 0.5, -0.75}, 3); // levels 2–5, wall y = 0.5
  const Feature_curve ring = grid_line(t, s, {0.5, 0, 0.5}, {0.5, 0.25, 0.5}, 16); // level 8
  BOOST_TEST((upper.type == Feature_curve_type::type3));
  BOOST_TEST((ring.type == Feature_curve_type::closed));
  const std::vector<Feature_curve> curves = {upper, lower, ring};
  BOOST_TEST(!valid_with(m, curves, sc));
  BOOST_TEST(valid_with(m, {upper, lower}, sc));
  BOOST_TEST(valid_with(m, {ring}, sc));
  BOOST_TEST(valid_with(m, {}, sc));

  for (Feature_curve_fallback fb : all_fallbacks) {
    BOOST_TEST_CONTEXT("fallback " << int(fb)) {
      Feature_curve_tracing_options fo;
      fo.fallback = fb;
      const Feature_curve_tracing r = trace_with_feature_curves(m, curves, {}, sc, fo);
      check_independent(m, compute_patch_layout(m, r.graph));
      BOOST_TEST(r.dropped == std::vector<std::size_t>{2});
      check_partition_of_curves(m, curves, r);
      BOOST_TEST(r.tracings > 1u);
      // Deterministic.
      const Feature_curve_tracing again = trace_with_feature_curves(m, curves, {}, sc, fo);
      BOOST_TEST(again.graph.edge_on_graph == r.graph.edge_on_graph);
      BOOST_TEST(again.dropped == r.dropped);
      if (fb == Feature_curve_fallback::localised) BOOST_TEST(r.tracings == 2u); // one round
      if (fb == Feature_curve_fallback::one_by_one) BOOST_TEST(r.tracings == curves.size() + 1);
    }
  }
}

// The common case: a valid first tracing is the only one, and it is the tracer's own
// result for the integrated curves.
BOOST_AUTO_TEST_CASE(valid_curves_cost_one_tracing) {
  const Polygon_soup s = open_box();
  const Quad_mesh m = make_quad_mesh(s);
  const Quad_topology& t = m.topology;
  const Speed_control sc(dihedral_angles(m));
  const std::vector<Feature_curve> curves = {grid_line(t, s, {0.5, 0, 0.75}, {0.5, 0, 1.0}, 2),
                                             grid_line(t, s, {0, 0.5, -1.0}, {0, 0.5, -0.75}, 3)};
  Tracing_options o;
  integrate_feature_curves(t, curves, o);
  const Motorcycle_graph direct = trace_motorcycle_graph(m, o, sc);
  for (Feature_curve_fallback fb : all_fallbacks) {
    Feature_curve_tracing_options fo;
    fo.fallback = fb;
    const Feature_curve_tracing r = trace_with_feature_curves(m, curves, {}, sc, fo);
    BOOST_TEST(r.tracings == 1u);
    BOOST_TEST(r.dropped.empty());
    BOOST_TEST(r.graph.edge_on_graph == direct.edge_on_graph);
    BOOST_TEST(r.graph.num_paths() == direct.num_paths());
    check_partition_of_curves(m, curves, r);
  }
}

// Localisation that does not settle the failure within its rounds gives the bisection's
// result (here with no round at all).
BOOST_AUTO_TEST_CASE(localised_without_rounds_is_bisection) {
  const Polygon_soup s = open_box();
  const Quad_mesh m = make_quad_mesh(s);
  const Quad_topology& t = m.topology;
  const Speed_control sc(dihedral_angles(m));
  const std::vector<Feature_curve> curves = {grid_line(t, s, {0.5, 0, 0.5}, {0.5, 0.25, 0.5}, 16),
                                             grid_line(t, s, {0, 0.5, -1.0}, {0, 0.5, -0.75}, 3),
                                             grid_line(t, s, {0.5, 0, 0.75}, {0.5, 0, 1.0}, 2)};
  Feature_curve_tracing_options fo;
  fo.fallback = Feature_curve_fallback::bisection;
  const Feature_curve_tracing b = trace_with_feature_curves(m, curves, {}, sc, fo);
  fo.fallback = Feature_curve_fallback::localised;
  fo.max_localised_rounds = 0;
  const Feature_curve_tracing l = trace_with_feature_curves(m, curves, {}, sc, fo);
  // Ring first this time: the type-3 curve in the band above it is the one that fails.
  BOOST_TEST(b.dropped == std::vector<std::size_t>{2});
  BOOST_TEST(l.dropped == b.dropped);
  BOOST_TEST(l.graph.edge_on_graph == b.graph.edge_on_graph);
  BOOST_TEST(l.tracings == b.tracings);
  check_independent(m, compute_patch_layout(m, l.graph));
}

// On the real meshes, untagged curves (thesis 4.2.3) close off non-disk regions on some
// meshes (olympic, neptune); every fallback repairs them, and the localised one needs
// no more tracings than the one-by-one reference.
BOOST_AUTO_TEST_CASE(fallbacks_on_untagged_real_curves) {
  std::size_t repaired = 0;
  for (const auto& rm : quadpart_test::real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
      const auto theta = dihedral_angles(m);
      const Speed_control sc(theta);
      Feature_curve_parameters fp;
      fp.tag_neighbours = false;
      const std::vector<Feature_curve> curves = extract_feature_curves(m.topology, theta, fp);
      if (curves.empty() || valid_with(m, curves, sc)) continue;
      ++repaired;
      std::size_t tracings[3] = {0, 0, 0};
      for (Feature_curve_fallback fb : all_fallbacks) {
        BOOST_TEST_CONTEXT("fallback " << int(fb)) {
          Feature_curve_tracing_options fo;
          fo.fallback = fb;
          const Feature_curve_tracing r = trace_with_feature_curves(m, curves, {}, sc, fo);
          check_independent(m, compute_patch_layout(m, r.graph));
          BOOST_TEST(!r.dropped.empty());
          BOOST_TEST(r.dropped.size() < curves.size());
          check_partition_of_curves(m, curves, r);
          tracings[int(fb)] = r.tracings;
          BOOST_TEST_MESSAGE(rm.file << " fallback " << int(fb) << ": " << curves.size() << " curves, dropped "
                                     << r.dropped.size() << ", tracings " << r.tracings);
        }
      }
      BOOST_TEST(tracings[int(Feature_curve_fallback::one_by_one)] == curves.size() + 1);
      BOOST_TEST(tracings[int(Feature_curve_fallback::localised)] <= tracings[int(Feature_curve_fallback::one_by_one)]);
    }
  }
  BOOST_TEST(repaired >= 1u); // the fallback is exercised on real data
}

// The pf pipeline with untagged (the default, thesis 4.2.3) and tagged (4.2.2.3) feature
// curves: valid on every real mesh, kept curves on patch boundaries, G_W never rising
// from one stage to the next.
BOOST_AUTO_TEST_CASE(untagged_and_tagged_pf_on_every_real_mesh) {
  BOOST_TEST(!Path_flipping_partition_options().features.curves.tag_neighbours);
  for (const auto& rm : quadpart_test::real_meshes()) {
    const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
    for (bool tag : {false, true}) {
      BOOST_TEST_CONTEXT(rm.file << (tag ? " tagged" : " untagged")) {
        Path_flipping_partition_options o;
        o.features.curves.tag_neighbours = tag;
        const Path_flipping_partition r = partition_path_flipping(m, o);
        check_independent(m, r.layout);
        for (const Feature_curve& c : r.feature_curves)
          for (index_t h : c.halfedges) BOOST_TEST(r.layout.edge_is_patch_boundary[m.topology.edge(h)] == 1);
        BOOST_TEST(r.stages.size() == 3u);
        for (std::size_t k = 1; k < r.stages.size(); ++k)
          BOOST_TEST(r.stages[k].global_cost <= r.stages[k - 1].global_cost + 1e-9);
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
