//! \file fitting/boundary_lines.h
//! `compute_boundary_lines`: the maximal straight lines of a quad patch layout, along
//! which boundary curves are fitted once and shared by every patch side on them (issue
//! "Watertight CAD", item 1; the surfaces themselves are those of thesis 4.2.3).
//!
//! A line is a maximal run of chains of the layout graph (layout/layout_graph.h) that
//! continues straight on through the nodes where that is possible: T-junctions (the
//! through side), X-junctions, and any node that a patch side passes through (an
//! extraordinary vertex inside a side), as long as the mesh edges there turn by less
//! than `max_turn_deg` (a smooth curve fitted across a sharp bend rings: with 180°,
//! interpolation on drillhole deviates 15 % more in RMS than patch by patch, with 25°
//! at most 6 % on the shared meshes). A patch side is then a contiguous sub-range of one
//! line, except at such a bend, and where two sides pass through one extraordinary
//! vertex along a common chain (a valence-5 vertex with three boundary edges; only one
//! of them can continue there): such a side is made of pieces of two lines that meet at
//! that vertex (`Side_pieces` with more than one piece; the side's curve has a C0 joint
//! there). A closed line (around a handle or a
//! cylinder) is opened at a corner that no side passes over when there is one, else at
//! the corner the fewest sides pass over; those sides are split there in two pieces.
#ifndef QUADPART_FITTING_BOUNDARY_LINES_H
#define QUADPART_FITTING_BOUNDARY_LINES_H

#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/point_grid.h>
#include <quadpart/fitting/shared_sides.h>
#include <quadpart/layout/layout_graph.h>
#include <quadpart/layout/patch_layout.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <utility>
#include <vector>

namespace quadpart {

//! One line: vertices v_0 … v_L joined by layout-boundary edges (v_L == v_0 for a
//! closed line, opened at v_0).
struct Boundary_line {
  std::vector<index_t> vertices;
  bool closed = false;  //!< while the lines are built only: a closed line not opened yet
  //! Positions (indices into `vertices`) of the patch corners on the line, increasing,
  //! both ends included: where the line's curve is split.
  std::vector<int> splits;
  int edges() const { return static_cast<int>(vertices.size()) - 1; }
};

//! Where a piece of a patch side lies on its line: the side's grid points from … to (in
//! increasing parameter, 0 ≤ from < to ≤ side length) are the line's vertices first …
//! last (`reversed`: last … first), first < last, last − first = to − from.
struct Side_on_line {
  index_t line = null_index;
  int first = 0, last = 0;
  bool reversed = false;
  int from = 0, to = 0;
};

//! The pieces of a patch side, in increasing parameter, covering it; empty only when
//! the side is not on the layout's boundary edges (a malformed layout).
struct Side_pieces {
  std::vector<Side_on_line> pieces;
  bool assigned() const { return !pieces.empty(); }
};

struct Boundary_lines {
  std::vector<Boundary_line> lines;
  //! Per patch, per `Side`: the side's pieces on lines.
  std::vector<std::array<Side_pieces, 4>> sides;
};

namespace internal {

//! The halfedge from v to w, null_index when there is none.
inline index_t halfedge_between(const Quad_topology& t, index_t v, index_t w) {
  if (t.is_isolated(v)) return null_index;
  const index_t o0 = t.vertex_halfedge(v);
  index_t o = o0;
  do {
    if (t.target(o) == w) return o;
    o = t.rotate_ccw(o);
  } while (o != o0);
  return null_index;
}

} // namespace internal

//! The lines of `layout` (structured patches, grids as in `Patch::vertices`).
//! Deterministic: lines are numbered by their first chain in chain order.
inline Boundary_lines compute_boundary_lines(const Quad_mesh& mesh, const Patch_layout& layout,
                                             const std::vector<Patch_grid>& grids, double max_turn_deg = 25) {
  const Quad_topology& t = mesh.topology;
  // Does the polyline turn by less than max_turn_deg from halfedge a (arriving) to b (leaving)?
  const double cos_max = std::cos(max_turn_deg * M_PI / 180);
  auto smooth = [&](index_t a, index_t b) {
    const Vec3 d0 = mesh.points[t.target(a)] - mesh.points[t.origin(a)], d1 = mesh.points[t.target(b)] - mesh.points[t.origin(b)];
    const double l = norm(d0) * norm(d1);
    return l > 0 && dot(d0, d1) >= cos_max * l;
  };
  const Layout_graph g = compute_layout_graph(t, layout);
  const std::size_t nc = g.chains.size();
  // Chain ends 2c (at first_node) and 2c + 1 (at last_node); partner end on the same line.
  std::vector<index_t> partner(2 * nc, null_index);
  auto end_at = [&](index_t e, index_t w) -> index_t {  // the end of edge e's chain at vertex w, if e ends it there
    const index_t c = g.edge_chain[e];
    if (c == null_index) return null_index;
    const Layout_chain& ch = g.chains[c];
    if (t.edge(ch.halfedges.back()) == e && t.target(ch.halfedges.back()) == w) return 2 * c + 1;
    if (t.edge(ch.halfedges.front()) == e && t.origin(ch.halfedges.front()) == w) return 2 * c;
    return null_index;
  };
  auto link = [&](index_t a, index_t b) {
    if (a == null_index || b == null_index || a == b || partner[a] != null_index || partner[b] != null_index) return;
    if (a / 2 == b / 2) return;  // both ends of one chain: a loop, handled as a closed line
    partner[a] = b;
    partner[b] = a;
  };
  // Patch sides passing through a node join its two chains there.
  for (const Patch_grid& grid : grids)
    for (int s = 0; s < 4; ++s) {
      const std::vector<index_t> v = side_vertices(grid, static_cast<Side>(s));
      for (std::size_t k = 1; k + 1 < v.size(); ++k) {
        if (g.vertex_node[v[k]] == null_index) continue;
        const index_t h0 = internal::halfedge_between(t, v[k - 1], v[k]), h1 = internal::halfedge_between(t, v[k], v[k + 1]);
        if (h0 == null_index || h1 == null_index) continue;
        if (smooth(h0, h1)) link(end_at(t.edge(h0), v[k]), end_at(t.edge(h1), v[k]));
      }
    }
  // Straight on through the remaining nodes (T- and X-junctions).
  for (std::size_t c = 0; c < nc; ++c)
    for (int end = 0; end < 2; ++end) {
      const index_t me = static_cast<index_t>(2 * c + end);
      if (partner[me] != null_index) continue;
      const Layout_chain& ch = g.chains[c];
      const index_t arrive = end ? ch.halfedges.back() : t.twin(ch.halfedges.front());
      const index_t s = t.straight(arrive);
      if (s == null_index || !layout.edge_is_patch_boundary[t.edge(s)]) continue;
      if (!smooth(arrive, s)) continue;
      link(me, end_at(t.edge(s), t.target(arrive)));
    }

  Boundary_lines out;
  // Line of each edge and the position of its first vertex along the line's direction.
  std::vector<index_t> edge_line(t.num_edges(), null_index);
  std::vector<int> edge_pos(t.num_edges(), 0);
  std::vector<char> chain_done(nc, 0);
  for (std::size_t c0 = 0; c0 < nc; ++c0) {
    if (chain_done[c0]) continue;
    // Walk back from the first end of c0 to the line's start, then forward.
    index_t start = static_cast<index_t>(2 * c0);  // entering c0 at its end `start`
    bool closed = false;
    for (;;) {
      const index_t p = partner[start];
      if (p == null_index) break;
      const index_t other = p ^ 1;  // leaving that chain at its other end
      if (other / 2 == static_cast<index_t>(c0)) {
        closed = true;
        break;
      }
      start = other;
    }
    Boundary_line line;
    const index_t id = static_cast<index_t>(out.lines.size());
    index_t enter = start;
    for (;;) {
      const index_t c = enter / 2;
      chain_done[c] = 1;
      const Layout_chain& ch = g.chains[c];
      const bool forward = (enter & 1) == 0;
      const std::size_t n = ch.halfedges.size();
      for (std::size_t k = 0; k < n; ++k) {
        const index_t h = forward ? ch.halfedges[k] : t.twin(ch.halfedges[n - 1 - k]);
        if (line.vertices.empty()) line.vertices.push_back(t.origin(h));
        edge_line[t.edge(h)] = id;
        edge_pos[t.edge(h)] = static_cast<int>(line.vertices.size()) - 1;
        line.vertices.push_back(t.target(h));
      }
      const index_t p = partner[enter ^ 1];
      if (p == null_index || chain_done[p / 2]) break;
      enter = p;
    }
    line.closed = closed;
    out.lines.push_back(std::move(line));
  }

  // Pieces of sides on lines (positions modulo L on closed lines).
  out.sides.assign(grids.size(), {});
  std::vector<std::vector<std::pair<int, int>>> spans(out.lines.size());  // (start, length) in line direction
  std::vector<std::vector<std::array<int, 3>>> owners(out.lines.size());  // (patch, side, piece)
  auto wrap = [](int pos, int L) { return ((pos % L) + L) % L; };
  for (std::size_t p = 0; p < grids.size(); ++p)
    for (int s = 0; s < 4; ++s) {
      const std::vector<index_t> v = side_vertices(grids[p], static_cast<Side>(s));
      const int m = static_cast<int>(v.size()) - 1;
      std::vector<Side_on_line> pieces;
      bool ok = true;
      for (int k = 0; k < m && ok; ++k) {
        const index_t h = internal::halfedge_between(t, v[k], v[k + 1]);
        if (h == null_index || edge_line[t.edge(h)] == null_index) {
          ok = false;
          break;
        }
        const index_t l = edge_line[t.edge(h)];
        const Boundary_line& line = out.lines[l];
        const int L = line.edges(), pos = edge_pos[t.edge(h)];
        const bool reversed = line.vertices[pos] != v[k];
        if (!pieces.empty()) {  // does the edge continue the current piece?
          Side_on_line& c = pieces.back();
          const int next = c.reversed ? c.first - 1 : c.last;  // line edge expected next
          if (c.line == l && c.reversed == reversed &&
              (line.closed ? wrap(next, L) == pos : next == pos) && c.to - c.from < L) {
            if (reversed) --c.first;
            else ++c.last;
            ++c.to;
            continue;
          }
        }
        Side_on_line c;
        c.line = l;
        c.first = pos;
        c.last = pos + 1;
        c.reversed = reversed;
        c.from = k;
        c.to = k + 1;
        pieces.push_back(c);
      }
      if (!ok) continue;
      for (std::size_t q = 0; q < pieces.size(); ++q) {
        Side_on_line& c = pieces[q];
        const int L = out.lines[c.line].edges();
        if (out.lines[c.line].closed) {
          const int len = c.last - c.first;
          c.first = wrap(c.first, L);
          c.last = c.first + len;
        }
        spans[c.line].push_back({c.first, c.last - c.first});
        owners[c.line].push_back({static_cast<int>(p), s, static_cast<int>(q)});
      }
      out.sides[p][s].pieces = std::move(pieces);
    }

  // Open closed lines at the piece end that the fewest pieces pass over (none, mostly);
  // a piece that does is split there in two (its side gets a C0 joint at that vertex).
  for (std::size_t l = 0; l < out.lines.size(); ++l) {
    Boundary_line& line = out.lines[l];
    const int L = line.edges();
    if (!line.closed) continue;
    std::vector<int> inside(L, 0);
    std::vector<char> end(L, 0);
    for (const auto& sp : spans[l]) {
      end[sp.first % L] = end[(sp.first + sp.second) % L] = 1;
      for (int q = 1; q < sp.second; ++q) ++inside[(sp.first + q) % L];
    }
    int cut = 0;
    for (int q = 0; q < L; ++q)
      if ((end[q] && !end[cut]) || (end[q] == end[cut] && inside[q] < inside[cut])) cut = q;
    std::vector<index_t> v(L + 1);
    for (int q = 0; q <= L; ++q) v[q] = line.vertices[(cut + q) % L];
    line.vertices = std::move(v);
    line.closed = false;
    for (const auto& o : owners[l]) {
      Side_on_line& c = out.sides[o[0]][o[1]].pieces[o[2]];
      const int len = c.last - c.first;
      c.first = wrap(c.first - cut, L);
      c.last = c.first + len;
    }
    for (auto& sides : out.sides)
      for (Side_pieces& sp : sides) {
        for (std::size_t q = 0; q < sp.pieces.size(); ++q) {
          Side_on_line c = sp.pieces[q];
          if (c.line != static_cast<index_t>(l) || c.last <= L) continue;
          // [first, L] and [0, last − L] on the opened line, in the side's order.
          Side_on_line a = c, b = c;
          a.last = L;
          b.first = 0;
          b.last = c.last - L;
          if (c.reversed) std::swap(a, b);
          a.to = a.from + (a.last - a.first);
          b.from = a.to;
          sp.pieces[q] = a;
          sp.pieces.insert(sp.pieces.begin() + static_cast<std::ptrdiff_t>(q) + 1, b);
          ++q;
        }
      }
  }
  for (auto& sides : out.sides)
    for (const Side_pieces& sp : sides)
      for (const Side_on_line& c : sp.pieces) {
        out.lines[c.line].splits.push_back(c.first);
        out.lines[c.line].splits.push_back(c.last);
      }
  for (Boundary_line& line : out.lines) {
    line.splits.push_back(0);
    line.splits.push_back(line.edges());
    std::sort(line.splits.begin(), line.splits.end());
    line.splits.erase(std::unique(line.splits.begin(), line.splits.end()), line.splits.end());
  }
  return out;
}

} // namespace quadpart

#endif
