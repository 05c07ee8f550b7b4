//! \file mesh/safe_scale.h
//! Coordinates whose squares overflow (beyond about 1e154) or underflow (below about
//! 1e-154) are valid input (doc/decisions.md: only NaN and infinity are refused). The geometry
//! that multiplies coordinates (normals, angles, lengths, fitting, distances) is computed
//! on points scaled by a power of two, which is exact, and results with a unit are scaled
//! back. Inside [2^-256, 2^256] nothing is scaled, so ordinary meshes give bit-identical
//! results. Used by every layer that computes on coordinates (mesh validation, geometry,
//! tracing, cut, fitting).
#ifndef QUADPART_MESH_SAFE_SCALE_H
#define QUADPART_MESH_SAFE_SCALE_H

#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iterator>

namespace quadpart {

//! Largest finite |coordinate| of points [first, last).
template <typename Iterator>
double max_abs_coordinate(Iterator first, Iterator last) {
  double m = 0;
  for (; first != last; ++first)
    for (double c : {first->x, first->y, first->z})
      if (std::isfinite(c)) m = std::max(m, std::abs(c));
  return m;
}

//! The power of two s that brings `max_abs` into [1/2, 1) when it lies outside
//! [2^-limit, 2^limit]; 1 otherwise (and for 0). The default limit suits products of
//! two coordinates (and a few more); code raising coordinates to the fourth power, like
//! the distances to triangles of fitting/deviation.h, asks for a smaller one.
inline double safe_scale_for(double max_abs, int limit = 256) {
  if (max_abs == 0 || (max_abs >= std::ldexp(1.0, -limit) && max_abs <= std::ldexp(1.0, limit))) return 1.0;
  int e = 0;
  std::frexp(max_abs, &e);  // max_abs = f 2^e, f in [1/2, 1)
  return std::ldexp(1.0, std::min(-e, 1023));  // 2^1023 at most: the subnormals end near 2^-51
}

//! The power of two by which `points` (or the listed points) are scaled (`safe_scale_for`).
template <typename Container>
double safe_scale(const Container& points, int limit = 256) {
  return safe_scale_for(max_abs_coordinate(std::begin(points), std::end(points)), limit);
}

inline double safe_scale(std::initializer_list<Vec3> points) {
  return safe_scale_for(max_abs_coordinate(points.begin(), points.end()));
}

} // namespace quadpart

#endif
