//! \file mesh/make_quad_dominant_mesh.h
//! Test data for quad-dominant input (mesh/refine_polygon_soup.h): a quad mesh with some
//! quads split into two triangles and some pairs of neighbouring quads merged into
//! hexagons, as quad remeshers' quad-dominant modes write them. Deterministic.
//!
//! \code
//!   quadpart::Polygon_soup s = quadpart::make_quad_dominant_mesh(quadpart::make_subdivided_box(6));
//! \endcode
#ifndef QUADPART_MESH_MAKE_QUAD_DOMINANT_MESH_H
#define QUADPART_MESH_MAKE_QUAD_DOMINANT_MESH_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/polygon_soup.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace quadpart {

//! From a valid quad soup: face f with f % period == 1 is split along its diagonal from
//! corner 0 into two triangles; face f with f % period == period / 2 + 1 is merged with
//! its first neighbour (across edges 0, 1, 2, 3 in that order) that is left a quad, shares
//! no vertex with it besides the common edge and lies in its plane, giving a planar
//! hexagon (so that the surface and its creases are those of `quads`). Other faces stay.
//! Faces keep their order (a split face gives two consecutive triangles, a merged pair
//! one hexagon in the place of the face that chose its neighbour) and the vertices are
//! those of `quads`.
//! \pre `quads` is a pure quad mesh; \throws Invalid_parameter when period < 4
inline Polygon_soup make_quad_dominant_mesh(const Polygon_soup& quads, int period = 12) {
  if (period < 4) throw Invalid_parameter("make_quad_dominant_mesh: period must be at least 4");
  const std::size_t nf = quads.polygons.size();
  for (std::size_t f = 0; f < nf; ++f)
    if (quads.polygons[f].size() != 4) throw Invalid_parameter("make_quad_dominant_mesh: the input must be quads");
  std::map<std::pair<index_t, index_t>, std::vector<std::size_t>> faces_of_edge;
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 4; ++k) {
      index_t a = quads.polygons[f][k], b = quads.polygons[f][(k + 1) % 4];
      faces_of_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  enum Role : std::uint8_t { keep, split, merged_first, merged_second };
  std::vector<Role> role(nf, keep);
  std::vector<std::size_t> partner(nf, nf);
  std::vector<int> shared_edge(nf, -1);  // the merged edge, as corner index of the first face
  for (std::size_t f = 0; f < nf; ++f)
    if (f % period == 1) role[f] = split;
  for (std::size_t f = 0; f < nf; ++f) {
    if (f % period != static_cast<std::size_t>(period / 2 + 1) || role[f] != keep) continue;
    const auto& P = quads.polygons[f];
    for (int k = 0; k < 4 && role[f] == keep; ++k) {
      index_t a = P[k], b = P[(k + 1) % 4];
      for (std::size_t g : faces_of_edge[{std::min(a, b), std::max(a, b)}]) {
        if (g == f || role[g] != keep) continue;
        int common = 0;
        for (index_t u : P)
          for (index_t w : quads.polygons[g]) common += u == w;
        if (common != 2) continue;
        // Coplanar: every corner of g in the plane of f (relative to the edge length).
        const Vec3 n = cross(quads.points[P[2]] - quads.points[P[0]], quads.points[P[3]] - quads.points[P[1]]);
        const double len = norm(quads.points[b] - quads.points[a]);
        if (!(norm(n) > 0)) continue;
        bool planar = true;
        for (index_t w : quads.polygons[g])
          planar = planar && std::abs(dot(quads.points[w] - quads.points[a], n)) <= 1e-9 * len * norm(n);
        if (!planar) continue;
        role[f] = merged_first, role[g] = merged_second, partner[f] = g, shared_edge[f] = k;
        break;
      }
    }
  }
  Polygon_soup out;
  out.points = quads.points;
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& P = quads.polygons[f];
    if (role[f] == keep) {
      out.polygons.push_back(P);
    } else if (role[f] == split) {
      out.polygons.push_back({P[0], P[1], P[2]});
      out.polygons.push_back({P[0], P[2], P[3]});
    } else if (role[f] == merged_first) {
      // f = (a b c d) with edge k from a to b; g holds b -> a: walk f from b round to a,
      // then g from a round to b (its two other corners).
      const auto& G = quads.polygons[partner[f]];
      const int k = shared_edge[f];
      const index_t a = P[k], b = P[(k + 1) % 4];
      std::vector<index_t> hex;
      for (int i = 1; i <= 4; ++i) hex.push_back(P[(k + i) % 4]);  // b, c, d, a
      int ga = 0;
      while (G[ga] != a) ++ga;
      if (G[(ga + 3) % 4] != b) throw Invalid_parameter("make_quad_dominant_mesh: the input is not consistently oriented");
      hex.push_back(G[(ga + 1) % 4]);
      hex.push_back(G[(ga + 2) % 4]);
      out.polygons.push_back(std::move(hex));
    }
  }
  return out;
}

} // namespace quadpart

#endif
