//! \file geometry/face_normals.h
//! Unit face normals of a quad mesh (thesis 3.4.1, 4.1; doc/decisions.md "Face normal").
#ifndef QUADPART_GEOMETRY_FACE_NORMALS_H
#define QUADPART_GEOMETRY_FACE_NORMALS_H

#include <quadpart/mesh/is_degenerate_quad.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/mesh/safe_scale.h>
#include <quadpart/parameters.h>

#include <vector>

namespace quadpart {

//! How a quad's normal is computed.
enum class Face_normal_mode {
  //! Normalised cross product of the two diagonals (the vector area; the same for
  //! both ways of splitting the quad). The default (doc/decisions.md).
  diagonals,
  //! The thesis' reading (3.4.1): split along the diagonal corner 0 - corner 2 (corner 0
  //! being the face's smallest vertex index) and average the two triangle normals.
  one_diagonal_split
};

//! Unit normal of each face, indexed by face; the zero vector where the normal is
//! undefined (a zero-area face: doc/decisions.md).
inline std::vector<Vec3> face_normals(const Quad_mesh& m, Face_normal_mode mode = Face_normal_mode::diagonals) {
  const Quad_topology& t = m.topology;
  std::vector<Vec3> n(t.num_faces());
  for (index_t f = 0; f < t.num_faces(); ++f) {
    // A normal has no unit: huge or tiny quads are scaled by a power of two first
    // (mesh/safe_scale.h; a no-op for ordinary coordinates).
    Vec3 p0 = m.point(t.face_vertex(f, 0)), p1 = m.point(t.face_vertex(f, 1)), p2 = m.point(t.face_vertex(f, 2)),
         p3 = m.point(t.face_vertex(f, 3));
    if (is_degenerate_quad(p0, p1, p2, p3)) continue;
    const double s = safe_scale({p0, p1, p2, p3});
    if (s != 1) p0 *= s, p1 *= s, p2 *= s, p3 *= s;
    Vec3 v;
    if (mode == Face_normal_mode::diagonals) {
      v = cross(p2 - p0, p3 - p1);
    } else {
      Vec3 a = cross(p1 - p0, p2 - p0), b = cross(p2 - p0, p3 - p0);
      double la = norm(a), lb = norm(b);
      if (la > 0) a *= 1.0 / la;
      if (lb > 0) b *= 1.0 / lb;
      v = a + b;
    }
    double l = norm(v);
    if (l > 0) n[f] = v * (1.0 / l);
  }
  return n;
}

namespace internal {
//! The `face_normal_mode` named parameter, `Face_normal_mode::diagonals` by default.
template <typename NamedParameters>
Face_normal_mode face_normal_mode_of(const NamedParameters& np) {
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::face_normal_mode),
                                      Face_normal_mode::diagonals);
}
} // namespace internal

//! Writes the unit normal of every face of `g` into `face_normal_map` (value type
//! constructible from three doubles, e.g. the kernel's `Vector_3`); undefined
//! normals are written as the zero vector. Throws `Invalid_input` for a bad mesh.
//! \param np `vertex_point_map`, `face_normal_mode` (default `Face_normal_mode::diagonals`)
template <typename FaceGraph, typename FaceNormalMap,
          typename NamedParameters = parameters::Default_named_parameters>
void compute_face_normals(const FaceGraph& g, FaceNormalMap face_normal_map,
                          const NamedParameters& np = parameters::default_values()) {
  const Face_normal_mode mode = internal::face_normal_mode_of(np);
  auto im = make_quad_mesh(g, np);
  std::vector<Vec3> n = face_normals(im.mesh, mode);
  using Vector = typename boost::property_traits<FaceNormalMap>::value_type;
  put_face_values(im, face_normal_map, [&n](index_t f) { return Vector(n[f].x, n[f].y, n[f].z); });
}

} // namespace quadpart

#endif
