// Small invalid (and borderline) soups for the error tests.
#ifndef QUADPART_TEST_COMMON_BAD_INPUTS_H
#define QUADPART_TEST_COMMON_BAD_INPUTS_H

#include <quadpart/mesh/polygon_soup.h>

#include <cmath>
#include <limits>

namespace quadpart_test {

using quadpart::Polygon_soup;
using quadpart::Vec3;

//! Two quads side by side (a valid 2x1 grid), vertices 0..5.
inline Polygon_soup two_quads() {
  Polygon_soup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  s.polygons = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  return s;
}

inline Polygon_soup with_triangle() {
  Polygon_soup s = two_quads();
  s.points.push_back({1, 2, 0});
  s.polygons.push_back({3, 4, 6});  // face 2
  return s;
}

//! Three quads on edge (0, 1).
inline Polygon_soup non_manifold_edge() {
  Polygon_soup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, -1, 0}, {1, -1, 0}, {1, 0, 1}, {0, 0, 1}};
  s.polygons = {{0, 1, 2, 3}, {1, 0, 4, 5}, {0, 1, 6, 7}};
  return s;
}

//! A Moebius strip of six quads.
inline Polygon_soup moebius_strip() {
  Polygon_soup s;
  const int n = 6;
  for (int i = 0; i < n; ++i) {
    double t = 2 * M_PI * i / n, w = 0.3;
    for (int side = 0; side < 2; ++side) {
      double r = side == 0 ? w : -w;
      double c = std::cos(t / 2) * r;
      s.points.push_back({(1 + c) * std::cos(t), (1 + c) * std::sin(t), std::sin(t / 2) * r});
    }
  }
  auto a = [](int i) { return 2 * i; };
  auto b = [](int i) { return 2 * i + 1; };
  for (int i = 0; i + 1 < n; ++i) s.polygons.push_back({a(i), a(i + 1), b(i + 1), b(i)});
  s.polygons.push_back({a(n - 1), b(0), a(0), b(n - 1)});
  return s;
}

//! Face 1 runs along edge (1, 4) the same way as face 0.
inline Polygon_soup flipped_face() {
  Polygon_soup s = two_quads();
  s.polygons[1] = {1, 4, 5, 2};
  return s;
}

//! Two quads that share only vertex 0.
inline Polygon_soup bowtie_vertex() {
  Polygon_soup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}};
  s.polygons = {{0, 1, 2, 3}, {0, 4, 5, 6}};
  return s;
}

inline Polygon_soup with_nan() {
  Polygon_soup s = two_quads();
  s.points[4].y = std::numeric_limits<double>::quiet_NaN();
  return s;
}

inline Polygon_soup repeated_vertex() {
  Polygon_soup s = two_quads();
  s.polygons[1] = {1, 2, 2, 4};
  return s;
}

//! Two quads, the second collapsed onto a segment (zero area).
inline Polygon_soup zero_area() {
  Polygon_soup s = two_quads();
  s.points[2] = {1, 0, 0};
  s.points[5] = {1, 1, 0};
  return s;
}

} // namespace quadpart_test

#endif
