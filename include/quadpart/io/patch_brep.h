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
//! halfedges; on the mesh boundary the only one) over the chain's parameter range, cut out by knot insertion; a vertex is the
//! end point of the first edge curve (in chain order) that ends there. Where the surfaces
//! on the two sides of a chain share their boundary curve (whole shared sides: to ~1e-14
//! of the diagonal), the other face's boundary is that curve too; where they do not (a
//! side with T-junctions whose surfaces were fitted independently), a reader sees the gap
//! as the edge's tolerance.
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
#include <quadpart/io/internal/curve_segment.h>
#include <quadpart/layout/layout_graph.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/safe_scale.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace quadpart {

//! A clamped cubic B-spline curve: `knots` has `control_points.size() + 4` entries.
struct Brep_curve {
  std::vector<double> knots;
  std::vector<Vec3> control_points;
};

//! Edge k is chain k of the layout graph; its curve runs from `start` to `end` (vertex ids).
struct Brep_edge {
  index_t start = null_index, end = null_index;
  Brep_curve curve;
  index_t patch = null_index;  //!< the patch whose boundary curve it is
  Side side = Side::u_min;     //!< on that side of it
};

//! An edge as a face's loop uses it: `forward` when the loop runs from its start to its end.
struct Brep_oriented_edge {
  index_t edge = null_index;
  bool forward = true;
};

//! Face p is patch p on `surfaces[p]`; `loop` runs counter-clockwise in the surface's
//! (u, v) from the corner (0, 0). `same_sense`: the surface normal S_u × S_v is the
//! face's outward (closed shells) or front (open shells) normal.
struct Brep_face {
  index_t patch = null_index;
  bool same_sense = true;
  std::vector<Brep_oriented_edge> loop;
};

//! The faces of one mesh component.
struct Brep_shell {
  index_t component = null_index;
  bool closed = false;  //!< the component has no mesh boundary: a solid
  std::vector<index_t> faces;
};

struct Patch_brep {
  std::vector<Vec3> vertices;            //!< vertex k is node k of the layout graph
  std::vector<index_t> vertex_mesh_vertex;  //!< its mesh vertex
  std::vector<Brep_edge> edges;
  std::vector<Brep_face> faces;
  std::vector<Bspline_surface> surfaces;  //!< the patches' surfaces, clamped (exact conversion)
  std::vector<Brep_shell> shells;         //!< by component
  double diagonal = 0;                    //!< bounding-box diagonal of the mesh
  std::size_t num_closed_shells() const {
    return static_cast<std::size_t>(std::count_if(shells.begin(), shells.end(), [](const Brep_shell& s) { return s.closed; }));
  }
  //! Edges used by one face only: the chains on the mesh boundary, a shell's free edges.
  std::size_t num_boundary_edges() const {
    std::vector<int> uses(edges.size(), 0);
    for (const Brep_face& f : faces)
      for (const Brep_oriented_edge& o : f.loop) ++uses[o.edge];
    return static_cast<std::size_t>(std::count(uses.begin(), uses.end(), 1));
  }
};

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

//! Bounding-box diagonal, its squares taken on points scaled by a power of two
//! (mesh/safe_scale.h); infinite only beyond the largest double.
inline double brep_diagonal(const std::vector<Vec3>& points) {
  if (points.empty()) return 0;
  Vec3 lo = points.front(), hi = lo;
  for (const Vec3& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double s = safe_scale(points);
  return norm(hi * s - lo * s) / s;
}

//! `fraction` of the diagonal `diagonal` as a finite length (the largest double at most;
//! `fraction` itself for an empty or flat-to-a-point mesh).
inline double brep_length(double diagonal, double fraction) {
  if (!(diagonal > 0)) return fraction;
  return std::min(fraction * diagonal, std::numeric_limits<double>::max());
}

//! Enclosed volume of the faces of each component (divergence theorem, quads split along
//! diagonal 0–2, about the component's first vertex to keep the sums small), in the units
//! of the points scaled by `safe_scale`: its sign tells the orientation.
inline std::vector<double> component_volumes(const Quad_mesh& m) {
  const Quad_topology& t = m.topology;
  const double s = safe_scale(m.points);  // cubes of coordinates: only the signs are used
  std::vector<double> volume(static_cast<std::size_t>(t.num_components()), 0.0);
  std::vector<index_t> origin(volume.size(), null_index);
  for (index_t f = 0; f < t.num_faces(); ++f) {
    const index_t c = t.face_component(f);
    if (origin[c] == null_index) origin[c] = t.face_vertex(f, 0);
    const Vec3 o = m.points[origin[c]] * s;
    const Vec3 a = m.points[t.face_vertex(f, 0)] * s - o, b = m.points[t.face_vertex(f, 1)] * s - o,
               c2 = m.points[t.face_vertex(f, 2)] * s - o, d = m.points[t.face_vertex(f, 3)] * s - o;
    volume[c] += (dot(a, cross(b, c2)) + dot(a, cross(c2, d))) / 6;
  }
  return volume;
}

} // namespace internal

//! The B-rep of `surfaces` fitted to the patches of `layout` (`surfaces[p]` to
//! `grids[p]`, the grid of `layout.patches[p]`, as `fit_bspline_patches` returns them).
//! Deterministic: ids follow the layout graph's nodes and chains, faces the patches,
//! shells the components.
//! \throws Invalid_parameter when the counts differ, a grid is not its patch's, or a
//!         patch corner is no node of the layout graph (a layout quadpart never makes)
inline Patch_brep make_patch_brep(const Quad_mesh& m, const Patch_layout& layout, const std::vector<Patch_grid>& grids,
                                  const std::vector<Bspline_surface>& surfaces) {
  const Quad_topology& t = m.topology;
  const std::size_t np = layout.patches.size();
  if (grids.size() != np || surfaces.size() != np)
    throw Invalid_parameter("make_patch_brep: " + std::to_string(np) + " patches but " + std::to_string(grids.size()) +
                            " grids and " + std::to_string(surfaces.size()) + " surfaces");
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
  for (std::size_t p = 0; p < np; ++p)
    for (const Run& r : runs[p]) {
      const Layout_chain& c = g.chains[r.chain];
      const index_t owner = c.left_region != null_index ? c.left_region : c.right_region;
      if (owner != static_cast<index_t>(p)) continue;
      if (c.first_node == c.last_node)
        throw Invalid_parameter("make_patch_brep: chain " + std::to_string(r.chain) + " of patch " + std::to_string(p) +
                                " is closed");
      const Bspline_surface& s = brep.surfaces[p];
      const bool along_v = r.side == Side::u_min || r.side == Side::u_max;
      const double t0 = internal::brep_side_parameter(s, grids[p], r.side, r.from),
                   t1 = internal::brep_side_parameter(s, grids[p], r.side, r.to);
      auto seg = internal::curve_segment(along_v ? s.knots_v() : s.knots_u(), s.boundary_control_points(r.side),
                                         std::min(t0, t1), std::max(t0, t1));
      Brep_edge& e = brep.edges[r.chain];
      e.curve.knots = std::move(seg.first);
      e.curve.control_points = std::move(seg.second);
      e.patch = static_cast<index_t>(p);
      e.side = r.side;
      const index_t other = r.start_node == c.first_node ? c.last_node : c.first_node;
      e.start = t0 < t1 ? r.start_node : other;
      e.end = t0 < t1 ? other : r.start_node;
    }
  for (std::size_t k = 0; k < brep.edges.size(); ++k)
    if (brep.edges[k].patch == null_index)
      throw Invalid_parameter("make_patch_brep: chain " + std::to_string(k) + " lies on no patch's boundary");

  brep.vertices.assign(g.num_nodes(), Vec3{});
  brep.vertex_mesh_vertex = g.node_vertex;
  std::vector<char> placed(g.num_nodes(), 0);
  for (const Brep_edge& e : brep.edges) {
    if (!placed[e.start]) brep.vertices[e.start] = e.curve.control_points.front(), placed[e.start] = 1;
    if (!placed[e.end]) brep.vertices[e.end] = e.curve.control_points.back(), placed[e.end] = 1;
  }

  // Shells by component; a component is open when a chain of it lies on the mesh boundary.
  const std::vector<double> volume = internal::component_volumes(m);
  std::vector<char> open(volume.size(), 0);
  for (const Layout_chain& c : g.chains)
    if (c.left_region == null_index || c.right_region == null_index)
      open[layout.patches[c.left_region == null_index ? c.right_region : c.left_region].component] = 1;
  brep.shells.resize(volume.size());
  for (std::size_t k = 0; k < volume.size(); ++k) {
    brep.shells[k].component = static_cast<index_t>(k);
    brep.shells[k].closed = !open[k];
  }
  brep.faces.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    Brep_face& f = brep.faces[p];
    const index_t comp = layout.patches[p].component;
    f.patch = static_cast<index_t>(p);
    f.same_sense = open[comp] || volume[comp] >= 0;
    for (const Run& r : runs[p]) f.loop.push_back({r.chain, brep.edges[r.chain].start == r.start_node});
    brep.shells[comp].faces.push_back(static_cast<index_t>(p));
  }
  brep.shells.erase(std::remove_if(brep.shells.begin(), brep.shells.end(), [](const Brep_shell& s) { return s.faces.empty(); }),
                    brep.shells.end());
  return brep;
}

//! The B-rep of the output of `fit_bspline_patches(m, layout, …)`.
inline Patch_brep make_patch_brep(const Quad_mesh& m, const Patch_layout& layout, const Patch_surfaces& fitted) {
  return make_patch_brep(m, layout, fitted.grids, fitted.surfaces);
}

} // namespace quadpart

#endif
