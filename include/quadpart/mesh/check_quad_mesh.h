//! \file mesh/check_quad_mesh.h
//! Validation of the input (thesis 1.1.3; doc/decisions.md "Exit 2 / Invalid_input").
//!
//! \code
//!   auto report = quadpart::check_quad_mesh(mesh);          // never throws on bad input
//!   quadpart::require_quad_mesh(mesh);                      // throws Invalid_input
//! \endcode
//! The validated index form, `make_quad_mesh`, is in mesh/make_quad_mesh.h.
#ifndef QUADPART_MESH_CHECK_QUAD_MESH_H
#define QUADPART_MESH_CHECK_QUAD_MESH_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/face_graph_soup.h>
#include <quadpart/mesh/internal/analyse_soup.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_mesh_report.h>
#include <quadpart/parameters.h>

#include <type_traits>

namespace quadpart {

//! Checks a polygon soup. Never throws on bad input: the report says what is wrong.
inline Quad_mesh_report check_quad_mesh(const Polygon_soup& soup) {
  return internal::analyse_polygon_soup(soup, nullptr);
}

//! Checks any FaceGraph (vertex and face indices in the order of `vertices(g)`,
//! `faces(g)`). \param np optional `vertex_point_map`
template <typename FaceGraph, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!std::is_same<FaceGraph, Polygon_soup>::value>>
Quad_mesh_report check_quad_mesh(const FaceGraph& g, const NamedParameters& np = parameters::default_values()) {
  return check_quad_mesh(face_graph_to_soup(g, np).soup);
}

//! Throws `Invalid_input` with the report's message unless the input is admissible.
inline void require_quad_mesh(const Polygon_soup& soup) {
  Quad_mesh_report r = check_quad_mesh(soup);
  if (!r.valid) throw Invalid_input(r.message);
}

template <typename FaceGraph, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!std::is_same<FaceGraph, Polygon_soup>::value>>
void require_quad_mesh(const FaceGraph& g, const NamedParameters& np = parameters::default_values()) {
  require_quad_mesh(face_graph_to_soup(g, np).soup);
}

} // namespace quadpart

#endif
