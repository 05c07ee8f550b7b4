//! \file optimisation/internal/path_set_editor.h
//! The one edit that path flipping (thesis 4.2.2.2) and flat-path removal (4.2.3) are
//! made of: cut a path short (or remove it), then re-trace by MCG rules every path whose
//! end vertex lay on the cut-off part, all of them starting together, with every other
//! path frozen (internal/extend_particles.h). A released path keeps its id: its
//! extension is appended to it, so G_W and the paths' "end vertex" stay meaningful for
//! the next edit.
//!
//! Which paths are released (thesis 4.2.2.2, step 2: "paths whose end vertices are
//! included in {v̂_k, …, v̂_m}"):
//! - a path (not a fixed one) whose last vertex is on the cut-off part and that stopped
//!   at that vertex (not head-on in the middle of an edge), when its straight
//!   continuation exists and is off the graph after the cut. A continuation along a
//!   graph edge cannot move (the + junction of Fig. 4.5 (d), the four-path collision
//!   of Fig. 4.6 (c)), so such a path is left alone;
//! - when the cut removes the edge on which Ŵ met a particle head-on, that particle:
//!   it continues along the edge it was on.
//! With k = m (the end vertex) Ŵ keeps all its edges and only stops blocking at v̂_m
//! (the thesis' "infinitesimal truncation", Fig. 4.6 (b)).
#ifndef QUADPART_OPTIMISATION_INTERNAL_PATH_SET_EDITOR_H
#define QUADPART_OPTIMISATION_INTERNAL_PATH_SET_EDITOR_H

#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/optimisation/internal/extend_particles.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace quadpart {
namespace internal {

//! An edit of the path set: cut path `path` after its vertex `k` (1 ≤ k ≤ m), or remove
//! it altogether (`remove`, k ignored).
struct Path_edit {
  index_t path = null_index;
  index_t k = 0;
  bool remove = false;
};

//! The outcome of an edit, before it is applied.
struct Edit_result {
  Path_edit edit;
  std::vector<Extension> extensions; //!< one per released path (`Extension::path` = its id)
  double delta = 0.0;                //!< change of G_W
};

template <typename SpeedPolicy>
class Path_set_editor {
public:
  Path_set_editor(const Quad_mesh& m, const std::vector<double>& theta, const SpeedPolicy& speed, Motorcycle_graph g,
                  const Path_cost_parameters& cost, Right_hand_rule rule)
      : m_(m), t_(m.topology), theta_(theta), speed_(speed), g_(std::move(g)), cost_(cost), rule_(rule) {
    rebuild();
  }

  const Motorcycle_graph& graph() const { return g_; }
  double global_cost() const { return total_; }
  double path_cost_of(index_t p) const { return cost_cache_[p]; }
  //! Number of path occurrences of v (a vertex visited twice by one path counts twice).
  int vertex_count(index_t v) const { return vcount_[v]; }
  const std::vector<index_t>& paths_ending_at(index_t v) const { return ends_at_[v]; }

  //! Traces the edit without applying it. O(length of Ŵ + length of the extensions).
  Edit_result evaluate(const Path_edit& ed) {
    Edit_result r;
    r.edit = ed;
    const Motorcycle_path& w = g_.paths[ed.path];
    const index_t m = static_cast<index_t>(w.halfedges.size());
    const index_t k = ed.remove ? 0 : ed.k;
    const bool cut_edges = ed.remove || k < m;
    // Take the cut-off part off the counts (restored below).
    removed_e_.clear();
    removed_v_.clear();
    if (cut_edges) {
      for (index_t i = k; i < m; ++i) removed_e_.push_back(t_.edge(w.halfedges[i]));
      if (w.mid_edge_halfedge != null_index) removed_e_.push_back(t_.edge(w.mid_edge_halfedge));
      for (index_t i = ed.remove ? 0 : k + 1; i <= m; ++i) removed_v_.push_back(w.vertices[i]);
    }
    index_t partner = null_index;
    if (cut_edges && w.mid_edge_halfedge != null_index) {
      const index_t e = t_.edge(w.mid_edge_halfedge);
      for (index_t q : ends_at_[t_.target(w.mid_edge_halfedge)])
        if (q != ed.path && g_.paths[q].mid_edge_halfedge != null_index && t_.edge(g_.paths[q].mid_edge_halfedge) == e)
          partner = q;
      if (partner != null_index) removed_e_.push_back(e);
    }
    for (index_t e : removed_e_) --ecount_[e];
    for (index_t v : removed_v_) --vcount_[v];

    std::vector<Released_particle> rel;
    if (partner != null_index) rel.push_back({partner, g_.paths[partner].mid_edge_halfedge});
    const index_t first = ed.remove ? 0 : k;
    for (index_t i = first; i <= m; ++i) {
      const index_t v = w.vertices[i];
      for (index_t p : ends_at_[v]) {
        const Motorcycle_path& pp = g_.paths[p];
        if (p == ed.path || pp.kind == Seed_kind::fixed || pp.mid_edge_halfedge != null_index || pp.halfedges.empty())
          continue;
        const index_t c = t_.straight(pp.halfedges.back());
        if (c == null_index || t_.is_boundary_edge(t_.edge(c)) || ecount_[t_.edge(c)] > 0) continue;
        bool dup = false;
        for (const auto& x : rel) dup = dup || x.path == p;
        if (!dup) rel.push_back({p, c});
      }
    }
    r.extensions = extend_particles(t_, speed_, rel, [this](index_t v) { return vcount_[v] > 0; }, rule_);
    for (index_t e : removed_e_) ++ecount_[e];
    for (index_t v : removed_v_) ++vcount_[v];

    // G_W change: the cut-off part of Ŵ goes, the extensions come.
    double d = 0.0;
    if (ed.remove) {
      d -= cost_cache_[ed.path];
    } else if (cut_edges) {
      for (index_t i = k; i < m; ++i) d -= edge_cost(theta_[t_.edge(w.halfedges[i])], cost_);
      if (w.mid_edge_halfedge != null_index) d -= 0.5 * edge_cost(theta_[t_.edge(w.mid_edge_halfedge)], cost_);
    }
    for (const Extension& x : r.extensions) {
      const Motorcycle_path& pp = g_.paths[x.path];
      if (pp.mid_edge_halfedge != null_index) d -= 0.5 * edge_cost(theta_[t_.edge(pp.mid_edge_halfedge)], cost_);
      for (index_t h : x.halfedges) d += edge_cost(theta_[t_.edge(h)], cost_);
      if (x.mid_edge_halfedge != null_index) d += 0.5 * edge_cost(theta_[t_.edge(x.mid_edge_halfedge)], cost_);
    }
    r.delta = d;
    return r;
  }

  //! The per-edge graph flags after `r` (mesh-boundary edges included). O(E).
  std::vector<std::uint8_t> edge_flags_after(const Edit_result& r) const {
    std::vector<std::uint8_t> f = g_.edge_on_graph;
    const Motorcycle_path& w = g_.paths[r.edit.path];
    const index_t m = static_cast<index_t>(w.halfedges.size());
    const index_t k = r.edit.remove ? 0 : r.edit.k;
    std::vector<int> cnt;
    auto drop = [&](index_t e) {
      if (!t_.is_boundary_edge(e) && ecount_[e] <= 1) f[e] = 0;
    };
    if (r.edit.remove || k < m) {
      for (index_t i = k; i < m; ++i) drop(t_.edge(w.halfedges[i]));
      // The head-on edge is counted once for each of the two particles.
      if (w.mid_edge_halfedge != null_index) {
        const index_t e = t_.edge(w.mid_edge_halfedge);
        bool partner_moves = false;
        for (const Extension& x : r.extensions)
          partner_moves = partner_moves || (g_.paths[x.path].mid_edge_halfedge != null_index &&
                                            t_.edge(g_.paths[x.path].mid_edge_halfedge) == e);
        if (partner_moves || ecount_[e] <= 1) f[e] = 0;
      }
    }
    for (const Extension& x : r.extensions) {
      for (index_t h : x.halfedges) f[t_.edge(h)] = 1;
      if (x.mid_edge_halfedge != null_index) f[t_.edge(x.mid_edge_halfedge)] = 1;
    }
    return f;
  }

  //! Applies an evaluated edit. O(total path length).
  void apply(const Edit_result& r) {
    const index_t id = r.edit.path;
    for (const Extension& x : r.extensions) {
      Motorcycle_path& p = g_.paths[x.path];
      p.mid_edge_halfedge = null_index;
      for (index_t h : x.halfedges) {
        p.halfedges.push_back(h);
        p.vertices.push_back(t_.target(h));
      }
      p.mid_edge_halfedge = x.mid_edge_halfedge;
      p.end = x.end;
      p.blocking_path = x.blocking_particle == null_index ? null_index : r.extensions[x.blocking_particle].path;
      p.end_time = x.end_time;
    }
    if (r.edit.remove) {
      g_.paths.erase(g_.paths.begin() + id);
      for (Motorcycle_path& p : g_.paths) {
        for (index_t* q : {&p.blocking_path, &p.parent})
          if (*q == id) *q = null_index;
          else if (*q > id) --*q;
      }
    } else {
      Motorcycle_path& w = g_.paths[id];
      const index_t m = static_cast<index_t>(w.halfedges.size());
      if (r.edit.k < m) {
        w.halfedges.resize(r.edit.k);
        w.vertices.resize(r.edit.k + 1);
        w.mid_edge_halfedge = null_index;
        w.end = Path_end::traced_vertex;
        w.blocking_path = null_index;
        const index_t v = w.vertices.back();
        for (const Extension& x : r.extensions)
          for (index_t h : x.halfedges)
            if (t_.origin(h) == v || t_.target(h) == v) w.blocking_path = x.path;
      }
    }
    rebuild();
  }

private:
  void rebuild() {
    const index_t nv = t_.num_vertices(), ne = t_.num_edges();
    vcount_.assign(nv, 0);
    ecount_.assign(ne, 0);
    ends_at_.assign(nv, {});
    cost_cache_.assign(g_.paths.size(), 0.0);
    g_.edge_on_graph.assign(ne, 0);
    g_.edge_path.assign(ne, null_index);
    total_ = 0.0;
    for (index_t p = 0; p < static_cast<index_t>(g_.paths.size()); ++p) {
      const Motorcycle_path& w = g_.paths[p];
      for (index_t v : w.vertices) ++vcount_[v];
      ends_at_[w.vertices.back()].push_back(p);
      auto mark = [&](index_t e) {
        ++ecount_[e];
        g_.edge_on_graph[e] = 1;
        if (g_.edge_path[e] == null_index) g_.edge_path[e] = p;
      };
      for (index_t h : w.halfedges) mark(t_.edge(h));
      if (w.mid_edge_halfedge != null_index) mark(t_.edge(w.mid_edge_halfedge));
      cost_cache_[p] = path_cost(w, t_, theta_, cost_);
      total_ += cost_cache_[p];
    }
    for (index_t e = 0; e < ne; ++e)
      if (t_.is_boundary_edge(e)) {
        g_.edge_on_graph[e] = 1;
        g_.edge_path[e] = null_index;
      }
  }

  const Quad_mesh& m_;
  const Quad_topology& t_;
  const std::vector<double>& theta_;
  const SpeedPolicy& speed_;
  Motorcycle_graph g_;
  Path_cost_parameters cost_;
  Right_hand_rule rule_;
  std::vector<int> vcount_, ecount_;
  std::vector<std::vector<index_t>> ends_at_;
  std::vector<double> cost_cache_;
  std::vector<index_t> removed_e_, removed_v_;
  double total_ = 0.0;
};

} // namespace internal
} // namespace quadpart

#endif
