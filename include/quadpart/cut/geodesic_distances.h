//! \file cut/geodesic_distances.h
//! Geodesic distances on the index mesh, for the mesh cut of thesis 4.3.2 ("Geodesic
//! distance is used for these computations": terminals, and dst(S, p), dst(T, p) of
//! the data term).
//!
//! The distance is the shortest path along mesh edges weighted by their Euclidean
//! length (Dijkstra). It overestimates the true surface distance by at most the
//! zig-zag factor of a quad grid (√2 on a diagonal), which is the same for both
//! terminals and cancels in the ratio D(L_p, p) of the energy; the terminals only
//! need an order of distances. A heat-method or exact geodesic would cost a sparse
//! factorisation or an O(n² log n) window propagation per source for no visible gain
//! in the cut.
//!
//! Determinism: the queue is ordered by (distance, vertex index), relaxation is strict
//! (<), so among equal-length paths the one settled first wins; `nearest_source`
//! therefore takes, at equal distance, the source whose wave reached the vertex first
//! in that order. Results do not depend on the order of `sources` except through this
//! rule.
#ifndef QUADPART_CUT_GEODESIC_DISTANCES_H
#define QUADPART_CUT_GEODESIC_DISTANCES_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/safe_scale.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! Distance of a vertex that no source reaches (another component).
constexpr double unreachable_distance = std::numeric_limits<double>::infinity();

namespace internal {
//! Per edge, its length times `scale` (a power of two), computed on the scaled points.
inline std::vector<double> scaled_edge_lengths(const Quad_mesh& m, double scale) {
  const Quad_topology& t = m.topology;
  std::vector<double> length(t.num_edges());
  for (index_t e = 0; e < t.num_edges(); ++e) {
    const Vec3 a = m.point(t.edge_vertex(e, 0)) * scale;
    const Vec3 b = m.point(t.edge_vertex(e, 1)) * scale;
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    length[e] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return length;
}

//! Edge lengths in the mesh's safe unit (mesh/safe_scale.h): lengths whose squares
//! neither overflow nor underflow. The mesh cut only compares distances and takes their
//! ratios, which a power-of-two unit leaves unchanged; returns the unit in `scale`.
inline std::vector<double> edge_lengths_in_safe_unit(const Quad_mesh& m, double& scale) {
  scale = safe_scale(m.points);
  return scaled_edge_lengths(m, scale);
}
} // namespace internal

//! Per edge of `m`, the Euclidean length of the edge (#E entries); infinite when it
//! exceeds the largest double (coordinates of opposite signs near 1e308).
inline std::vector<double> compute_edge_lengths(const Quad_mesh& m) {
  const double s = safe_scale(m.points);
  std::vector<double> length = internal::scaled_edge_lengths(m, s);
  if (s != 1)
    for (double& l : length) l /= s;
  return length;
}

//! Options of `compute_geodesic_distances`.
struct Geodesic_distance_options {
  //! Stop once every vertex of `targets` is settled (their distances are then exact;
  //! others may be left at `unreachable_distance` or an upper bound). Empty: all.
  std::vector<index_t> targets;
};

//! Dijkstra over edge lengths from several sources (each at distance 0).
//! \param edge_length #E lengths, e.g. from `compute_edge_lengths`
//! \param sources vertex indices (duplicates allowed)
//! \param nearest_source optional, receives per vertex the index *into `sources`* of
//!        the source whose shortest path reaches it (null_index when unreachable)
//! \returns #V distances; `unreachable_distance` for vertices in no source's component
//! \throws Invalid_parameter on a source out of range or a negative edge length
inline std::vector<double> compute_geodesic_distances(const Quad_mesh& m, const std::vector<double>& edge_length,
                                                      const std::vector<index_t>& sources,
                                                      std::vector<index_t>* nearest_source = nullptr,
                                                      const Geodesic_distance_options& options = {}) {
  const Quad_topology& t = m.topology;
  const index_t nv = t.num_vertices();
  if (static_cast<index_t>(edge_length.size()) != t.num_edges())
    throw Invalid_parameter("geodesic distances: " + std::to_string(edge_length.size()) + " edge lengths for " +
                            std::to_string(t.num_edges()) + " edges");
  for (double l : edge_length)
    if (!(l >= 0)) throw Invalid_parameter("geodesic distances: negative or NaN edge length");
  std::vector<double> dist(nv, unreachable_distance);
  std::vector<index_t> from(nv, null_index);
  std::vector<char> settled(nv, 0), wanted(nv, 0);
  index_t targets_left = 0;
  for (index_t v : options.targets) {
    if (v < 0 || v >= nv) throw Invalid_parameter("geodesic distances: target " + std::to_string(v) + " out of range");
    if (!wanted[v]) { wanted[v] = 1; ++targets_left; }
  }
  using Item = std::pair<double, index_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const index_t s = sources[k];
    if (s < 0 || s >= nv) throw Invalid_parameter("geodesic distances: source " + std::to_string(s) + " out of range");
    if (dist[s] == 0) continue;  // a duplicate keeps the first index
    dist[s] = 0;
    from[s] = static_cast<index_t>(k);
    queue.push({0.0, s});
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (settled[v]) continue;
    settled[v] = 1;
    if (wanted[v] && --targets_left == 0) break;
    const index_t o0 = t.vertex_halfedge(v);
    if (o0 == null_index) continue;
    index_t o = o0;
    do {
      const index_t w = t.target(o);
      const double dw = d + edge_length[t.edge(o)];
      if (dw < dist[w]) {
        dist[w] = dw;
        from[w] = from[v];
        queue.push({dw, w});
      }
      o = t.rotate_ccw(o);
    } while (o != o0);
  }
  if (nearest_source) *nearest_source = std::move(from);
  return dist;
}

//! Distances from one source over the mesh's Euclidean edge lengths.
inline std::vector<double> compute_geodesic_distances(const Quad_mesh& m, index_t source) {
  return compute_geodesic_distances(m, compute_edge_lengths(m), std::vector<index_t>{source});
}

} // namespace quadpart

#endif
