//! \file mesh/quad_soup.h
//! A pure-quad soup stored flat: four corner indices a face, in one array. What a large
//! quad file is read into (`read_quad_soup`, io/read_polygon_soup.h) and built into a
//! mesh from (`make_quad_mesh`, mesh/make_quad_mesh.h) without one allocation per face:
//! at 10^6 faces a `Polygon_soup` holds a million small vectors (about 56 bytes a face
//! and a million calls to the allocator), a `Quad_soup` 16 bytes a face.
//! Same vertex and face order, same corners, as the `Polygon_soup` of the same file.
#ifndef QUADPART_MESH_QUAD_SOUP_H
#define QUADPART_MESH_QUAD_SOUP_H

#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/vec3.h>

#include <cassert>
#include <cstddef>
#include <vector>

namespace quadpart {

//! Points, and the corners of face f at `corners[4 f] .. corners[4 f + 3]`, in input order.
struct Quad_soup {
  std::vector<Vec3> points;
  std::vector<index_t> corners;
  std::size_t num_faces() const { return corners.size() / 4; }
};

namespace internal {

//! A face of either soup, as the readers and the validation see it.
struct Soup_face {
  const index_t* first;
  std::size_t n;
  std::size_t size() const { return n; }
  index_t operator[](std::size_t k) const { return first[k]; }
  const index_t* begin() const { return first; }
  const index_t* end() const { return first + n; }
};

inline std::size_t num_soup_faces(const Polygon_soup& s) { return s.polygons.size(); }
inline std::size_t num_soup_faces(const Quad_soup& s) { return s.num_faces(); }
inline Soup_face soup_face(const Polygon_soup& s, std::size_t f) { return {s.polygons[f].data(), s.polygons[f].size()}; }
inline Soup_face soup_face(const Quad_soup& s, std::size_t f) { return {s.corners.data() + 4 * f, 4}; }

inline void reserve_soup_faces(Polygon_soup& s, std::size_t n) { s.polygons.reserve(s.polygons.size() + n); }
inline void reserve_soup_faces(Quad_soup& s, std::size_t n) { s.corners.reserve(s.corners.size() + 4 * n); }
inline void add_soup_face(Polygon_soup& s, const index_t* first, const index_t* last) {
  s.polygons.emplace_back(first, last);
}
//! The readers refuse a face of degree != 4 before adding it when reading quads.
inline void add_soup_face(Quad_soup& s, const index_t* first, const index_t* last) {
  assert(last - first == 4);
  s.corners.insert(s.corners.end(), first, last);
}
//! Frees the faces (the points stay).
inline void release_soup_faces(Polygon_soup& s) { std::vector<std::vector<index_t>>().swap(s.polygons); }
inline void release_soup_faces(Quad_soup& s) { std::vector<index_t>().swap(s.corners); }

} // namespace internal
} // namespace quadpart

#endif
