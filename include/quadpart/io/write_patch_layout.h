//! \file io/write_patch_layout.h
//! Writers for partitions of a quad mesh: `write_patches_ply` (the mesh, faces
//! coloured so that neighbouring patches differ, binary or ASCII) and
//! `write_polylines_obj` (patch boundaries or separatrices as OBJ polylines, with only
//! the vertices they use). Files are written atomically (temporary name, then rename).
#ifndef QUADPART_IO_WRITE_PATCH_LAYOUT_H
#define QUADPART_IO_WRITE_PATCH_LAYOUT_H

#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/layout/colour_patches.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace quadpart {

//! Encoding of `write_patches_ply`'s file.
enum class Ply_format { binary_little_endian, ascii };

namespace internal {

//! Appends the little-endian bytes of a trivially copyable value (any host byte order).
template <typename T>
void append_little_endian(std::string& buffer, T value) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  if (first == 0) std::reverse(bytes, bytes + sizeof(T));  // big-endian host
  buffer.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

} // namespace internal

//! PLY of the mesh with a per-face colour and a `patch` property from `face_patch`
//! (null_index: grey, patch -1). The colours are a proper colouring of the patch
//! adjacency graph (layout/colour_patches.h): patches that share an edge differ.
//! Binary little-endian by default (24 bytes per vertex and per face), or ASCII.
//! \pre face_patch has one entry per face of `m`.
inline void write_patches_ply(const std::string& path, const Quad_mesh& m, const std::vector<index_t>& face_patch,
                              Ply_format format = Ply_format::binary_little_endian) {
  const Quad_topology& t = m.topology;
  index_t num_patches = 0;
  for (index_t p : face_patch) num_patches = std::max(num_patches, p + 1);
  const std::vector<int> colour = colour_patches(t, face_patch, num_patches);
  const bool binary = format == Ply_format::binary_little_endian;
  internal::write_file_atomically(
      path,
      [&](std::ostream& out) {
        out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment quadpart patch layout\n"
            << "element vertex " << m.points.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
            << "element face " << t.num_faces() << "\nproperty list uchar int vertex_indices\n"
            << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int patch\nend_header\n";
        auto face_colour = [&](index_t f) {
          const index_t p = face_patch[f];
          return p == null_index ? std::array<unsigned char, 3>{160, 160, 160} : patch_palette_colour(colour[p]);
        };
        if (!binary) {
          out << std::setprecision(std::numeric_limits<double>::max_digits10);
          for (const Vec3& p : m.points) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
          for (index_t f = 0; f < t.num_faces(); ++f) {
            const std::array<unsigned char, 3> c = face_colour(f);
            out << 4;
            for (int k = 0; k < 4; ++k) out << ' ' << t.face_vertex(f, k);
            out << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << ' ' << face_patch[f] << '\n';
          }
          return;
        }
        std::string buffer;
        const std::size_t chunk = std::size_t(1) << 20;
        buffer.reserve(chunk + 64);
        auto flush_if_full = [&] {
          if (buffer.size() >= chunk) out.write(buffer.data(), static_cast<std::streamsize>(buffer.size())), buffer.clear();
        };
        for (const Vec3& p : m.points) {
          internal::append_little_endian(buffer, p.x);
          internal::append_little_endian(buffer, p.y);
          internal::append_little_endian(buffer, p.z);
          flush_if_full();
        }
        for (index_t f = 0; f < t.num_faces(); ++f) {
          const std::array<unsigned char, 3> c = face_colour(f);
          buffer.push_back(static_cast<char>(4));
          for (int k = 0; k < 4; ++k) internal::append_little_endian(buffer, static_cast<std::int32_t>(t.face_vertex(f, k)));
          buffer.append(reinterpret_cast<const char*>(c.data()), 3);
          internal::append_little_endian(buffer, static_cast<std::int32_t>(face_patch[f]));
          flush_if_full();
        }
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      },
      binary);
}

//! OBJ with one `l` polyline per vertex chain (chains of fewer than two vertices are
//! skipped) and only the vertices the polylines use, numbered in order of first use.
inline void write_polylines_obj(const std::string& path, const Quad_mesh& m,
                                const std::vector<std::vector<index_t>>& vertex_chains) {
  std::vector<index_t> obj_index(m.points.size(), 0);  // 1-based OBJ index, 0: unused
  std::vector<index_t> used;
  for (const auto& chain : vertex_chains) {
    if (chain.size() < 2) continue;
    for (index_t v : chain)
      if (obj_index[v] == 0) {
        used.push_back(v);
        obj_index[v] = static_cast<index_t>(used.size());
      }
  }
  internal::write_file_atomically(path, [&](std::ostream& out) {
    out << "# quadpart polylines\n" << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (index_t v : used) {
      const Vec3& p = m.points[v];
      out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    }
    for (const auto& chain : vertex_chains) {
      if (chain.size() < 2) continue;
      out << 'l';
      for (index_t v : chain) out << ' ' << obj_index[v];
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
