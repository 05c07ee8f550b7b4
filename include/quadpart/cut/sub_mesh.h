//! \file cut/sub_mesh.h
//! Sub-meshes B_i of a cut (thesis 4.3.2, "Extended Enumeration Algorithm"): a set of
//! faces of a mesh, as a quad mesh of its own with a boundary (the cut boundary), so
//! that its base complex and its separatrix coordinates are computed on it alone.
//!
//! Each connected component of a face set (faces joined through shared edges) is one
//! sub-mesh: a min-cut side that falls apart becomes several sub-meshes (issue 6).
//! Within a component, the faces around a vertex may form several fans that touch
//! only at that vertex (the side's boundary pinches there); such a vertex is split,
//! one sub-mesh vertex per fan, so that the sub-mesh is vertex-manifold as
//! `make_quad_mesh` requires. Several sub-mesh vertices may then map to one parent
//! vertex. Sub-mesh vertices are numbered by first appearance in the sub-mesh's face
//! order, faces keep their parent order.
#ifndef QUADPART_CUT_SUB_MESH_H
#define QUADPART_CUT_SUB_MESH_H

#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_topology.h>

#include <numeric>
#include <string>
#include <vector>

namespace quadpart {

//! A sub-mesh with the maps to the mesh it was taken from.
struct Sub_mesh {
  Quad_mesh mesh;
  std::vector<index_t> vertex_to_parent;  //!< per sub-mesh vertex: parent vertex
  std::vector<index_t> face_to_parent;    //!< per sub-mesh face: parent face (ascending)
};

namespace internal {

inline index_t find_root(std::vector<index_t>& parent, index_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}
inline void unite(std::vector<index_t>& parent, index_t a, index_t b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

} // namespace internal

//! Splits the faces with `selected[f]` into edge-connected components, one
//! `Sub_mesh` each, ordered by their smallest face.
//! \param selected #F flags
inline std::vector<Sub_mesh> extract_sub_meshes(const Quad_mesh& m, const std::vector<char>& selected) {
  const Quad_topology& t = m.topology;
  const index_t nf = t.num_faces();
  // Corner (f, k) = 4 f + k; corners joined across every edge with both faces selected
  // (same vertex, adjacent faces) form the fans; faces joined across them form components.
  std::vector<index_t> corner(4 * static_cast<std::size_t>(nf)), face(nf);
  std::iota(corner.begin(), corner.end(), 0);
  std::iota(face.begin(), face.end(), 0);
  for (index_t f = 0; f < nf; ++f) {
    if (!selected[f]) continue;
    for (int k = 0; k < 4; ++k) {
      const index_t h = t.face_halfedge(f, k), r = t.twin(h);
      const index_t g = t.face(r);
      if (g == null_index || g < f || !selected[g]) continue;
      // h runs a → b in f; r runs b → a in g.
      internal::unite(corner, 4 * f + k, (r & ~index_t(3)) | ((r + 1) & 3));  // at a
      internal::unite(corner, 4 * f + ((k + 1) & 3), r);                      // at b
      internal::unite(face, f, g);
    }
  }
  std::vector<index_t> component_of(nf, null_index);
  std::vector<Sub_mesh> out;
  for (index_t f = 0; f < nf; ++f) {
    if (!selected[f]) continue;
    const index_t root = internal::find_root(face, f);
    if (component_of[root] == null_index) {
      component_of[root] = static_cast<index_t>(out.size());
      out.emplace_back();
    }
    out[component_of[root]].face_to_parent.push_back(f);
  }
  std::vector<index_t> new_vertex(corner.size(), null_index);  // per corner root
  for (Sub_mesh& s : out) {
    Polygon_soup soup;
    for (index_t f : s.face_to_parent) {
      std::vector<index_t> poly(4);
      for (int k = 0; k < 4; ++k) {
        const index_t root = internal::find_root(corner, 4 * f + k);
        if (new_vertex[root] == null_index) {
          new_vertex[root] = static_cast<index_t>(soup.points.size());
          const index_t v = t.face_vertex(f, k);
          soup.points.push_back(m.point(v));
          s.vertex_to_parent.push_back(v);
        }
        poly[k] = new_vertex[root];
      }
      soup.polygons.push_back(std::move(poly));
    }
    s.mesh = make_quad_mesh(std::move(soup));
  }
  return out;
}

//! Composes the maps of `child`, taken from `parent`, so that they lead to the mesh
//! `parent` maps to (the input mesh at the root of a recursion).
inline void compose_sub_mesh_maps(Sub_mesh& child, const Sub_mesh& parent) {
  for (index_t& v : child.vertex_to_parent) v = parent.vertex_to_parent[v];
  for (index_t& f : child.face_to_parent) f = parent.face_to_parent[f];
}

} // namespace quadpart

#endif
