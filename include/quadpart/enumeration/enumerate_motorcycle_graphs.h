//! \file enumeration/enumerate_motorcycle_graphs.h
//! Enumeration of the motorcycle graphs of a quad mesh (thesis 4.3.1) and selection of
//! the one with the lowest path cost G_W (thesis 4.1).
//!
//! - `enumerate_naive`: all coordinate vectors, filtered by A1–A4 (the thesis' naive
//!   `Enumerate`; for tests).
//! - `enumerate`: the bounds-propagating enumerator with B1, B2, B3 and B4 (every valid
//!   vector once) or B4′ (default: no non-penetrated cracks, every graph at least once).
//! - `count`: the same, counting only.
//! - `optimum`: the graph minimising G_W, ties broken by the lexicographically smallest
//!   coordinate vector; optionally with branch-and-bound (the cost of the separatrices
//!   not fixed yet is bounded below by the minimum of their track costs within their
//!   current bounds), and on several threads. Both return exactly the optimum of the
//!   exhaustive serial search: costs are exact fixed-point sums
//!   (enumeration/internal/track_costs.h), pruning is strict, and the subtrees of the
//!   parallel search are merged by (cost, x).
//!
//! G_W is incremental: fixing x_i adds the cost of the track prefix of S_i (a prefix
//! sum), so every enumerated graph is costed in O(1).
//!
//! Visitor (concept `MotorcycleTracksVisitor`): a copyable type with
//! `bool tracks(const std::vector<index_t>& x, double global_cost)`, called once per
//! valid coordinate vector (x indexed like the base complex's separatrices, G_W in the
//! units of layout/path_cost.h); returning false stops the search. Visitors are taken
//! by value and may be copied (as Boost.Graph visitors are): keep results behind a pointer.
//!
//! \code
//!   quadpart::Motorcycle_graph_enumerator e(mesh);          // base complex, θ, costs
//!   quadpart::Enumeration_result best = e.optimum();       // G_W-optimal tracks
//!   quadpart::Motorcycle_graph g = e.graph(best.best);
//! \endcode
#ifndef QUADPART_ENUMERATION_ENUMERATE_MOTORCYCLE_GRAPHS_H
#define QUADPART_ENUMERATION_ENUMERATE_MOTORCYCLE_GRAPHS_H

#include <quadpart/enumeration/internal/bounds_enumerator.h>
#include <quadpart/enumeration/internal/track_costs.h>
#include <quadpart/enumeration/motorcycle_graph_validity.h>
#include <quadpart/enumeration/search_rules.h>
#include <quadpart/enumeration/separatrix_coordinates.h>
#include <quadpart/exceptions.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/structure/base_complex.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace quadpart {

//! The default visitor: accepts every vector, does nothing.
struct Default_enumeration_visitor {
  bool tracks(const std::vector<index_t>&, double) { return true; }
};

//! Options (the parameter table (doc/manual.md): max_graphs, time_limit_s, threads, alpha, epsilon).
struct Enumeration_options {
  Enumeration_rule rule = Enumeration_rule::b4_prime;  //!< B4′ (thesis' improved algorithm) or B4
  std::uint64_t max_graphs = 1000000000;               //!< stop after this many graphs (max_graphs)
  double time_limit_s = 600;                           //!< stop after this many seconds (time_limit_s)
  unsigned threads = 1;                                //!< worker threads of `count` and `optimum` (threads)
  bool branch_and_bound = true;                        //!< `optimum` prunes by a cost lower bound
  Path_cost_parameters cost;                           //!< α and ε of F(W) (alpha, epsilon)
  //! Order in which coordinates are fixed (does not change the results).
  Search_order order = Search_order::coupled;
  //! Initial lower bounds of the coordinates, one per separatrix (empty: all 0). Used by
  //! cut-and-merge (cut/merge_motorcycle_graphs.h) for free particles entering a
  //! sub-mesh, which may not stop at their start (thesis 4.3.2, PMG).
  std::vector<index_t> lower_bounds;
  //! Initial upper bounds, one per separatrix (empty: all length(S_i)). With equal lower
  //! and upper bounds a coordinate is fixed (cut-and-merge: tracks held while the others
  //! are enumerated, and tracks that must or must not leave a sub-mesh).
  std::vector<index_t> upper_bounds;
  //! A valid coordinate vector known beforehand (empty: none): `optimum` starts from it
  //! as the incumbent of branch-and-bound and returns it when nothing enumerated is
  //! better (ties, as always, by the lexicographically smallest x). The caller vouches
  //! for its validity (`check_motorcycle_tracks`) and its bounds.
  std::vector<index_t> incumbent;
  //! Per vertex (empty: none): internal vertices of separatrices made junctions even
  //! where nothing crosses (`compute_separatrix_coordinates`).
  std::vector<char> extra_junction_vertices;
};

//! Outcome of a search.
struct Enumeration_result {
  //! Valid coordinate vectors reached (with branch-and-bound: those not pruned).
  std::uint64_t graphs = 0;
  std::uint64_t nodes = 0;             //!< recursion nodes visited
  bool converged = true;               //!< the search ran to its end (no limit, no visitor stop)
  Enumeration_stop stop = Enumeration_stop::none;
  std::vector<index_t> best;           //!< `optimum`: the optimal x (empty when there is none)
  double best_cost = std::numeric_limits<double>::infinity();  //!< G_W of `best`
  std::int64_t best_cost_fixed = std::numeric_limits<std::int64_t>::max();  //!< G_W in 2^-32 units
  double seconds = 0;
};

//! Enumerates the motorcycle graphs of one quad mesh (all components together).
class Motorcycle_graph_enumerator {
public:
  //! \param theta_deg θ(e) in degrees per edge (geometry/dihedral_angles.h)
  Motorcycle_graph_enumerator(const Quad_mesh& m, Base_complex bc, const std::vector<double>& theta_deg,
                              const Enumeration_options& options = {})
      : m_(m), bc_(std::move(bc)),
        c_(compute_separatrix_coordinates(
            m_, bc_, options.extra_junction_vertices.empty() ? nullptr : &options.extra_junction_vertices)),
        costs_(m_, bc_, c_, theta_deg, options.cost), options_(options),
        order_(internal::search_order(c_, options.order)) {
    if (options.threads == 0) throw Invalid_parameter("threads must be at least 1");
    for (const std::vector<index_t>* v : {&options.lower_bounds, &options.upper_bounds, &options.incumbent})
      if (!v->empty() && static_cast<index_t>(v->size()) != c_.size())
        throw Invalid_parameter("lower_bounds, upper_bounds, incumbent: " + std::to_string(v->size()) + " given for " +
                                std::to_string(c_.size()) + " separatrices");
    if (!(options.time_limit_s > 0)) throw Invalid_parameter("time_limit_s must be positive");
  }
  explicit Motorcycle_graph_enumerator(const Quad_mesh& m, const Enumeration_options& options = {})
      : Motorcycle_graph_enumerator(m, compute_base_complex(m), dihedral_angles(m), options) {}

  const Quad_mesh& mesh() const { return m_; }
  const Base_complex& base_complex() const { return bc_; }
  const Separatrix_coordinates& coordinates() const { return c_; }
  const Enumeration_options& options() const { return options_; }
  //! G_W of the tracks `x`.
  double cost(const std::vector<index_t>& x) const { return internal::dequantize_cost(costs_.total(x)); }
  Motorcycle_graph graph(const std::vector<index_t>& x) const { return tracks_to_motorcycle_graph(m_, bc_, c_, x); }
  std::vector<std::uint8_t> edge_flags(const std::vector<index_t>& x) const { return track_edge_flags(m_, bc_, c_, x); }

  //! Replaces the initial bounds and the incumbent (`Enumeration_options`), for a search
  //! whose bounds depend on the coordinates (cut-and-merge: tracks held, exits kept).
  //! \throws Invalid_parameter for a vector of the wrong size
  void restrict(std::vector<index_t> lower, std::vector<index_t> upper, std::vector<index_t> incumbent) {
    for (const std::vector<index_t>* v : {&lower, &upper, &incumbent})
      if (!v->empty() && static_cast<index_t>(v->size()) != c_.size())
        throw Invalid_parameter("restrict: " + std::to_string(v->size()) + " given for " + std::to_string(c_.size()) +
                                " separatrices");
    options_.lower_bounds = std::move(lower), options_.upper_bounds = std::move(upper);
    options_.incumbent = std::move(incumbent);
  }

  //! The naive enumerator: every x in Π [0, length(S_i)], filtered by A1–A4. Serial.
  template <typename Visitor = Default_enumeration_visitor>
  Enumeration_result enumerate_naive(Visitor visitor = Visitor()) const {
    Enumeration_result r;
    const auto t0 = internal::Search_clock::now();
    const auto deadline = deadline_from(t0);
    const index_t n = c_.size();
    std::vector<index_t> x(n, 0);
    // Odometer over all vectors, last coordinate fastest.
    for (;;) {
      ++r.nodes;
      if ((r.nodes & 0xFFFF) == 0 && internal::Search_clock::now() > deadline) { stop(r, Enumeration_stop::time_limit); break; }
      if (above_lower_bounds(x) && is_valid_motorcycle_tracks(c_, x)) {
        if (r.graphs >= options_.max_graphs) { stop(r, Enumeration_stop::max_graphs); break; }
        ++r.graphs;
        if (!visitor.tracks(x, cost(x))) { stop(r, Enumeration_stop::visitor); break; }
      }
      index_t k = n - 1;
      while (k >= 0 && x[k] == c_.length(k)) x[k--] = 0;
      if (k < 0) break;
      ++x[k];
    }
    r.seconds = seconds_since(t0);
    return r;
  }

  //! The bounds-propagating enumerator (B1, B2, B3 and B4 or B4′). Serial; the visitor
  //! sees the vectors in the search's deterministic order.
  template <typename Visitor = Default_enumeration_visitor>
  Enumeration_result enumerate(Visitor visitor = Visitor()) const {
    struct Leaf {
      Visitor* v;
      bool operator()(const std::vector<index_t>& x, std::int64_t c) { return v->tracks(x, internal::dequantize_cost(c)); }
    } leaf{&visitor};
    return run_serial<Leaf, false>(leaf, &costs_);
  }

  //! Counting mode: the number of vectors B4 / B4′ produces, costs not computed.
  Enumeration_result count() const {
    struct Leaf {
      bool operator()(const std::vector<index_t>&, std::int64_t) { return true; }
      void merge(const Leaf&) {}
    };
    return run<Leaf, false>(nullptr);
  }

  //! The G_W-optimal tracks (ties: lexicographically smallest x), with branch-and-bound
  //! when `options().branch_and_bound`, on `options().threads` threads.
  Enumeration_result optimum() const {
    return options_.branch_and_bound ? run<Best_leaf, true>(&costs_) : run<Best_leaf, false>(&costs_);
  }

private:
  struct Best_leaf {
    internal::Shared_search_state* shared = nullptr;
    std::int64_t cost = std::numeric_limits<std::int64_t>::max();
    std::vector<index_t> x;
    bool operator()(const std::vector<index_t>& y, std::int64_t c) {
      if (c < cost || (c == cost && y < x)) {
        cost = c;
        x = y;
        shared->offer_cost(c);
      }
      return true;
    }
    void merge(const Best_leaf& o) {
      if (o.x.empty()) return;
      if (x.empty() || o.cost < cost || (o.cost == cost && o.x < x)) cost = o.cost, x = o.x;
    }
  };

  bool above_lower_bounds(const std::vector<index_t>& x) const {
    for (std::size_t i = 0; i < options_.lower_bounds.size(); ++i)
      if (x[i] < options_.lower_bounds[i]) return false;
    for (std::size_t i = 0; i < options_.upper_bounds.size(); ++i)
      if (x[i] > options_.upper_bounds[i]) return false;
    return true;
  }
  internal::Initial_bounds initial_bounds() const {
    return {options_.lower_bounds.empty() ? nullptr : &options_.lower_bounds,
            options_.upper_bounds.empty() ? nullptr : &options_.upper_bounds};
  }
  //! The incumbent as a leaf's starting point (`Enumeration_options::incumbent`).
  template <typename Leaf>
  void seed(Leaf& leaf, internal::Shared_search_state& shared) const {
    if constexpr (std::is_same<Leaf, Best_leaf>::value) {
      if (!options_.incumbent.empty()) {
        leaf.x = options_.incumbent;
        leaf.cost = costs_.total(options_.incumbent);
        shared.offer_cost(leaf.cost);
      }
    }
  }
  internal::Search_clock::time_point deadline_from(internal::Search_clock::time_point t0) const {
    const double limit = std::min(options_.time_limit_s, 1e9);
    return t0 + std::chrono::duration_cast<internal::Search_clock::duration>(std::chrono::duration<double>(limit));
  }
  static double seconds_since(internal::Search_clock::time_point t0) {
    return std::chrono::duration<double>(internal::Search_clock::now() - t0).count();
  }
  static void stop(Enumeration_result& r, Enumeration_stop why) { r.converged = false, r.stop = why; }

  static void finish(Enumeration_result& r, const internal::Shared_search_state& shared) {
    r.stop = static_cast<Enumeration_stop>(shared.reason.load());
    r.converged = r.stop == Enumeration_stop::none;
  }
  template <typename Leaf>
  static void take_best(Enumeration_result& r, const Leaf& leaf) {
    if constexpr (std::is_same<Leaf, Best_leaf>::value) {
      if (!leaf.x.empty()) {
        r.best = leaf.x;
        r.best_cost_fixed = leaf.cost;
        r.best_cost = internal::dequantize_cost(leaf.cost);
      }
    }
  }

  template <typename Leaf, bool BnB>
  Enumeration_result run_serial(Leaf& leaf, const internal::Track_costs* costs) const {
    const auto t0 = internal::Search_clock::now();
    internal::Shared_search_state shared;
    shared.max_graphs = options_.max_graphs;
    shared.deadline = deadline_from(t0);
    set_shared(leaf, shared);
    seed(leaf, shared);
    internal::Bounds_enumerator<Leaf, BnB> e(c_, costs, options_.rule, order_, shared, leaf, initial_bounds());
    e.run();
    Enumeration_result r;
    r.graphs = e.graphs();
    r.nodes = e.nodes();
    finish(r, shared);
    take_best(r, leaf);
    r.seconds = seconds_since(t0);
    return r;
  }

  template <typename Leaf>
  static void set_shared(Leaf& leaf, internal::Shared_search_state& s) {
    if constexpr (std::is_same<Leaf, Best_leaf>::value) leaf.shared = &s;
  }

  //! Serial, or parallel over the subtrees below a cut depth: tasks are the consistent
  //! nodes at that depth (at least 32 per thread when the tree allows), taken by the
  //! workers in turn; the per-worker results are merged (sums; min of (cost, x)).
  template <typename Leaf, bool BnB>
  Enumeration_result run(const internal::Track_costs* costs) const {
    if (options_.threads <= 1 || c_.size() == 0) {
      Leaf leaf{};
      return run_serial<Leaf, BnB>(leaf, costs);
    }
    const auto t0 = internal::Search_clock::now();
    internal::Shared_search_state shared;
    shared.max_graphs = options_.max_graphs;
    shared.deadline = deadline_from(t0);
    const unsigned nt = options_.threads;
    std::vector<std::vector<int>> tasks;
    {
      Leaf probe{};
      set_shared(probe, shared);
      for (int cut = 1;; ++cut) {
        tasks.clear();
        internal::Bounds_enumerator<Leaf, false> g(c_, costs, options_.rule, order_, shared, probe, initial_bounds());
        g.generate(cut, tasks);
        if (tasks.size() >= 32 * std::size_t(nt) || cut >= c_.size()) break;
      }
    }
    std::atomic<std::size_t> next{0};
    std::vector<Leaf> leaves(nt);
    std::vector<std::uint64_t> graphs(nt, 0), nodes(nt, 0);
    auto work = [&](unsigned w) {
      set_shared(leaves[w], shared);
      seed(leaves[w], shared);
      internal::Bounds_enumerator<Leaf, BnB> e(c_, costs, options_.rule, order_, shared, leaves[w], initial_bounds());
      for (std::size_t k; (k = next.fetch_add(1)) < tasks.size();) {
        const std::int64_t cost = e.replay(tasks[k]);
        e.run(static_cast<int>(tasks[k].size()), cost);
        if (e.stopped()) break;
      }
      graphs[w] = e.graphs();
      nodes[w] = e.nodes();
    };
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < nt; ++w) pool.emplace_back(work, w);
    work(0);
    for (std::thread& th : pool) th.join();
    Enumeration_result r;
    for (unsigned w = 0; w < nt; ++w) {
      r.graphs += graphs[w];
      r.nodes += nodes[w];
      if (w > 0) leaves[0].merge(leaves[w]);
    }
    finish(r, shared);
    take_best(r, leaves[0]);
    r.seconds = seconds_since(t0);
    return r;
  }

  const Quad_mesh& m_;
  Base_complex bc_;
  Separatrix_coordinates c_;
  internal::Track_costs costs_;
  Enumeration_options options_;
  std::vector<index_t> order_;
};

//! The optimal motorcycle graph of `m` by enumeration (thesis 4.3.1, 4.1), with the
//! search's figures. \throws Not_available when the search hit a limit (max_graphs,
//! time_limit_s) before it could prove the optimum; meshes too large to enumerate
//! whole go through cut-and-merge (thesis 4.3.2, partition_cut_and_merge.h).
struct Optimal_motorcycle_graph {
  Motorcycle_graph graph;
  std::vector<index_t> coordinates;
  double global_cost = 0;
  Enumeration_result search;
};

inline Optimal_motorcycle_graph find_optimal_motorcycle_graph(const Quad_mesh& m, const Enumeration_options& options = {}) {
  Motorcycle_graph_enumerator e(m, options);
  Optimal_motorcycle_graph o;
  o.search = e.optimum();
  if (!o.search.converged)
    throw Not_available("enumeration stopped at " + std::string(o.search.stop == Enumeration_stop::time_limit
                                                                    ? "time_limit_s"
                                                                    : "max_graphs") +
                        " after " + std::to_string(o.search.graphs) + " graphs on " +
                        std::to_string(e.coordinates().size()) +
                        " separatrices; use cut-and-merge (thesis 4.3.2, partition_cut_and_merge.h) for larger meshes");
  if (o.search.best.empty()) throw Invalid_input("the mesh has no valid motorcycle tracks");
  o.coordinates = o.search.best;
  o.global_cost = o.search.best_cost;
  o.graph = e.graph(o.coordinates);
  return o;
}

} // namespace quadpart

#endif
