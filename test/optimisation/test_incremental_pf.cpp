// The incremental machinery of the pf pipeline (issue 4: "evaluate the cost change of a
// PF operation incrementally, not by recomputing G_W") against full recomputation:
// the local layout check against compute_patch_layout, the editor's incremental counts
// against a graph rebuilt from its paths, the PF result cache against fresh
// evaluations, and the incremental searches against the full ones (same graph, same
// G_W, bit for bit) on every real mesh and on generated ones.
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/optimisation/internal/local_layout_check.h>
#include <quadpart/partition_path_flipping.h>

#include "common/mesh_types.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace quadpart;

namespace {

// An open tube: nu quads around, nv along; no extraordinary vertex, two boundary loops,
// so the MCG leaves one annulus patch (compute_patch_layout splits it, thesis 3.3).
Polygon_soup pf_make_tube(int nu, int nv) {
  Polygon_soup s;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu;
      s.points.push_back({std::cos(a), std::sin(a), 0.3 * j});
    }
  auto v = [nu](int i, int j) { return static_cast<index_t>((i % nu) + j * nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) s.polygons.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)});
  return s;
}

struct Pf_named_mesh {
  std::string name;
  Polygon_soup soup;
};

std::vector<Pf_named_mesh> pf_generated_meshes() {
  std::vector<Pf_named_mesh> g;
  g.push_back({"box k=6", make_subdivided_box(6)});
  g.push_back({"l_shape cc2", make_l_shape(2)});
  g.push_back({"stair cc2", make_stair(2)});
  g.push_back({"voxel_cross cc1", make_voxel_cross(1)});
  g.push_back({"voxel_ring cc2", make_voxel_ring(2)});
  g.push_back({"two_boxes k=5", make_two_boxes(5)});
  g.push_back({"tube 24x10", pf_make_tube(24, 10)});
  g.push_back({"open grid 9x7", make_open_grid(9, 7)});
  return g;
}

std::vector<Pf_named_mesh> all_meshes() {
  std::vector<Pf_named_mesh> all;
  for (const auto& rm : quadpart_test::real_meshes()) all.push_back({rm.file, quadpart_test::read_real_mesh(rm.file)});
  for (auto& g : pf_generated_meshes()) all.push_back(std::move(g));
  return all;
}

// Two graphs are the same: every path record, and the per-edge arrays.
void check_same_graph(const Motorcycle_graph& a, const Motorcycle_graph& b) {
  BOOST_TEST_REQUIRE(a.paths.size() == b.paths.size());
  for (std::size_t p = 0; p < a.paths.size(); ++p) {
    const Motorcycle_path &x = a.paths[p], &y = b.paths[p];
    BOOST_TEST((x.kind == y.kind), "path " << p);
    BOOST_TEST(x.seed_halfedge == y.seed_halfedge, "path " << p);
    BOOST_TEST(x.parent == y.parent, "path " << p);
    BOOST_TEST(x.vertices == y.vertices, "path " << p);
    BOOST_TEST(x.halfedges == y.halfedges, "path " << p);
    BOOST_TEST((x.end == y.end), "path " << p);
    BOOST_TEST(x.blocking_path == y.blocking_path, "path " << p);
    BOOST_TEST(x.mid_edge_halfedge == y.mid_edge_halfedge, "path " << p);
    BOOST_TEST(x.end_time == y.end_time, "path " << p);
  }
  BOOST_TEST(a.edge_on_graph == b.edge_on_graph);
  BOOST_TEST(a.edge_path == b.edge_path);
}

// The SC graph with feature curves of the pf pipeline's first stage (the input of PF).
Motorcycle_graph sc_with_curves(const Quad_mesh& m, const std::vector<double>& theta, const Speed_control& sc) {
  Tracing_options to;
  integrate_feature_curves(m.topology, extract_feature_curves(m.topology, theta), to);
  Motorcycle_graph g = trace_motorcycle_graph(m, to, sc);
  if (!compute_patch_layout(m, g).checks.all()) g = trace_motorcycle_graph(m, {}, sc);
  return g;
}

} // namespace

BOOST_AUTO_TEST_SUITE(optimisation)

// Incremental greedy and random PF and flat-path removal give bit for bit the graph and
// G_W of the full recomputation (every operation re-traced every round, every layout
// checked on the whole mesh); the incremental runs trace fewer operations.
BOOST_AUTO_TEST_CASE(incremental_searches_equal_full_recomputation) {
  std::size_t flips = 0, removals = 0;
  for (const Pf_named_mesh& nm : all_meshes()) {
    if (nm.name == "neptune.obj") continue; // the full recomputation takes ~10 s there; see the pipeline test
    BOOST_TEST_CONTEXT(nm.name) {
      Quad_mesh m = make_quad_mesh(nm.soup);
      auto theta = dihedral_angles(m);
      Speed_control sc(theta);
      Motorcycle_graph g = sc_with_curves(m, theta, sc);
      for (Pf_search search : {Pf_search::greedy, Pf_search::random}) {
        Path_flipping_options inc, full;
        inc.search = full.search = search;
        inc.seed = full.seed = 3;
        full.incremental = false;
        const Path_flipping_result a = flip_paths(m, theta, sc, g, inc);
        const Path_flipping_result b = flip_paths(m, theta, sc, g, full);
        check_same_graph(a.graph, b.graph);
        BOOST_TEST(a.final_cost == b.final_cost);
        BOOST_TEST(a.operations == b.operations);
        BOOST_TEST(a.rejected_invalid == b.rejected_invalid);
        BOOST_TEST(a.evaluated <= b.evaluated);
        BOOST_TEST(std::abs(a.final_cost - global_path_cost(a.graph, m.topology, theta)) < 1e-6);
        flips += a.operations;
        if (search == Pf_search::greedy) {
          Flat_path_removal_options fi, ff;
          ff.incremental = false;
          const Flat_path_removal_result x = remove_flat_paths(m, theta, sc, a.graph, fi);
          const Flat_path_removal_result y = remove_flat_paths(m, theta, sc, a.graph, ff);
          check_same_graph(x.graph, y.graph);
          BOOST_TEST(x.final_cost == y.final_cost);
          BOOST_TEST(x.removed == y.removed);
          BOOST_TEST(x.refused == y.refused);
          BOOST_TEST(compute_patch_layout(m, x.graph).checks.all());
          removals += x.removed;
        }
      }
    }
  }
  BOOST_TEST(flips > 0u);
  BOOST_TEST(removals > 0u);
}

// The editor's incremental state after every applied edit equals the state rebuilt from
// its paths: per-edge flags, G_W, the predicted flag changes of the edit; the graph it
// returns is what erasing the removed paths one by one gives.
BOOST_AUTO_TEST_CASE(editor_counts_equal_a_rebuild) {
  std::size_t edits = 0;
  for (const char* file : {"fandisk_pmp.off", "drillhole.off", "botijo_miq.obj", "halftunnel.off"}) {
    BOOST_TEST_CONTEXT(file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
      const Quad_topology& t = m.topology;
      auto theta = dihedral_angles(m);
      Speed_control sc(theta);
      Motorcycle_graph g = trace_motorcycle_graph(m, {}, sc);
      internal::Path_set_editor<Speed_control> ed(m, theta, sc, g, {}, Right_hand_rule::from_right_continues);
      for (int step = 0; step < 40; ++step) {
        // Alternate PF operations and removals; apply the first with a valid layout.
        bool applied = false;
        std::vector<internal::Edit_result> tries;
        if (step % 2 == 0) {
          for (const Pf_operation& op : internal::pf_operations(ed)) {
            internal::Edit_result r;
            if (internal::evaluate_pf(ed, op, r)) tries.push_back(r);
            if (tries.size() > 20) break;
          }
        } else {
          for (index_t p = 0; p < static_cast<index_t>(ed.paths().size()) && tries.size() < 20; ++p)
            if (!ed.removed(p) && ed.paths()[p].kind != Seed_kind::fixed) tries.push_back(ed.evaluate({p, 0, true}));
        }
        for (const internal::Edit_result& r : tries) {
          const std::vector<std::uint8_t> after = ed.edge_flags_after(r);
          if (!compute_patch_layout(m, after).checks.all()) continue;
          std::vector<internal::Edge_change> predicted = ed.changes(r);
          const index_t removed_id = r.edit.remove ? r.edit.path : null_index;
          std::vector<internal::Edge_change> done = ed.apply(r);
          auto by_edge = [](const internal::Edge_change& a, const internal::Edge_change& b) { return a.edge < b.edge; };
          std::sort(predicted.begin(), predicted.end(), by_edge);
          std::sort(done.begin(), done.end(), by_edge);
          BOOST_TEST_REQUIRE(predicted.size() == done.size());
          for (std::size_t i = 0; i < done.size(); ++i) {
            BOOST_TEST(predicted[i].edge == done[i].edge);
            BOOST_TEST(predicted[i].on_graph == done[i].on_graph);
          }
          const Motorcycle_graph now = ed.graph();
          BOOST_TEST(ed.edge_flags() == after);
          BOOST_TEST(now.edge_on_graph == after);
          BOOST_TEST(std::abs(ed.global_cost() - global_path_cost(now, t, theta)) < 1e-9);
          // The live paths in id order, pointers to removed paths cleared.
          std::vector<index_t> alive, new_id(ed.paths().size(), null_index);
          for (index_t p = 0; p < static_cast<index_t>(ed.paths().size()); ++p)
            if (!ed.removed(p)) {
              new_id[p] = static_cast<index_t>(alive.size());
              alive.push_back(p);
            }
          BOOST_TEST_REQUIRE(now.paths.size() == alive.size());
          for (std::size_t i = 0; i < alive.size(); ++i) {
            const Motorcycle_path& w = ed.paths()[alive[i]];
            BOOST_TEST(now.paths[i].seed_halfedge == w.seed_halfedge);
            BOOST_TEST(now.paths[i].halfedges == w.halfedges);
            for (auto q : {std::make_pair(now.paths[i].blocking_path, w.blocking_path),
                           std::make_pair(now.paths[i].parent, w.parent)})
              BOOST_TEST(q.first == (q.second == null_index ? null_index : new_id[q.second]));
          }
          ++edits;
          applied = true;
          break;
        }
        if (!applied && step % 2 == 1) break;
      }
    }
  }
  BOOST_TEST(edits > 10u);
}

// A cached PF result is what a fresh evaluation gives, after every applied operation
// of a greedy search (the read sets of internal/path_set_editor.h are complete).
BOOST_AUTO_TEST_CASE(pf_cache_entries_equal_fresh_evaluations) {
  std::size_t reused = 0;
  for (const char* file : {"fandisk_pmp.off", "drillhole.off", "botijo_miq.obj", "bunny_qex.obj", "joint.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
      auto theta = dihedral_angles(m);
      Speed_control sc(theta);
      Motorcycle_graph g = sc_with_curves(m, theta, sc);
      internal::Path_set_editor<Speed_control> ed(m, theta, sc, g, {}, Right_hand_rule::from_right_continues);
      internal::Pf_cache cache(m.topology.num_vertices());
      std::vector<index_t> reads, changed, touched;
      for (int round = 0; round < 30; ++round) {
        std::vector<std::pair<double, Pf_operation>> lowering;
        for (const Pf_operation& op : internal::pf_operations(ed)) {
          internal::Edit_result r;
          reads.clear();
          const bool changes = internal::evaluate_pf(ed, op, r, &reads);
          if (const internal::Pf_cache::Entry* c = cache.find(op)) {
            BOOST_TEST(c->changes == changes, "path " << op.path << " k " << op.k);
            BOOST_TEST(c->delta == r.delta, "path " << op.path << " k " << op.k);
            ++reused;
          } else {
            cache.store(op, changes, r.delta, reads);
          }
          if (changes && r.delta < -1e-9) lowering.push_back({r.delta, op});
        }
        bool applied = false;
        std::sort(lowering.begin(), lowering.end(), [](const auto& a, const auto& b) {
          return a.first != b.first ? a.first < b.first : std::make_pair(a.second.path, a.second.k) < std::make_pair(b.second.path, b.second.k);
        });
        for (const auto& c : lowering) {
          internal::Edit_result r;
          internal::evaluate_pf(ed, c.second, r);
          if (!compute_patch_layout(m, ed.edge_flags_after(r)).checks.all()) continue;
          changed.clear();
          touched.assign(1, r.edit.path);
          for (const auto& x : r.extensions) touched.push_back(x.path);
          ed.apply(r, &changed);
          cache.invalidate(changed, touched);
          applied = true;
          break;
        }
        if (!applied) break;
      }
    }
  }
  BOOST_TEST(reused > 100u);
}

// The local layout check answers as compute_patch_layout does, for random edits (lines
// of edges switched on or off) on generated meshes, annuli included (the tube, where the
// full check must decide), and for every PF operation and removal on the real meshes.
BOOST_AUTO_TEST_CASE(local_layout_check_equals_the_full_check) {
  std::size_t compared = 0, valid = 0, invalid = 0, full = 0;
  std::mt19937 rng(11);
  for (const Pf_named_mesh& nm : pf_generated_meshes()) {
    BOOST_TEST_CONTEXT(nm.name) {
      Quad_mesh m = make_quad_mesh(nm.soup);
      const Quad_topology& t = m.topology;
      Motorcycle_graph g = trace_motorcycle_graph(m);
      std::vector<std::uint8_t> flags = g.edge_on_graph;
      internal::Local_layout_check check(m, flags);
      for (int step = 0; step < 300; ++step) {
        // A straight line of up to 6 interior edges from a random halfedge, all set to one value.
        index_t h = static_cast<index_t>(rng() % t.num_halfedges());
        const std::uint8_t value = rng() % 2;
        std::vector<internal::Edge_change> ch;
        std::vector<std::uint8_t> after = flags;
        for (int k = 0; k < 1 + int(rng() % 6) && h != null_index; ++k, h = t.straight(h)) {
          const index_t e = t.edge(h);
          if (t.is_boundary_edge(e) || after[e] == value) break;
          bool seen = false;
          for (const auto& c : ch) seen = seen || c.edge == e;
          if (seen) break;
          after[e] = value;
          ch.push_back({e, value});
        }
        if (ch.empty()) continue;
        const bool expected = compute_patch_layout(m, after).checks.all();
        const std::size_t full_before = check.full_checks();
        BOOST_TEST(check.valid_after(ch, [&] { return after; }) == expected, "step " << step);
        full += check.full_checks() - full_before;
        ++compared;
        if (expected) {
          ++valid;
          check.accept(ch);
          flags = after;
        } else {
          ++invalid;
        }
      }
    }
  }
  for (const char* file : {"fandisk_pmp.off", "halftunnel.off", "botijo_miq.obj", "3holes.obj"}) {
    BOOST_TEST_CONTEXT(file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
      auto theta = dihedral_angles(m);
      Speed_control sc(theta);
      Motorcycle_graph g = trace_motorcycle_graph(m, {}, sc);
      internal::Path_set_editor<Speed_control> ed(m, theta, sc, g, {}, Right_hand_rule::from_right_continues);
      internal::Local_layout_check check(m, ed.edge_flags());
      std::vector<internal::Edit_result> edits;
      for (const Pf_operation& op : internal::pf_operations(ed)) {
        internal::Edit_result r;
        internal::evaluate_pf(ed, op, r);
        edits.push_back(r);
      }
      for (index_t p = 0; p < static_cast<index_t>(ed.paths().size()); ++p) edits.push_back(ed.evaluate({p, 0, true}));
      for (const internal::Edit_result& r : edits) {
        const std::vector<std::uint8_t> after = ed.edge_flags_after(r);
        const bool expected = compute_patch_layout(m, after).checks.all();
        BOOST_TEST(check.valid_after(ed.changes(r), [&] { return after; }) == expected);
        ++compared;
        (expected ? valid : invalid) += 1;
      }
    }
  }
  BOOST_TEST_MESSAGE("local layout check: " << compared << " edits, " << valid << " valid, " << invalid
                                            << " invalid, " << full << " decided by the full check");
  BOOST_TEST(valid > 50u);
  BOOST_TEST(invalid > 50u);
  BOOST_TEST(full > 0u); // the annulus fallback was exercised
}

BOOST_AUTO_TEST_SUITE_END()
