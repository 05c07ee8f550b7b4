// Small meshes for the enumeration tests: planar polyominoes (their reflex corners
// are boundary extraordinary vertices whose separatrices cross each other), connected
// pieces of the generated meshes, and random geometric perturbations.
#ifndef QUADPART_TEST_ENUMERATION_FIXTURES_H
#define QUADPART_TEST_ENUMERATION_FIXTURES_H

#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/polygon_soup.h>

#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace quadpart_test {

using quadpart::index_t;
using quadpart::Polygon_soup;

//! The planar union of the unit cells `cells` (lattice coordinates), each split into
//! s x s quads, normals +z. Interior vertices have valence 4; reflex boundary corners
//! valence 4 (extraordinary on the boundary, two separatrices each).
inline Polygon_soup make_polyomino(const std::set<std::pair<int, int>>& cells, int s) {
  Polygon_soup soup;
  std::map<std::pair<int, int>, index_t> id;
  auto vertex = [&](int x, int y) {
    auto it = id.find({x, y});
    if (it != id.end()) return it->second;
    index_t v = static_cast<index_t>(soup.points.size());
    soup.points.push_back({double(x) / s, double(y) / s, 0.0});
    id.emplace(std::make_pair(x, y), v);
    return v;
  };
  for (const auto& c : cells)
    for (int j = 0; j < s; ++j)
      for (int i = 0; i < s; ++i) {
        const int x = c.first * s + i, y = c.second * s + j;
        soup.polygons.push_back({vertex(x, y), vertex(x + 1, y), vertex(x + 1, y + 1), vertex(x, y + 1)});
      }
  return soup;
}

//! A random polyomino of `size` cells grown from (0, 0) inside [0, box)², kept only when
//! its surface is a valid quad mesh (no cells touching at a corner only).
inline std::set<std::pair<int, int>> random_polyomino(std::mt19937& rng, int size, int box) {
  for (;;) {
    std::set<std::pair<int, int>> cells{{0, 0}};
    while (static_cast<int>(cells.size()) < size) {
      auto it = cells.begin();
      std::advance(it, std::uniform_int_distribution<int>(0, int(cells.size()) - 1)(rng));
      static const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      const int k = std::uniform_int_distribution<int>(0, 3)(rng);
      std::pair<int, int> c{it->first + d[k][0], it->second + d[k][1]};
      if (c.first < 0 || c.second < 0 || c.first >= box || c.second >= box) continue;
      cells.insert(c);
    }
    if (quadpart::check_quad_mesh(make_polyomino(cells, 1)).valid) return cells;
  }
}

//! The faces `faces` of `soup` as a soup of their own (vertices renumbered by first use).
inline Polygon_soup sub_soup(const Polygon_soup& soup, const std::vector<index_t>& faces) {
  Polygon_soup r;
  std::map<index_t, index_t> id;
  for (index_t f : faces) {
    std::vector<index_t> p;
    for (index_t v : soup.polygons[f]) {
      auto it = id.find(v);
      if (it == id.end()) {
        it = id.emplace(v, static_cast<index_t>(r.points.size())).first;
        r.points.push_back(soup.points[v]);
      }
      p.push_back(it->second);
    }
    r.polygons.push_back(p);
  }
  return r;
}

//! Up to k faces grown breadth first from face f0 across edges.
inline std::vector<index_t> grow_faces(const quadpart::Quad_mesh& m, index_t f0, int k) {
  const quadpart::Quad_topology& t = m.topology;
  std::vector<index_t> out{f0};
  std::set<index_t> in{f0};
  for (std::size_t q = 0; q < out.size() && static_cast<int>(out.size()) < k; ++q)
    for (int e = 0; e < 4 && static_cast<int>(out.size()) < k; ++e) {
      index_t g = t.face(t.twin(4 * out[q] + e));
      if (g != quadpart::null_index && in.insert(g).second) out.push_back(g);
    }
  return out;
}

//! Moves every point by a uniform random offset in [-a, a]³ (changes θ, not topology).
inline void perturb(Polygon_soup& soup, std::mt19937& rng, double a) {
  std::uniform_real_distribution<double> u(-a, a);
  for (auto& p : soup.points) p = p + quadpart::Vec3{u(rng), u(rng), u(rng)};
}

} // namespace quadpart_test

#endif
