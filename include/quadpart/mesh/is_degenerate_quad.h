//! \file mesh/is_degenerate_quad.h
//! Whether a quad has no normal (doc/decisions.md: zero-area faces): the test shared by the
//! validation of the input (a zero-area face is reported) and the face normals of
//! geometry/face_normals.h (which are zero there).
#ifndef QUADPART_MESH_IS_DEGENERATE_QUAD_H
#define QUADPART_MESH_IS_DEGENERATE_QUAD_H

#include <quadpart/mesh/safe_scale.h>
#include <quadpart/mesh/vec3.h>

namespace quadpart {

//! Vector area test: the normal of a face whose diagonals' cross product vanishes
//! (relative to the diagonals' lengths) is undefined (doc/decisions.md: zero-area faces).
//! Scale-invariant: huge or tiny quads are tested on points scaled by a power of two.
inline bool is_degenerate_quad(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  const double s = safe_scale({p0, p1, p2, p3});
  Vec3 d1 = (p2 * s) - (p0 * s), d2 = (p3 * s) - (p1 * s);
  double l = norm(d1) * norm(d2);
  if (!(l > 0)) return true;
  return norm(cross(d1, d2)) <= 1e-12 * l;
}

} // namespace quadpart

#endif
