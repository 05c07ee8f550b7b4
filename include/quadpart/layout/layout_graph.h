//! \file layout/layout_graph.h
//! The node/chain graph of a region layout (layout/region_layout.h), whichever kind it
//! is: quad patches or bi-monotone partitions, or any region id per face with a boundary
//! flag per edge. Its nodes are the
//! vertices where region boundaries meet, end or turn: patch corners, T-junctions
//! (thesis 4.1: a track ending on another), tracks ending on the mesh boundary, corners of
//! the mesh boundary, extraordinary vertices on a boundary. Its chains are the runs of
//! boundary edges between two nodes, each with the region on either side: the sides of
//! the regions as the CAD export sees them (one edge curve per chain, used by the faces on
//! both sides). A closed boundary loop without any such vertex gets its smallest vertex
//! as a node, so that every chain has two ends.
//!
//! For a layout whose regions are disks, nodes − chains + regions is the mesh's Euler
//! characteristic (test/layout/test_layout_graph.cpp checks it on every topology).
//!
//! \code
//!   quadpart::Layout_graph g = quadpart::compute_layout_graph(m.topology, layout);   // either kind
//!   quadpart::Layout_graph h = quadpart::compute_layout_graph(m.topology, face_region, edge_is_boundary, n);
//!   for (const quadpart::Layout_chain& c : g.chains) ... c.halfedges, c.left_region, c.right_region
//! \endcode
#ifndef QUADPART_LAYOUT_LAYOUT_GRAPH_H
#define QUADPART_LAYOUT_LAYOUT_GRAPH_H

#include <quadpart/exceptions.h>
#include <quadpart/layout/region_layout.h>
#include <quadpart/mesh/quad_topology.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace quadpart {

//! A run of region-boundary edges between two nodes (the same node for a closed loop).
struct Layout_chain {
  index_t first_node = null_index, last_node = null_index;  //!< node ids (`Layout_graph::node_vertex`)
  //! The halfedges from the first node to the last, each starting where the previous ends.
  std::vector<index_t> halfedges;
  //! The region of the faces on the left of the halfedges (their own faces) and on the
  //! right (the faces of their twins); null_index on the mesh boundary (no face there).
  index_t left_region = null_index, right_region = null_index;
};

//! Nodes and chains of a region layout (see the file comment).
struct Layout_graph {
  std::vector<index_t> node_vertex;   //!< vertex of each node, in increasing vertex order
  std::vector<index_t> vertex_node;   //!< node of each vertex, null_index when it is none
  std::vector<Layout_chain> chains;   //!< from the nodes in order, around each node in rotation order
  std::vector<index_t> edge_chain;    //!< chain of each edge, null_index for edges inside a region
  //! Chains on the boundary of each region, in chain order (a chain with the region on
  //! both sides, a seam, is listed once).
  std::vector<std::vector<index_t>> region_chains;
  std::size_t num_nodes() const { return node_vertex.size(); }
  std::size_t num_chains() const { return chains.size(); }
};

//! The node/chain graph of the layout given by `face_region` (a region id in
//! [0, num_regions) per face) and `edge_is_boundary` (per edge; mesh-boundary edges must
//! be set, as every layout of quadpart sets them).
//! \throws Invalid_parameter when the sizes do not match `t`, a region id is out of range
//! or a mesh-boundary edge is not flagged
inline Layout_graph compute_layout_graph(const Quad_topology& t, const std::vector<index_t>& face_region,
                                         const std::vector<std::uint8_t>& edge_is_boundary, std::size_t num_regions) {
  const index_t nv = t.num_vertices(), ne = t.num_edges();
  if (face_region.size() != static_cast<std::size_t>(t.num_faces()) || edge_is_boundary.size() != static_cast<std::size_t>(ne))
    throw Invalid_parameter("compute_layout_graph: the layout is not one of this mesh (" +
                            std::to_string(face_region.size()) + " faces, " + std::to_string(edge_is_boundary.size()) +
                            " edges; the mesh has " + std::to_string(t.num_faces()) + " and " + std::to_string(ne) + ")");
  for (index_t f = 0; f < t.num_faces(); ++f)
    if (face_region[f] < 0 || static_cast<std::size_t>(face_region[f]) >= num_regions)
      throw Invalid_parameter("compute_layout_graph: face " + std::to_string(f) + " has region " +
                              std::to_string(face_region[f]) + ", not in [0, " + std::to_string(num_regions) + ")");
  for (index_t e = 0; e < ne; ++e)
    if (t.is_boundary_edge(e) && !edge_is_boundary[e])
      throw Invalid_parameter("compute_layout_graph: mesh-boundary edge " + std::to_string(e) +
                              " is not flagged as a region boundary");

  auto on_boundary = [&](index_t h) { return edge_is_boundary[t.edge(h)] != 0; };
  // The outgoing boundary halfedges of v, in rotation order from vertex_halfedge(v).
  auto boundary_out = [&](index_t v, std::vector<index_t>& out) {
    out.clear();
    if (t.is_isolated(v)) return;
    const index_t o0 = t.vertex_halfedge(v);
    index_t o = o0;
    do {
      if (on_boundary(o)) out.push_back(o);
      o = t.rotate_ccw(o);
    } while (o != o0);
  };

  Layout_graph g;
  g.vertex_node.assign(nv, null_index);
  std::vector<char> is_node(nv, 0);
  std::vector<index_t> out;
  for (index_t v = 0; v < nv; ++v) {
    boundary_out(v, out);
    if (out.empty()) continue;
    // Passing straight through: two boundary edges, one the straight continuation of
    // the other (topology.straight: regular interior vertex, or regular boundary vertex
    // along the boundary). Anything else is a node.
    const bool through = out.size() == 2 && (t.straight(t.twin(out[0])) == out[1] || t.straight(t.twin(out[1])) == out[0]);
    is_node[v] = through ? 0 : 1;
  }

  g.edge_chain.assign(ne, null_index);
  auto walk = [&](index_t v0, index_t o) {
    Layout_chain c;
    index_t h = o;
    for (;;) {
      c.halfedges.push_back(h);
      g.edge_chain[t.edge(h)] = static_cast<index_t>(g.chains.size());
      const index_t w = t.target(h);
      if (is_node[w]) {
        c.last_node = w;  // a vertex for now; node ids below
        break;
      }
      boundary_out(w, out);
      const index_t next = t.edge(out[0]) == t.edge(h) ? out[1] : out[0];
      h = next;
    }
    c.first_node = v0;
    const index_t fl = t.face(c.halfedges.front()), fr = t.face(t.twin(c.halfedges.front()));
    c.left_region = fl == null_index ? null_index : face_region[fl];
    c.right_region = fr == null_index ? null_index : face_region[fr];
    g.chains.push_back(std::move(c));
  };
  auto walk_from = [&](index_t v) {
    boundary_out(v, out);
    const std::vector<index_t> starts = out;
    for (index_t o : starts)
      if (g.edge_chain[t.edge(o)] == null_index) walk(v, o);
  };
  for (index_t v = 0; v < nv; ++v)
    if (is_node[v]) walk_from(v);
  // Closed loops without a node: their smallest vertex becomes one (vertices in order, so
  // the first unvisited loop vertex met is its smallest).
  for (index_t v = 0; v < nv; ++v) {
    boundary_out(v, out);
    bool unvisited = false;
    for (index_t o : out) unvisited = unvisited || g.edge_chain[t.edge(o)] == null_index;
    if (!unvisited) continue;
    is_node[v] = 1;
    walk_from(v);
  }

  for (index_t v = 0; v < nv; ++v)
    if (is_node[v]) {
      g.vertex_node[v] = static_cast<index_t>(g.node_vertex.size());
      g.node_vertex.push_back(v);
    }
  g.region_chains.assign(num_regions, {});
  for (std::size_t k = 0; k < g.chains.size(); ++k) {
    Layout_chain& c = g.chains[k];
    c.first_node = g.vertex_node[c.first_node];
    c.last_node = g.vertex_node[c.last_node];
    if (c.left_region != null_index) g.region_chains[c.left_region].push_back(static_cast<index_t>(k));
    if (c.right_region != null_index && c.right_region != c.left_region)
      g.region_chains[c.right_region].push_back(static_cast<index_t>(k));
  }
  return g;
}

//! The node/chain graph of a patch layout.
inline Layout_graph compute_layout_graph(const Quad_topology& t, const Patch_layout& L) {
  return compute_layout_graph(t, L.face_patch, L.edge_is_patch_boundary, L.num_patches());
}

} // namespace quadpart

#endif
