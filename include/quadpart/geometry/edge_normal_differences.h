//! \file geometry/edge_normal_differences.h
//! Per-edge measures of the two face normals at an edge: the normal difference
//! ‖n_a − n_b‖ (thesis 3.4.1 non-flat edges, 3.6.1, 3.6.2) and, through the same loop,
//! the dihedral angle of geometry/dihedral_angles.h and the traits' measure of
//! bimonotone/bimonotone_region_traits.h. Boundary edges and edges at a face with
//! undefined normal (the zero vector, doc/decisions.md: zero-area faces) get 0.
#ifndef QUADPART_GEOMETRY_EDGE_NORMAL_DIFFERENCES_H
#define QUADPART_GEOMETRY_EDGE_NORMAL_DIFFERENCES_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/vec3.h>

#include <string>
#include <vector>

namespace quadpart {

//! `measure(n_a, n_b)` of the normals of the two faces of every edge, indexed by edge; 0
//! on boundary edges and where a normal is undefined.
template <typename Measure>
std::vector<double> edge_normal_measure(const Quad_topology& t, const std::vector<Vec3>& normals, Measure measure) {
  std::vector<double> d(t.num_edges(), 0.0);
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (t.is_boundary_edge(e)) continue;
    const index_t h = t.edge_halfedge(e);
    const Vec3& a = normals[t.face(h)];
    const Vec3& b = normals[t.face(t.twin(h))];
    if (a == Vec3() || b == Vec3()) continue;
    d[e] = measure(a, b);
  }
  return d;
}

//! ‖n_a − n_b‖ of the two faces of each edge, indexed by edge; 0 on boundary edges and
//! where a normal is undefined.
//! \throws Invalid_parameter when `face_normals` does not hold one normal per face
inline std::vector<double> edge_normal_differences(const Quad_mesh& m, const std::vector<Vec3>& face_normals) {
  const Quad_topology& t = m.topology;
  if (static_cast<index_t>(face_normals.size()) != t.num_faces())
    throw Invalid_parameter("edge_normal_differences: " + std::to_string(face_normals.size()) + " normals for " +
                            std::to_string(t.num_faces()) + " faces");
  return edge_normal_measure(t, face_normals, [](const Vec3& a, const Vec3& b) { return norm(a - b); });
}

} // namespace quadpart

#endif
