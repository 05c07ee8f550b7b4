//! \file layout/internal/region_cuts.h
//! Machinery of `complete_layout` (layout/complete_layout.h): the analysis of one region
//! that is no structured disk (its boundary loops, Euler characteristic, defects) and
//! its candidate cuts, straight lines of mesh edges from its boundary into it, traced
//! with the motorcycle rules (stop on reaching a traced vertex: the region's boundary or
//! the line's own track) or closed straight loops when the region has no boundary.
//! Plain arrays with stamps, reused from region to region.
#ifndef QUADPART_LAYOUT_INTERNAL_REGION_CUTS_H
#define QUADPART_LAYOUT_INTERNAL_REGION_CUTS_H

#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

//! How a region fails to be an embedded disk (report.json `completion`).
enum class Region_kind { annulus, cylinder, multiply_connected, handle, closed, other };

//! A cut: the halfedges of a straight line in the region, in walking order.
struct Region_cut {
  std::vector<index_t> halfedges;
  double cost = 0;      //!< F(W) of the line (thesis 4.1)
  int end_loop = -1;    //!< boundary loop of the region where it ends (-1: on its own track)
  int start_loop = -1;  //!< boundary loop where it starts
  std::size_t order = 0;
};

//! Topological and grid defects of a face set cut along the patch boundary: D = Σ (1 − χ)
//! over its pieces (0 exactly when every piece is a topological disk) and the grid
//! defects (seam edges with one piece on both sides, concave boundary corners, pinched
//! vertices). A piece with regular interior vertices and no defect is an a×b grid.
struct Region_defects {
  std::int64_t topology = 0;
  std::int64_t grid = 0;
  bool operator<(const Region_defects& o) const { return std::tie(topology, grid) < std::tie(o.topology, o.grid); }
};

class Region_cutter {
public:
  Region_cutter(const Quad_topology& t, std::vector<std::uint8_t>& pb, const std::vector<double>& theta_deg,
                const Path_cost_parameters& p)
      : t_(t), pb_(pb), theta_(theta_deg), cost_(p), fin_(t.num_faces(), 0), fpiece_(t.num_faces()),
        vmark_(t.num_vertices(), 0), vdeg_(t.num_vertices(), 0), hmark_(t.num_halfedges(), 0) {}

  //! Patch-boundary degree of every vertex, from `pb` (once per round).
  void begin_round() {
    std::fill(vdeg_.begin(), vdeg_.end(), 0);
    for (index_t e = 0; e < t_.num_edges(); ++e)
      if (pb_[e]) ++vdeg_[t_.edge_vertex(e, 0)], ++vdeg_[t_.edge_vertex(e, 1)];
  }

  //! Analyses the region made of `faces` (a flood-fill group of the current `pb`).
  Region_kind analyse(const std::vector<index_t>& faces) {
    faces_ = &faces;
    ++rstamp_;
    for (index_t f : faces) fin_[f] = rstamp_;
    bh_.clear();
    std::int64_t inner_halfedges = 0;
    for (index_t f : faces)
      for (int k = 0; k < 4; ++k) {
        if (pb_[t_.edge(4 * f + k)]) bh_.push_back(4 * f + k);
        else ++inner_halfedges;
      }
    std::sort(bh_.begin(), bh_.end());
    loop_of_.assign(bh_.size(), -1);
    loops_ = 0;
    for (std::size_t s = 0; s < bh_.size(); ++s) {
      if (loop_of_[s] >= 0) continue;
      for (std::size_t c = s; loop_of_[c] < 0; c = index_of(next_boundary(bh_[c]))) loop_of_[c] = loops_;
      ++loops_;
    }
    ++vstamp_;
    std::int64_t inner_vertices = 0;
    for (index_t f : faces)
      for (int k = 0; k < 4; ++k) {
        const index_t v = t_.face_vertex(f, k);
        if (vmark_[v] != vstamp_ && vdeg_[v] == 0) ++inner_vertices;
        vmark_[v] = vstamp_;
      }
    chi_ = inner_vertices - inner_halfedges / 2 + static_cast<std::int64_t>(faces.size());
    if (loops_ == 0) return Region_kind::closed;
    if (chi_ == 1 && loops_ == 1) return Region_kind::other;
    if (loops_ == 1) return Region_kind::handle;
    if (loops_ == 2 && chi_ == 0) {
      for (index_t h : bh_)
        if (!t_.is_boundary_edge(t_.edge(h))) return Region_kind::annulus;
      return Region_kind::cylinder;
    }
    return Region_kind::multiply_connected;
  }

  //! The cut for the region of the last `analyse`: a closed straight loop when it has no
  //! boundary; else, among the lines from its boundary, in order of path cost F(W), then
  //! fewest edges, then start, the first that lowers the topological defect (one joining
  //! two boundary loops always does), else the first that lowers the grid defects.
  //! Returns false when no line makes progress.
  bool choose_cut(Region_cut& out) {
    if (loops_ == 0) return closed_loop(out);
    candidates_.clear();
    std::size_t order = 0;
    for (std::size_t s = 0; s < bh_.size(); ++s) {
      index_t cur = t_.next(bh_[s]);
      while (!pb_[t_.edge(cur)]) {
        Region_cut c;
        if (trace_line(cur, c)) {
          c.start_loop = loop_of_[s];
          c.order = order;
          candidates_.push_back(std::move(c));
        }
        ++order;
        cur = t_.next(t_.twin(cur));
      }
    }
    std::sort(candidates_.begin(), candidates_.end(), [](const Region_cut& a, const Region_cut& b) {
      return std::make_tuple(a.cost, a.halfedges.size(), a.order) < std::make_tuple(b.cost, b.halfedges.size(), b.order);
    });
    for (const Region_cut& c : candidates_)
      if (c.end_loop >= 0 && c.end_loop != c.start_loop) {
        out = c;  // joins two loops: not separating, χ rises by one
        return true;
      }
    const Region_defects before = defects({});
    const Region_cut* grid_progress = nullptr;
    for (const Region_cut& c : candidates_) {
      const Region_defects after = defects(c.halfedges);
      if (after.topology < before.topology) {
        out = c;
        return true;
      }
      if (!grid_progress && after.topology == before.topology && after.grid < before.grid) {
        grid_progress = &c;
        if (before.topology == 0) break;  // a disk: no cut lowers its topology
      }
    }
    if (!grid_progress) return false;
    out = *grid_progress;
    return true;
  }

private:
  std::size_t index_of(index_t h) const {
    return static_cast<std::size_t>(std::lower_bound(bh_.begin(), bh_.end(), h) - bh_.begin());
  }
  //! The boundary halfedge of the same region that follows h.
  index_t next_boundary(index_t h) const {
    index_t g = t_.next(h);
    while (!pb_[t_.edge(g)]) g = t_.next(t_.twin(g));
    return g;
  }
  double edge_cost(index_t h) const {
    const index_t e = t_.edge(h);
    return internal::edge_cost(theta_[static_cast<std::size_t>(e)], cost_);
  }

  //! The straight line from origin(s) along s: through vertices with no patch-boundary
  //! edge (regular, interior), until a vertex on the region's boundary or on the line
  //! itself. False when it meets an extraordinary vertex.
  bool trace_line(index_t s, Region_cut& c) {
    ++vstamp_;
    vmark_[t_.origin(s)] = vstamp_;
    index_t cur = s;
    const std::size_t limit = 2 * faces_->size() + 4;
    for (std::size_t step = 0; step < limit; ++step) {
      c.halfedges.push_back(cur);
      c.cost += edge_cost(cur);
      const index_t w = t_.target(cur);
      if (vdeg_[w] > 0) {
        // The boundary loop of the wedge the line arrives in.
        index_t g = t_.twin(cur);
        while (!pb_[t_.edge(t_.prev(g))]) g = t_.twin(t_.prev(g));
        c.end_loop = loop_of_[index_of(t_.prev(g))];
        return true;
      }
      if (vmark_[w] == vstamp_) return true;  // on its own track: a T-junction there
      vmark_[w] = vstamp_;
      const index_t nxt = t_.straight(cur);
      if (nxt == null_index || t_.valence(w) != 4) return false;
      cur = nxt;
    }
    return false;
  }

  //! A region without boundary (a component no track reached): the cheapest closed
  //! straight line (an orbit of `straight`), then the shortest, then the first.
  bool closed_loop(Region_cut& out) {
    ++hstamp_;
    bool found = false;
    std::size_t order = 0;
    for (index_t f : *faces_)
      for (int k = 0; k < 4; ++k) {
        const index_t h = 4 * f + k;
        if (hmark_[h] == hstamp_) continue;
        Region_cut c;
        c.order = order++;
        index_t cur = h;
        bool ok = false;
        const std::size_t limit = 4 * faces_->size() + 4;
        for (std::size_t step = 0; step < limit; ++step) {
          hmark_[cur] = hmark_[t_.twin(cur)] = hstamp_;
          c.halfedges.push_back(cur);
          c.cost += edge_cost(cur);
          const index_t nxt = t_.straight(cur);
          if (nxt == null_index || t_.valence(t_.target(cur)) != 4) break;
          if (nxt == h) {
            ok = true;
            break;
          }
          cur = nxt;
        }
        if (!ok) continue;
        if (!found || std::make_tuple(c.cost, c.halfedges.size(), c.order) <
                          std::make_tuple(out.cost, out.halfedges.size(), out.order)) {
          out = std::move(c);
          found = true;
        }
      }
    return found;
  }

  //! `Region_defects` of the region with the edges of `cut` added to the patch boundary.
  Region_defects defects(const std::vector<index_t>& cut) {
    for (index_t h : cut) {
      pb_[t_.edge(h)] = 1;
      ++vdeg_[t_.origin(h)], ++vdeg_[t_.target(h)];
    }
    const std::vector<index_t>& faces = *faces_;
    // Pieces: flood fill across the edges that are not on the patch boundary.
    ++pstamp_;
    std::vector<index_t>& queue = queue_;
    piece_faces_.clear();
    piece_inner_halfedges_.clear();
    for (index_t s : faces) {
      if (fpiece_[s].stamp == pstamp_) continue;
      const index_t id = static_cast<index_t>(piece_faces_.size());
      piece_faces_.push_back(0);
      piece_inner_halfedges_.push_back(0);
      queue.assign(1, s);
      fpiece_[s] = {pstamp_, id};
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const index_t f = queue[q];
        ++piece_faces_[id];
        for (int k = 0; k < 4; ++k) {
          const index_t h = 4 * f + k;
          if (pb_[t_.edge(h)]) continue;
          ++piece_inner_halfedges_[id];
          const index_t g = t_.face(t_.twin(h));
          if (fpiece_[g].stamp != pstamp_) {
            fpiece_[g] = {pstamp_, id};
            queue.push_back(g);
          }
        }
      }
    }
    std::vector<std::int64_t> chi(piece_faces_.size());
    for (std::size_t p = 0; p < chi.size(); ++p) chi[p] = piece_faces_[p] - piece_inner_halfedges_[p] / 2;
    ++vstamp_;
    Region_defects d;
    pinch_.clear();
    for (index_t f : faces) {
      const index_t id = fpiece_[f].id;
      for (int k = 0; k < 4; ++k) {
        const index_t v = t_.face_vertex(f, k);
        if (vdeg_[v] == 0 && vmark_[v] != vstamp_) ++chi[static_cast<std::size_t>(id)];
        vmark_[v] = vstamp_;
        const index_t h = 4 * f + k;
        if (!pb_[t_.edge(h)]) continue;
        const index_t g = t_.face(t_.twin(h));
        if (g != null_index && fin_[g] == rstamp_ && fpiece_[g].id == id) ++d.grid;  // seam
        index_t cur = t_.next(h);
        int wedge = 1;
        while (!pb_[t_.edge(cur)]) ++wedge, cur = t_.next(t_.twin(cur));
        if (wedge >= 3) d.grid += wedge - 2;  // concave corner
        pinch_.emplace_back(t_.target(h), id);
      }
    }
    std::sort(pinch_.begin(), pinch_.end());
    for (std::size_t k = 1; k < pinch_.size(); ++k)
      if (pinch_[k] == pinch_[k - 1]) ++d.grid;
    for (std::int64_t c : chi) d.topology += 1 - c;
    for (index_t h : cut) {
      pb_[t_.edge(h)] = 0;
      --vdeg_[t_.origin(h)], --vdeg_[t_.target(h)];
    }
    return d;
  }

  const Quad_topology& t_;
  std::vector<std::uint8_t>& pb_;
  const std::vector<double>& theta_;
  Path_cost_parameters cost_;
  struct Piece_mark {
    std::uint32_t stamp = 0;
    index_t id = 0;
  };
  std::vector<std::uint32_t> fin_;
  std::vector<Piece_mark> fpiece_;
  std::vector<std::uint32_t> vmark_;
  std::vector<int> vdeg_;
  std::vector<std::uint32_t> hmark_;
  std::uint32_t rstamp_ = 0, vstamp_ = 0, hstamp_ = 0, pstamp_ = 0;
  const std::vector<index_t>* faces_ = nullptr;
  std::vector<index_t> bh_, queue_;
  std::vector<int> loop_of_;
  int loops_ = 0;
  std::int64_t chi_ = 1;
  std::vector<Region_cut> candidates_;
  std::vector<std::int64_t> piece_faces_, piece_inner_halfedges_;
  std::vector<std::pair<index_t, index_t>> pinch_;
};

} // namespace internal
} // namespace quadpart

#endif
