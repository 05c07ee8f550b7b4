//! \file geometry/dihedral_angles.h
//! Unsigned dihedral angle θ(e) of every edge, in degrees (thesis 4.1): the angle
//! between the normals of the two faces at e, 0 for a flat edge, up to 180.
//! Boundary edges and edges at a face with undefined normal get θ = 0 (doc/decisions.md).
#ifndef QUADPART_GEOMETRY_DIHEDRAL_ANGLES_H
#define QUADPART_GEOMETRY_DIHEDRAL_ANGLES_H

#include <quadpart/geometry/edge_normal_differences.h>
#include <quadpart/geometry/face_normals.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace quadpart {

//! θ(e) in degrees for each edge, from unit face normals (zero vector = undefined).
inline std::vector<double> dihedral_angles(const Quad_topology& t, const std::vector<Vec3>& normals) {
  return edge_normal_measure(t, normals, [](const Vec3& a, const Vec3& b) {
    // atan2 of |a x b| and a.b is accurate near 0 and 180 degrees, unlike acos.
    return std::atan2(norm(cross(a, b)), dot(a, b)) * (180.0 / M_PI);
  });
}

inline std::vector<double> dihedral_angles(const Quad_mesh& m, Face_normal_mode mode = Face_normal_mode::diagonals) {
  return dihedral_angles(m.topology, face_normals(m, mode));
}

//! Writes θ(e) (degrees) into `edge_angle_map` (key: edge_descriptor).
//! \param np `vertex_point_map`, `face_normal_mode`
template <typename FaceGraph, typename EdgeAngleMap, typename NamedParameters = parameters::Default_named_parameters>
void compute_dihedral_angles(const FaceGraph& g, EdgeAngleMap edge_angle_map,
                             const NamedParameters& np = parameters::default_values()) {
  const Face_normal_mode mode = internal::face_normal_mode_of(np);
  compute_into_edge_map(g, edge_angle_map, np, [mode](const Quad_mesh& m) { return dihedral_angles(m, mode); });
}

} // namespace quadpart

#endif
