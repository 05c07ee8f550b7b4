// Decoding of fuzz bytes into a small quad soup (test/fuzz/README.md, "fuzz_pipelines"):
// a generated shape or raw vertices and faces, scaled and shifted by powers of two, then
// edited: special coordinate values (huge, tiny, NaN, infinite, signed zero, raw bits),
// repeated vertices, bad or repeated face indices, flipped, removed and added faces.
#ifndef QUADPART_TEST_FUZZ_FUZZ_SOUP_H
#define QUADPART_TEST_FUZZ_FUZZ_SOUP_H

#include "fuzz_common.h"

#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/polygon_soup.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fuzz {

constexpr std::size_t max_soup_faces = 400;    //!< keeps one input below ~a second
constexpr std::size_t max_soup_vertices = 500;
constexpr std::size_t max_soup_edits = 64;

inline double special_value(Byte_reader& in) {
  using L = std::numeric_limits<double>;
  static const double table[] = {0.0, -0.0, 1.0, -1.0, 0.5, 1e308, -1e308, L::max(), -L::max(), 1e154, 1e-154,
                                 L::min(), L::denorm_min(), 1e-308, 1e300, 1e200, 1e16, 1.0 + L::epsilon(),
                                 L::quiet_NaN(), L::infinity(), -L::infinity()};
  constexpr std::size_t n = sizeof table / sizeof table[0];
  const std::uint8_t k = in.byte();
  return k < n ? table[k] : (k < 128 ? static_cast<double>(static_cast<std::int8_t>(k)) : in.raw_double());
}

//! A generated shape (small sizes) chosen by `kind`.
inline quadpart::Polygon_soup fuzz_shape(int kind, int a, int b, int c) {
  using namespace quadpart;
  switch (kind) {
    case 1: return make_open_grid(1 + a % 6, 1 + b % 6);
    case 2: return make_subdivided_box(1 + a % 3);
    case 3: return make_l_shape(0);
    case 4: return make_voxel_cross(0);
    case 5: return make_structured_torus(3 + a % 4, 3 + b % 4);
    case 6: return make_two_boxes(1);
    case 7: return make_stair(0);
    case 8: return make_voxel_ring(0);
    case 9: return make_subdivided_box(1 + a % 3, 1 + b % 3, 1 + c % 3, {1, 1, 1});
    default: return {};
  }
}

//! The soup of an input; `in` is left after the bytes it used.
inline quadpart::Polygon_soup decode_soup(Byte_reader& in) {
  using quadpart::index_t;
  const int kind = in.byte() % 10;
  const int a = in.byte(), b = in.byte(), c = in.byte();
  const int scale_code = static_cast<std::int8_t>(in.byte()), shift_code = static_cast<std::int8_t>(in.byte());
  quadpart::Polygon_soup soup = fuzz_shape(kind, a, b, c);
  if (kind == 0) {  // raw: up to 32 vertices on a small lattice, up to 32 faces
    const int nv = 1 + a % 32, nf = b % 33;
    for (int v = 0; v < nv; ++v) {
      const double x = static_cast<std::int8_t>(in.byte()), y = static_cast<std::int8_t>(in.byte()),
                   z = static_cast<std::int8_t>(in.byte());
      soup.points.emplace_back(x / 4, y / 4, z / 4);
    }
    for (int f = 0; f < nf; ++f) {
      std::vector<index_t> poly(4);
      for (index_t& i : poly) i = in.byte() % nv;
      soup.polygons.push_back(poly);
    }
  }
  // Scale by 2^(8 s) and shift x by +-2^|t|: exact operations, so a shape keeps its
  // structure at any magnitude until the coordinates overflow or underflow.
  if (scale_code != 0)
    for (quadpart::Vec3& p : soup.points) p *= std::ldexp(1.0, 8 * scale_code);
  if (shift_code != 0)
    for (quadpart::Vec3& p : soup.points) p.x += std::copysign(std::ldexp(1.0, 8 * std::abs(shift_code)), shift_code);

  for (std::size_t edit = 0; edit < max_soup_edits && !in.empty(); ++edit) {
    const std::size_t nv = soup.points.size(), nf = soup.polygons.size();
    switch (in.byte() % 8) {
      case 0: {  // one coordinate takes a special value
        const std::size_t v = in.u16() % std::max<std::size_t>(nv, 1);
        const int axis = in.byte() % 3;
        const double x = special_value(in);
        if (nv == 0) break;
        quadpart::Vec3& p = soup.points[v];
        (axis == 0 ? p.x : axis == 1 ? p.y : p.z) = x;
        break;
      }
      case 1: {  // a vertex repeats another's position
        const std::size_t from = in.u16(), to = in.u16();
        if (nv) soup.points[to % nv] = soup.points[from % nv];
        break;
      }
      case 2: {  // a face corner names another vertex (out of range too: -1 .. nv)
        const std::size_t f = in.u16(), k = in.byte();
        const index_t v = static_cast<index_t>(in.u16() % (nv + 2)) - 1;
        if (nf && !soup.polygons[f % nf].empty()) soup.polygons[f % nf][k % soup.polygons[f % nf].size()] = v;
        break;
      }
      case 3: {  // a face is flipped
        const std::size_t f = in.u16();
        if (nf) std::reverse(soup.polygons[f % nf].begin(), soup.polygons[f % nf].end());
        break;
      }
      case 4: {  // a face is removed
        const std::size_t f = in.u16();
        if (nf) soup.polygons.erase(soup.polygons.begin() + static_cast<std::ptrdiff_t>(f % nf));
        break;
      }
      case 5: {  // a face of 0 to 5 corners is added
        std::vector<index_t> poly(in.byte() % 6);
        for (index_t& i : poly) i = static_cast<index_t>(in.u16() % std::max<std::size_t>(nv, 1));
        if (nf < max_soup_faces) soup.polygons.push_back(poly);
        break;
      }
      case 6: {  // a vertex with raw coordinates is added
        const double x = in.raw_double(), y = in.raw_double(), z = in.raw_double();
        if (nv < max_soup_vertices) soup.points.emplace_back(x, y, z);
        break;
      }
      case 7: {  // a vertex moves by a small amount relative to its size
        const std::size_t v = in.u16();
        const int e = in.byte() % 64;
        const double dx = static_cast<std::int8_t>(in.byte()), dy = static_cast<std::int8_t>(in.byte()),
                     dz = static_cast<std::int8_t>(in.byte());
        if (nv == 0) break;
        quadpart::Vec3& p = soup.points[v % nv];
        const double m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1e-300});
        if (std::isfinite(m)) p += quadpart::Vec3(dx, dy, dz) * std::ldexp(m, -e - 7);
        break;
      }
    }
  }
  return soup;
}

} // namespace fuzz

#endif
