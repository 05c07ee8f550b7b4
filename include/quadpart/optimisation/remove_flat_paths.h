//! \file optimisation/remove_flat_paths.h
//! Removal of flat paths (thesis 4.2.3, "Removal of Flat Paths"): paths whose cost F(W)
//! exceeds η are removed, the highest first. A removal is refused when it would leave
//! two consecutive edges of an extraordinary vertex off the graph ("no two consecutive
//! edges at an extraordinary vertex are removed"); the paths left dangling by it (those
//! whose end vertex was on the removed path) are extended by MCG tracing, as in a PF
//! operation (optimisation/internal/path_set_editor.h); a removal that raises G_W, or
//! that leaves an invalid layout, is undone and the next path is tried
//! (reference/doc/thesis_readings.md, 4.2.3/4.3.4: η is in the units of F(W) and may be negative).
//! Fixed paths (feature curves) are never removed.
#ifndef QUADPART_OPTIMISATION_REMOVE_FLAT_PATHS_H
#define QUADPART_OPTIMISATION_REMOVE_FLAT_PATHS_H

#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/optimisation/internal/local_layout_check.h>
#include <quadpart/optimisation/internal/path_set_editor.h>

#include <algorithm>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace quadpart {

//! Options of `remove_flat_paths` (doc/decisions.md: eta, alpha, epsilon).
struct Flat_path_removal_options {
  Path_cost_parameters cost;
  double eta = 0.1;           //!< η: paths with F(W) > η are candidates
  double tolerance = 1e-9;    //!< a removal may not raise G_W by more than this
  Right_hand_rule right_hand_rule = Right_hand_rule::from_right_continues;
  //! Check each removal's layout around the changed edges (the default,
  //! internal/local_layout_check.h); false checks the whole mesh each time. Both give
  //! the same graph (test/optimisation).
  bool incremental = true;
};

//! Result of `remove_flat_paths`.
struct Flat_path_removal_result {
  Motorcycle_graph graph;
  double initial_cost = 0.0, final_cost = 0.0;
  std::size_t removed = 0;  //!< paths removed
  std::size_t refused = 0;  //!< removals refused (extraordinary vertex, G_W, layout)
};

namespace internal {
//! No two consecutive edges of an extraordinary vertex off the graph (mesh-boundary
//! edges are graph edges).
//! \param on_graph per-edge flag accessor, `bool(index_t e)`
template <typename OnGraph>
bool extraordinary_edges_kept(const Quad_topology& t, OnGraph on_graph, index_t v) {
  if (!t.is_extraordinary(v)) return true;
  index_t o = t.vertex_halfedge(v);
  const int n = t.valence(v);
  for (int k = 0; k < n; ++k, o = t.rotate_ccw(o)) {
    const index_t o2 = t.rotate_ccw(o);
    if (!on_graph(t.edge(o)) && !on_graph(t.edge(o2))) return false;
  }
  return true;
}
} // namespace internal

//! Removes flat paths from `g` (traced with `speed`). G_W never rises.
template <typename SpeedPolicy>
Flat_path_removal_result remove_flat_paths(const Quad_mesh& m, const std::vector<double>& theta,
                                           const SpeedPolicy& speed, Motorcycle_graph g,
                                           const Flat_path_removal_options& o = {}) {
  const Quad_topology& t = m.topology;
  internal::Path_set_editor<SpeedPolicy> ed(m, theta, speed, std::move(g), o.cost, o.right_hand_rule);
  Flat_path_removal_result res;
  res.initial_cost = ed.global_cost();
  // Built on the first layout check (a full layout, O(E)): searches that try nothing pay nothing.
  std::optional<internal::Local_layout_check> checker;
  auto check = [&]() -> internal::Local_layout_check& {
    if (!checker) checker.emplace(m, ed.edge_flags());
    return *checker;
  };
  // A per-edge overlay of the flags after the edit being tried.
  std::vector<std::uint32_t> stamp(t.num_edges(), 0);
  std::vector<std::uint8_t> after(t.num_edges(), 0);
  std::uint32_t round = 0;
  // A refused path is identified by its seed halfedge and length; it is tried again only
  // after it changed.
  std::set<std::pair<index_t, std::size_t>> refused;
  const auto& paths = ed.paths();
  auto key = [&](index_t p) { return std::make_pair(paths[p].seed_halfedge, paths[p].halfedges.size()); };
  // The candidates, highest F(W) first (ties by id), kept up to date from edit to edit:
  // only the paths an edit touches change their cost, length or candidacy.
  std::set<std::pair<double, index_t>> cand;
  auto consider = [&](index_t p) {
    if (!ed.removed(p) && paths[p].kind != Seed_kind::fixed && ed.path_cost_of(p) > o.eta && !refused.count(key(p)))
      cand.emplace(-ed.path_cost_of(p), p);
  };
  for (index_t p = 0; p < static_cast<index_t>(paths.size()); ++p) consider(p);
  for (auto it = cand.begin(); it != cand.end();) {
    const index_t p = it->second;
    internal::Edit_result r = ed.evaluate({p, 0, true});
    bool ok = r.delta <= o.tolerance;
    std::vector<internal::Edge_change> ch;
    if (ok) {
      ch = ed.changes(r);
      ++round;
      for (const internal::Edge_change& x : ch) {
        stamp[x.edge] = round;
        after[x.edge] = x.on_graph;
      }
      auto on_graph_after = [&](index_t e) { return stamp[e] == round ? after[e] != 0 : ed.on_graph(e); };
      for (index_t v : {paths[p].vertices.front(), paths[p].vertices.back()})
        ok = ok && internal::extraordinary_edges_kept(t, on_graph_after, v);
    }
    if (ok) {
      if (o.incremental) ok = check().valid_after(ch, [&] { return ed.edge_flags_after(r); });
      else ok = compute_patch_layout(m, ed.edge_flags_after(r)).checks.all();
    }
    if (!ok) {
      ++res.refused;
      refused.insert(key(p));
      it = cand.erase(it);
      continue;
    }
    // Take the touched paths out, apply, put them back with their new cost.
    std::vector<index_t> touched{p};
    for (const internal::Extension& x : r.extensions) touched.push_back(x.path);
    for (index_t q : touched) cand.erase({-ed.path_cost_of(q), q});
    const std::vector<internal::Edge_change> done = ed.apply(r);
    if (o.incremental) check().accept(done);
    for (index_t q : touched) consider(q);
    ++res.removed;
    it = cand.begin();
  }
  res.final_cost = ed.global_cost();
  res.graph = ed.graph();
  return res;
}

} // namespace quadpart

#endif
