//! \file geometry/face_nonflatness.h
//! Face non-flatness F_i = max over the 8-neighbourhood N(q_i) of ||n_i - n_j||
//! (thesis 3.4.1). N(q) is q and every face sharing a vertex with q: the eight
//! surrounding faces at regular vertices, more or fewer at extraordinary ones.
//! Faces with undefined normal neither get nor give non-flatness (value 0).
#ifndef QUADPART_GEOMETRY_FACE_NONFLATNESS_H
#define QUADPART_GEOMETRY_FACE_NONFLATNESS_H

#include <quadpart/geometry/face_normals.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>

#include <algorithm>
#include <vector>

namespace quadpart {

//! F_i with N(q_i) restricted to the faces g with `in_neighbourhood(i, g)` (the partition
//! of q_i, for instance: bimonotone/detect_feature_regions.h).
template <typename InNeighbourhood>
std::vector<double> face_nonflatness_within(const Quad_topology& t, const std::vector<Vec3>& normals,
                                            InNeighbourhood in_neighbourhood) {
  std::vector<double> F(t.num_faces(), 0.0);
  for (index_t f = 0; f < t.num_faces(); ++f) {
    const Vec3& nf = normals[f];
    if (nf == Vec3()) continue;
    double best = 0;
    for (int k = 0; k < 4; ++k) {
      index_t start = t.face_halfedge(f, k);  // outgoing at corner k
      index_t o = start;
      do {
        index_t g = t.face(o);
        if (g != null_index && normals[g] != Vec3() && in_neighbourhood(f, g)) best = std::max(best, norm(nf - normals[g]));
        o = t.rotate_ccw(o);
      } while (o != start);
    }
    F[f] = best;
  }
  return F;
}

//! F_i per face from unit face normals (zero vector = undefined).
inline std::vector<double> face_nonflatness(const Quad_topology& t, const std::vector<Vec3>& normals) {
  return face_nonflatness_within(t, normals, [](index_t, index_t) { return true; });
}

inline std::vector<double> face_nonflatness(const Quad_mesh& m, Face_normal_mode mode = Face_normal_mode::diagonals) {
  return face_nonflatness(m.topology, face_normals(m, mode));
}

//! Writes F_i into `face_nonflatness_map` (key: face_descriptor).
//! \param np `vertex_point_map`, `face_normal_mode`
template <typename FaceGraph, typename FaceValueMap, typename NamedParameters = parameters::Default_named_parameters>
void compute_face_nonflatness(const FaceGraph& g, FaceValueMap face_nonflatness_map,
                              const NamedParameters& np = parameters::default_values()) {
  const Face_normal_mode mode = internal::face_normal_mode_of(np);
  compute_into_face_map(g, face_nonflatness_map, np, [mode](const Quad_mesh& m) { return face_nonflatness(m, mode); });
}

} // namespace quadpart

#endif
