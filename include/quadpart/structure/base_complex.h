//! \file structure/base_complex.h
//! The base complex of a quad mesh (thesis 4.3.1, "Base Complex vs. Motorcycle
//! Graph"): separatrices traced straight on from every extraordinary vertex, one per
//! incident edge, ending at an extraordinary vertex or at the boundary; their union
//! cuts the mesh into the base-complex patches.
//!
//! Readings (documented deviations where the thesis is silent):
//! - A boundary extraordinary vertex (valence not 2 or 3) sends separatrices along
//!   its interior edges only; the boundary itself belongs to the complex.
//! - Self-crossing (thesis 4.3.1, end of "Notations and Definitions"): a separatrix
//!   that reaches one of its own internal vertices again is truncated there.
//! - `opposite` pairs a separatrix S_i ending at an extraordinary vertex with the one
//!   that starts there along S_i's last edge, reversed; on a closed mesh without
//!   self-crossings every separatrix has one. Truncated separatrices have none.
//! - Ordinary junctions n_j (4.3.2, Fig. 4.22): regular vertices where separatrices
//!   cross, i.e. interior vertices of separatrices lying on both mesh lines through
//!   them. Ends on the boundary are not counted.
#ifndef QUADPART_STRUCTURE_BASE_COMPLEX_H
#define QUADPART_STRUCTURE_BASE_COMPLEX_H

#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/parameters.h>

#include <algorithm>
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

//! The base complex: separatrices, traced edges, ordinary junctions and patches.
struct Base_complex {
  std::vector<Separatrix> separatrices;  //!< by extraordinary vertex, then CCW from vertex_halfedge
  std::vector<char> edge_on_complex;     //!< per edge: on a separatrix or on the boundary
  std::vector<index_t> junctions;        //!< ordinary junctions (sorted vertex indices); n_j = size
  std::vector<index_t> face_patch;       //!< per face: base-complex patch id (by smallest face)
  index_t num_patches = 0;
};

namespace internal {

//! Traces one separatrix from outgoing halfedge `o`; `mark` is scratch of size V.
inline Separatrix trace_separatrix(const Quad_topology& t, index_t o, std::vector<index_t>& mark, index_t stamp) {
  Separatrix s;
  index_t h = o;
  mark[t.origin(o)] = stamp;
  for (;;) {
    s.halfedges.push_back(h);
    const index_t v = t.target(h);
    if (t.is_extraordinary(v)) { s.end = Separatrix_end::extraordinary_vertex; break; }
    if (t.is_boundary_vertex(v)) { s.end = Separatrix_end::boundary; break; }
    if (mark[v] == stamp) { s.end = Separatrix_end::self_crossing; break; }
    mark[v] = stamp;
    h = t.straight(h);  // v is a regular interior vertex: straight() is defined
  }
  return s;
}

} // namespace internal

//! Computes the base complex of a validated quad mesh. Linear in the total length
//! of the separatrices plus the mesh size.
inline Base_complex compute_base_complex(const Quad_mesh& m) {
  const Quad_topology& t = m.topology;
  Base_complex bc;
  std::vector<index_t> mark(t.num_vertices(), null_index);
  // start_of[h]: index of the separatrix starting with halfedge h (for opposites).
  std::vector<index_t> start_of(t.num_halfedges(), null_index);
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (!t.is_extraordinary(v)) continue;
    const index_t o0 = t.vertex_halfedge(v);
    index_t o = o0;
    do {
      if (!t.is_boundary_edge(t.edge(o))) {
        index_t id = static_cast<index_t>(bc.separatrices.size());
        start_of[o] = id;
        bc.separatrices.push_back(internal::trace_separatrix(t, o, mark, id));
      }
      o = t.rotate_ccw(o);
    } while (o != o0);
  }

  bc.edge_on_complex.assign(t.num_edges(), 0);
  for (index_t e = 0; e < t.num_edges(); ++e)
    if (t.is_boundary_edge(e)) bc.edge_on_complex[e] = 1;
  // Per vertex, which of its (at most two) lines are traced through it: bit 0 for
  // the line of its vertex_halfedge, bit 1 for the other one (regular vertices).
  std::vector<unsigned char> lines(t.num_vertices(), 0);
  for (std::size_t i = 0; i < bc.separatrices.size(); ++i) {
    Separatrix& s = bc.separatrices[i];
    for (index_t h : s.halfedges) bc.edge_on_complex[t.edge(h)] = 1;
    for (std::size_t k = 0; k + 1 < s.halfedges.size(); ++k) {
      index_t v = t.target(s.halfedges[k]);
      index_t out = s.halfedges[k + 1];
      index_t o0 = t.vertex_halfedge(v);
      bool first_line = (out == o0) || (out == t.rotate_ccw(t.rotate_ccw(o0)));
      lines[v] |= first_line ? 1 : 2;
    }
    if (s.end == Separatrix_end::self_crossing) {
      // The crossing vertex is internal to the earlier pass; count the crossing line.
      index_t v = s.end_vertex(t);
      index_t back = t.twin(s.halfedges.back());
      index_t o0 = t.vertex_halfedge(v);
      bool first_line = (back == o0) || (back == t.rotate_ccw(t.rotate_ccw(o0)));
      lines[v] |= first_line ? 1 : 2;
    }
  }
  for (index_t v = 0; v < t.num_vertices(); ++v)
    if (lines[v] == 3) bc.junctions.push_back(v);

  for (std::size_t i = 0; i < bc.separatrices.size(); ++i) {
    Separatrix& s = bc.separatrices[i];
    if (s.end != Separatrix_end::extraordinary_vertex) continue;
    index_t j = start_of[t.twin(s.halfedges.back())];
    if (j != null_index && bc.separatrices[j].end == Separatrix_end::extraordinary_vertex &&
        bc.separatrices[j].length() == s.length())
      s.opposite = j;
  }

  // Patches: flood fill across edges not on the complex.
  bc.face_patch.assign(t.num_faces(), null_index);
  std::vector<index_t> stack;
  for (index_t f0 = 0; f0 < t.num_faces(); ++f0) {
    if (bc.face_patch[f0] != null_index) continue;
    const index_t id = bc.num_patches++;
    bc.face_patch[f0] = id;
    stack.push_back(f0);
    while (!stack.empty()) {
      index_t f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k) {
        index_t h = t.face_halfedge(f, k);
        if (bc.edge_on_complex[t.edge(h)]) continue;
        index_t g = t.face(t.twin(h));
        if (bc.face_patch[g] == null_index) { bc.face_patch[g] = id; stack.push_back(g); }
      }
    }
  }
  return bc;
}

//! Base complex of any FaceGraph: writes per edge whether it lies on the complex
//! (a separatrix or the boundary) and per face its patch id; returns the number of
//! patches. Throws `Invalid_input` for an inadmissible mesh.
//! \param np `vertex_point_map`
template <typename FaceGraph, typename EdgeIsSeparatrixMap, typename FacePatchMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t compute_base_complex(const FaceGraph& g, EdgeIsSeparatrixMap edge_on_complex_map,
                                 FacePatchMap face_patch_map, const NamedParameters& np = parameters::default_values()) {
  auto im = make_quad_mesh(g, np);
  Base_complex bc = compute_base_complex(im.mesh);
  for (index_t e = 0; e < im.mesh.topology.num_edges(); ++e)
    put(edge_on_complex_map, im.edge(e, g), bc.edge_on_complex[e] != 0);
  using Id = typename boost::property_traits<FacePatchMap>::value_type;
  for (std::size_t f = 0; f < im.faces.size(); ++f) put(face_patch_map, im.faces[f], static_cast<Id>(bc.face_patch[f]));
  return static_cast<std::size_t>(bc.num_patches);
}

} // namespace quadpart

#endif
