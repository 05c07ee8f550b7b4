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
//! Cost: one Dijkstra per extraordinary vertex, each stopped once all of them are
//! settled: O(k · V log V) for k extraordinary vertices.
#ifndef QUADPART_CUT_SELECT_TERMINALS_H
#define QUADPART_CUT_SELECT_TERMINALS_H

#include <quadpart/cut/geodesic_distances.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <string>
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
  Geodesic_distance_options options;
  options.targets = irregular;
  for (std::size_t i = 0; i + 1 < k; ++i) {
    const std::vector<double> di = compute_geodesic_distances(m, length, {irregular[i]}, nullptr, options);
    for (std::size_t j = i + 1; j < k; ++j) {
      if (di[irregular[j]] == unreachable_distance)
        throw Invalid_input("select_terminals: vertices " + std::to_string(irregular[i]) + " and " +
                            std::to_string(irregular[j]) + " are not connected");
      d[i][j] = d[j][i] = di[irregular[j]];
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
