//! \file cut/select_terminals.h
//! Source and sink terminals of the mesh cut (thesis 4.3.2, "Selection of Terminals",
//! Fig. 4.23):
//! 1. the pair p_1, p_2 of extraordinary vertices furthest apart (geodesic distance);
//! 2. every extraordinary vertex joins the group of the nearer of p_1, p_2;
//! 3. the centre of each group is its member minimising the sum of geodesic distances
//!    to the other members (doc/thesis_readings.md, 4.3.2 terminals: "the center of the two groups");
//!    the source is the centre of p_1's group, the sink that of p_2's.
//!
//! Distances (our rule, the thesis only says "geodesic distance"): shortest paths over
//! the edges with each edge length rounded to an integer number of quanta, a power of two
//! small enough that the longest edge has fewer than 2^b quanta (b ≤ 40, smaller only when
//! V · k · 2^b would exceed 2^63, k the number of extraordinary vertices). Sums of
//! integers are exact, so d(x, y) = d(y, x) whichever run computes it, the triangle
//! inequality holds exactly and every bound below is exact: the terminals are those of
//! the plain definition (all k² distances) bit for bit, found with far fewer runs. The
//! rounding moves a distance by at most half a quantum per edge, 2^-(b+1) of the longest
//! edge (neptune's first cut, 51,119 vertices of which 344 extraordinary: b = 38).
//!
//! Ties, all deterministic: the farthest pair is the first in (i, j) order of the
//! vertex-sorted list with i < j; a vertex at equal distance from p_1 and p_2 joins the
//! source group; among equal sums the smaller vertex is the centre.
//!
//! Cost (the thesis, on Table 4.1: "Computation of the geodesic distance ... dominates the
//! processing time in this step"): the plain definition needs a Dijkstra run from every
//! extraordinary vertex, k runs of O(V log V) per cut. Here
//! - the farthest pair comes from the bounding-diameter scheme (after Takes and Kosters):
//!   a run from s gives its eccentricity e(s) = max_q d(s, q) and, for every q, the bounds
//!   d(s, q) ≤ e(q) ≤ d(s, q) + e(s); runs alternate between the vertex with the largest
//!   upper and the one with the largest lower bound while a vertex not yet run can still
//!   reach the best distance found: its upper bound reaches it and, when the candidates
//!   are few enough to test their pairs, d(x, y) ≤ min_s d(s, x) + d(s, y) reaches it for
//!   one of its pairs;
//! - each centre comes from candidates in increasing order of a lower bound of their sum,
//!   Σ_y max_s |d(s, x) − d(s, y)| over the runs s made (triangle inequality; for groups
//!   above 2,048 members the weaker max_s Σ_y |d(s, x) − d(s, y)|); a candidate is run
//!   (stopped once its group is settled), which raises the bounds, until the next bound
//!   exceeds the best sum.
//! Measured on neptune's pipeline (enum, χ = 20): 144 cuts, Σ k·V = 56.0 M vertex visits for
//! the plain definition against at most 6.7 M (runs × V) here; the first cut (V = 51,119, k = 344)
//! takes 19 runs instead of 344.
#ifndef QUADPART_CUT_SELECT_TERMINALS_H
#define QUADPART_CUT_SELECT_TERMINALS_H

#include <quadpart/cut/geodesic_distances.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! The terminals of one mesh cut and the two groups of extraordinary vertices.
struct Cut_terminals {
  index_t source = null_index;          //!< the source terminal S (a mesh vertex)
  index_t sink = null_index;            //!< the sink terminal T (a mesh vertex)
  index_t p1 = null_index, p2 = null_index;  //!< the farthest pair (p1 < p2 by vertex index unless given)
  double farthest_distance = 0;         //!< dst(p1, p2)
  std::vector<index_t> source_group;    //!< vertices grouped with p1 (ascending)
  std::vector<index_t> sink_group;      //!< vertices grouped with p2 (ascending)
  //! False when fewer than two extraordinary vertices were given: nothing to separate.
  bool found() const { return source != null_index && sink != null_index; }
};

namespace internal {

//! Unreachable in `Terminal_dijkstra` distances.
constexpr std::uint64_t unreachable_quanta = std::numeric_limits<std::uint64_t>::max();

//! Edge lengths as integer quanta for `k` terminals (file comment): the quantum is a
//! power of two in the mesh's safe unit, returned in `quantum` (so a distance D is
//! D · quantum / unit in the mesh's unit).
//! \throws Invalid_input when a length is not finite
inline std::vector<std::uint64_t> terminal_edge_lengths(const Quad_mesh& m, std::size_t k, double& quantum,
                                                        double& unit) {
  const std::vector<double> length = edge_lengths_in_safe_unit(m, unit);
  double longest = 0;
  for (std::size_t e = 0; e < length.size(); ++e) {
    if (!std::isfinite(length[e]) || length[e] < 0)
      throw Invalid_input("select_terminals: edge " + std::to_string(e) + " has no finite length");
    longest = std::max(longest, length[e]);
  }
  auto bits = [](std::uint64_t n) { int b = 0; while (n) ++b, n >>= 1; return b; };
  const int b = std::max(1, std::min(40, 63 - bits(static_cast<std::uint64_t>(m.topology.num_vertices())) -
                                             bits(static_cast<std::uint64_t>(k))));
  quantum = longest > 0 ? std::ldexp(1.0, std::ilogb(longest) + 1 - b) : 1.0;  // longest / quantum < 2^b
  std::vector<std::uint64_t> q(length.size());
  for (std::size_t e = 0; e < length.size(); ++e) q[e] = static_cast<std::uint64_t>(std::nearbyint(length[e] / quantum));
  return q;
}

//! The Dijkstra runs of `select_terminals` over integer edge lengths: run i, from the i-th
//! of the sorted vertices, stops once every wanted one of them is settled. The adjacency
//! is flattened once (per vertex its neighbours and edge lengths, counter-clockwise, with
//! the vertices renumbered breadth-first so a run's wave reads neighbouring memory), the
//! arrays are reused and reset where a run touched them.
class Terminal_dijkstra {
public:
  Terminal_dijkstra(const Quad_topology& t, const std::vector<std::uint64_t>& edge_length,
                    const std::vector<index_t>& sorted)
      : source_(sorted.size()), at_(sorted.size(), unreachable_quanta) {
    const index_t nv = t.num_vertices();
    std::vector<index_t> order, number(nv, null_index);
    order.reserve(nv);
    for (index_t r = 0; r < nv; ++r) {
      if (number[r] != null_index || t.is_isolated(r)) continue;
      number[r] = static_cast<index_t>(order.size());
      order.push_back(r);
      for (std::size_t q = order.size() - 1; q < order.size(); ++q) {
        const index_t o0 = t.vertex_halfedge(order[q]);
        index_t o = o0;
        do {
          const index_t w = t.target(o);
          if (number[w] == null_index) number[w] = static_cast<index_t>(order.size()), order.push_back(w);
          o = t.rotate_ccw(o);
        } while (o != o0);
      }
    }
    const index_t n = static_cast<index_t>(order.size());
    first_.assign(n + 1, 0);
    for (index_t x = 0; x < n; ++x) {
      first_[x] = static_cast<index_t>(arc_.size());
      const index_t o0 = t.vertex_halfedge(order[x]);
      index_t o = o0;
      do {
        arc_.push_back({edge_length[t.edge(o)], number[t.target(o)]});
        o = t.rotate_ccw(o);
      } while (o != o0);
    }
    first_[n] = static_cast<index_t>(arc_.size());
    dist_.assign(n, unreachable_quanta);
    settled_.assign(n, 0);
    rank_.assign(n, null_index);
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      source_[i] = number[sorted[i]];  // null for an isolated vertex
      if (source_[i] != null_index) rank_[source_[i]] = static_cast<index_t>(i);
    }
  }
  //! Per rank j, d(sorted[i], sorted[j]), exact for every wanted j (`wanted[j]` != 0, or
  //! all when `wanted` is null; unreachable: another component or an isolated vertex),
  //! unspecified for the others. Counts the run in `runs()`.
  const std::vector<std::uint64_t>& run(std::size_t i, const std::vector<char>* wanted = nullptr) {
    ++runs_;
    for (index_t v : touched_) dist_[v] = unreachable_quanta, settled_[v] = 0;
    touched_.clear();
    heap_.clear();
    std::fill(at_.begin(), at_.end(), unreachable_quanta);
    std::size_t left = 0;
    for (std::size_t j = 0; j < source_.size(); ++j)
      if ((!wanted || (*wanted)[j]) && source_[j] != null_index) ++left;
    const index_t s = source_[i];
    if (s == null_index) return at_;
    dist_[s] = 0;
    touched_.push_back(s);
    heap_.push(0, s);
    while (!heap_.empty() && left > 0) {
      const auto [dv, v] = heap_.pop();
      if (settled_[v]) continue;
      settled_[v] = 1;
      const index_t r = rank_[v];
      if (r != null_index) {
        at_[r] = dv;
        if (!wanted || (*wanted)[r]) --left;
      }
      for (index_t q = first_[v]; q < first_[v + 1]; ++q) {
        const index_t w = arc_[q].to;
        const std::uint64_t dw = dv + arc_[q].length;
        if (dw < dist_[w]) {
          if (dist_[w] == unreachable_quanta) touched_.push_back(w);
          dist_[w] = dw;
          heap_.push(dw, w);
        }
      }
    }
    return at_;
  }
  std::size_t runs() const { return runs_; }

private:
  //! A monotone priority queue (radix heap) of unsigned keys: a key pushed is never below
  //! the last one popped (a Dijkstra's, lengths ≥ 0). Equal keys leave in any order (the
  //! distances do not depend on it).
  class Radix_heap {
  public:
    bool empty() const { return size_ == 0; }
    void clear() {
      for (auto& b : bucket_) b.clear();
      size_ = 0, last_ = 0;
    }
    void push(std::uint64_t key, index_t v) {
      bucket_[slot(key)].push_back({key, v});
      ++size_;
    }
    std::pair<std::uint64_t, index_t> pop() {
      if (bucket_[0].empty()) {
        std::size_t b = 1;
        while (bucket_[b].empty()) ++b;
        std::uint64_t low = bucket_[b][0].first;
        for (const auto& e : bucket_[b]) low = std::min(low, e.first);
        last_ = low;
        for (const auto& e : bucket_[b]) bucket_[slot(e.first)].push_back(e);
        bucket_[b].clear();
      }
      const auto e = bucket_[0].back();
      bucket_[0].pop_back();
      --size_;
      return e;
    }

  private:
    std::size_t slot(std::uint64_t k) const { return k == last_ ? 0 : 64 - static_cast<std::size_t>(__builtin_clzll(k ^ last_)); }
    std::array<std::vector<std::pair<std::uint64_t, index_t>>, 65> bucket_;
    std::size_t size_ = 0;
    std::uint64_t last_ = 0;
  };
  struct Arc {
    std::uint64_t length;
    index_t to;
  };
  std::vector<index_t> source_, rank_, first_, touched_;
  std::vector<Arc> arc_;
  std::vector<std::uint64_t> dist_, at_;
  std::vector<char> settled_;
  Radix_heap heap_;
  std::size_t runs_ = 0;
};

//! Σ_j |v − values_j| for a sorted `values` with prefix sums `prefix` (prefix[0] = 0).
inline std::uint64_t sum_of_differences(std::uint64_t v, const std::vector<std::uint64_t>& values,
                                        const std::vector<std::uint64_t>& prefix) {
  const std::size_t n = values.size();
  const std::size_t c = static_cast<std::size_t>(std::upper_bound(values.begin(), values.end(), v) - values.begin());
  return (v * c - prefix[c]) + ((prefix[n] - prefix[c]) - v * (n - c));
}

//! Groups of more members than this bound their centres' sums per run, not per pair
//! (file comment): the pairwise bounds take n² memory.
constexpr std::size_t pairwise_bound_members = 2048;

//! `select_terminals` with the group size above which the per-run bound is used as a
//! parameter (`pairwise_bound_members` there; lower here only to test that branch on
//! small inputs). The terminals do not depend on it, only the runs made.
inline Cut_terminals select_terminals_bounded(const Quad_mesh& m, std::vector<index_t> irregular, std::size_t* runs,
                                              std::size_t pairwise_members);

} // namespace internal

//! Terminals from a given set of irregular vertices (thesis 4.3.2 uses the
//! extraordinary vertices; see the overload below). `runs`, when given, receives the
//! number of Dijkstra runs made (the plain definition makes one per vertex).
//! \pre the vertices lie in one connected component of `m`
//! \throws Invalid_parameter for a vertex out of range,
//!         Invalid_input when two of them are not connected
inline Cut_terminals select_terminals(const Quad_mesh& m, std::vector<index_t> irregular, std::size_t* runs = nullptr) {
  return internal::select_terminals_bounded(m, std::move(irregular), runs, internal::pairwise_bound_members);
}

inline Cut_terminals internal::select_terminals_bounded(const Quad_mesh& m, std::vector<index_t> irregular,
                                                        std::size_t* runs, std::size_t pairwise_members) {
  using internal::unreachable_quanta;
  using Quanta = std::uint64_t;
  const Quad_topology& t = m.topology;
  for (index_t v : irregular)
    if (v < 0 || v >= t.num_vertices())
      throw Invalid_parameter("select_terminals: vertex " + std::to_string(v) + " out of range");
  std::sort(irregular.begin(), irregular.end());
  irregular.erase(std::unique(irregular.begin(), irregular.end()), irregular.end());
  Cut_terminals out;
  const std::size_t k = irregular.size();
  if (runs) *runs = 0;
  if (k < 2) return out;

  double quantum = 1, unit = 1;
  const std::vector<Quanta> length = internal::terminal_edge_lengths(m, k, quantum, unit);
  internal::Terminal_dijkstra dijkstra(t, length, irregular);
  std::vector<std::vector<Quanta>> row(k);  // row[s]: d(s, ·) to every vertex, once s is run
  auto full_row = [&](std::size_t s) -> const std::vector<Quanta>& {
    if (row[s].empty()) {
      row[s] = dijkstra.run(s);
      for (std::size_t j = 0; j < k; ++j)
        if (row[s][j] == unreachable_quanta)
          throw Invalid_input("select_terminals: vertices " + std::to_string(irregular[std::min(s, j)]) + " and " +
                              std::to_string(irregular[std::max(s, j)]) + " are not connected");
    }
    return row[s];
  };

  // 1. The farthest pair (bounding diameters): lo/hi bound each vertex's eccentricity.
  std::vector<Quanta> lo(k, 0), hi(k, unreachable_quanta);
  Quanta best = 0;
  std::size_t a = 0, b = 1;
  auto absorb = [&](std::size_t s) {
    const std::vector<Quanta>& r = full_row(s);
    const Quanta ecc = *std::max_element(r.begin(), r.end());
    for (std::size_t j = 0; j < k; ++j) {
      if (j == s) continue;
      const std::size_t i0 = std::min(s, j), j0 = std::max(s, j);
      if (r[j] > best || (r[j] == best && std::make_pair(i0, j0) < std::make_pair(a, b))) best = r[j], a = i0, b = j0;
      lo[j] = std::max(lo[j], r[j]);
      hi[j] = std::min(hi[j], r[j] + ecc);  // < 2^64: both below 2^63
    }
    lo[s] = hi[s] = ecc;
  };
  absorb(0);
  // Pairs of vertices not yet run bound each other too: d(j, q) ≤ d(s, j) + d(s, q) for
  // every run s. That test costs |C|² per run for the candidates C, so it is made when
  // that is at most a few Dijkstra runs' worth of work.
  const std::size_t budget = 8 * static_cast<std::size_t>(t.num_vertices()) + 4096;
  std::vector<std::size_t> sources{0}, candidates;
  for (bool by_upper = true;; by_upper = !by_upper) {
    // A vertex not yet run whose upper bound reaches the best distance may be in a pair
    // at least as far (or an equal pair earlier in (i, j) order).
    candidates.clear();
    for (std::size_t j = 0; j < k; ++j)
      if (row[j].empty() && hi[j] >= best) candidates.push_back(j);
    const std::size_t c = candidates.size();
    if (c > 1 && c * c <= budget / sources.size()) {
      std::vector<char> needed(c, 0);
      for (std::size_t x = 0; x < c; ++x)
        for (std::size_t y = x + 1; y < c; ++y) {
          if (needed[x] && needed[y]) continue;
          Quanta bound = unreachable_quanta;
          for (std::size_t s : sources) bound = std::min(bound, row[s][candidates[x]] + row[s][candidates[y]]);
          if (bound >= best) needed[x] = needed[y] = 1;
        }
      std::size_t kept = 0;
      for (std::size_t x = 0; x < c; ++x)
        if (needed[x]) candidates[kept++] = candidates[x];
      candidates.resize(kept);
    } else if (c == 1) {
      candidates.clear();  // its pairs with run vertices are known: none can be farther
    }
    if (candidates.empty()) break;
    std::size_t pick = candidates.front();
    for (std::size_t j : candidates)
      if (by_upper ? hi[j] > hi[pick] : lo[j] > lo[pick]) pick = j;
    absorb(pick);
    sources.push_back(pick);
  }
  out.p1 = irregular[a];
  out.p2 = irregular[b];
  out.farthest_distance = static_cast<double>(best) * quantum / unit;

  // 2. The groups, by the nearer of p1 and p2.
  const std::vector<Quanta>& da = full_row(a);
  const std::vector<Quanta>& db = full_row(b);
  std::vector<std::size_t> group[2];
  for (std::size_t i = 0; i < k; ++i) group[i == b || (i != a && db[i] < da[i]) ? 1 : 0].push_back(i);

  // 3. The centres: candidates by a lower bound of their sum (file comment).
  index_t centre[2];
  for (int g = 0; g < 2; ++g) {
    const std::vector<std::size_t>& members = group[g];
    const std::size_t n = members.size();
    std::vector<char> wanted(k, 0);
    for (std::size_t i : members) wanted[i] = 1;
    // Lower bounds of each member's sum from the runs made: with few members, per pair
    // max_s |d(s, x) − d(s, y)| summed over y; otherwise the weaker per run
    // max_s Σ_y |d(s, x) − d(s, y)| (sorted distances and prefix sums, O(n log n) a run).
    const bool pairwise = n <= pairwise_members;
    std::vector<Quanta> bound(n, 0), values(n), prefix(n + 1), pair(pairwise ? n * n : 0, 0);
    auto raise_bounds = [&](const std::vector<Quanta>& r) {
      if (pairwise) {
        for (std::size_t x = 0; x < n; ++x) {
          const Quanta rx = r[members[x]];
          Quanta* px = &pair[x * n];
          Quanta sum = 0;
          for (std::size_t y = 0; y < n; ++y) {
            const Quanta ry = r[members[y]];
            px[y] = std::max(px[y], rx > ry ? rx - ry : ry - rx);
            sum += px[y];
          }
          bound[x] = sum;
        }
        return;
      }
      for (std::size_t x = 0; x < n; ++x) values[x] = r[members[x]];
      std::sort(values.begin(), values.end());
      prefix[0] = 0;
      for (std::size_t x = 0; x < n; ++x) prefix[x + 1] = prefix[x] + values[x];
      for (std::size_t x = 0; x < n; ++x)
        bound[x] = std::max(bound[x], internal::sum_of_differences(r[members[x]], values, prefix));
    };
    for (std::size_t s = 0; s < k; ++s)
      if (!row[s].empty()) raise_bounds(row[s]);
    std::vector<char> done(n, 0);
    Quanta best_sum = unreachable_quanta;
    std::size_t best_x = n;
    for (;;) {
      std::size_t x = n;
      for (std::size_t y = 0; y < n; ++y)  // the smallest bound, ties to the smaller vertex
        if (!done[y] && (x == n || bound[y] < bound[x])) x = y;
      if (x == n || bound[x] > best_sum) break;
      done[x] = 1;
      if (bound[x] == best_sum && x > best_x) continue;  // equal at best: loses the tie
      const std::vector<Quanta>& r = row[members[x]].empty() ? dijkstra.run(members[x], &wanted) : row[members[x]];
      Quanta sum = 0;
      for (std::size_t j : members) {
        if (r[j] == unreachable_quanta)
          throw Invalid_input("select_terminals: vertices " + std::to_string(irregular[members[x]]) + " and " +
                              std::to_string(irregular[j]) + " are not connected");
        sum += r[j];
      }
      if (sum < best_sum || (sum == best_sum && x < best_x)) best_sum = sum, best_x = x;
      raise_bounds(r);
    }
    centre[g] = irregular[members[best_x]];
    for (std::size_t i : members) (g == 0 ? out.source_group : out.sink_group).push_back(irregular[i]);
  }
  out.source = centre[0];
  out.sink = centre[1];
  if (runs) *runs = dijkstra.runs();
  return out;
}

//! Terminals from the extraordinary vertices of `m` (`Quad_topology::is_extraordinary`,
//! boundary ones included: on a sub-mesh, cut-boundary vertices of valence ≥ 4 start
//! separatrices too, thesis 4.3.2 "Extended Enumeration Algorithm").
inline Cut_terminals select_terminals(const Quad_mesh& m) {
  std::vector<index_t> ev;
  for (index_t v = 0; v < m.topology.num_vertices(); ++v)
    if (m.topology.is_extraordinary(v)) ev.push_back(v);
  return select_terminals(m, std::move(ev));
}

} // namespace quadpart

#endif
