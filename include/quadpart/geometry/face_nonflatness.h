//! \file geometry/face_nonflatness.h
//! Face non-flatness F_i = max over the 8-neighbourhood N(q_i) of ||n_i - n_j||
//! (thesis 3.4.1). N(q) is q and every face sharing a vertex with q: the eight
//! surrounding faces at regular vertices, more or fewer at extraordinary ones.
//! Faces with undefined normal neither get nor give non-flatness (value 0).
#ifndef QUADPART_GEOMETRY_FACE_NONFLATNESS_H
#define QUADPART_GEOMETRY_FACE_NONFLATNESS_H

#include <quadpart/geometry/face_normals.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <algorithm>
#include <vector>

namespace quadpart {

inline std::vector<double> face_nonflatness(const Quad_topology& t, const std::vector<Vec3>& normals) {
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
        if (g != null_index && normals[g] != Vec3()) best = std::max(best, norm(nf - normals[g]));
        o = t.rotate_ccw(o);
      } while (o != start);
    }
    F[f] = best;
  }
  return F;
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
  auto im = make_quad_mesh(g, np);
  std::vector<double> F = face_nonflatness(im.mesh, mode);
  for (std::size_t f = 0; f < F.size(); ++f) put(face_nonflatness_map, im.faces[f], F[f]);
}

} // namespace quadpart

#endif
