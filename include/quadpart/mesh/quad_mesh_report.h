//! \file mesh/quad_mesh_report.h
//! What `check_quad_mesh` finds out about an input (thesis 1.1.3; doc/decisions.md).
#ifndef QUADPART_MESH_QUAD_MESH_REPORT_H
#define QUADPART_MESH_QUAD_MESH_REPORT_H

#include <quadpart/mesh/quad_topology.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace quadpart {

//! The first reason an input is not admissible, in the order the checks run.
enum class Input_problem {
  none,
  empty,                  //!< no faces
  non_finite_coordinate,  //!< a NaN or infinite coordinate (names the vertex)
  bad_vertex_index,       //!< a face refers to a vertex that does not exist
  repeated_vertex,        //!< a face uses the same vertex twice
  non_quad_face,          //!< a face with other than four vertices
  non_manifold_edge,      //!< an edge shared by more than two faces
  inconsistent_orientation, //!< two faces run along an edge the same way
  non_orientable,         //!< no consistent orientation exists
  non_manifold_vertex     //!< a vertex whose faces form more than one fan
};

//! Counts and flags of a polygon soup or FaceGraph read as a quad mesh.
//! Fields that need a manifold structure are only meaningful when
//! `edge_manifold && vertex_manifold && consistently_oriented`.
struct Quad_mesh_report {
  std::size_t vertices = 0;          //!< as in the input, isolated ones included
  std::size_t faces = 0;
  std::size_t edges = 0;
  std::size_t isolated_vertices = 0; //!< used by no face (ignored by every algorithm)
  bool pure_quad = false;
  std::size_t non_quad_faces = 0;
  bool edge_manifold = false;
  bool vertex_manifold = false;
  bool consistently_oriented = false; //!< every interior edge run both ways
  bool orientable = false;            //!< some orientation of the faces is consistent
  std::size_t boundary_edges = 0;
  std::size_t boundary_loops = 0;
  std::size_t components = 0;
  long euler_characteristic = 0;      //!< V - E + F over the vertices in use
  long genus = 0;                     //!< sum over components of (2 - chi_i - b_i) / 2
  //! Interior valence != 4 plus boundary valence not in {2, 3} (doc/decisions.md).
  std::size_t extraordinary_vertices = 0;
  std::size_t boundary_extraordinary_vertices = 0;
  std::map<int, std::size_t> interior_valence_histogram;  //!< every interior vertex
  std::map<int, std::size_t> boundary_valence_histogram;  //!< every boundary vertex
  std::map<int, std::size_t> extraordinary_valence_histogram; //!< interior EVs only
  std::size_t degenerate_faces = 0;   //!< zero vector area (normal undefined)
  std::vector<index_t> degenerate_face_list;
  std::size_t non_finite_vertices = 0;
  //! Components with neither boundary nor extraordinary vertex: a motorcycle graph
  //! cannot cut them into disks (thesis 3.3, theorem), so `partition` refuses them.
  std::size_t structured_tori = 0;

  //! True when the input is admissible for quadpart (doc/decisions.md "Exit 2").
  bool valid = false;
  Input_problem problem = Input_problem::none;
  //! One line naming the first offending element; empty when valid.
  std::string message;
};

} // namespace quadpart

#endif
