//! \file mesh/make_quad_mesh.h
//! The validated index form of the input (thesis 1.1.3; doc/decisions.md "Exit 2 /
//! Invalid_input"): the first call of every user. Throws `Invalid_input` naming the first
//! offending element; `check_quad_mesh` (mesh/check_quad_mesh.h) reports without throwing.
//!
//! \code
//!   quadpart::Quad_mesh q = quadpart::make_quad_mesh(soup);   // a Polygon_soup
//!   auto iq = quadpart::make_quad_mesh(surface_mesh);          // any FaceGraph, with its descriptors
//! \endcode
#ifndef QUADPART_MESH_MAKE_QUAD_MESH_H
#define QUADPART_MESH_MAKE_QUAD_MESH_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/face_graph_soup.h>
#include <quadpart/mesh/internal/analyse_soup.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_soup.h>
#include <quadpart/mesh/quad_mesh_report.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/parameters.h>

#include <algorithm>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadpart {

//! The validated index form of a soup (a Polygon_soup or a Quad_soup); throws
//! `Invalid_input` naming the first offending element. `report`, when given, receives
//! the full report. Each face's corners are taken from its smallest vertex index on,
//! so that the topology (and every result) does not depend on where a mesh type starts a face.
inline Quad_mesh make_quad_mesh(const Polygon_soup& soup, Quad_mesh_report* report = nullptr) {
  Quad_mesh m;
  Quad_mesh_report r = internal::analyse_polygon_soup(soup, &m.topology, true);
  if (report) *report = r;
  if (!r.valid) throw Invalid_input(r.message);
  m.points = soup.points;
  return m;
}

namespace internal {
template <typename Soup>
Quad_mesh make_quad_mesh_consuming(Soup& soup, Quad_mesh_report* report) {
  Quad_mesh m;
  Quad_mesh_report r = analyse_polygon_soup(soup, &m.topology, true, &soup);
  release_soup_faces(soup);  // also when the analysis stopped early
  if (report) *report = r;
  if (!r.valid) throw Invalid_input(r.message);
  m.points = std::move(soup.points);
  return m;
}
} // namespace internal

//! As above, consuming `soup`: its points move into the mesh and its faces are released
//! as soon as the halfedges are built (about 60 bytes per face of a Polygon_soup, whose
//! memory the rest of the analysis then reuses instead of touching fresh pages).
inline Quad_mesh make_quad_mesh(Polygon_soup&& soup, Quad_mesh_report* report = nullptr) {
  return internal::make_quad_mesh_consuming(soup, report);
}
inline Quad_mesh make_quad_mesh(Quad_soup&& soup, Quad_mesh_report* report = nullptr) {
  return internal::make_quad_mesh_consuming(soup, report);
}

//! The validated index form of a FaceGraph, with the descriptors of its indices:
//! `halfedges[h]` is the FaceGraph halfedge of topology halfedge h (boundary ones too),
//! so results on indices go back through the caller's property maps.
namespace internal {
// `edge(h, g)` found by argument-dependent lookup, outside the member named edge.
template <typename FaceGraph, typename H>
auto edge_of(H h, const FaceGraph& g) { return edge(h, g); }
} // namespace internal

template <typename FaceGraph>
struct Indexed_quad_mesh {
  using Traits = boost::graph_traits<FaceGraph>;
  Quad_mesh mesh;
  std::vector<typename Traits::vertex_descriptor> vertices;
  std::vector<typename Traits::face_descriptor> faces;
  std::vector<typename Traits::halfedge_descriptor> halfedges;
  typename Traits::edge_descriptor edge(index_t e, const FaceGraph& g) const {
    return internal::edge_of(halfedges[mesh.topology.edge_halfedge(e)], g);
  }
};

template <typename FaceGraph, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!std::is_same<FaceGraph, Polygon_soup>::value &&
                                              !std::is_same<FaceGraph, Quad_soup>::value>>
Indexed_quad_mesh<FaceGraph> make_quad_mesh(const FaceGraph& g, const NamedParameters& np = parameters::default_values()) {
  auto ig = face_graph_to_soup(g, np);
  // make_quad_mesh(soup) starts every face at its smallest vertex: do the same to
  // the halfedge lists so that topology halfedge 4f+k maps to face_halfedges[f][k].
  for (std::size_t f = 0; f < ig.soup.polygons.size(); ++f) {
    auto& poly = ig.soup.polygons[f];
    std::size_t s = static_cast<std::size_t>(std::min_element(poly.begin(), poly.end()) - poly.begin());
    std::rotate(ig.face_halfedges[f].begin(), ig.face_halfedges[f].begin() + s, ig.face_halfedges[f].end());
  }
  Indexed_quad_mesh<FaceGraph> out;
  out.mesh = make_quad_mesh(std::move(ig.soup));
  out.vertices = std::move(ig.vertices);
  out.faces = std::move(ig.faces);
  const Quad_topology& t = out.mesh.topology;
  out.halfedges.resize(t.num_halfedges());
  for (index_t f = 0; f < t.num_faces(); ++f)
    for (int k = 0; k < 4; ++k) out.halfedges[4 * f + k] = ig.face_halfedges[f][k];
  for (index_t h = 4 * t.num_faces(); h < t.num_halfedges(); ++h)
    out.halfedges[h] = opposite(out.halfedges[t.twin(h)], g);
  return out;
}

} // namespace quadpart

#endif
