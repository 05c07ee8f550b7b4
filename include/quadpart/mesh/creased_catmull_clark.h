//! \file mesh/creased_catmull_clark.h
//! Catmull–Clark subdivision of a quad soup with sharp creases, and the random creased
//! voxel unions built with it (property tests of cut-and-merge, thesis 4.3.2–4.3.3:
//! feature curves on sub-meshes).
//!
//! Rules (Catmull–Clark with infinitely sharp edges, as in Hoppe et al. 1994 and DeRose
//! et al. 1998; boundary edges count as sharp):
//! - face point: the centroid of the face;
//! - edge point: (v0 + v1 + f0 + f1) / 4 for a smooth interior edge, (v0 + v1) / 2 for a
//!   sharp one;
//! - vertex point, by the number s of sharp edges at v: s ≤ 1 the smooth rule
//!   (Q + 2R + (n − 3) v) / n (Q the mean of the face points, R of the edge midpoints,
//!   n the valence); s = 2 the crease rule (6 v + a + b) / 8 (a, b the far ends of the two
//!   sharp edges); s ≥ 3 a corner, v stays.
//! Both halves of a sharp edge are sharp in the next step, so a crease stays a polyline
//! of mesh edges with dihedral angles that do not flatten out.
#ifndef QUADPART_MESH_CREASED_CATMULL_CLARK_H
#define QUADPART_MESH_CREASED_CATMULL_CLARK_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/polygon_soup.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! An undirected edge of a soup, (smaller vertex, larger vertex).
using Soup_edge = std::array<index_t, 2>;

//! A quad soup with sharp edges.
struct Creased_soup {
  Polygon_soup soup;
  std::vector<Soup_edge> creases;  //!< sorted, each (a, b) with a < b
};

//! `steps` Catmull–Clark steps of the quad soup `in` whose edges `in.creases` are sharp.
//! The output's creases are the halves of the input's.
//! \pre every polygon is a quad and every edge has one or two faces
//! \throws Invalid_input naming the polygon that is not a quad or the edge with more than
//!         two faces, Invalid_parameter for negative `steps` or a crease that is no edge
inline Creased_soup catmull_clark_with_creases(Creased_soup in, int steps) {
  if (steps < 0) throw Invalid_parameter("catmull_clark_with_creases: steps must be >= 0");
  for (int step = 0; step < steps; ++step) {
    const Polygon_soup& s = in.soup;
    const index_t nv = static_cast<index_t>(s.points.size());
    const index_t nf = static_cast<index_t>(s.polygons.size());
    std::map<Soup_edge, index_t> edge_id;
    std::vector<Soup_edge> edges;
    std::vector<std::array<index_t, 2>> edge_faces;
    for (index_t f = 0; f < nf; ++f) {
      if (s.polygons[f].size() != 4)
        throw Invalid_input("catmull_clark_with_creases: polygon " + std::to_string(f) + " is not a quad");
      for (int k = 0; k < 4; ++k) {
        const index_t a = s.polygons[f][k], b = s.polygons[f][(k + 1) % 4];
        const Soup_edge e{std::min(a, b), std::max(a, b)};
        auto [it, fresh] = edge_id.insert({e, static_cast<index_t>(edges.size())});
        if (fresh) edges.push_back(e), edge_faces.push_back({f, null_index});
        else if (edge_faces[it->second][1] == null_index) edge_faces[it->second][1] = f;
        else
          throw Invalid_input("catmull_clark_with_creases: edge (" + std::to_string(e[0]) + ", " +
                              std::to_string(e[1]) + ") has more than two faces");
      }
    }
    const index_t ne = static_cast<index_t>(edges.size());
    std::vector<char> sharp(ne, 0);
    for (index_t e = 0; e < ne; ++e) sharp[e] = edge_faces[e][1] == null_index;
    for (const Soup_edge& c : in.creases) {
      const auto it = edge_id.find({std::min(c[0], c[1]), std::max(c[0], c[1])});
      if (it == edge_id.end())
        throw Invalid_parameter("catmull_clark_with_creases: crease (" + std::to_string(c[0]) + ", " +
                                std::to_string(c[1]) + ") is no edge");
      sharp[it->second] = 1;
    }
    std::vector<Vec3> face_point(nf);
    for (index_t f = 0; f < nf; ++f) {
      Vec3 c{0, 0, 0};
      for (index_t v : s.polygons[f]) c = c + s.points[v];
      face_point[f] = c * 0.25;
    }
    std::vector<Vec3> edge_point(ne);
    for (index_t e = 0; e < ne; ++e) {
      const Vec3 m = (s.points[edges[e][0]] + s.points[edges[e][1]]) * 0.5;
      edge_point[e] = sharp[e] ? m : (m + (face_point[edge_faces[e][0]] + face_point[edge_faces[e][1]]) * 0.5) * 0.5;
    }
    // Per vertex: valence, sums of adjacent face points and edge midpoints, sharp edges.
    std::vector<int> valence(nv, 0), faces_at(nv, 0), sharp_count(nv, 0);
    std::vector<Vec3> q(nv, Vec3{0, 0, 0}), r(nv, Vec3{0, 0, 0}), sharp_ends(nv, Vec3{0, 0, 0});
    for (index_t f = 0; f < nf; ++f)
      for (index_t v : s.polygons[f]) q[v] = q[v] + face_point[f], ++faces_at[v];
    for (index_t e = 0; e < ne; ++e)
      for (int k = 0; k < 2; ++k) {
        const index_t v = edges[e][k], w = edges[e][1 - k];
        ++valence[v];
        r[v] = r[v] + (s.points[v] + s.points[w]) * 0.5;
        if (sharp[e]) ++sharp_count[v], sharp_ends[v] = sharp_ends[v] + s.points[w];
      }
    Creased_soup out;
    out.soup.points.resize(static_cast<std::size_t>(nv + ne + nf));
    for (index_t v = 0; v < nv; ++v) {
      const Vec3 p = s.points[v];
      if (valence[v] == 0) out.soup.points[v] = p;
      else if (sharp_count[v] >= 3) out.soup.points[v] = p;
      else if (sharp_count[v] == 2) out.soup.points[v] = (p * 6.0 + sharp_ends[v]) * 0.125;
      else {
        const double n = valence[v];
        out.soup.points[v] = (q[v] * (1.0 / faces_at[v]) + r[v] * (2.0 / n) + p * (n - 3)) * (1.0 / n);
      }
    }
    for (index_t e = 0; e < ne; ++e) out.soup.points[nv + e] = edge_point[e];
    for (index_t f = 0; f < nf; ++f) out.soup.points[nv + ne + f] = face_point[f];
    for (index_t f = 0; f < nf; ++f) {
      const auto& p = s.polygons[f];
      auto ep = [&](int k) {
        const index_t a = p[k], b = p[(k + 1) % 4];
        return nv + edge_id.at({std::min(a, b), std::max(a, b)});
      };
      for (int k = 0; k < 4; ++k)  // the quad at corner k: corner, next edge point, face point, previous edge point
        out.soup.polygons.push_back({p[k], ep(k), nv + ne + f, ep((k + 3) % 4)});
    }
    for (index_t e = 0; e < ne; ++e)
      if (sharp[e] && edge_faces[e][1] != null_index)
        for (int k = 0; k < 2; ++k) {
          const index_t a = edges[e][k], b = nv + e;
          out.creases.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(out.creases.begin(), out.creases.end());
    in = std::move(out);
  }
  std::sort(in.creases.begin(), in.creases.end());
  in.creases.erase(std::unique(in.creases.begin(), in.creases.end()), in.creases.end());
  return in;
}

//! A random voxel union (`make_random_voxel_topology(seed, max_side, 0, max_removed_faces)`)
//! whose interior edges are each sharp with probability `crease_probability` (drawn from
//! `seed`), refined by `cc_steps` creased Catmull–Clark steps. Deterministic in its
//! arguments.
//! \throws Invalid_parameter for a probability outside [0, 1] or negative `cc_steps`
inline Creased_soup make_random_creased_voxel_union(std::uint32_t seed, int max_side, int cc_steps,
                                                    int max_removed_faces, double crease_probability) {
  if (!(crease_probability >= 0 && crease_probability <= 1))
    throw Invalid_parameter("make_random_creased_voxel_union: crease_probability must be in [0, 1]");
  Creased_soup c;
  c.soup = make_random_voxel_topology(seed, max_side, 0, max_removed_faces);
  std::mt19937 rng(seed ^ 0x9e3779b9u);
  std::map<Soup_edge, int> faces;
  for (const auto& p : c.soup.polygons)
    for (std::size_t k = 0; k < p.size(); ++k) {
      const index_t a = p[k], b = p[(k + 1) % p.size()];
      ++faces[{std::min(a, b), std::max(a, b)}];
    }
  std::uniform_real_distribution<double> coin(0, 1);
  for (const auto& [e, n] : faces)  // std::map: edges in sorted order, one draw each
    if (coin(rng) < crease_probability && n == 2) c.creases.push_back(e);
  return catmull_clark_with_creases(std::move(c), cc_steps);
}

} // namespace quadpart

#endif
