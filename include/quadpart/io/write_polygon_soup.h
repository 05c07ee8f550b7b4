//! \file io/write_polygon_soup.h
//! Writes a polygon soup as OFF, OBJ or ASCII PLY, keeping vertex and face order (atomically).
#ifndef QUADPART_IO_WRITE_POLYGON_SOUP_H
#define QUADPART_IO_WRITE_POLYGON_SOUP_H

#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/mesh/polygon_soup.h>

#include <iomanip>
#include <limits>
#include <string>

namespace quadpart {

inline void write_off(const std::string& path, const Polygon_soup& soup) {
  internal::write_file_atomically(path, [&](std::ostream& out) {
    out << "OFF\n" << soup.points.size() << ' ' << soup.polygons.size() << " 0\n"
        << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (const Vec3& p : soup.points) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& poly : soup.polygons) {
      out << poly.size();
      for (index_t v : poly) out << ' ' << v;
      out << '\n';
    }
  });
}

//! OBJ: `v x y z` lines, then `f` lines with 1-based vertex indices.
inline void write_obj(const std::string& path, const Polygon_soup& soup) {
  internal::write_file_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (const Vec3& p : soup.points) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& poly : soup.polygons) {
      out << 'f';
      for (index_t v : poly) out << ' ' << v + 1;
      out << '\n';
    }
  });
}

//! ASCII PLY with `vertex` (x, y, z as double) and `face` (vertex_indices) elements.
inline void write_ply(const std::string& path, const Polygon_soup& soup) {
  internal::write_file_atomically(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\nelement vertex " << soup.points.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << soup.polygons.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n"
        << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (const Vec3& p : soup.points) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& poly : soup.polygons) {
      out << poly.size();
      for (index_t v : poly) out << ' ' << v;
      out << '\n';
    }
  });
}

} // namespace quadpart

#endif
