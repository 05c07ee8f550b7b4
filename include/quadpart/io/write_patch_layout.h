//! \file io/write_patch_layout.h
//! Writers for partitions of a quad mesh: `write_patches_ply` (the mesh, one colour
//! per patch) and `write_polylines_obj` (patch boundaries or separatrices as OBJ
//! polylines). Files are written atomically (temporary name, then rename).
#ifndef QUADPART_IO_WRITE_PATCH_LAYOUT_H
#define QUADPART_IO_WRITE_PATCH_LAYOUT_H

#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/mesh/quad_topology.h>

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace quadpart {

//! A well-spread, deterministic colour for patch `id` (golden-ratio hue steps).
inline void patch_colour(index_t id, unsigned char rgb[3]) {
  double h = std::fmod(0.137 + 0.618033988749895 * static_cast<double>(id), 1.0) * 6.0;
  const double s = 0.65, v = 0.95;
  int i = static_cast<int>(h);
  double f = h - i, p = v * (1 - s), q = v * (1 - s * f), u = v * (1 - s * (1 - f));
  double r, g, b;
  switch (i % 6) {
    case 0: r = v; g = u; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = u; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = u; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  rgb[0] = static_cast<unsigned char>(r * 255 + 0.5);
  rgb[1] = static_cast<unsigned char>(g * 255 + 0.5);
  rgb[2] = static_cast<unsigned char>(b * 255 + 0.5);
}

//! ASCII PLY of the mesh with a per-face colour from `face_patch` (null_index: grey).
inline void write_patches_ply(const std::string& path, const Quad_mesh& m, const std::vector<index_t>& face_patch) {
  internal::write_file_atomically(path, [&](std::ostream& out) {
    const Quad_topology& t = m.topology;
    out << "ply\nformat ascii 1.0\ncomment quadpart patch layout\n"
        << "element vertex " << m.points.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
        << "element face " << t.num_faces() << "\nproperty list uchar int vertex_indices\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int patch\nend_header\n";
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (const Vec3& p : m.points) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (index_t f = 0; f < t.num_faces(); ++f) {
      unsigned char c[3] = {160, 160, 160};
      if (face_patch[f] != null_index) patch_colour(face_patch[f], c);
      out << 4;
      for (int k = 0; k < 4; ++k) out << ' ' << t.face_vertex(f, k);
      out << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << ' ' << face_patch[f] << '\n';
    }
  });
}

//! OBJ with the mesh vertices and one `l` polyline per vertex chain.
inline void write_polylines_obj(const std::string& path, const Quad_mesh& m,
                                const std::vector<std::vector<index_t>>& vertex_chains) {
  internal::write_file_atomically(path, [&](std::ostream& out) {
    out << "# quadpart polylines\n" << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (const Vec3& p : m.points) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& chain : vertex_chains) {
      if (chain.size() < 2) continue;
      out << 'l';
      for (index_t v : chain) out << ' ' << v + 1;
      out << '\n';
    }
  });
}

//! Chains the flagged edges (per edge id) into maximal polylines: each runs between
//! vertices where other than two flagged edges meet (corners, T-junctions, ends);
//! closed loops of degree-2 vertices start at their smallest vertex. Deterministic.
inline std::vector<std::vector<index_t>> edge_polylines(const Quad_topology& t, const std::vector<std::uint8_t>& edge_flag) {
  std::vector<int> degree(t.num_vertices(), 0);
  for (index_t e = 0; e < t.num_edges(); ++e)
    if (edge_flag[e]) { ++degree[t.edge_vertex(e, 0)]; ++degree[t.edge_vertex(e, 1)]; }
  std::vector<char> used(t.num_edges(), 0);
  std::vector<std::vector<index_t>> chains;
  auto walk = [&](index_t o) {  // o: outgoing halfedge on an unused flagged edge
    std::vector<index_t> chain{t.origin(o)};
    for (;;) {
      used[t.edge(o)] = 1;
      index_t v = t.target(o);
      chain.push_back(v);
      if (degree[v] != 2) break;
      index_t next = null_index, start = t.vertex_halfedge(v), q = start;
      do {
        if (edge_flag[t.edge(q)] && !used[t.edge(q)]) { next = q; break; }
        q = t.rotate_ccw(q);
      } while (q != start);
      if (next == null_index) break;  // closed the loop
      o = next;
    }
    chains.push_back(std::move(chain));
  };
  for (int pass = 0; pass < 2; ++pass)  // first from junctions and ends, then loops
    for (index_t v = 0; v < t.num_vertices(); ++v) {
      if (t.is_isolated(v) || degree[v] == 0 || (pass == 0 && degree[v] == 2)) continue;
      index_t start = t.vertex_halfedge(v), q = start;
      do {
        if (edge_flag[t.edge(q)] && !used[t.edge(q)]) walk(q);
        q = t.rotate_ccw(q);
      } while (q != start);
    }
  return chains;
}

//! OBJ polylines of the patch boundaries (`edge_is_patch_boundary` per edge id).
inline void write_layout_obj(const std::string& path, const Quad_mesh& m,
                             const std::vector<std::uint8_t>& edge_is_patch_boundary) {
  write_polylines_obj(path, m, edge_polylines(m.topology, edge_is_patch_boundary));
}

} // namespace quadpart

#endif
