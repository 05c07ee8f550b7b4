//! \file fitting/internal/mesh_samples.h
//! The samples of the flat quad mesh that the deviation measure takes (fitting/deviation.h:
//! grid points, edge midpoints, face centres), as least-squares data and as the criterion
//! of the tolerance-driven fit (fit_bspline_patches.h, `Fit_options::tolerance`; the
//! data reduction of thesis 4.2.3 refined until the mesh is met, as the least squares of
//! 3.7 fits a surface to the mesh, not only to its vertices).
//!
//! A patch's (m+1) × (n+1) data points P become the (2m+1) × (2n+1) "half grid" of the
//! mesh: P at even (I, J), edge midpoints at one odd index, and at two the point of the
//! face's four triangles (both diagonals, as the deviation triangulates it) nearest to
//! the face's bilinear centre (the mean of its corners). The bilinear centre itself is
//! off the triangles of a non-planar quad: on the shared meshes up to 5.1e-3 of the
//! diagonal (botijo_miq; drillhole 4.0e-3, fandisk_pmp 4.4e-3), and a fit to it ended
//! exactly that far from the mesh at such faces. A surface with the data parameters of
//! `approximate_patch` on the half grid has half grid point (I, J) at (I U / 2m, J V / 2n),
//! the same parameters as the deviation samples of its patch.
#ifndef QUADPART_FITTING_INTERNAL_MESH_SAMPLES_H
#define QUADPART_FITTING_INTERNAL_MESH_SAMPLES_H

#include <quadpart/fitting/point_grid.h>
#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace quadpart {
namespace internal {

//! The point of triangle (a, b, c) nearest to p: the projection onto its plane when it
//! falls inside, else the nearest point of its three edges (a degenerate triangle: of
//! its edges).
inline Vec3 nearest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  auto on_segment = [&p](const Vec3& x, const Vec3& y) {
    const Vec3 e = y - x;
    const double ee = dot(e, e);
    const double t = ee > 0 ? std::min(1.0, std::max(0.0, dot(p - x, e) / ee)) : 0.0;
    return x + t * e;
  };
  const Vec3 n = cross(b - a, c - a);
  const double nn = dot(n, n);
  if (nn > 0) {
    const Vec3 q = p - (dot(p - a, n) / nn) * n;
    // Barycentric signs by the sub-triangle normals.
    if (dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 && dot(cross(a - c, q - c), n) >= 0)
      return q;
  }
  Vec3 best = on_segment(a, b);
  for (const Vec3& x : {on_segment(b, c), on_segment(c, a)})
    if (norm(x - p) < norm(best - p)) best = x;
  return best;
}

//! The face-centre sample of the quad p0 p1 p2 p3 (see the file comment).
inline Vec3 face_sample(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  const Vec3 centre = 0.25 * ((p0 + p2) + (p1 + p3));
  Vec3 best = nearest_on_triangle(centre, p0, p1, p2);
  for (const Vec3& x : {nearest_on_triangle(centre, p0, p2, p3), nearest_on_triangle(centre, p1, p2, p3),
                        nearest_on_triangle(centre, p1, p3, p0)})
    if (norm(x - centre) < norm(best - centre)) best = x;
  return best;
}

//! The half grid of `d` (see the file comment).
inline Point_grid half_grid(const Point_grid& d) {
  Point_grid h;
  h.m = 2 * d.m;
  h.n = 2 * d.n;
  h.points.resize(static_cast<std::size_t>(h.m + 1) * (h.n + 1));
  for (int J = 0; J <= h.n; ++J)
    for (int I = 0; I <= h.m; ++I) {
      const int i = I / 2, j = J / 2, di = I % 2, dj = J % 2;
      if (!di && !dj) h(I, J) = d(i, j);
      else if (!dj) h(I, J) = 0.5 * (d(i, j) + d(i + 1, j));
      else if (!di) h(I, J) = 0.5 * (d(i, j) + d(i, j + 1));
      else h(I, J) = face_sample(d(i, j), d(i + 1, j), d(i + 1, j + 1), d(i, j + 1));
    }
  return h;
}

//! A polyline's points with its edge midpoints between them (2 L + 1 points).
inline std::vector<Vec3> with_midpoints(const std::vector<Vec3>& P) {
  std::vector<Vec3> out;
  out.reserve(2 * P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (i > 0) out.push_back(0.5 * (P[i - 1] + P[i]));
    out.push_back(P[i]);
  }
  return out;
}

//! The criterion distance of surface (or curve) point `x` at half grid point (I, J) of
//! data grid `d` (a line: n = 0, J = 0): at a grid point the distance to the data point
//! (it bounds both directions of the deviation there); elsewhere the distance to the
//! mesh, bounded first by the half grid point `h(I, J)` (`half_grid(d)`: a point of the
//! mesh's triangles) and taken from `to_mesh` only when that bound exceeds `T`. Returns
//! at most the bound; above `T`, the distance to the mesh.
template <class To_mesh>
double sample_distance(const Point_grid& h, const Point_grid& d, int I, int J, const Vec3& x, double T,
                       const To_mesh& to_mesh) {
  if (I % 2 == 0 && J % 2 == 0) return norm(x - d(I / 2, J / 2));
  const double bound = norm(x - h(I, J));
  return bound <= T ? bound : std::min(bound, to_mesh(x));
}

} // namespace internal
} // namespace quadpart

#endif
