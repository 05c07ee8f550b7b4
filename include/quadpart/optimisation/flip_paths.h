//! \file optimisation/flip_paths.h
//! Path flipping (PF, thesis 4.2.2.2): the PF operation, and the greedy and random
//! searches that apply PF operations while they lower the global path cost G_W (4.1).
//!
//! The PF operation on Ŵ = ⟨v̂_0 … v̂_m⟩ at v̂_k (1 ≤ k ≤ m) cuts Ŵ to ⟨v̂_0 … v̂_k⟩
//! (reference/doc/thesis_readings.md, 4.2.2.2: v̂_0 is kept) and re-traces by MCG rules, all starting
//! together, every path whose end vertex lay on {v̂_k … v̂_m}; all other paths stay.
//! Intermediate vertices give the T- and +-junction cases (Fig. 4.5), k = m the
//! coincident junctions, where Ŵ is "infinitesimally truncated": it keeps its edges but
//! no longer blocks at v̂_m (Fig. 4.6 (a, b)). A released path whose continuation is a
//! graph edge cannot move (the colliding W_l, W'_l of Fig. 4.5 and the four-path case of
//! Fig. 4.6 (c), which the thesis ignores): an operation where nothing moves and nothing
//! is cut is not offered. Re-tracing uses the tracing stage's speed policy (SC in the pf
//! pipeline); the thesis says "MCG tracing" for both.
//!
//! The re-tracing is incremental (internal/extend_particles.h): it gives exactly what
//! `trace_motorcycle_graph` gives with every other path as a fixed path and the released
//! particles as extra seeds (checked in test/optimisation), in time proportional to the
//! extensions. Fixed paths (feature curves, 4.2.2.3) are never cut: they are what the
//! pipeline wants on the graph. Every applied operation keeps a valid layout
//! (`compute_patch_layout(...).checks.all()`); an operation that would break it is
//! skipped.
//!
//! \code
//!   auto theta = quadpart::dihedral_angles(m);
//!   quadpart::Speed_control sc(theta);
//!   auto g = quadpart::trace_motorcycle_graph(m, {}, sc);
//!   quadpart::Path_flipping_result r = quadpart::flip_paths(m, theta, sc, g);   // greedy
//! \endcode
#ifndef QUADPART_OPTIMISATION_FLIP_PATHS_H
#define QUADPART_OPTIMISATION_FLIP_PATHS_H

#include <quadpart/exceptions.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/optimisation/internal/path_set_editor.h>
#include <quadpart/progress.h>

#include <algorithm>
#include <optional>
#include <cstdint>
#include <random>
#include <utility>
#include <tuple>
#include <vector>

namespace quadpart {

//! One PF operation: path `path` (id in the graph) at its vertex index `k`, 1 ≤ k ≤ m.
struct Pf_operation {
  index_t path = null_index;
  index_t k = 0;
};

//! Search strategies of thesis 4.2.2.2 ("Optimization with PF Operations").
enum class Pf_search {
  greedy, //!< evaluate every operation, apply the one lowering G_W most, repeat
  random  //!< try operations in a seeded random order, apply the first that lowers G_W, repeat
};

//! Options of `flip_paths` (the parameter table (doc/manual.md): alpha, epsilon, search, seed).
struct Path_flipping_options {
  Path_cost_parameters cost;              //!< α, ε of F(W)
  Pf_search search = Pf_search::greedy;   //!< `search`
  std::uint32_t seed = 1;                 //!< `seed` of the random search
  std::size_t max_operations = 1000000;   //!< a safety bound; G_W strictly falls anyway
  double tolerance = 1e-9;                //!< an operation must lower G_W by more than this
  Right_hand_rule right_hand_rule = Right_hand_rule::from_right_continues;
  //! Keep PF results from round to round and check layouts around the changed edges
  //! (the default); false re-traces every operation every round and checks each
  //! candidate layout on the whole mesh. Both give the same graph (test/optimisation).
  bool incremental = true;
  //! Called after every applied operation (stage "path_flipping"; `done` counts them,
  //! `global_cost` is G_W after it).
  Progress_callback progress;
};

//! Result of `flip_paths`.
struct Path_flipping_result {
  Motorcycle_graph graph;
  double initial_cost = 0.0, final_cost = 0.0; //!< G_W before and after
  std::size_t operations = 0;                  //!< PF operations applied
  std::size_t evaluated = 0;                   //!< PF operations traced
  std::size_t rejected_invalid = 0;            //!< lowering operations skipped for an invalid layout
};

namespace internal {

//! Every PF operation of the current graph: junction vertices v̂_k of non-fixed paths
//! (another path passes or ends there), and v̂_m when another path ends there too.
template <typename SpeedPolicy>
std::vector<Pf_operation> pf_operations(const Path_set_editor<SpeedPolicy>& ed) {
  std::vector<Pf_operation> ops;
  const std::vector<Motorcycle_path>& paths = ed.paths();
  for (index_t p = 0; p < static_cast<index_t>(paths.size()); ++p) {
    const Motorcycle_path& w = paths[p];
    if (ed.removed(p) || w.kind == Seed_kind::fixed) continue;
    const index_t m = static_cast<index_t>(w.halfedges.size());
    for (index_t k = 1; k < m; ++k)
      if (ed.vertex_count(w.vertices[k]) > 1) ops.push_back({p, k});
    if (m >= 1 && w.mid_edge_halfedge == null_index && ed.paths_ending_at(w.vertices[m]).size() > 1)
      ops.push_back({p, m});
  }
  return ops;
}

//! Traces `op`; false when it changes nothing (k = m and no path moves).
template <typename SpeedPolicy>
bool evaluate_pf(Path_set_editor<SpeedPolicy>& ed, const Pf_operation& op, Edit_result& r,
                 std::vector<index_t>* reads = nullptr) {
  r = ed.evaluate({op.path, op.k, false}, reads);
  const bool cuts = op.k < static_cast<index_t>(ed.paths()[op.path].halfedges.size());
  bool moves = false;
  for (const Extension& x : r.extensions) moves = moves || !x.halfedges.empty() || x.mid_edge_halfedge != null_index;
  return cuts || moves;
}

//! The results of PF operations, kept from round to round of a search (issue 4: "evaluate
//! the cost change of a PF operation incrementally, not by recomputing G_W"). An entry
//! stays valid while nothing changes at the vertices its evaluation read
//! (`Path_set_editor::evaluate`, `reads`) and its path is untouched; an applied edit
//! invalidates the entries that read a vertex it changed (an index from vertex to
//! readers) and every entry of the paths it touched.
class Pf_cache {
public:
  explicit Pf_cache(index_t num_vertices) : num_vertices_(num_vertices) {}

  struct Entry {
    bool valid = false;
    bool changes = false; //!< `evaluate_pf`'s result: the operation cuts or moves something
    double delta = 0.0;
  };

  //! The entry of `op`, or null when it must be evaluated again.
  const Entry* find(const Pf_operation& op) const {
    if (op.path >= static_cast<index_t>(entries_.size())) return nullptr;
    const auto& es = entries_[op.path];
    if (op.k >= static_cast<index_t>(es.size()) || !es[op.k].valid) return nullptr;
    return &es[op.k];
  }
  void store(const Pf_operation& op, bool changes, double delta, const std::vector<index_t>& reads) {
    if (op.path >= static_cast<index_t>(entries_.size())) entries_.resize(op.path + 1);
    auto& es = entries_[op.path];
    if (op.k >= static_cast<index_t>(es.size())) es.resize(op.k + 1);
    es[op.k] = {true, changes, delta};
    if (head_.empty()) head_.assign(num_vertices_, -1);
    for (index_t v : reads) {
      nodes_.push_back({op, head_[v]});
      head_[v] = static_cast<std::int64_t>(nodes_.size() - 1);
    }
  }
  //! After an edit that changed the state at `changed` and touched the paths `touched`.
  void invalidate(const std::vector<index_t>& changed, const std::vector<index_t>& touched) {
    if (!head_.empty())
      for (index_t v : changed) {
        for (std::int64_t n = head_[v]; n >= 0; n = nodes_[n].next) {
          const Pf_operation& op = nodes_[n].op;
          if (op.path < static_cast<index_t>(entries_.size()) && op.k < static_cast<index_t>(entries_[op.path].size()))
            entries_[op.path][op.k].valid = false;
        }
        head_[v] = -1;
      }
    for (index_t p : touched)
      if (p < static_cast<index_t>(entries_.size())) entries_[p].clear();
  }

private:
  struct Node {
    Pf_operation op;
    std::int64_t next;
  };
  index_t num_vertices_;
  std::vector<std::vector<Entry>> entries_; // per path, per k
  std::vector<std::int64_t> head_;          // per vertex: its last reader in nodes_, or -1
  std::vector<Node> nodes_;                 // readers, one list per vertex
};

} // namespace internal

//! The graph after one PF operation (for tests and tools; the searches use the editor).
//! \pre `op` is one of the graph's PF operations; `g` comes from the tracer (or a previous
//! operation) with the same speed policy.
template <typename SpeedPolicy>
Motorcycle_graph apply_pf_operation(const Quad_mesh& m, const std::vector<double>& theta, const SpeedPolicy& speed,
                                    const Motorcycle_graph& g, const Pf_operation& op,
                                    const Path_flipping_options& o = {}) {
  internal::Path_set_editor<SpeedPolicy> ed(m, theta, speed, g, o.cost, o.right_hand_rule);
  if (op.path < 0 || op.path >= static_cast<index_t>(g.paths.size()) ||
      op.k < 1 || op.k > static_cast<index_t>(g.paths[op.path].halfedges.size()))
    throw Invalid_parameter("PF operation outside the path");
  internal::Edit_result r;
  internal::evaluate_pf(ed, op, r);
  ed.apply(r);
  return ed.graph();
}

//! Every PF operation on `g`, in (path, k) order.
template <typename SpeedPolicy>
std::vector<Pf_operation> pf_operations(const Quad_mesh& m, const std::vector<double>& theta, const SpeedPolicy& speed,
                                        const Motorcycle_graph& g, const Path_flipping_options& o = {}) {
  internal::Path_set_editor<SpeedPolicy> ed(m, theta, speed, g, o.cost, o.right_hand_rule);
  return internal::pf_operations(ed);
}

//! Greedy or random PF search (thesis 4.2.2.2). G_W never rises; every intermediate
//! layout is valid when the input's is.
//! \param theta θ(e) in degrees per edge; \param speed the speed policy the graph was traced with
template <typename SpeedPolicy>
Path_flipping_result flip_paths(const Quad_mesh& m, const std::vector<double>& theta, const SpeedPolicy& speed,
                                Motorcycle_graph g, const Path_flipping_options& o = {}) {
  internal::Path_set_editor<SpeedPolicy> ed(m, theta, speed, std::move(g), o.cost, o.right_hand_rule);
  Path_flipping_result res;
  res.initial_cost = ed.global_cost();
  std::mt19937 rng(o.seed);
  internal::Edit_result r;
  // Built on the first layout check (a full layout, O(E)): searches that try nothing pay nothing.
  std::optional<internal::Local_layout_check> checker;
  auto check = [&]() -> internal::Local_layout_check& {
    if (!checker) checker.emplace(m, ed.edge_flags());
    return *checker;
  };
  internal::Pf_cache cache(m.topology.num_vertices());
  std::vector<index_t> reads, changed, touched;
  // The cached (changes, delta) of `op`, evaluated when the cache has none.
  auto lookup = [&](const Pf_operation& op) {
    if (!o.incremental) {
      ++res.evaluated;
      const bool changes = internal::evaluate_pf(ed, op, r);
      return std::make_pair(changes, r.delta);
    }
    if (const internal::Pf_cache::Entry* c = cache.find(op)) return std::make_pair(c->changes, c->delta);
    ++res.evaluated;
    reads.clear();
    const bool changes = internal::evaluate_pf(ed, op, r, &reads);
    cache.store(op, changes, r.delta, reads);
    return std::make_pair(changes, r.delta);
  };
  // Applies the evaluated edit `r` unless its layout is invalid (counted as rejected).
  // The layout is checked around the changed edges (internal/local_layout_check.h).
  auto apply_if_valid = [&] {
    if (!o.incremental) {
      if (!compute_patch_layout(m, ed.edge_flags_after(r)).checks.all()) {
        ++res.rejected_invalid;
        return false;
      }
      ed.apply(r);
      return true;
    }
    if (!check().valid_after(ed.changes(r), [&] { return ed.edge_flags_after(r); })) {
      ++res.rejected_invalid;
      return false;
    }
    changed.clear();
    touched.clear();
    for (const internal::Extension& x : r.extensions) touched.push_back(x.path);
    touched.push_back(r.edit.path);
    check().accept(ed.apply(r, &changed));
    cache.invalidate(changed, touched);
    return true;
  };
  while (res.operations < o.max_operations) {
    std::vector<Pf_operation> ops = internal::pf_operations(ed);
    bool applied = false;
    if (o.search == Pf_search::greedy) {
      std::vector<std::tuple<double, index_t, index_t>> lowering;
      for (const Pf_operation& op : ops) {
        const auto c = lookup(op);
        if (c.first && c.second < -o.tolerance) lowering.emplace_back(c.second, op.path, op.k);
      }
      std::sort(lowering.begin(), lowering.end());
      for (const auto& c : lowering) {
        internal::evaluate_pf(ed, {std::get<1>(c), std::get<2>(c)}, r);
        if ((applied = apply_if_valid())) break;
      }
    } else {
      // Fisher-Yates with the engine's raw output: the same order on every platform.
      for (std::size_t i = ops.size(); i > 1; --i) std::swap(ops[i - 1], ops[rng() % i]);
      for (const Pf_operation& op : ops) {
        const auto c = lookup(op);
        if (!c.first || !(c.second < -o.tolerance)) continue;
        internal::evaluate_pf(ed, op, r);
        if ((applied = apply_if_valid())) break;
      }
    }
    if (!applied) break;
    ++res.operations;
    if (o.progress) {
      Progress_event e;
      e.stage = "path_flipping";
      e.done = res.operations;
      e.global_cost = ed.global_cost();
      e.detail = std::to_string(res.operations) + " operations, G_W " + std::to_string(e.global_cost);
      o.progress(e);
    }
  }
  res.final_cost = ed.global_cost();
  res.graph = ed.graph();
  return res;
}

} // namespace quadpart

#endif
