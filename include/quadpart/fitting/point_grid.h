//! \file fitting/point_grid.h
//! The inputs of patch fitting: `Patch_grid`, a structured patch as an (a+1) × (b+1)
//! grid of mesh vertex indices (the layout's grid order), and `Point_grid`, the
//! (m+1) × (n+1) data points P_{i,j} gathered from it (thesis 4.2.3: i indexes
//! columns, j rows).
#ifndef QUADPART_FITTING_POINT_GRID_H
#define QUADPART_FITTING_POINT_GRID_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <string>
#include <vector>

namespace quadpart {

//! Data points P_{i,j}, 0 ≤ i ≤ m, 0 ≤ j ≤ n, stored i fastest: `points[j (m+1) + i]`.
struct Point_grid {
  int m = 0, n = 0;
  std::vector<Vec3> points;
  const Vec3& operator()(int i, int j) const { return points[static_cast<std::size_t>(j) * (m + 1) + i]; }
  Vec3& operator()(int i, int j) { return points[static_cast<std::size_t>(j) * (m + 1) + i]; }
};

//! A structured a × b patch: `vertices[j (a+1) + i]` is the mesh vertex at grid point
//! (i, j), 0 ≤ i ≤ a, 0 ≤ j ≤ b (the convention of layout/patch_layout.h).
struct Patch_grid {
  index_t a = 0, b = 0;
  std::vector<index_t> vertices;
  index_t vertex(int i, int j) const { return vertices[static_cast<std::size_t>(j) * (a + 1) + i]; }
};

namespace internal {
inline void require_grid(int m, int n, std::size_t size, const char* who) {
  if (m < 1 || n < 1 || size != static_cast<std::size_t>(m + 1) * static_cast<std::size_t>(n + 1))
    throw Invalid_parameter(std::string(who) + ": a grid of " + std::to_string(size) + " points is not " +
                            std::to_string(m + 1) + " x " + std::to_string(n + 1) + " with m, n >= 1");
}
} // namespace internal

//! The data points of `grid` taken from `mesh` (m = a, n = b).
//! \throws Invalid_parameter on a malformed grid or a vertex index out of range
inline Point_grid gather_points(const Quad_mesh& mesh, const Patch_grid& grid) {
  internal::require_grid(grid.a, grid.b, grid.vertices.size(), "gather_points");
  Point_grid g;
  g.m = grid.a;
  g.n = grid.b;
  g.points.reserve(grid.vertices.size());
  for (index_t v : grid.vertices) {
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.points.size())
      throw Invalid_parameter("gather_points: vertex " + std::to_string(v) + " is not a mesh vertex");
    g.points.push_back(mesh.points[v]);
  }
  return g;
}

} // namespace quadpart

#endif
