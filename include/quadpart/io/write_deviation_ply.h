//! \file io/write_deviation_ply.h
//! `write_deviation_ply`: the input mesh with its vertices coloured by the fitting
//! deviation of `compute_deviation` (fitting/deviation.h), as `deviation.ply` of
//! `partition --fit` (doc/decisions.md). ASCII PLY, written atomically.
#ifndef QUADPART_IO_WRITE_DEVIATION_PLY_H
#define QUADPART_IO_WRITE_DEVIATION_PLY_H

#include <quadpart/fitting/deviation.h>
#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>

namespace quadpart {

//! Vertex properties x, y, z, red, green, blue, `distance` (the larger of the two
//! directions at the vertex, `Deviation_report::vertex_distance`), `mesh_to_surface`,
//! `surface_to_mesh` (−1 for a vertex in no patch: grey); faces as quads. Colours run
//! blue → green → red over [0, max distance].
inline void write_deviation_ply(std::ostream& out, const Quad_mesh& m, const Deviation_report& dev) {
  const Quad_topology& t = m.topology;
  double top = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) top = std::max(top, dev.vertex_distance(static_cast<index_t>(v)));
  out << "ply\nformat ascii 1.0\ncomment quadpart fitting deviation, bbox diagonal "
      << std::setprecision(std::numeric_limits<double>::max_digits10) << dev.bbox_diagonal << "\n"
      << "element vertex " << m.points.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "property double distance\nproperty double mesh_to_surface\nproperty double surface_to_mesh\n"
      << "element face " << t.num_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const double d = dev.vertex_distance(static_cast<index_t>(v));
    int r = 160, g = 160, b = 160;
    if (d >= 0) {
      const double s = top > 0 ? d / top : 0.0;  // 0 blue, 0.5 green, 1 red
      r = static_cast<int>(255 * std::clamp(2 * s - 1, 0.0, 1.0) + 0.5);
      g = static_cast<int>(255 * (1 - std::abs(2 * s - 1)) + 0.5);
      b = static_cast<int>(255 * std::clamp(1 - 2 * s, 0.0, 1.0) + 0.5);
    }
    const Vec3& p = m.points[v];
    out << p.x << ' ' << p.y << ' ' << p.z << ' ' << r << ' ' << g << ' ' << b << ' ' << d << ' '
        << dev.vertex_mesh_to_surface[v] << ' ' << dev.vertex_surface_to_mesh[v] << '\n';
  }
  for (index_t f = 0; f < t.num_faces(); ++f)
    out << 4 << ' ' << t.face_vertex(f, 0) << ' ' << t.face_vertex(f, 1) << ' ' << t.face_vertex(f, 2) << ' '
        << t.face_vertex(f, 3) << '\n';
}

//! Writes `path` atomically; see the stream overload.
inline void write_deviation_ply(const std::string& path, const Quad_mesh& m, const Deviation_report& dev) {
  internal::write_file_atomically(path, [&](std::ostream& out) { write_deviation_ply(out, m, dev); });
}

} // namespace quadpart

#endif
