//! \file enumeration/internal/track_costs.h
//! Prefix sums of the path cost F along every separatrix, per junction coordinate, so
//! that G_W of a coordinate vector is Σ_i prefix_i[x_i] (thesis 4.1: F is a sum over
//! the edges of a path, and a track is the prefix of S_i up to x_i; tracks of valid
//! coordinates never share an edge, A1, and never stop mid-edge).
//!
//! Costs are held in fixed point (2^-32 units, int64): sums are then exact and
//! independent of their order, so equal graphs have equal costs whatever coordinates
//! represent them, serial and parallel searches agree bit for bit, and branch-and-bound
//! prunes without a rounding tolerance. The rounding of each edge cost is below 2^-33,
//! far under any meaningful cost difference.
#ifndef QUADPART_ENUMERATION_INTERNAL_TRACK_COSTS_H
#define QUADPART_ENUMERATION_INTERNAL_TRACK_COSTS_H

#include <quadpart/enumeration/separatrix_coordinates.h>
#include <quadpart/exceptions.h>
#include <quadpart/layout/path_cost.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace quadpart {
namespace internal {

constexpr double cost_scale = 4294967296.0;  // 2^32
inline std::int64_t quantize_cost(double c) { return static_cast<std::int64_t>(std::llround(c * cost_scale)); }
inline double dequantize_cost(std::int64_t q) { return static_cast<double>(q) / cost_scale; }

//! prefix(i, j): fixed-point cost of the track of S_i that stops at junction j.
//! range_min(i, a, b): min over j ∈ [a, b] of prefix(i, j) (sparse table), for the
//! branch-and-bound lower bound.
class Track_costs {
public:
  Track_costs() = default;
  Track_costs(const Quad_mesh& m, const Base_complex& bc, const Separatrix_coordinates& c,
              const std::vector<double>& theta_deg, const Path_cost_parameters& p) {
    const Quad_topology& t = m.topology;
    if (static_cast<index_t>(theta_deg.size()) != t.num_edges())
      throw Invalid_parameter("dihedral angles: " + std::to_string(theta_deg.size()) + " given for " +
                              std::to_string(t.num_edges()) + " edges");
    first_ = c.first;
    prefix_.resize(c.first.back());
    for (index_t i = 0; i < c.size(); ++i) {
      const Separatrix& s = bc.separatrices[i];
      std::int64_t sum = 0;
      index_t p0 = 0;
      prefix_[first_[i]] = 0;
      for (index_t j = 1; j <= c.length(i); ++j) {
        for (index_t q = p0; q < c.position(i, j); ++q) sum += quantize_cost(edge_cost(theta_deg[t.edge(s.halfedges[q])], p));
        p0 = c.position(i, j);
        prefix_[first_[i] + j] = sum;
      }
    }
    build_sparse_table(c);
  }

  std::int64_t prefix(index_t i, index_t j) const { return prefix_[first_[i] + j]; }
  const std::int64_t* prefix_row(index_t i) const { return prefix_.data() + first_[i]; }

  std::int64_t range_min(index_t i, index_t a, index_t b) const {
    const index_t len = b - a + 1;
    const int k = log2_[len];
    const std::int64_t* lvl = table_[k].data() + first_[i];
    return std::min(lvl[a], lvl[b - (index_t(1) << k) + 1]);
  }

  //! Σ_i prefix(i, x_i) (exact).
  std::int64_t total(const std::vector<index_t>& x) const {
    std::int64_t sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sum += prefix(static_cast<index_t>(i), x[i]);
    return sum;
  }

private:
  void build_sparse_table(const Separatrix_coordinates& c) {
    index_t max_len = 1;
    for (index_t i = 0; i < c.size(); ++i) max_len = std::max(max_len, c.length(i) + 1);
    log2_.assign(max_len + 1, 0);
    for (index_t k = 2; k <= max_len; ++k) log2_[k] = log2_[k / 2] + 1;
    table_.assign(log2_[max_len] + 1, prefix_);
    for (std::size_t k = 1; k < table_.size(); ++k)
      for (index_t i = 0; i < c.size(); ++i) {
        const index_t n = c.length(i) + 1, w = index_t(1) << (k - 1);
        for (index_t j = 0; j + 2 * w <= n; ++j)
          table_[k][first_[i] + j] = std::min(table_[k - 1][first_[i] + j], table_[k - 1][first_[i] + j + w]);
      }
  }

  std::vector<index_t> first_;
  std::vector<std::int64_t> prefix_;
  std::vector<std::vector<std::int64_t>> table_;
  std::vector<int> log2_;
};

} // namespace internal
} // namespace quadpart

#endif
