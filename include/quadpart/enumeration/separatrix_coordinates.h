//! \file enumeration/separatrix_coordinates.h
//! The local coordinate systems of the separatrices (thesis 4.3.1, "Notations and
//! Definitions", Fig. 4.18), indexed by *junctions* (doc/decisions.md, "Separatrix
//! coordinates"; doc/thesis_readings.md 4.3.1 l. 886): coordinate 0 is the start of S_i, coordinates
//! 1 … length(S_i) − 1 are the internal vertices of S_i where another separatrix
//! crosses it, and length(S_i) is its end. A track T_i is then given by one integer
//! x_i ∈ [0, length(S_i)], the coordinate of its crashing point κ_i.
//!
//! How left(i, j) and right(i, j) are found. At an internal junction v = vertex(i, j)
//! S_i arrives along halfedge h. The crossing line is the other mesh line through v;
//! its two halves leave v along `turn_left(h)` and `turn_right(h)`. A separatrix *runs
//! through* v along that line when v is one of its internal vertices; it then arrives
//! on one side of S_i and leaves on the other. left(i, j) is the separatrix that
//! *leaves* v to the left of S_i (looking along S_i, w.r.t. the faces' orientation),
//! i.e. it arrives from the right; right(i, j) leaves v to the right. Its coordinate
//! φ_l(v) is the junction index of v on S_l. What A2/A4 need is exactly this: the
//! coordinate, on each separatrix that can carry a track *across* S_i at v, of v itself
//! (x_l ≤ φ_l(v): l's particle has not gone past v; x_l ≥ φ_l(v) + 1: it has). On a
//! closed mesh the two are opposite separatrices (φ_l(v) + φ_r(v) = length(S_l)), and
//! A1–A4 and B1–B4′ are symmetric in l and r, so the other labelling (by the side a
//! separatrix arrives from) gives the same valid tracks; it fixes only the order of the
//! enumeration branches. Separatrices that start or end at v (an extraordinary vertex,
//! a truncated self-crossing) do not run through v and are not left/right.
//!
//! Extended rules (thesis 4.3.2, "Extended Enumeration Algorithm"): a separatrix that
//! ends on the boundary or was truncated at a self-crossing has no opposite
//! (`opp == null_index`); a junction whose crossing line is traced only on one side
//! has no left or no right separatrix (`null_index`). The rules that need the missing
//! separatrix are dropped (A1, A2 terms; B1, B2 updates) or their branch is not taken
//! (A3/B3, the cases of A4/B4/B4′ that mention it); see motorcycle_graph_validity.h.
#ifndef QUADPART_ENUMERATION_SEPARATRIX_COORDINATES_H
#define QUADPART_ENUMERATION_SEPARATRIX_COORDINATES_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/structure/base_complex.h>

#include <string>
#include <vector>

namespace quadpart {

//! A separatrix crossing S_i at one of its internal junctions: its index and the
//! coordinate φ of the junction on it. `separatrix == null_index` when there is none.
struct Junction_crossing {
  index_t separatrix = null_index;
  index_t phi = 0;
  bool exists() const { return separatrix != null_index; }
};

//! Junction coordinates of every separatrix of a base complex (thesis 4.3.1).
//! Per separatrix i (same index as in `Base_complex::separatrices`):
//! `length(i)` junction intervals, `vertex(i, j)` for j ∈ [0, length(i)],
//! `opp(i)`, and for internal junctions (0 < j < length(i)) `left(i, j)`, `right(i, j)`.
struct Separatrix_coordinates {
  //! Per separatrix: offset of its junction list in `junction_position` (size n + 1).
  std::vector<index_t> first;
  //! Per junction (all separatrices concatenated): position along S_i in mesh edges
  //! (0 = start vertex, S_i.length() = end vertex).
  std::vector<index_t> junction_position;
  //! Per junction: its mesh vertex.
  std::vector<index_t> junction_vertex;
  //! Per junction: left and right separatrices (meaningful for internal junctions).
  std::vector<Junction_crossing> junction_left, junction_right;
  std::vector<index_t> opposite;  //!< opp(i), null_index when missing

  index_t size() const { return static_cast<index_t>(opposite.size()); }
  index_t length(index_t i) const { return first[i + 1] - first[i] - 1; }          //!< length(S_i), in junctions
  index_t vertex(index_t i, index_t j) const { return junction_vertex[first[i] + j]; }  //!< vertex(i, j)
  index_t position(index_t i, index_t j) const { return junction_position[first[i] + j]; }  //!< in mesh edges
  index_t opp(index_t i) const { return opposite[i]; }
  const Junction_crossing& left(index_t i, index_t j) const { return junction_left[first[i] + j]; }
  const Junction_crossing& right(index_t i, index_t j) const { return junction_right[first[i] + j]; }
  //! Product over i of (length(S_i) + 1): the number of coordinate vectors the naive
  //! enumerator visits (saturates at 2^62).
  double naive_space() const {
    double p = 1;
    for (index_t i = 0; i < size(); ++i) p *= double(length(i) + 1);
    return p;
  }
};

//! φ_i(v) for a vertex v of S_i: its junction coordinate, or null_index when v is not
//! a junction of S_i (thesis 4.3.1: "v should be a vertex of S_i").
inline index_t phi(const Separatrix_coordinates& c, index_t i, index_t v) {
  for (index_t j = 0; j <= c.length(i); ++j)
    if (c.vertex(i, j) == v) return j;
  return null_index;
}

//! Computes the junction coordinates of `bc` (a base complex of `m`). Linear in the
//! total length of the separatrices.
//! \throws Invalid_input if two separatrices leave one vertex along one halfedge as
//! internal vertices (impossible for a base complex from `compute_base_complex`).
//! \param extra_junction optional per-vertex flags: internal vertices of a separatrix
//!        flagged here are junctions of it even where nothing crosses (cut-and-merge:
//!        the vertices where free particles enter a sub-mesh, cut/merge_motorcycle_graphs.h)
inline Separatrix_coordinates compute_separatrix_coordinates(const Quad_mesh& m, const Base_complex& bc,
                                                             const std::vector<char>* extra_junction = nullptr) {
  const Quad_topology& t = m.topology;
  const index_t n = static_cast<index_t>(bc.separatrices.size());
  // through[h] = (k, q): separatrix k leaves origin(h) along h at its internal position q.
  std::vector<index_t> through_sep(t.num_halfedges(), null_index), through_pos(t.num_halfedges(), 0);
  for (index_t k = 0; k < n; ++k) {
    const Separatrix& s = bc.separatrices[k];
    for (index_t q = 1; q < s.length(); ++q) {
      const index_t h = s.halfedges[q];
      if (through_sep[h] != null_index)
        throw Invalid_input("separatrices " + std::to_string(through_sep[h]) + " and " + std::to_string(k) +
                            " both run through vertex " + std::to_string(t.origin(h)) + " along one halfedge");
      through_sep[h] = k;
      through_pos[h] = q;
    }
  }
  // Junction index of each internal position, per separatrix (for φ of crossings).
  std::vector<std::vector<index_t>> junction_of(n);
  Separatrix_coordinates c;
  c.first.assign(n + 1, 0);
  c.opposite.assign(n, null_index);
  auto crossing = [&](index_t h) { return h == null_index ? null_index : through_sep[h]; };
  for (index_t i = 0; i < n; ++i) {
    const Separatrix& s = bc.separatrices[i];
    junction_of[i].assign(s.length() + 1, null_index);
    junction_of[i][0] = 0;
    index_t count = 1;
    for (index_t p = 1; p < s.length(); ++p) {
      const index_t h = s.halfedges[p - 1];
      if (crossing(t.turn_left(h)) != null_index || crossing(t.turn_right(h)) != null_index ||
          (extra_junction && (*extra_junction)[t.target(h)]))
        junction_of[i][p] = count++;
    }
    junction_of[i][s.length()] = count;
    c.first[i + 1] = c.first[i] + count + 1;
    c.opposite[i] = s.opposite;
  }
  const index_t total = c.first[n];
  c.junction_position.resize(total);
  c.junction_vertex.resize(total);
  c.junction_left.resize(total);
  c.junction_right.resize(total);
  for (index_t i = 0; i < n; ++i) {
    const Separatrix& s = bc.separatrices[i];
    for (index_t p = 0; p <= s.length(); ++p) {
      const index_t j = junction_of[i][p];
      if (j == null_index) continue;
      const index_t slot = c.first[i] + j;
      c.junction_position[slot] = p;
      c.junction_vertex[slot] = s.vertex(t, p);
      if (p == 0 || p == s.length()) continue;
      const index_t h = s.halfedges[p - 1];
      for (int side = 0; side < 2; ++side) {
        const index_t out = side == 0 ? t.turn_left(h) : t.turn_right(h);
        const index_t k = crossing(out);
        if (k == null_index) continue;
        Junction_crossing& jc = side == 0 ? c.junction_left[slot] : c.junction_right[slot];
        jc.separatrix = k;
        jc.phi = junction_of[k][through_pos[out]];
      }
    }
  }
  return c;
}

} // namespace quadpart

#endif
