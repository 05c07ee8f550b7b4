//! \file structure/trace_separatrix.h
//! Separatrices (thesis 4.3.1): a separatrix is traced straight on from a halfedge until a
//! stop. One tracer serves both base complexes: `compute_base_complex`
//! (structure/base_complex.h: stops at extraordinary vertices and the boundary) and
//! `compute_sub_mesh_base_complex` (cut/sub_mesh_base_complex.h: also at vertices outside
//! the sub-mesh and at the feature-curve particles' seed vertices); each passes its stops
//! as a predicate. A separatrix that reaches one of its own internal vertices again is
//! truncated there (self-crossing, thesis 4.3.1, end of "Notations and Definitions").
//! `mark_complex_edges_and_junctions` derives the edges on the complex and the ordinary
//! junctions from the separatrices, for both.
#ifndef QUADPART_STRUCTURE_TRACE_SEPARATRIX_H
#define QUADPART_STRUCTURE_TRACE_SEPARATRIX_H

#include <quadpart/mesh/quad_topology.h>

#include <vector>

namespace quadpart {

//! Why a separatrix ends.
enum class Separatrix_end {
  extraordinary_vertex,  //!< reached an extraordinary vertex
  boundary,              //!< reached the boundary
  self_crossing          //!< truncated where it crosses itself (thesis 4.3.1)
};

//! One separatrix S_i: halfedges from its start (an extraordinary vertex) to its end.
struct Separatrix {
  std::vector<index_t> halfedges;
  Separatrix_end end = Separatrix_end::extraordinary_vertex;
  index_t opposite = null_index;  //!< opp(i), or null_index

  index_t length() const { return static_cast<index_t>(halfedges.size()); }  //!< in edges
  index_t start_vertex(const Quad_topology& t) const { return t.origin(halfedges.front()); }
  index_t end_vertex(const Quad_topology& t) const { return t.target(halfedges.back()); }
  //! The vertex at local coordinate j (0 = start, length() = end), in mesh vertices.
  index_t vertex(const Quad_topology& t, index_t j) const {
    return j == 0 ? t.origin(halfedges.front()) : t.target(halfedges[j - 1]);
  }
};

//! Traces one separatrix from halfedge `o`. At every vertex v reached, `stop(v, end)`
//! returns true (and sets `end`) when the separatrix ends there; otherwise a vertex reached
//! a second time ends it as `self_crossing`. The stops must include the extraordinary and
//! the boundary vertices (where `straight` is undefined; a separatrix reaching such a
//! vertex anyway ends as `boundary`). `mark` (size V) is scratch: its entries equal to
//! `stamp` are the vertices visited, so each separatrix needs its own stamp.
template <typename Stop>
Separatrix trace_separatrix(const Quad_topology& t, index_t o, std::vector<index_t>& mark, index_t stamp, Stop stop) {
  Separatrix s;
  index_t h = o;
  mark[t.origin(o)] = stamp;
  for (;;) {
    s.halfedges.push_back(h);
    const index_t v = t.target(h);
    if (stop(v, s.end)) break;
    if (mark[v] == stamp) { s.end = Separatrix_end::self_crossing; break; }
    mark[v] = stamp;
    h = t.straight(h);
    if (h == null_index) { s.end = Separatrix_end::boundary; break; }  // not reached: v is regular interior
  }
  return s;
}

//! Which of the two mesh lines through the regular vertex origin(out) `out` lies on: 1 for
//! the line of its `vertex_halfedge`, 2 for the other.
inline unsigned char separatrix_line_bit(const Quad_topology& t, index_t out) {
  const index_t o0 = t.vertex_halfedge(t.origin(out));
  return (out == o0 || out == t.rotate_ccw(t.rotate_ccw(o0))) ? 1 : 2;
}

//! Sets `edge_on_complex` (per edge: on a separatrix or on the mesh boundary) and returns
//! the ordinary junctions (4.3.2, Fig. 4.22): the vertices v with `counts(v)` that lie on
//! both mesh lines through them, crossed or continued by separatrices (internal vertices,
//! and the crossing line of a self-crossing's end), ascending. Ends on the boundary are not
//! counted.
template <typename Counts>
std::vector<index_t> mark_complex_edges_and_junctions(const Quad_topology& t, const std::vector<Separatrix>& separatrices,
                                                      std::vector<char>& edge_on_complex, Counts counts) {
  edge_on_complex.assign(t.num_edges(), 0);
  for (index_t e = 0; e < t.num_edges(); ++e)
    if (t.is_boundary_edge(e)) edge_on_complex[e] = 1;
  std::vector<unsigned char> lines(t.num_vertices(), 0);
  for (const Separatrix& s : separatrices) {
    for (index_t h : s.halfedges) edge_on_complex[t.edge(h)] = 1;
    for (std::size_t k = 0; k + 1 < s.halfedges.size(); ++k)
      lines[t.target(s.halfedges[k])] |= separatrix_line_bit(t, s.halfedges[k + 1]);
    // The crossing vertex is internal to the earlier pass; count the crossing line.
    if (s.end == Separatrix_end::self_crossing) lines[s.end_vertex(t)] |= separatrix_line_bit(t, t.twin(s.halfedges.back()));
  }
  std::vector<index_t> junctions;
  for (index_t v = 0; v < t.num_vertices(); ++v)
    if (lines[v] == 3 && counts(v)) junctions.push_back(v);
  return junctions;
}

} // namespace quadpart

#endif
