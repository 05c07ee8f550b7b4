//! \file cut/select_terminals.h
//! Source and sink terminals of the mesh cut (thesis 4.3.2, "Selection of Terminals",
//! Fig. 4.23):
//! 1. the pair p_1, p_2 of extraordinary vertices furthest apart (geodesic distance);
//! 2. every extraordinary vertex joins the group of the nearer of p_1, p_2;
//! 3. the centre of each group is its member minimising the sum of geodesic distances
//!    to the other members (doc/thesis_readings.md, 4.3.2 terminals: "the center of the two groups");
//!    the source is the centre of p_1's group, the sink that of p_2's.
//!
//! Ties, all deterministic: the farthest pair is the first in (i, j) order of the
//! vertex-sorted list with i < j; p_1 is its smaller vertex; a vertex at equal
//! distance from p_1 and p_2 joins the source group; among equal sums the smaller
//! vertex is the centre. The distance between two extraordinary vertices a < b is the
//! one computed by the Dijkstra run from a (the runs differ only in rounding).
//!
//! Cost: one Dijkstra per extraordinary vertex but the last, each stopped once the
//! vertices after it are settled: O(k · V log V) for k extraordinary vertices.
#ifndef QUADPART_CUT_SELECT_TERMINALS_H
#define QUADPART_CUT_SELECT_TERMINALS_H

#include <quadpart/cut/geodesic_distances.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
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

//! The Dijkstra runs of `select_terminals`: run i, from the i-th of the sorted vertices,
//! stops once every later one is settled (only d[i][j], j > i, is read from it). The
//! same distances as `compute_geodesic_distances`: a settled vertex's distance is the
//! least left-to-right floating-point sum over its paths, min over its neighbours v of
//! dist(v) + length (rounding is monotone and lengths are ≥ 0), whatever order the queue
//! settles equal keys in. The adjacency is flattened once (per vertex its neighbours and
//! edge lengths, counter-clockwise), the arrays are reused and reset where a run touched
//! them: a cut's k runs cost k · O(V log V) with a small constant (thesis 4.3.2 needs the
//! k × k distances for the farthest pair, the groups and their centres).
class Terminal_dijkstra {
public:
  Terminal_dijkstra(const Quad_topology& t, const std::vector<double>& edge_length, const std::vector<index_t>& sorted)
      : source_(sorted.size()), rank_(t.num_vertices(), null_index), at_(sorted.size(), unreachable_distance) {
    const index_t nv = t.num_vertices();
    for (double l : edge_length)
      if (!(l >= 0)) throw Invalid_parameter("geodesic distances: negative or NaN edge length");
    // Vertices renumbered in breadth-first order (from each component's smallest vertex),
    // so that a run's wave reads neighbouring memory; distances do not depend on numbering.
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
    dist_.assign(n, unreachable_distance);
    settled_.assign(n, 0);
    rank_.assign(n, null_index);
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      source_[i] = number[sorted[i]];  // a vertex with a face: a target of the others
      if (source_[i] != null_index) rank_[source_[i]] = static_cast<index_t>(i);
    }
  }
  //! Per j, the distance from sorted[i] to sorted[j]: exact for j > i (unreachable:
  //! another component or an isolated vertex), unspecified for j ≤ i.
  const std::vector<double>& run(std::size_t i) {
    for (index_t v : touched_) dist_[v] = unreachable_distance, settled_[v] = 0;
    touched_.clear();
    heap_.clear();
    std::fill(at_.begin(), at_.end(), unreachable_distance);
    std::size_t left = source_.size() - 1 - i;
    const index_t s = source_[i];
    if (s == null_index) return at_;
    dist_[s] = 0;
    touched_.push_back(s);
    heap_.push(0.0, s);
    while (!heap_.empty() && left > 0) {
      const auto [dv, v] = heap_.pop();
      if (settled_[v]) continue;
      settled_[v] = 1;
      if (rank_[v] != null_index && static_cast<std::size_t>(rank_[v]) > i) --left, at_[rank_[v]] = dv;
      for (index_t q = first_[v]; q < first_[v + 1]; ++q) {
        const index_t w = arc_[q].to;
        const double dw = dv + arc_[q].length;
        if (dw < dist_[w]) {
          if (dist_[w] == unreachable_distance) touched_.push_back(w);
          dist_[w] = dw;
          heap_.push(dw, w);
        }
      }
    }
    return at_;
  }

private:
  //! A monotone priority queue (radix heap) of non-negative doubles, whose bit patterns
  //! order as unsigned integers: a key pushed is never below the last one popped (a
  //! Dijkstra's, lengths ≥ 0). Equal keys leave in any order (the distances do not depend on it).
  class Radix_heap {
  public:
    bool empty() const { return size_ == 0; }
    void clear() {
      for (auto& b : bucket_) b.clear();
      size_ = 0, last_ = 0;
    }
    void push(double key, index_t v) {
      const std::uint64_t k = bits(key);
      bucket_[slot(k)].push_back({k, v});
      ++size_;
    }
    std::pair<double, index_t> pop() {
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
      double key;
      std::memcpy(&key, &e.first, sizeof key);
      return {key, e.second};
    }

  private:
    static std::uint64_t bits(double x) {
      std::uint64_t k;
      std::memcpy(&k, &x, sizeof k);
      return k;
    }
    std::size_t slot(std::uint64_t k) const { return k == last_ ? 0 : 64 - static_cast<std::size_t>(__builtin_clzll(k ^ last_)); }
    std::array<std::vector<std::pair<std::uint64_t, index_t>>, 65> bucket_;
    std::size_t size_ = 0;
    std::uint64_t last_ = 0;
  };
  struct Arc {
    double length;
    index_t to;
  };
  std::vector<index_t> source_, rank_, first_, touched_;
  std::vector<Arc> arc_;
  std::vector<double> dist_, at_;
  std::vector<char> settled_;
  Radix_heap heap_;
};

} // namespace internal

//! Terminals from a given set of irregular vertices (thesis 4.3.2 uses the
//! extraordinary vertices; see the overload below).
//! \pre the vertices lie in one connected component of `m`
//! \throws Invalid_parameter for a vertex out of range,
//!         Invalid_input when two of them are not connected
inline Cut_terminals select_terminals(const Quad_mesh& m, std::vector<index_t> irregular) {
  const Quad_topology& t = m.topology;
  for (index_t v : irregular)
    if (v < 0 || v >= t.num_vertices())
      throw Invalid_parameter("select_terminals: vertex " + std::to_string(v) + " out of range");
  std::sort(irregular.begin(), irregular.end());
  irregular.erase(std::unique(irregular.begin(), irregular.end()), irregular.end());
  Cut_terminals out;
  const std::size_t k = irregular.size();
  if (k < 2) return out;

  // d[i][j], i < j, from the run of vertex i; mirrored for j < i.
  double unit = 1;  // lengths in a unit whose squares stay finite: the order of distances is kept
  const std::vector<double> length = internal::edge_lengths_in_safe_unit(m, unit);
  std::vector<std::vector<double>> d(k, std::vector<double>(k, 0.0));
  internal::Terminal_dijkstra dijkstra(t, length, irregular);
  for (std::size_t i = 0; i + 1 < k; ++i) {
    const std::vector<double>& di = dijkstra.run(i);
    for (std::size_t j = i + 1; j < k; ++j) {
      if (di[j] == unreachable_distance)
        throw Invalid_input("select_terminals: vertices " + std::to_string(irregular[i]) + " and " +
                            std::to_string(irregular[j]) + " are not connected");
      d[i][j] = d[j][i] = di[j];
    }
  }

  std::size_t a = 0, b = 1;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j)
      if (d[i][j] > d[a][b]) { a = i; b = j; }
  out.p1 = irregular[a];
  out.p2 = irregular[b];
  out.farthest_distance = d[a][b] / unit;

  std::vector<std::size_t> group[2];
  for (std::size_t i = 0; i < k; ++i) {
    const bool to_sink = i == b || (i != a && d[i][b] < d[i][a]);
    group[to_sink ? 1 : 0].push_back(i);
  }
  index_t centre[2];
  for (int g = 0; g < 2; ++g) {
    double best = unreachable_distance;
    centre[g] = null_index;
    for (std::size_t i : group[g]) {  // ascending vertex order: strict < keeps the smaller on ties
      double sum = 0;
      for (std::size_t j : group[g]) sum += d[i][j];
      if (sum < best) { best = sum; centre[g] = irregular[i]; }
    }
    for (std::size_t i : group[g]) (g == 0 ? out.source_group : out.sink_group).push_back(irregular[i]);
  }
  out.source = centre[0];
  out.sink = centre[1];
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
