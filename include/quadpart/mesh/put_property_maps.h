//! \file mesh/put_property_maps.h
//! Writing results on indices back into the caller's FaceGraph: every FaceGraph overload
//! (base complex, tracing, patch layout, normals, angles, non-flatness, partitions) reads
//! the mesh once with `make_quad_mesh(g)` (mesh/make_quad_mesh.h), runs on the index form
//! and writes its per-face and per-edge results through these, keyed by the descriptors
//! of `Indexed_quad_mesh`.
#ifndef QUADPART_MESH_PUT_PROPERTY_MAPS_H
#define QUADPART_MESH_PUT_PROPERTY_MAPS_H

#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/quad_topology.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>

namespace quadpart {

//! `put(face_map, f, value(i))` for the face descriptor f of every face index i.
template <typename FaceGraph, typename FaceMap, typename Value>
void put_face_values(const Indexed_quad_mesh<FaceGraph>& im, FaceMap face_map, Value value) {
  for (std::size_t f = 0; f < im.faces.size(); ++f) put(face_map, im.faces[f], value(static_cast<index_t>(f)));
}

//! `put(edge_map, e, value(i))` for the edge descriptor e of `g` of every edge index i.
template <typename FaceGraph, typename EdgeMap, typename Value>
void put_edge_values(const Indexed_quad_mesh<FaceGraph>& im, const FaceGraph& g, EdgeMap edge_map, Value value) {
  for (index_t e = 0; e < im.mesh.topology.num_edges(); ++e) put(edge_map, im.edge(e, g), value(e));
}

//! The FaceGraph wrapper of a per-face computation: reads `g` once (`make_quad_mesh(g, np)`,
//! throws `Invalid_input` for an inadmissible mesh), computes `values = compute(im.mesh)`
//! (one value per face) and writes it into `face_map`.
template <typename FaceGraph, typename FaceMap, typename NamedParameters, typename Compute>
void compute_into_face_map(const FaceGraph& g, FaceMap face_map, const NamedParameters& np, Compute compute) {
  auto im = make_quad_mesh(g, np);
  const auto values = compute(im.mesh);
  put_face_values(im, face_map, [&values](index_t f) { return values[f]; });
}

//! As `compute_into_face_map`, for one value per edge written into `edge_map`.
template <typename FaceGraph, typename EdgeMap, typename NamedParameters, typename Compute>
void compute_into_edge_map(const FaceGraph& g, EdgeMap edge_map, const NamedParameters& np, Compute compute) {
  auto im = make_quad_mesh(g, np);
  const auto values = compute(im.mesh);
  put_edge_values(im, g, edge_map, [&values](index_t e) { return values[e]; });
}

//! Per-face ids (patch, partition), converted to the map's value type.
template <typename FaceGraph, typename FaceIdMap, typename Ids>
void put_face_ids(const Indexed_quad_mesh<FaceGraph>& im, FaceIdMap face_map, const Ids& ids) {
  using Id = typename boost::property_traits<FaceIdMap>::value_type;
  put_face_values(im, face_map, [&ids](index_t f) { return static_cast<Id>(ids[f]); });
}

//! Per-edge flags, written as bool (`flags[e] != 0`).
template <typename FaceGraph, typename EdgeFlagMap, typename Flags>
void put_edge_flags(const Indexed_quad_mesh<FaceGraph>& im, const FaceGraph& g, EdgeFlagMap edge_map, const Flags& flags) {
  put_edge_values(im, g, edge_map, [&flags](index_t e) { return flags[e] != 0; });
}

//! The FaceGraph form of a partitioning pipeline (pf, enum, bimonotone): reads `g` once
//! (`make_quad_mesh(g, np)`, throws `Invalid_input` for an inadmissible mesh), runs `partition(im.mesh)`, which returns its layout (a
//! `Patch_layout`, layout/region_layout.h: any type with `face_patch`,
//! `edge_is_patch_boundary` and `num_patches()`), writes the region of every face into
//! `face_map` and the boundary flag of every edge into `edge_map`, and returns the number
//! of regions.
template <typename FaceGraph, typename FaceMap, typename EdgeMap, typename NamedParameters, typename Partition>
std::size_t partition_into_maps(const FaceGraph& g, FaceMap face_map, EdgeMap edge_map, const NamedParameters& np,
                                Partition partition) {
  auto im = make_quad_mesh(g, np);
  const auto layout = partition(im.mesh);
  put_face_ids(im, face_map, layout.face_patch);
  put_edge_flags(im, g, edge_map, layout.edge_is_patch_boundary);
  return layout.num_patches();
}

} // namespace quadpart

#endif
