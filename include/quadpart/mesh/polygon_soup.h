//! \file mesh/polygon_soup.h
//! A polygon soup with double-precision points: what files are read into, and the
//! common form in which every FaceGraph is validated (a FaceGraph cannot represent
//! every invalid input, a soup can).
#ifndef QUADPART_MESH_POLYGON_SOUP_H
#define QUADPART_MESH_POLYGON_SOUP_H

#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/vec3.h>

#include <vector>

namespace quadpart {

//! Points and polygons (vertex index lists), in input order.
struct Polygon_soup {
  std::vector<Vec3> points;
  std::vector<std::vector<index_t>> polygons;
};

} // namespace quadpart

#endif
