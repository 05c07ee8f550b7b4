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
//!   that reaches one of its own internal vertices again is truncated there
//!   (structure/trace_separatrix.h, the tracer shared with cut/sub_mesh_base_complex.h).
//! - `opposite` pairs a separatrix S_i ending at an extraordinary vertex with the one
//!   that starts there along S_i's last edge, reversed; on a closed mesh without
//!   self-crossings every separatrix has one. Truncated separatrices have none.
//! - Ordinary junctions n_j (4.3.2, Fig. 4.22): regular vertices where separatrices
//!   cross, i.e. interior vertices of separatrices lying on both mesh lines through
//!   them. Ends on the boundary are not counted.
#ifndef QUADPART_STRUCTURE_BASE_COMPLEX_H
#define QUADPART_STRUCTURE_BASE_COMPLEX_H

#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/parameters.h>
#include <quadpart/structure/trace_separatrix.h>

#include <algorithm>
#include <vector>

namespace quadpart {

//! The base complex: separatrices, traced edges, ordinary junctions and patches.
struct Base_complex {
  std::vector<Separatrix> separatrices;  //!< by extraordinary vertex, then CCW from vertex_halfedge
  std::vector<char> edge_on_complex;     //!< per edge: on a separatrix or on the boundary
  std::vector<index_t> junctions;        //!< ordinary junctions (sorted vertex indices); n_j = size
  std::vector<index_t> face_patch;       //!< per face: base-complex patch id (by smallest face)
  index_t num_patches = 0;
};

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
        bc.separatrices.push_back(trace_separatrix(t, o, mark, id, [&t](index_t w, Separatrix_end& end) {
          if (t.is_extraordinary(w)) end = Separatrix_end::extraordinary_vertex;
          else if (t.is_boundary_vertex(w)) end = Separatrix_end::boundary;
          else return false;
          return true;
        }));
      }
      o = t.rotate_ccw(o);
    } while (o != o0);
  }

  bc.junctions = mark_complex_edges_and_junctions(t, bc.separatrices, bc.edge_on_complex, [](index_t) { return true; });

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
  put_edge_flags(im, g, edge_on_complex_map, bc.edge_on_complex);
  put_face_ids(im, face_patch_map, bc.face_patch);
  return static_cast<std::size_t>(bc.num_patches);
}

} // namespace quadpart

#endif
