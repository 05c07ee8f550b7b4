//! \file io/write_polygon_soup.h
//! Writes a polygon soup as OFF, keeping vertex and face order (atomically).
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

} // namespace quadpart

#endif
