//! \file optimisation/internal/local_layout_check.h
//! Whether the patch layout stays valid (`compute_patch_layout(...).checks.all()`)
//! after a few graph edges change, decided from the patches around the changed edges
//! instead of the whole mesh (issue 4: PF operations and flat-path removals must not
//! pay O(E) each). Exactly the same answer as the full check (test/optimisation checks
//! it on every applied and every refused edit of the pipeline on all real meshes):
//!
//! - A patch (flood-fill group) that contains no face next to a changed edge is the same
//!   face set, with the same boundary, before and after, so its check result is the old
//!   one; the old layout is valid (the full check is run once at the start; when it
//!   fails every query is answered by the full check). Annulus patches (thesis 3.3,
//!   split in two by `compute_patch_layout`) are kept apart: when a changed edge touches
//!   a face of a split annulus, the full check decides.
//! - Each group that contains a face next to a changed edge is flood-filled and
//!   developed with the rules of `compute_patch_layout` (layout/internal/develop_patch.h:
//!   consistent grid, a·b faces, every grid neighbour pair across an interior edge,
//!   distinct grid points distinct vertices, interior grid points regular valence 4).
//!   A group that fails and could still be an annulus by the Euler count that
//!   `split_annulus` requires (2·interior + B − 2F = 0) goes to the full check; one that
//!   fails otherwise makes the layout invalid, as it does in the full check.
//! - When no group next to a changed edge may be an annulus, the vertex checks (no
//!   interior extraordinary vertex, no dangling track) change only at the ends of
//!   changed edges; their patch-boundary degree is counted with the
//!   new flags there and the old patch-boundary flags (annulus cuts included) elsewhere.
//! The work is proportional to the size of the patches next to the changed edges.
#ifndef QUADPART_OPTIMISATION_INTERNAL_LOCAL_LAYOUT_CHECK_H
#define QUADPART_OPTIMISATION_INTERNAL_LOCAL_LAYOUT_CHECK_H

#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

//! One changed graph edge and its flag after the edit.
struct Edge_change {
  index_t edge = null_index;
  std::uint8_t on_graph = 0;
};

class Local_layout_check {
public:
  //! \param on_graph the current per-edge graph flags (mesh-boundary edges count as graph edges)
  Local_layout_check(const Quad_mesh& m, const std::vector<std::uint8_t>& on_graph)
      : m_(m), t_(m.topology), edge_stamp_(t_.num_edges(), 0), edge_new_(t_.num_edges(), 0),
        face_stamp_(t_.num_faces(), 0), vertex_stamp_(t_.num_vertices(), 0), vertex_pos_(t_.num_vertices(), 0),
        cell_(t_.num_faces()) {
    reset(on_graph);
  }

  //! Recomputes the cached layout from scratch (O(E)).
  void reset(const std::vector<std::uint8_t>& on_graph) { take(compute_patch_layout(m_, on_graph)); }

  bool current_valid() const { return valid_; }
  std::size_t full_checks() const { return full_checks_; }
  std::size_t local_checks() const { return local_checks_; }

  //! Whether the layout is valid after `changes` (edges listed once each).
  //! `full_flags()` builds the flags for the fallback to the full check.
  template <typename FullFlags>
  bool valid_after(const std::vector<Edge_change>& changes, FullFlags full_flags) {
    mark(changes);
    last_full_ = false;
    if (!valid_ || needs_full(changes)) return full(full_flags());
    ++local_checks_;
    // The groups next to the changed edges first: when one of them may be an annulus,
    // compute_patch_layout splits it and its cuts count in the vertex checks, so the
    // full check decides.
    ++face_round_;
    bool invalid = false;
    for (const Edge_change& c : changes) {
      const index_t h = t_.edge_halfedge(c.edge);
      for (index_t s : {h, t_.twin(h)}) {
        if (t_.is_boundary_halfedge(s)) continue;
        const index_t f = t_.face(s);
        if (face_stamp_[f] == face_round_) continue;
        const int r = check_group(f);
        if (r == 2) return full(full_flags());
        if (r == 0) invalid = true;
      }
    }
    if (invalid) return false;
    // Vertex checks at the ends of the changed edges (new flags there, old
    // patch-boundary flags, annulus cuts included, elsewhere).
    for (const Edge_change& c : changes)
      for (int s = 0; s < 2; ++s) {
        const index_t v = t_.edge_vertex(c.edge, s);
        int degree = 0;
        index_t o = t_.vertex_halfedge(v);
        for (int k = 0; k < t_.valence(v); ++k, o = t_.rotate_ccw(o)) degree += boundary_after(t_.edge(o)) ? 1 : 0;
        if (degree == 0 && t_.is_extraordinary(v)) return false;
        if (degree == 1) return false;
      }
    return true;
  }

  //! After the edit of the last `valid_after` call (which returned true) was applied.
  void accept(const std::vector<Edge_change>& changes) {
    if (last_full_) {
      take(std::move(last_layout_));
      last_full_ = false;
      return;
    }
    // Decided locally: no annulus is involved, only the changed edges' flags change.
    for (const Edge_change& c : changes) pb_[c.edge] = c.on_graph || t_.is_boundary_edge(c.edge) ? 1 : 0;
  }

private:
  void take(Patch_layout L) {
    valid_ = L.checks.all();
    pb_ = std::move(L.edge_is_patch_boundary);
    annulus_face_.assign(t_.num_faces(), 0);
    for (const Patch& p : L.patches)
      if (p.from_annulus)
        for (index_t f : p.faces) annulus_face_[f] = 1;
  }

  void mark(const std::vector<Edge_change>& changes) {
    if (++round_ == 0) {
      std::fill(edge_stamp_.begin(), edge_stamp_.end(), 0u);
      round_ = 1;
    }
    for (const Edge_change& c : changes) {
      edge_stamp_[c.edge] = round_;
      edge_new_[c.edge] = c.on_graph;
    }
  }

  bool boundary_after(index_t e) const {
    if (edge_stamp_[e] == round_) return edge_new_[e] != 0 || t_.is_boundary_edge(e);
    return pb_[e] != 0;
  }

  bool needs_full(const std::vector<Edge_change>& changes) const {
    for (const Edge_change& c : changes) {
      const index_t h = t_.edge_halfedge(c.edge);
      for (index_t s : {h, t_.twin(h)})
        if (!t_.is_boundary_halfedge(s) && annulus_face_[t_.face(s)]) return true;
    }
    return false;
  }

  template <typename Flags>
  bool full(const Flags& flags) {
    ++full_checks_;
    last_layout_ = compute_patch_layout(m_, flags);
    last_full_ = true;
    return last_layout_.checks.all();
  }

  //! Flood fill and development of the group of face `s` under the new flags, with the
  //! rules of layout/internal/develop_patch.h. 1: structured disk; 0: invalid layout;
  //! 2: not a disk but possibly an annulus (the full check decides).
  int check_group(index_t s) {
    static constexpr int di[4] = {0, 1, 0, -1}, dj[4] = {-1, 0, 1, 0};
    order_.clear();
    face_stamp_[s] = face_round_;
    cell_[s] = {0, 0, 0};
    order_.push_back(s);
    index_t imin = 0, imax = 0, jmin = 0, jmax = 0;
    bool ok = true;
    std::int64_t crossings = 0;
    for (std::size_t q = 0; q < order_.size(); ++q) {
      const index_t f = order_[q];
      const Cell c = cell_[f];
      for (int side = 0; side < 4; ++side) {
        const index_t h = 4 * f + ((c.k + side) & 3);
        if (boundary_after(t_.edge(h))) continue;
        ++crossings;
        const index_t tw = t_.twin(h), g = tw >> 2;
        const int k0 = static_cast<int>((tw - ((side + 2) & 3)) & 3);
        const index_t gi = c.i + di[side], gj = c.j + dj[side];
        if (face_stamp_[g] != face_round_) {
          face_stamp_[g] = face_round_;
          cell_[g] = {gi, gj, k0};
          order_.push_back(g);
          imin = std::min(imin, gi); imax = std::max(imax, gi);
          jmin = std::min(jmin, gj); jmax = std::max(jmax, gj);
        } else if (cell_[g].i != gi || cell_[g].j != gj || cell_[g].k != k0) {
          ok = false;
        }
      }
    }
    if (ok && develops(imin, imax, jmin, jmax, crossings)) return 1;
    return could_be_annulus() ? 2 : 0;
  }

  bool develops(index_t imin, index_t imax, index_t jmin, index_t jmax, std::int64_t crossings) {
    const std::int64_t a = imax - imin + 1, b = jmax - jmin + 1;
    if (a * b != static_cast<std::int64_t>(order_.size())) return false;
    if (crossings != 2 * ((a - 1) * b + a * (b - 1))) return false;
    if ((a + 1) * (b + 1) > std::int64_t(std::numeric_limits<std::uint32_t>::max())) return false;
    grid_f_.assign(static_cast<std::size_t>(a * b), null_index);
    grid_v_.assign(static_cast<std::size_t>((a + 1) * (b + 1)), null_index);
    next_vertex_round();
    static constexpr int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
    for (index_t f : order_) {
      const Cell& c = cell_[f];
      const std::int64_t i = c.i - imin, j = c.j - jmin;
      index_t& slot = grid_f_[static_cast<std::size_t>(j * a + i)];
      if (slot != null_index) return false;
      slot = f;
      for (int corner = 0; corner < 4; ++corner) {
        const index_t v = t_.face_vertex(f, (c.k + corner) & 3);
        const auto pos = static_cast<std::uint32_t>((j + cj[corner]) * (a + 1) + i + ci[corner]);
        if (grid_v_[pos] == null_index) {
          if (vertex_stamp_[v] == vertex_round_ && vertex_pos_[v] != pos) return false;
          vertex_stamp_[v] = vertex_round_;
          vertex_pos_[v] = pos;
          grid_v_[pos] = v;
        } else if (grid_v_[pos] != v) {
          return false;
        }
      }
    }
    for (std::int64_t j = 1; j < b; ++j)
      for (std::int64_t i = 1; i < a; ++i) {
        const index_t v = grid_v_[static_cast<std::size_t>(j * (a + 1) + i)];
        if (t_.is_boundary_vertex(v) || t_.valence(v) != 4) return false;
      }
    return true;
  }

  //! The necessary condition of `split_annulus`: interior vertices regular and
  //! 2·interior + B − 2F = 0 (B: patch-boundary halfedges inside the group's faces).
  bool could_be_annulus() {
    next_vertex_round();
    std::int64_t B = 0;
    for (index_t f : order_)
      for (int k = 0; k < 4; ++k)
        if (boundary_after(t_.edge(4 * f + k))) {
          ++B;
          const index_t v = t_.target(4 * f + k);
          vertex_stamp_[v] = vertex_round_;
          vertex_pos_[v] = 1;
        }
    std::int64_t interior = 0;
    for (index_t f : order_)
      for (int k = 0; k < 4; ++k) {
        const index_t v = t_.face_vertex(f, k);
        if (vertex_stamp_[v] == vertex_round_) continue;
        if (t_.is_boundary_vertex(v) || t_.valence(v) != 4) return false;
        vertex_stamp_[v] = vertex_round_;
        vertex_pos_[v] = 0;
        ++interior;
      }
    return 2 * interior + B - 2 * static_cast<std::int64_t>(order_.size()) == 0;
  }

  void next_vertex_round() {
    if (++vertex_round_ == 0) {
      std::fill(vertex_stamp_.begin(), vertex_stamp_.end(), 0u);
      vertex_round_ = 1;
    }
  }

  struct Cell {
    index_t i, j;
    int k;
  };
  const Quad_mesh& m_;
  const Quad_topology& t_;
  bool valid_ = false;
  std::vector<std::uint8_t> pb_;
  std::vector<char> annulus_face_;
  std::vector<std::uint32_t> edge_stamp_;
  std::vector<std::uint8_t> edge_new_;
  std::uint32_t round_ = 0;
  std::vector<std::uint32_t> face_stamp_;
  std::uint32_t face_round_ = 0;
  std::vector<std::uint32_t> vertex_stamp_, vertex_pos_;
  std::uint32_t vertex_round_ = 0;
  std::vector<Cell> cell_;
  std::vector<index_t> order_, grid_f_, grid_v_;
  Patch_layout last_layout_;
  bool last_full_ = false;
  std::size_t full_checks_ = 0, local_checks_ = 0;
};

} // namespace internal
} // namespace quadpart

#endif
