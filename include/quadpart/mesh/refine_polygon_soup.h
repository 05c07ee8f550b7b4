//! \file mesh/refine_polygon_soup.h
//! One refinement of a quad-dominant polygon soup (quads with some triangles,
//! pentagons, hexagons, ... as quad remeshers such as Instant Meshes write them) into a
//! pure quad mesh: primal quadrilateral quadrisection (PQQ). Every n-gon becomes n quads,
//! each joining one corner, the midpoints of the corner's two edges and the face point.
//!
//! - `Refinement::linear`: the face point is the centroid of the corners, edge points
//!   are edge midpoints and the input vertices stay where they are. Planar faces stay in
//!   their planes, so the surface, its creases and its boundary are kept; only a non-planar
//!   face (already not a flat patch) is replaced by four or more quads through its centroid.
//! - `Refinement::catmull_clark`: one step of Catmull-Clark subdivision (Catmull & Clark,
//!   1978): face point = centroid; interior edge point = mean of the edge's two vertices
//!   and two face points; interior vertex of valence n: (F + 2R + (n - 3)S) / n with F the
//!   mean of the incident face points, R of the incident edge midpoints, S the vertex.
//!   Boundary rule: boundary curves are refined as cubic B-splines (boundary edge point =
//!   midpoint, boundary vertex = (a + 6S + b) / 8 with a, b its boundary neighbours), except
//!   that a boundary vertex of a single face (a corner of the boundary) stays in place,
//!   so straight boundaries and their corners are kept; creases are smoothed (there is
//!   no crease rule), as Catmull-Clark does. A boundary vertex with more than two
//!   boundary edges (non-manifold; refused by validation afterwards) stays in place too.
//!
//! Numbering: input vertex v stays vertex v; then one edge point per edge in order of
//! first use (faces in order, corners in order); then one face point per face. The
//! refined faces of input face f are consecutive, one per corner in corner order, with
//! the orientation of f; `input_face` gives each refined face's input face.
//!
//! A soup whose faces are mostly not quads (more than half: a triangle mesh) is refused:
//! refining it would make about half of all vertices extraordinary, which no
//! partitioning makes good; such a mesh must first be remeshed into quads.
//!
//! \code
//!   quadpart::Refined_polygon_soup r = quadpart::refine_polygon_soup(soup, quadpart::Refinement::linear);
//!   quadpart::Quad_mesh m = quadpart::make_quad_mesh(r.soup);   // r.input_face[f]: f's input face
//! \endcode
#ifndef QUADPART_MESH_REFINE_POLYGON_SOUP_H
#define QUADPART_MESH_REFINE_POLYGON_SOUP_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/polygon_soup.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace quadpart {

//! The refinements of parameter `refine` (none leaves the soup as it is).
enum class Refinement { none, linear, catmull_clark };

//! Parses the values of parameter `refine` ("none", "linear", "catmull_clark").
inline Refinement refinement_from_string(const std::string& s) {
  if (s == "none") return Refinement::none;
  if (s == "linear") return Refinement::linear;
  if (s == "catmull_clark") return Refinement::catmull_clark;
  throw Invalid_parameter("bad value '" + s + "' for parameter 'refine': expected one of none, linear, catmull_clark");
}

//! A refined soup and, per refined face, the input face it lies in.
struct Refined_polygon_soup {
  Polygon_soup soup;
  std::vector<index_t> input_face;
};

//! Number of faces of `soup` that are not quads.
inline std::size_t count_non_quad_faces(const Polygon_soup& soup) {
  std::size_t n = 0;
  for (const auto& poly : soup.polygons) n += poly.size() != 4 ? 1 : 0;
  return n;
}

//! Throws `Invalid_input` when more than half of the faces are not quads, naming the
//! count and pointing to quad remeshing (see the file comment).
inline void require_quad_dominant(const Polygon_soup& soup) {
  const std::size_t bad = count_non_quad_faces(soup);
  if (2 * bad > soup.polygons.size())
    throw Invalid_input(std::to_string(bad) + " of " + std::to_string(soup.polygons.size()) +
                        " faces are not quads (a triangle mesh?): splitting them would make about half of all "
                        "vertices extraordinary; remesh it into a quad mesh first with a quad remesher "
                        "(e.g. Instant Meshes or QuadWild), then partition the result");
}

//! Refines `soup` (see the file comment). `Refinement::none` returns the soup with the
//! identity face map.
//! \throws Invalid_input for a mostly non-quad soup, a face with fewer than 3 corners,
//!   a repeated corner or a bad vertex index, or an edge shared by more than two faces
//!   (each named by its face or vertex indices)
inline Refined_polygon_soup refine_polygon_soup(const Polygon_soup& soup, Refinement mode) {
  const index_t nv = static_cast<index_t>(soup.points.size());
  const index_t nf = static_cast<index_t>(soup.polygons.size());
  Refined_polygon_soup r;
  if (mode == Refinement::none) {
    r.soup = soup;
    r.input_face.resize(nf);
    for (index_t f = 0; f < nf; ++f) r.input_face[f] = f;
    return r;
  }
  require_quad_dominant(soup);
  for (index_t f = 0; f < nf; ++f) {
    const auto& poly = soup.polygons[f];
    if (poly.size() < 3)
      throw Invalid_input("face " + std::to_string(f) + " has " + std::to_string(poly.size()) +
                          " vertices (a face needs at least 3)");
    for (std::size_t k = 0; k < poly.size(); ++k) {
      if (poly[k] < 0 || poly[k] >= nv)
        throw Invalid_input("face " + std::to_string(f) + " refers to vertex " + std::to_string(poly[k]) +
                            ", but there are only " + std::to_string(nv) + " vertices");
      for (std::size_t l = 0; l < k; ++l)
        if (poly[l] == poly[k])
          throw Invalid_input("face " + std::to_string(f) + " uses vertex " + std::to_string(poly[k]) + " twice");
    }
  }

  // Undirected edges in order of first use, with their (up to two) faces.
  struct Edge {
    index_t a, b;
    index_t faces[2];
    int count;
  };
  std::vector<Edge> edges;
  std::unordered_map<std::uint64_t, index_t> edge_of;
  std::vector<std::vector<index_t>> face_edges(nf);  // edge k joins corners k and k+1
  for (index_t f = 0; f < nf; ++f) {
    const auto& poly = soup.polygons[f];
    const std::size_t n = poly.size();
    face_edges[f].resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      index_t a = poly[k], b = poly[(k + 1) % n];
      if (a > b) std::swap(a, b);
      const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
                                static_cast<std::uint32_t>(b);
      auto it = edge_of.find(key);
      index_t e;
      if (it == edge_of.end()) {
        e = static_cast<index_t>(edges.size());
        edge_of.emplace(key, e);
        edges.push_back({a, b, {f, -1}, 1});
      } else {
        e = it->second;
        Edge& E = edges[e];
        if (E.count == 2)
          throw Invalid_input("edge (" + std::to_string(a) + ", " + std::to_string(b) + ") is shared by faces " +
                              std::to_string(E.faces[0]) + ", " + std::to_string(E.faces[1]) + " and " +
                              std::to_string(f) + " (non-manifold edge)");
        E.faces[1] = f;
        E.count = 2;
      }
      face_edges[f][k] = e;
    }
  }
  const index_t ne = static_cast<index_t>(edges.size());

  std::vector<Vec3> face_point(nf);
  for (index_t f = 0; f < nf; ++f) {
    Vec3 c{0, 0, 0};
    for (index_t v : soup.polygons[f]) c += soup.points[v];
    face_point[f] = c * (1.0 / static_cast<double>(soup.polygons[f].size()));
  }
  std::vector<Vec3> edge_point(ne);
  std::vector<Vec3> vertex_point(soup.points);
  for (index_t e = 0; e < ne; ++e) {
    const Edge& E = edges[e];
    const Vec3 mid = 0.5 * (soup.points[E.a] + soup.points[E.b]);
    if (mode == Refinement::catmull_clark && E.count == 2)
      edge_point[e] = 0.25 * (soup.points[E.a] + soup.points[E.b] + face_point[E.faces[0]] + face_point[E.faces[1]]);
    else
      edge_point[e] = mid;
  }

  if (mode == Refinement::catmull_clark) {
    // Per vertex: sums of incident face points and edge midpoints, and boundary neighbours.
    std::vector<Vec3> face_sum(nv, Vec3{0, 0, 0}), mid_sum(nv, Vec3{0, 0, 0}), boundary_sum(nv, Vec3{0, 0, 0});
    std::vector<int> faces_at(nv, 0), edges_at(nv, 0), boundary_edges_at(nv, 0);
    for (index_t f = 0; f < nf; ++f)
      for (index_t v : soup.polygons[f]) face_sum[v] += face_point[f], ++faces_at[v];
    for (const Edge& E : edges) {
      const Vec3 mid = 0.5 * (soup.points[E.a] + soup.points[E.b]);
      mid_sum[E.a] += mid, mid_sum[E.b] += mid;
      ++edges_at[E.a], ++edges_at[E.b];
      if (E.count == 1) {
        boundary_sum[E.a] += soup.points[E.b], boundary_sum[E.b] += soup.points[E.a];
        ++boundary_edges_at[E.a], ++boundary_edges_at[E.b];
      }
    }
    for (index_t v = 0; v < nv; ++v) {
      const Vec3& S = soup.points[v];
      if (edges_at[v] == 0) continue;  // isolated vertex
      if (boundary_edges_at[v] == 2 && faces_at[v] == 1) {
        // a corner of the boundary: kept
      } else if (boundary_edges_at[v] == 2) {
        vertex_point[v] = (1.0 / 8.0) * (boundary_sum[v] + 6.0 * S);
      } else if (boundary_edges_at[v] == 0 && faces_at[v] == edges_at[v]) {
        const double n = faces_at[v];
        const Vec3 F = face_sum[v] * (1.0 / n), R = mid_sum[v] * (1.0 / edges_at[v]);
        vertex_point[v] = (F + 2.0 * R + (n - 3.0) * S) * (1.0 / n);
      }  // otherwise non-manifold around v: kept in place, refused by validation
    }
  }

  Polygon_soup& out = r.soup;
  out.points = std::move(vertex_point);
  out.points.reserve(static_cast<std::size_t>(nv) + ne + nf);
  // Edge points numbered in order of first use (which is edge order by construction).
  for (index_t e = 0; e < ne; ++e) out.points.push_back(edge_point[e]);
  for (index_t f = 0; f < nf; ++f) out.points.push_back(face_point[f]);
  std::size_t total = 0;
  for (const auto& poly : soup.polygons) total += poly.size();
  out.polygons.reserve(total);
  r.input_face.reserve(total);
  for (index_t f = 0; f < nf; ++f) {
    const auto& poly = soup.polygons[f];
    const std::size_t n = poly.size();
    const index_t c = nv + ne + f;
    for (std::size_t k = 0; k < n; ++k) {
      const index_t next = nv + face_edges[f][k], prev = nv + face_edges[f][(k + n - 1) % n];
      out.polygons.push_back({poly[k], next, c, prev});
      r.input_face.push_back(f);
    }
  }
  return r;
}

} // namespace quadpart

#endif
