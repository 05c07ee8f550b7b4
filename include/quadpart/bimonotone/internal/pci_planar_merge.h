//! \file bimonotone/internal/pci_planar_merge.h
//! The merges of PCI (`improve_partition_configuration`): the planar merge of thesis 3.6.1
//! and the absorption after the growth of 3.6.3 (`Pci_absorption::whole_neighbours`).
//! Both merge two neighbouring partitions when no feature edge separates them and their
//! union is a bi-monotone region (`Bimonotone_region_checker`) that meets the shape
//! control; the planar merge also needs both partitions and their union planar (T_Γ0).
//! The rules, their order and the deviations from the thesis are documented in
//! bimonotone/improve_partition_configuration.h (paragraphs "3.6.1, planar merge",
//! "Shape control of a union" and "Absorption").
#ifndef QUADPART_BIMONOTONE_INTERNAL_PCI_PLANAR_MERGE_H
#define QUADPART_BIMONOTONE_INTERNAL_PCI_PLANAR_MERGE_H

#include <quadpart/bimonotone/internal/pci_partitions.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/partition_configuration_options.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

//! The planar merge (3.6.1) and the absorption on the partitions `s`.
template <class Traits>
class Pci_merger {
public:
  explicit Pci_merger(Pci_partitions<Traits>& s) : s_(s) {}

  // --- 3.6.1 -----------------------------------------------------------------------------
  void merge_planar() {
    std::vector<char> planar(s_.parts.size());
    std::vector<Vec3> normal(s_.parts.size());
    for (std::size_t p = 0; p < s_.parts.size(); ++p) {
      planar[p] = s_.traits.is_planar(s_.n, s_.parts[p].faces, s_.o.planarity);
      normal[p] = s_.traits.partition_normal(s_.n, s_.parts[p].faces);
    }
    std::set<std::pair<index_t, index_t>> tried;  // ids are never reused, so a pair once refused stays refused
    for (bool changed = true; changed;) {
      changed = false;
      std::vector<std::pair<index_t, index_t>> pairs;
      std::set<std::pair<index_t, index_t>> separated;  // by a feature edge
      for (index_t e = 0; e < s_.t.num_edges(); ++e) {
        if (s_.t.is_boundary_edge(e)) continue;
        const index_t h = s_.t.edge_halfedge(e);
        index_t a = s_.part[s_.t.face(h)], b = s_.part[s_.t.face(s_.t.twin(h))];
        if (a == b || !planar[a] || !planar[b]) continue;
        if (a > b) std::swap(a, b);
        if (s_.in.edge_is_feature[e]) separated.emplace(a, b);
        pairs.emplace_back(a, b);
      }
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      for (const auto& ab : pairs) {
        const index_t a = ab.first, b = ab.second;
        if (!s_.parts[a].alive || !s_.parts[b].alive || separated.count(ab) || tried.count(ab)) continue;
        if (!(s_.traits.normal_difference(normal[a], normal[b]) < s_.o.planarity)) {
          tried.insert(ab);
          continue;
        }
        std::vector<index_t> u = s_.parts[a].faces;
        u.insert(u.end(), s_.parts[b].faces.begin(), s_.parts[b].faces.end());
        if (s_.checker.check(u) != Bimonotone_region_defect::none ||
            (s_.o.planar_merge_shape == Pci_merge_shape::shape_control && !s_.union_shape_ok(u)) ||
            !s_.traits.is_planar(s_.n, u, s_.o.planarity)) {
          tried.insert(ab);
          continue;
        }
        s_.adopt_development(u);
        s_.parts[a].alive = s_.parts[b].alive = false;
        const index_t c = s_.new_part(std::move(u));
        planar.push_back(1);
        normal.push_back(s_.traits.partition_normal(s_.n, s_.parts[c].faces));
        changed = true;
      }
    }
  }

  // --- absorption (after 3.6.3; `Pci_absorption::whole_neighbours`) ----------------------
  void absorb() {
    // The edges between two partitions: merges only remove such edges, never add any.
    std::vector<index_t> seams;
    for (index_t e = 0; e < s_.t.num_edges(); ++e) {
      if (s_.t.is_boundary_edge(e)) continue;
      const index_t h = s_.t.edge_halfedge(e);
      if (s_.part[s_.t.face(h)] != s_.part[s_.t.face(s_.t.twin(h))]) seams.push_back(e);
    }
    std::set<std::pair<index_t, index_t>> tried;  // ids are never reused
    std::vector<std::pair<index_t, index_t>> pairs, separated;
    for (bool changed = true; changed;) {
      changed = false;
      pairs.clear();
      separated.clear();
      std::size_t kept = 0;
      for (index_t e : seams) {
        const index_t h = s_.t.edge_halfedge(e);
        index_t a = s_.part[s_.t.face(h)], b = s_.part[s_.t.face(s_.t.twin(h))];
        if (a == b) continue;
        seams[kept++] = e;
        if (a > b) std::swap(a, b);
        (s_.in.edge_is_feature[e] ? separated : pairs).emplace_back(a, b);
      }
      seams.resize(kept);
      std::sort(separated.begin(), separated.end());
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      // Smallest pairs first: remnants go before large partitions meet.
      auto key = [&](const std::pair<index_t, index_t>& p) {
        const std::size_t x = s_.parts[p.first].faces.size(), y = s_.parts[p.second].faces.size();
        return std::make_pair(std::min(x, y), std::max(x, y));
      };
      std::stable_sort(pairs.begin(), pairs.end(), [&](const auto& x, const auto& y) { return key(x) < key(y); });
      for (const auto& ab : pairs) {
        const index_t a = ab.first, b = ab.second;
        if (!s_.parts[a].alive || !s_.parts[b].alive || tried.count(ab)) continue;
        tried.insert(ab);
        if (std::binary_search(separated.begin(), separated.end(), ab)) continue;  // a feature edge between
        std::vector<index_t> u = s_.parts[a].faces;
        u.insert(u.end(), s_.parts[b].faces.begin(), s_.parts[b].faces.end());
        if (s_.checker.check(u) != Bimonotone_region_defect::none || !s_.union_shape_ok(u)) continue;
        s_.adopt_development(u);
        s_.parts[a].alive = s_.parts[b].alive = false;
        const index_t c = s_.new_part(std::move(u));
        s_.parts[c].processed = true;
        changed = true;
      }
    }
  }

private:
  Pci_partitions<Traits>& s_;
};

}  // namespace internal
}  // namespace quadpart

#endif
