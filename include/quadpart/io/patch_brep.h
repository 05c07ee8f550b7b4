//! \file io/patch_brep.h
//! `make_patch_brep`: the boundary representation of fitted quad patches that the CAD
//! writers put into STEP and IGES (io/write_step.h, io/write_iges.h): one vertex per node
//! of the layout graph (layout/layout_graph.h: corners, T-junctions, boundary ends), one
//! edge per chain between two nodes, used by the faces on both sides of it, one face per
//! patch bounded by the edges of its chains (more than four where T-junctions lie on its
//! sides), one shell per mesh component: closed where the component has no boundary (a
//! solid), open otherwise, its free edges exactly the mesh boundary.
//!
//! Geometry (exact, no approximation): an edge's curve is the isoparametric boundary curve
//! of the surface of the patch on the left of the chain (the one whose faces own its
//! halfedges; on the mesh boundary the only one) over the chain's parameter range, cut out
//! by knot insertion (`snapped_piece`, fitting/bspline_curve.h), its parameter the
//! surface's along that side; a vertex is the end point of the first edge curve (in chain
//! order) that ends there. Each edge carries a pcurve on each of its faces (io/brep.h): a
//! chain lies on one side of each patch, an iso-line u = 0, u = u_max, v = 0 or v = v_max
//! of its surface, so the pcurve is the straight line through the (u, v) of the chain's
//! grid points (knots at the chain's vertices), exact on the owner, and on the other face
//! the curve on that surface, which is the edge's curve where the two surfaces share
//! their boundary curve (fitting/fit_boundary_curves.h). `Brep_edge::gap` measures the
//! rest (sampled), `Brep::vertex_gap` the vertices'.
//!
//! Orientation: every patch grid runs with the mesh's face orientation (grid convention
//! of layout/patch_layout.h: i × j along the face normal), so a face's loop, listed
//! counter-clockwise in its surface's (u, v), has the patch on its left seen from the
//! mesh's front, and the surface normal S_u × S_v points to the mesh's front side. For a
//! closed component whose faces are oriented inwards (negative enclosed volume) every face
//! is flagged reversed (`same_sense` false), so that solids have outward normals; open
//! components keep the mesh's orientation.
#ifndef QUADPART_IO_PATCH_BREP_H
#define QUADPART_IO_PATCH_BREP_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/point_grid.h>
#include <quadpart/io/brep.h>
#include <quadpart/layout/layout_graph.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/safe_scale.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace quadpart {

using Patch_brep = Brep;  //!< the B-rep of io/brep.h, not `trimmed`

namespace internal {

//! One step of a patch's boundary walk: the halfedge (of a face of the patch) and the
//! grid index along the side at both of its ends.
struct Brep_walk_step {
  index_t halfedge;
  Side side;
  int from, to;
};

//! The boundary of patch `p` counter-clockwise in (i, j) from grid point (0, 0): sides
//! v_min, u_max, v_max, u_min (grid convention of layout/patch_layout.h: halfedge
//! 4f + k0 + r of the face at (i, j) runs along +i, +j, −i, −j for r = 0 … 3).
inline std::vector<Brep_walk_step> brep_boundary_walk(const Quad_topology& t, const Patch_layout& L, std::size_t p,
                                                      const quadpart::Patch_grid& grid) {
  const Patch& patch = L.patches[p];
  const int a = static_cast<int>(patch.a), b = static_cast<int>(patch.b);
  if (!patch.structured || grid.a != patch.a || grid.b != patch.b || grid.vertices != patch.vertices)
    throw Invalid_parameter("make_patch_brep: grid " + std::to_string(p) + " is not the grid of patch " + std::to_string(p));
  auto halfedge = [&](int i, int j, int r) {
    const index_t f = patch.faces[static_cast<std::size_t>(j) * a + i];
    return t.face_halfedge(f, (L.face_frame[f] + r) % 4);
  };
  std::vector<Brep_walk_step> walk;
  walk.reserve(2 * static_cast<std::size_t>(a + b));
  for (int i = 0; i < a; ++i) walk.push_back({halfedge(i, 0, 0), Side::v_min, i, i + 1});
  for (int j = 0; j < b; ++j) walk.push_back({halfedge(a - 1, j, 1), Side::u_max, j, j + 1});
  for (int i = a; i > 0; --i) walk.push_back({halfedge(i - 1, b - 1, 2), Side::v_max, i, i - 1});
  for (int j = b; j > 0; --j) walk.push_back({halfedge(0, j - 1, 3), Side::u_min, j, j - 1});
  return walk;
}

//! Parameter of grid index k on `side` of a surface fitted to an a × b grid: the data
//! parameters of fitting (k · u_max / a, the end exactly u_max).
inline double brep_side_parameter(const Bspline_surface& s, const quadpart::Patch_grid& g, Side side, int k) {
  const bool along_v = side == Side::u_min || side == Side::u_max;
  const int count = static_cast<int>(along_v ? g.b : g.a);
  const double top = along_v ? s.v_max() : s.u_max();
  return k == count ? top : k * top / count;
}

} // namespace internal

//! The B-rep of `surfaces` fitted to the patches of `layout` (`surfaces[p]` to
//! `grids[p]`, the grid of `layout.patches[p]`, as `fit_bspline_patches` returns them).
//! `samples` ≥ 1 gap samples per mesh edge (`Brep_edge::gap`, `Brep::vertex_gap`).
//! Deterministic: ids follow the layout graph's nodes and chains, faces the patches,
//! shells the components.
//! \throws Invalid_parameter when the counts differ, a grid is not its patch's, a patch
//!         corner is no node of the layout graph (a layout quadpart never makes) or
//!         `samples` < 1
inline Patch_brep make_patch_brep(const Quad_mesh& m, const Patch_layout& layout, const std::vector<Patch_grid>& grids,
                                  const std::vector<Bspline_surface>& surfaces, int samples = 8) {
  const Quad_topology& t = m.topology;
  const std::size_t np = layout.patches.size();
  if (grids.size() != np || surfaces.size() != np)
    throw Invalid_parameter("make_patch_brep: " + std::to_string(np) + " patches but " + std::to_string(grids.size()) +
                            " grids and " + std::to_string(surfaces.size()) + " surfaces");
  if (samples < 1) throw Invalid_parameter("make_patch_brep: samples must be >= 1");
  const Layout_graph g = compute_layout_graph(t, layout);
  Patch_brep brep;
  brep.diagonal = internal::brep_diagonal(m.points);
  brep.surfaces.reserve(np);
  for (const Bspline_surface& s : surfaces) brep.surfaces.push_back(s.to_clamped());

  // Each patch's loop as runs of one chain; the patch on the left of a chain (its faces
  // own the chain's halfedges), or on the mesh boundary the only one, gives its curve.
  struct Run {
    index_t chain;
    Side side;
    int from, to;
    index_t start_node;
  };
  std::vector<std::vector<Run>> runs(np);
  brep.edges.assign(g.num_chains(), Brep_edge{});
  for (std::size_t p = 0; p < np; ++p) {
    for (const internal::Brep_walk_step& st : internal::brep_boundary_walk(t, layout, p, grids[p])) {
      const index_t chain = g.edge_chain[t.edge(st.halfedge)];
      std::vector<Run>& r = runs[p];
      if (!r.empty() && r.back().chain == chain && r.back().side == st.side) {
        r.back().to = st.to;
        continue;
      }
      const index_t node = g.vertex_node[t.origin(st.halfedge)];
      if (node == null_index || chain == null_index)
        throw Invalid_parameter("make_patch_brep: the boundary of patch " + std::to_string(p) + " turns or changes chain at vertex " +
                                std::to_string(t.origin(st.halfedge)) + ", which is no node of the layout graph");
      r.push_back({chain, st.side, st.from, st.to, node});
    }
  }
  // The (u, v) of grid index k on a side of patch p's surface.
  auto side_point = [&](std::size_t p, Side side, int k) {
    const Bspline_surface& s = brep.surfaces[p];
    const double x = internal::brep_side_parameter(s, grids[p], side, k);
    switch (side) {
      case Side::u_min: return Parameter_point{0.0, x};
      case Side::u_max: return Parameter_point{s.u_max(), x};
      case Side::v_min: return Parameter_point{x, 0.0};
      default: return Parameter_point{x, s.v_max()};
    }
  };
  // The owner's run gives the edge's direction (increasing parameter), 3D curve and parameters.
  for (std::size_t p = 0; p < np; ++p)
    for (const Run& r : runs[p]) {
      const Layout_chain& c = g.chains[r.chain];
      const index_t owner = c.left_region != null_index ? c.left_region : c.right_region;
      if (owner != static_cast<index_t>(p) || (c.left_region == c.right_region && r.start_node != c.first_node)) continue;
      if (c.first_node == c.last_node)
        throw Invalid_parameter("make_patch_brep: chain " + std::to_string(r.chain) + " of patch " + std::to_string(p) +
                                " is closed");
      const Bspline_surface& s = brep.surfaces[p];
      const double t0 = internal::brep_side_parameter(s, grids[p], r.side, r.from),
                   t1 = internal::brep_side_parameter(s, grids[p], r.side, r.to);
      Brep_edge& e = brep.edges[r.chain];
      e.curve = snapped_piece(s.boundary_curve(r.side), std::min(t0, t1), std::max(t0, t1));
      e.owner = static_cast<index_t>(p);
      e.side = r.side;
      e.faces = {c.left_region, c.right_region};
      const index_t other = r.start_node == c.first_node ? c.last_node : c.first_node;
      e.start = t0 < t1 ? r.start_node : other;
      e.end = t0 < t1 ? other : r.start_node;
      const int step = r.to > r.from ? 1 : -1, n = std::abs(r.to - r.from);
      for (int q = 0; q <= n; ++q) {
        const int k = t0 < t1 ? r.from + q * step : r.to - q * step;
        e.parameters.push_back(internal::brep_side_parameter(s, grids[p], r.side, k));
      }
      e.parameters.front() = e.curve.domain_min();  // the curve's own ends (snapped to its knots)
      e.parameters.back() = e.curve.domain_max();
    }
  for (std::size_t k = 0; k < brep.edges.size(); ++k)
    if (brep.edges[k].owner == null_index)
      throw Invalid_parameter("make_patch_brep: chain " + std::to_string(k) + " lies on no patch's boundary");
  // Pcurves: each run's grid points on its side, from the edge's start to its end; the
  // face on the chain's left runs from the chain's first node.
  brep.faces.resize(np);
  for (std::size_t p = 0; p < np; ++p)
    for (const Run& r : runs[p]) {
      Brep_edge& e = brep.edges[r.chain];
      const int s = r.start_node == g.chains[r.chain].first_node ? 0 : 1;
      const bool forward = e.start == r.start_node;
      const int step = r.to > r.from ? 1 : -1, n = std::abs(r.to - r.from);
      if (static_cast<std::size_t>(n) + 1 != e.parameters.size())
        throw Invalid_parameter("make_patch_brep: patch " + std::to_string(p) + " and patch " + std::to_string(e.owner) +
                                " see chain " + std::to_string(r.chain) + " with different lengths");
      e.pcurves[s].clear();
      for (int q = 0; q <= n; ++q) e.pcurves[s].push_back(side_point(p, r.side, forward ? r.from + q * step : r.to - q * step));
      brep.faces[p].loop.push_back({r.chain, forward, s});
    }
  for (std::size_t k = 0; k < brep.edges.size(); ++k) {
    Brep_edge& e = brep.edges[k];
    for (index_t h : g.chains[k].halfedges) e.mesh_vertices.push_back(t.origin(h));
    e.mesh_vertices.push_back(t.target(g.chains[k].halfedges.back()));
    if (e.start != g.chains[k].first_node) std::reverse(e.mesh_vertices.begin(), e.mesh_vertices.end());
  }
  internal::place_brep_vertices(brep, g.num_nodes());
  brep.vertex_mesh_vertex = g.node_vertex;
  internal::measure_brep_gaps(brep, samples);
  std::vector<index_t> component(np);
  for (std::size_t p = 0; p < np; ++p) component[p] = layout.patches[p].component;
  internal::make_brep_shells(brep, m, component);
  return brep;
}

//! The B-rep of the output of `fit_bspline_patches(m, layout, …)`.
inline Patch_brep make_patch_brep(const Quad_mesh& m, const Patch_layout& layout, const Patch_surfaces& fitted) {
  return make_patch_brep(m, layout, fitted.grids, fitted.surfaces);
}

} // namespace quadpart

#endif
