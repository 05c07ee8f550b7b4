//! \file enumeration/internal/bounds_enumerator.h
//! The search engine of enumerate_motorcycle_graphs.h: the bounds-propagating
//! recursive enumerator of thesis 4.3.1 ("Enumeration without Invalid Tracks",
//! "Improved Algorithm"), with the cost G_W accumulated along the recursion and an
//! optional branch-and-bound cut.
//!
//! State: x, the lower and upper bounds, and one trail (undo log) holding the old
//! (lower, upper) pair of every bound that an update made stronger; restoring pops the
//! trail back to a mark. This is the thesis' "stacks of bounds" with one shared stack.
//! Setting x_i = j also sets both bounds of i to j, so that an update of an already
//! fixed coordinate is a consistency check.
//!
//! Choices: at depth d the separatrix order[d] takes a value j ∈ [lower, upper] and,
//! for 0 < j < length, one of the B4 (four) or B4′ (two) branches. A choice is coded
//! as 8 j + branch; a path of choices from the root identifies a subtree (a task of the
//! parallel search), replayed by `replay`.
#ifndef QUADPART_ENUMERATION_INTERNAL_BOUNDS_ENUMERATOR_H
#define QUADPART_ENUMERATION_INTERNAL_BOUNDS_ENUMERATOR_H

#include <quadpart/enumeration/internal/track_costs.h>
#include <quadpart/enumeration/search_rules.h>
#include <quadpart/enumeration/separatrix_coordinates.h>

#include <atomic>
#include <cassert>
#include <chrono>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace quadpart {

namespace internal {

using Search_clock = std::chrono::steady_clock;

//! What the workers of one search share.
struct Shared_search_state {
  std::atomic<bool> stop{false};
  std::atomic<int> reason{static_cast<int>(Enumeration_stop::none)};
  std::atomic<std::int64_t> best_cost{std::numeric_limits<std::int64_t>::max()};
  std::atomic<std::uint64_t> published_graphs{0};
  std::uint64_t max_graphs = std::numeric_limits<std::uint64_t>::max();
  Search_clock::time_point deadline = Search_clock::time_point::max();

  void request_stop(Enumeration_stop why) {
    int none = static_cast<int>(Enumeration_stop::none);
    reason.compare_exchange_strong(none, static_cast<int>(why));
    stop.store(true, std::memory_order_relaxed);
  }
  //! Lowers the shared incumbent (branch-and-bound) to `c` if it is lower.
  void offer_cost(std::int64_t c) {
    std::int64_t cur = best_cost.load(std::memory_order_relaxed);
    while (c < cur && !best_cost.compare_exchange_weak(cur, c, std::memory_order_relaxed)) {}
  }
};

//! Initial bounds of the coordinates (null: 0 and length(S_i)).
struct Initial_bounds {
  const std::vector<index_t>* lower = nullptr;
  const std::vector<index_t>* upper = nullptr;
};

//! \tparam Leaf `bool operator()(const std::vector<index_t>& x, std::int64_t cost)`,
//!   called per valid vector; false stops the search.
//! \tparam BranchAndBound prune nodes whose cost lower bound exceeds `shared.best_cost`.
template <typename Leaf, bool BranchAndBound>
class Bounds_enumerator {
public:
  Bounds_enumerator(const Separatrix_coordinates& c, const Track_costs* costs, Enumeration_rule rule,
                    const std::vector<index_t>& order, Shared_search_state& shared, Leaf& leaf,
                    Initial_bounds initial = {})
      : c_(c), costs_(costs), rule_(rule), order_(order), shared_(shared), leaf_(leaf),
        n_(static_cast<int>(order.size())), initial_lower_(initial.lower), initial_upper_(initial.upper) {
    x_.assign(n_, 0);
    lb_.assign(n_, 0);
    ub_.resize(n_);
    path_.assign(n_, 0);
    trail_.reserve(1024);
    position_.assign(n_, 0);
    for (int d = 0; d < n_; ++d) position_[order_[d]] = d;
    reset();
  }

  void reset() {
    trail_.clear();
    // Initial lower bounds other than 0 (cut-and-merge: a free particle entering a
    // sub-mesh has already left its first vertex, thesis 4.3.2 PMG) and upper bounds other
    // than length(S_i) (tracks held, or kept inside a sub-mesh); inconsistent bounds leave
    // no valid vector.
    for (int i = 0; i < n_; ++i)
      lb_[i] = initial_lower_ ? (*initial_lower_)[i] : 0,
      ub_[i] = initial_upper_ ? std::min((*initial_upper_)[i], c_.length(i)) : c_.length(i), x_[i] = 0;
    if constexpr (BranchAndBound) {
      fixed_.assign(n_, 0);
      unit_.assign(n_, 0);
      open_sum_ = 0, infeasible_ = 0;
      if (costs_)
        for (index_t k = 0; k < n_; ++k)
          if (representative(k) == k) set_unit(k, unit_value(k), false);
    }
  }

  //! Full search from the root (or from the state left by `replay(path)` at depth path.size()).
  void run(int depth = 0, std::int64_t cost = 0) { descend(depth, cost); }

  //! Collects the choice paths of all consistent nodes at depth `cut` (tasks).
  void generate(int cut, std::vector<std::vector<int>>& tasks) {
    cut_ = cut;
    tasks_ = &tasks;
    descend(0, 0);
    cut_ = -1;
    tasks_ = nullptr;
  }

  //! Resets and applies the choices of `path`; returns the cost so far.
  std::int64_t replay(const std::vector<int>& path) {
    reset();
    std::int64_t cost = 0;
    for (std::size_t d = 0; d < path.size(); ++d) {
      const index_t i = order_[d], j = path[d] / 8;
      const int b = path[d] % 8;
      path_[d] = path[d];
      fix(i, j);
      cost += cost_of(i, j);
      const index_t len = c_.length(i);
      if (j == 0) { if (c_.opp(i) != null_index) raise_lb(c_.opp(i), len); }
      else if (common(i, j) && j < len) branch(i, j, b);
    }
    return cost;
  }

  std::uint64_t graphs() const { return graphs_; }
  std::uint64_t nodes() const { return nodes_; }
  bool stopped() const { return stop_; }

private:
  std::int64_t cost_of(index_t i, index_t j) const { return costs_ ? costs_->prefix(i, j) : 0; }

  // --- bounds with trail ------------------------------------------------------------
  bool lower_ub(index_t k, index_t v) {
    if (v >= ub_[k]) return true;
    trail_.emplace_back(Entry::bounds, k, lb_[k], ub_[k], 0);
    ub_[k] = v;
    bounds_changed(k);
    return lb_[k] <= v;
  }
  bool raise_lb(index_t k, index_t v) {
    if (v <= lb_[k]) return true;
    trail_.emplace_back(Entry::bounds, k, lb_[k], ub_[k], 0);
    lb_[k] = v;
    bounds_changed(k);
    return v <= ub_[k];
  }
  void fix(index_t i, index_t j) {
    trail_.emplace_back(Entry::bounds, i, lb_[i], ub_[i], 0);
    lb_[i] = ub_[i] = j;
    x_[i] = j;
    if constexpr (BranchAndBound) {
      if (!costs_) return;
      // i leaves the open separatrices: its unit goes; an open opposite becomes single.
      set_unit(representative(i), 0, true);
      trail_.emplace_back(Entry::fixed, i, 0, 0, 0);
      fixed_[i] = 1;
      const index_t o = c_.opp(i);
      if (o != null_index && !fixed_[o]) set_unit(o, unit_value(o), true);
    }
  }
  void restore(std::size_t mark) {
    while (trail_.size() > mark) {
      const Entry& e = trail_.back();
      if (e.kind == Entry::bounds) {
        lb_[e.var] = e.lb;
        ub_[e.var] = e.ub;
      } else if (e.kind == Entry::fixed) {
        fixed_[e.var] = 0;
      } else {
        put_unit(e.var, e.old_unit);
      }
      trail_.pop_back();
    }
  }

  // --- incremental lower bound (branch-and-bound) -----------------------------------
  // cost_lower_bound's sum over the open (not yet fixed) separatrices, kept up to date on
  // every bound change and fix and undone with the trail: one term ("unit") per open
  // separatrix without an open opposite, one per open pair, held by its member that comes
  // first in the search order. A bound is then O(1) per node instead of O(n · length).
  static constexpr std::int64_t no_completion = std::numeric_limits<std::int64_t>::max();
  index_t representative(index_t k) const {
    const index_t o = c_.opp(k);
    if (o == null_index || fixed_[o]) return k;
    return position_[k] < position_[o] ? k : o;
  }
  //! The term of the unit held by `k` (its representative) under the current bounds.
  std::int64_t unit_value(index_t k) const {
    const index_t o = c_.opp(k);
    if (lb_[k] > ub_[k]) return no_completion;
    if (o == null_index || fixed_[o]) return costs_->range_min(k, lb_[k], ub_[k]);
    if (lb_[o] > ub_[o]) return no_completion;
    const std::int64_t* pk = costs_->prefix_row(k);
    const index_t len = c_.length(k);
    std::int64_t best = no_completion;
    for (index_t xk = lb_[k]; xk <= ub_[k]; ++xk) {
      const index_t hi = std::min(ub_[o], len - xk);
      if (hi >= lb_[o]) best = std::min(best, pk[xk] + costs_->range_min(o, lb_[o], hi));
    }
    return best;
  }
  void put_unit(index_t k, std::int64_t v) {
    const std::int64_t old = unit_[k];
    if (old == no_completion) --infeasible_; else open_sum_ -= old;
    if (v == no_completion) ++infeasible_; else open_sum_ += v;
    unit_[k] = v;
  }
  void set_unit(index_t k, std::int64_t v, bool logged) {
    if (unit_[k] == v) return;
    if (logged) trail_.emplace_back(Entry::unit, k, 0, 0, unit_[k]);
    put_unit(k, v);
  }
  void bounds_changed(index_t k) {
    if constexpr (BranchAndBound) {
      if (!costs_ || fixed_[k]) return;
      const index_t r = representative(k);
      set_unit(r, unit_value(r), true);
    }
  }

  // --- update rules -----------------------------------------------------------------
  //! B1 and B2 for x_i = j > 0 (thesis 4.3.1; extended rules of 4.3.2 for missing
  //! separatrices).
  bool common(index_t i, index_t j) {
    const index_t o = c_.opp(i), len = c_.length(i);
    if (o != null_index && !lower_ub(o, len - j)) return false;  // B1 (doc/thesis_readings.md: upper bound)
    const index_t base = c_.first[i];
    for (index_t k = 1; k < j && k < len; ++k) {  // B2
      const Junction_crossing& l = c_.junction_left[base + k];
      const Junction_crossing& r = c_.junction_right[base + k];
      if (l.separatrix != null_index && !lower_ub(l.separatrix, l.phi)) return false;
      if (r.separatrix != null_index && !lower_ub(r.separatrix, r.phi)) return false;
    }
    return true;
  }
  int num_branches() const { return rule_ == Enumeration_rule::b4 ? 4 : 3; }
  //! B4′ drops non-penetrated cracks because moving the crack to an end of S_i (x_i = 0,
  //! x_opp = length, or the reverse) gives the same graph (thesis 4.3.1). With initial
  //! lower bounds above 0 on both i and opp(i) (two free particles entering a sub-mesh
  //! head-on, cut/merge_motorcycle_graphs.h) neither end is available, so the crack
  //! branch (B4-1) is kept for exactly those pairs.
  bool crack_needed(index_t i) const {
    const index_t o = c_.opp(i);
    return initial_lower_ && o != null_index && (*initial_lower_)[i] > 0 && (*initial_lower_)[o] > 0;
  }
  //! Branch b (1-based) of B4 / B4′ for x_i = j, 0 < j < length(S_i). Returns false
  //! when the branch does not exist (missing separatrix) or the bounds are inconsistent.
  bool branch(index_t i, index_t j, int b) {
    const index_t o = c_.opp(i), len = c_.length(i);
    const Junction_crossing& l = c_.junction_left[c_.first[i] + j];
    const Junction_crossing& r = c_.junction_right[c_.first[i] + j];
    const bool hl = l.separatrix != null_index, hr = r.separatrix != null_index;
    if (rule_ == Enumeration_rule::b4_prime) {  // B4′ (doc/thesis_readings.md: k is j)
      if (b == 1) return hl && raise_lb(l.separatrix, l.phi + 1);
      if (b == 2) return hr && raise_lb(r.separatrix, r.phi + 1);
      return crack_needed(i) && raise_lb(o, len - j) && lower_ub(o, len - j);  // B4-1, see crack_needed
    }
    switch (b) {
    case 1:  // B4-1: crack, both particles stop at vertex(i, j)
      return o != null_index && raise_lb(o, len - j) && lower_ub(o, len - j);
    case 2:  // B4-2: l passes vertex(i, j)
      return hl && (o == null_index || lower_ub(o, len - j - 1)) && raise_lb(l.separatrix, l.phi + 1);
    case 3:  // B4-3: r passes; l does not (implied by A1 when l, r are opposite; keeps branches disjoint)
      return hr && (o == null_index || lower_ub(o, len - j - 1)) && raise_lb(r.separatrix, r.phi + 1) &&
             (!hl || lower_ub(l.separatrix, l.phi));
    default:  // B4-4: l and r both stop at vertex(i, j)
      return hl && hr && (o == null_index || lower_ub(o, len - j - 1)) && raise_lb(l.separatrix, l.phi) &&
             lower_ub(l.separatrix, l.phi) && raise_lb(r.separatrix, r.phi) && lower_ub(r.separatrix, r.phi);
    }
  }

  // --- branch-and-bound ---------------------------------------------------------------
  //! A lower bound on G_W of every completion of the current node: the cost so far plus,
  //! for each separatrix not fixed yet, the cheapest track within its bounds; a
  //! separatrix and its opposite, both not fixed, are bounded together under A1
  //! (x_i + x_opp ≤ length), since their tracks cover the edges of S_i at most once.
  //! Returns max() when the bounds admit no completion of such a pair.
  std::int64_t cost_lower_bound(int d, std::int64_t cost) const {
    std::int64_t bound = cost;
    for (int e = d; e < n_; ++e) {
      const index_t k = order_[e], o = c_.opp(k);
      if (o == null_index || position_[o] < d) {
        bound += costs_->range_min(k, lb_[k], ub_[k]);
      } else if (position_[o] > e) {
        const std::int64_t* pk = costs_->prefix_row(k);
        const index_t len = c_.length(k);
        std::int64_t best = std::numeric_limits<std::int64_t>::max();
        for (index_t xk = lb_[k]; xk <= ub_[k]; ++xk) {
          const index_t hi = std::min(ub_[o], len - xk);
          if (hi >= lb_[o]) best = std::min(best, pk[xk] + costs_->range_min(o, lb_[o], hi));
        }
        if (best == std::numeric_limits<std::int64_t>::max()) return best;
        bound += best;
      }
    }
    return bound;
  }

  // --- recursion --------------------------------------------------------------------
  void poll() {
    // Parallel searches share the graph count here (serial ones stop exactly in `leaf`).
    const std::uint64_t total = shared_.published_graphs.fetch_add(graphs_ - published_) + (graphs_ - published_);
    published_ = graphs_;
    if (total > shared_.max_graphs) shared_.request_stop(Enumeration_stop::max_graphs);
    if (shared_.stop.load(std::memory_order_relaxed)) { stop_ = true; return; }
    if (Search_clock::now() > shared_.deadline) { shared_.request_stop(Enumeration_stop::time_limit); stop_ = true; }
  }

  void leaf(std::int64_t cost) {
    if (graphs_ >= shared_.max_graphs) { shared_.request_stop(Enumeration_stop::max_graphs); stop_ = true; return; }
    ++graphs_;
    if (!leaf_(x_, cost)) { shared_.request_stop(Enumeration_stop::visitor); stop_ = true; }
  }

  void go(int d, index_t j, int b, std::int64_t cost) {
    path_[d] = 8 * j + b;
    descend(d + 1, cost);
  }

  void descend(int d, std::int64_t cost) {
    if ((++nodes_ & 0xFFF) == 0) poll();
    if (stop_) return;
    if (d == cut_) { tasks_->emplace_back(path_.begin(), path_.begin() + d); return; }
    if (d == n_) { leaf(cost); return; }
    if constexpr (BranchAndBound) {
      const std::int64_t bound = infeasible_ > 0 ? no_completion : cost + open_sum_;
      assert(!costs_ || bound == cost_lower_bound(d, cost));  // the incremental sum is the bound
      if (bound > shared_.best_cost.load(std::memory_order_relaxed)) return;
    }
    const index_t i = order_[d], lo = lb_[i], hi = ub_[i], len = c_.length(i), o = c_.opp(i);
    const std::int64_t* prefix = costs_ ? costs_->prefix_row(i) : nullptr;
    // B1 and B2 (`common`) only tighten as j grows (x_opp ≤ length − j, and the crossings
    // below j): they are applied once for the whole loop, extended at each j, and only
    // the fix of x_i and the branch are undone per value. The bounds at every node are
    // those of applying `common(i, j)` afresh, so the search is the same.
    const std::size_t base = trail_.size();
    const index_t first = c_.first[i];
    index_t crossed = 0;  // B2 applied for the crossings 1..crossed
    for (index_t j = lo; j <= hi && !stop_; ++j) {
      if (j == 0) {
        // B3; no opposite: x_i = 0 is an inactive particle (extended B3).
        const std::size_t mark = trail_.size();
        fix(i, j);
        if (o != null_index && raise_lb(o, len)) go(d, j, 0, cost + (prefix ? prefix[j] : 0));
        restore(mark);
        continue;
      }
      if (o != null_index && !lower_ub(o, len - j)) break;  // B1 (doc/thesis_readings.md: upper bound)
      bool ok = true;
      for (; crossed + 1 < j && crossed + 1 < len && ok; ++crossed) {  // B2
        const Junction_crossing& l = c_.junction_left[first + crossed + 1];
        const Junction_crossing& r = c_.junction_right[first + crossed + 1];
        ok = (l.separatrix == null_index || lower_ub(l.separatrix, l.phi)) &&
             (r.separatrix == null_index || lower_ub(r.separatrix, r.phi));
      }
      if (!ok || j > ub_[i]) break;  // a crossing of S_i itself bounds x_i below j
      const std::size_t mark = trail_.size();
      fix(i, j);
      const std::int64_t cj = cost + (prefix ? prefix[j] : 0);
      if (j == len) {
        go(d, j, 0, cj);
      } else {
        const int nb = num_branches();
        for (int b = 1; b <= nb && !stop_; ++b) {
          const std::size_t m2 = trail_.size();
          if (branch(i, j, b)) go(d, j, b, cj);
          restore(m2);
        }
      }
      restore(mark);
    }
    restore(base);
  }

  struct Entry {
    enum Kind : std::uint8_t { bounds, fixed, unit };
    // Built in place (emplace_back): a temporary copied in stalls on store forwarding.
    Entry(Kind k, index_t v, index_t l, index_t u, std::int64_t o) : kind(k), var(v), lb(l), ub(u), old_unit(o) {}
    Kind kind;
    index_t var, lb, ub;
    std::int64_t old_unit;
  };

  const Separatrix_coordinates& c_;
  const Track_costs* costs_;
  Enumeration_rule rule_;
  const std::vector<index_t>& order_;
  Shared_search_state& shared_;
  Leaf& leaf_;
  int n_;
  const std::vector<index_t>* initial_lower_ = nullptr;
  const std::vector<index_t>* initial_upper_ = nullptr;
  std::vector<index_t> x_, lb_, ub_;
  std::vector<int> position_;  // of each separatrix in order_
  std::vector<char> fixed_;           // open / fixed (branch-and-bound)
  std::vector<std::int64_t> unit_;    // per separatrix: the term of the unit it holds, else 0
  std::int64_t open_sum_ = 0;         // Σ unit_ but the no_completion ones
  int infeasible_ = 0;                // units without completion
  std::vector<Entry> trail_;
  std::vector<int> path_;
  int cut_ = -1;
  std::vector<std::vector<int>>* tasks_ = nullptr;
  std::uint64_t graphs_ = 0, nodes_ = 0, published_ = 0;
  bool stop_ = false;
};

//! The separatrices in the order `o` (`Search_order`, enumeration/search_rules.h).
inline std::vector<index_t> search_order(const Separatrix_coordinates& c, Search_order o) {
  const index_t n = c.size();
  std::vector<index_t> order;
  order.reserve(n);
  if (o == Search_order::natural) {
    for (index_t i = 0; i < n; ++i) order.push_back(i);
    return order;
  }
  std::vector<char> seen(n, 0);
  std::vector<index_t> queue;
  for (index_t s = 0; s < n; ++s) {
    if (seen[s]) continue;
    queue.assign(1, s);
    seen[s] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const index_t i = queue[q];
      auto visit = [&](index_t k) {
        if (k != null_index && !seen[k]) { seen[k] = 1; queue.push_back(k); }
      };
      order.push_back(i);
      const index_t o = c.opp(i);
      if (o != null_index && !seen[o]) { seen[o] = 1; order.push_back(o); }
      for (index_t j = 1; j < c.length(i); ++j) visit(c.left(i, j).separatrix), visit(c.right(i, j).separatrix);
    }
  }
  return order;
}

} // namespace internal
} // namespace quadpart

#endif
