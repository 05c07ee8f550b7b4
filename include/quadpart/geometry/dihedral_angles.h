//! \file geometry/dihedral_angles.h
//! Unsigned dihedral angle θ(e) of every edge, in degrees (thesis 4.1): the angle
//! between the normals of the two faces at e, 0 for a flat edge, up to 180.
//! Boundary edges and edges at a face with undefined normal get θ = 0 (doc/decisions.md).
#ifndef QUADPART_GEOMETRY_DIHEDRAL_ANGLES_H
#define QUADPART_GEOMETRY_DIHEDRAL_ANGLES_H

#include <quadpart/geometry/face_normals.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace quadpart {

//! θ(e) in degrees for each edge, from unit face normals (zero vector = undefined).
inline std::vector<double> dihedral_angles(const Quad_topology& t, const std::vector<Vec3>& normals) {
  std::vector<double> theta(t.num_edges(), 0.0);
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (t.is_boundary_edge(e)) continue;
    index_t h = t.edge_halfedge(e);
    const Vec3& a = normals[t.face(h)];
    const Vec3& b = normals[t.face(t.twin(h))];
    if (a == Vec3() || b == Vec3()) continue;
    // atan2 of |a x b| and a.b is accurate near 0 and 180 degrees, unlike acos.
    theta[e] = std::atan2(norm(cross(a, b)), dot(a, b)) * (180.0 / M_PI);
  }
  return theta;
}

inline std::vector<double> dihedral_angles(const Quad_mesh& m, Face_normal_mode mode = Face_normal_mode::diagonals) {
  return dihedral_angles(m.topology, face_normals(m, mode));
}

//! Writes θ(e) (degrees) into `edge_angle_map` (key: edge_descriptor) and, when
//! given, whether e is a boundary edge into `edge_is_boundary_map`.
//! \param np `vertex_point_map`, `face_normal_mode`
template <typename FaceGraph, typename EdgeAngleMap, typename NamedParameters = parameters::Default_named_parameters>
void compute_dihedral_angles(const FaceGraph& g, EdgeAngleMap edge_angle_map,
                             const NamedParameters& np = parameters::default_values()) {
  const Face_normal_mode mode = internal::face_normal_mode_of(np);
  auto im = make_quad_mesh(g, np);
  std::vector<double> theta = dihedral_angles(im.mesh, mode);
  for (index_t e = 0; e < im.mesh.topology.num_edges(); ++e) put(edge_angle_map, im.edge(e, g), theta[e]);
}

} // namespace quadpart

#endif
