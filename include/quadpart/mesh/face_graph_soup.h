//! \file mesh/face_graph_soup.h
//! Between any CGAL FaceGraph (Surface_mesh, Polyhedron_3, OpenMesh through CGAL's
//! graph traits) and quadpart's index-based world.
//!
//! - `face_graph_to_soup` numbers the vertices and faces of a FaceGraph 0..n-1 in the
//!   order of `vertices(g)` and `faces(g)`, and keeps those descriptors, so that
//!   results computed on indices go back through the caller's property maps.
//! - `soup_to_face_graph` builds a FaceGraph from a soup, keeping the soup's vertex
//!   and face order and orientation (doc/decisions.md, "Reading"); for OpenMesh the points
//!   are written in double precision (CGAL's OpenMesh point map rounds to float).
#ifndef QUADPART_MESH_FACE_GRAPH_SOUP_H
#define QUADPART_MESH_FACE_GRAPH_SOUP_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/parameters.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace quadpart {

//! A FaceGraph seen through indices: descriptors by index, and the soup.
template <typename FaceGraph>
struct Indexed_face_graph {
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<FaceGraph>::face_descriptor;
  std::vector<vertex_descriptor> vertices;  //!< index -> descriptor
  std::vector<face_descriptor> faces;       //!< index -> descriptor
  //! For face i, its halfedges in polygon order: face_halfedges[i][k] runs from
  //! corner k to corner k+1 of soup.polygons[i].
  std::vector<std::vector<typename boost::graph_traits<FaceGraph>::halfedge_descriptor>> face_halfedges;
  Polygon_soup soup;
};

namespace internal {
template <typename P>
Vec3 to_vec3(const P& p) {
  return Vec3(CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2]));
}

template <typename G, typename = void>
struct Has_set_point : std::false_type {};
template <typename G>
struct Has_set_point<G, std::void_t<decltype(std::declval<G&>().set_point(
                            std::declval<typename G::VertexHandle>(), std::declval<typename G::Point>()))>>
    : std::true_type {};
} // namespace internal

//! Reads `g` into index form. Vertex and face indices follow `vertices(g)` and
//! `faces(g)`; polygons keep the face's own halfedge order starting at `halfedge(f, g)`.
//! \tparam FaceGraph a model of `FaceListGraph`
//! \param np optional `vertex_point_map` (default: the mesh's own)
template <typename FaceGraph, typename NamedParameters = parameters::Default_named_parameters>
Indexed_face_graph<FaceGraph> face_graph_to_soup(const FaceGraph& g,
                                                 const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              CGAL::get_const_property_map(CGAL::vertex_point, g));
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  Indexed_face_graph<FaceGraph> out;
  std::unordered_map<vertex_descriptor, index_t> index;
  index.reserve(num_vertices(g));
  for (vertex_descriptor v : vertices(g)) {
    index.emplace(v, static_cast<index_t>(out.vertices.size()));
    out.vertices.push_back(v);
    out.soup.points.push_back(internal::to_vec3(get(vpm, v)));
  }
  for (auto f : faces(g)) {
    out.faces.push_back(f);
    std::vector<index_t> poly;
    std::vector<typename boost::graph_traits<FaceGraph>::halfedge_descriptor> hs;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, g), g)) {
      poly.push_back(index.at(target(prev(h, g), g)));
      hs.push_back(h);
    }
    out.soup.polygons.push_back(std::move(poly));
    out.face_halfedges.push_back(std::move(hs));
  }
  return out;
}

//! Appends the soup to `g` (normally empty), vertex i and face i in soup order.
//! The soup must have passed `check_quad_mesh` (a FaceGraph cannot hold every
//! invalid input); throws `Invalid_input` naming the face CGAL refuses otherwise.
template <typename FaceGraph, typename NamedParameters = parameters::Default_named_parameters>
Indexed_face_graph<FaceGraph> soup_to_face_graph(const Polygon_soup& soup, FaceGraph& g,
                                                 const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  Indexed_face_graph<FaceGraph> out;
  out.soup = soup;
  out.vertices.reserve(soup.points.size());
  constexpr bool use_vpm = !CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::vertex_point_t>::value;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              CGAL::get_property_map(CGAL::vertex_point, g));
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;
  for (const Vec3& p : soup.points) {
    vertex_descriptor v = add_vertex(g);
    if constexpr (!use_vpm && internal::Has_set_point<FaceGraph>::value) {
      g.set_point(v, typename FaceGraph::Point(p.x, p.y, p.z));
    } else {
      put(vpm, v, Point(p.x, p.y, p.z));
    }
    out.vertices.push_back(v);
  }
  std::vector<vertex_descriptor> corners;
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    corners.clear();
    for (index_t i : soup.polygons[f]) corners.push_back(out.vertices[i]);
    auto fd = CGAL::Euler::add_face(corners, g);
    if (fd == boost::graph_traits<FaceGraph>::null_face())
      throw Invalid_input("face " + std::to_string(f) + " cannot be added to the mesh (non-manifold or inconsistently oriented)");
    out.faces.push_back(fd);
  }
  return out;
}

} // namespace quadpart

#endif
