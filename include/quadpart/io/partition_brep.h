//! \file io/partition_brep.h
//! `make_partition_brep`: the trimmed surfaces of bi-monotone partitions
//! (fitting/fit_bimonotone_partitions.h, thesis 3.7) as one boundary representation per
//! mesh component, as the CAD writers put it into STEP and IGES (io/write_step.h,
//! io/write_iges.h): one vertex per node of the layout graph (layout/layout_graph.h), one
//! edge per chain between two nodes, used by the faces on both sides of it, one face per
//! partition (its trimmed surface) bounded by the oriented edges of its chains, one shell
//! per component: closed where the component has no mesh boundary, open otherwise.
//!
//! Geometry: a partition's boundary runs along its grid lines, so in its surface's (u, v)
//! a chain is an axis-parallel polyline through the parameters of its vertices (the
//! trimming curve's points). Each edge carries
//! - a parameter-space curve (pcurve) on each of its faces: that degree-1 B-spline in the
//!   face's (u, v), knots at the chain's vertices;
//! - a 3D curve: the image of the pcurve on the surface of the chain's owner (the region
//!   on the left of the chain, on the mesh boundary the only one), exact: each straight
//!   run of the pcurve is an isoparametric curve of that surface, cut out by knot
//!   insertion (io/internal/curve_segment.h) and joined with C0 knots at the turns, its
//!   parameter the pcurve's (the run's length in u or v), so S_owner(pcurve(t)) = C(t).
//! The surfaces are least-squares fits, so on the other face S(pcurve(t)) differs from
//! C(t) by the two fits' difference there: `Partition_brep_edge::gap` is that distance,
//! sampled (`samples` points per mesh edge), and `vertex_gap` the largest distance from a
//! vertex to the ends of its edges' curves and pcurves; a reader takes them as tolerances.
//!
//! Orientation: a partition's grid runs with the mesh's face orientation (face frame
//! convention of layout/region_layout.h), its boundary loop is counter-clockwise in (u, v)
//! and the surface normal S_u × S_v points to the mesh's front; a closed component whose
//! faces point inwards (negative enclosed volume) gets every face flagged reversed, as
//! io/patch_brep.h does.
#ifndef QUADPART_IO_PARTITION_BREP_H
#define QUADPART_IO_PARTITION_BREP_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/io/internal/curve_segment.h>
#include <quadpart/io/patch_brep.h>
#include <quadpart/layout/layout_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace quadpart {

//! Edge k is chain k of the layout graph, from its first node (`start`) to its last.
struct Partition_brep_edge {
  index_t start = null_index, end = null_index;
  Brep_curve curve;  //!< the 3D curve over [knots.front(), knots.back()] = [0, parameters.back()]
  //! The faces on the left and on the right of the chain (null_index on the mesh boundary).
  std::array<index_t, 2> faces{null_index, null_index};
  index_t owner = null_index;  //!< the face whose surface gives `curve`
  //! The chain's vertices' curve parameters t_0 = 0 < t_1 < … (knots of the pcurves).
  std::vector<double> parameters;
  //! The pcurve on faces[s]: the (u, v) of the chain's vertices, from start to end.
  std::array<std::vector<Parameter_point>, 2> pcurves;
  std::vector<index_t> mesh_vertices;  //!< the chain's vertices, from start to end
  double gap = 0;  //!< max sampled |S_f(pcurve_f(t)) − C(t)| over both faces
};

struct Partition_brep {
  std::vector<Vec3> vertices;               //!< vertex k is node k of the layout graph
  std::vector<index_t> vertex_mesh_vertex;  //!< its mesh vertex
  std::vector<double> vertex_gap;           //!< see the file comment
  std::vector<Partition_brep_edge> edges;
  std::vector<Brep_face> faces;             //!< face p is partition p (`patch` = p)
  std::vector<Bspline_surface> surfaces;    //!< the partitions' surfaces, clamped (exact conversion)
  std::vector<Brep_shell> shells;           //!< by component
  double diagonal = 0;                      //!< bounding-box diagonal of the mesh
  double max_edge_gap() const {
    double g = 0;
    for (const Partition_brep_edge& e : edges) g = std::max(g, e.gap);
    return g;
  }
  double max_vertex_gap() const {
    double g = 0;
    for (double x : vertex_gap) g = std::max(g, x);
    return g;
  }
  std::size_t num_closed_shells() const {
    return static_cast<std::size_t>(std::count_if(shells.begin(), shells.end(), [](const Brep_shell& s) { return s.closed; }));
  }
  std::size_t num_boundary_edges() const {
    return static_cast<std::size_t>(std::count_if(edges.begin(), edges.end(), [](const Partition_brep_edge& e) {
      return e.faces[0] == null_index || e.faces[1] == null_index;
    }));
  }
};

namespace internal {

//! Evaluates the degree-1 pcurve (`knots` t_k, points `p`) at t.
inline Parameter_point pcurve_point(const std::vector<double>& knots, const std::vector<Parameter_point>& p, double t) {
  std::size_t k = static_cast<std::size_t>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin());
  k = std::min(std::max<std::size_t>(k, 1), knots.size() - 1);
  const double w = (t - knots[k - 1]) / (knots[k] - knots[k - 1]);
  return {(1 - w) * p[k - 1].u + w * p[k].u, (1 - w) * p[k - 1].v + w * p[k].v};
}

//! The exact 3D curve S(pcurve(t)) of an axis-parallel pcurve on the clamped surface `s`.
inline Brep_curve iso_polyline_curve(const Bspline_surface& s, const std::vector<Parameter_point>& p,
                                     const std::vector<double>& t) {
  Brep_curve out;
  std::size_t a = 0;
  while (a + 1 < p.size()) {
    const bool along_u = p[a].v == p[a + 1].v;
    std::size_t b = a + 1;
    while (b + 1 < p.size() && (along_u ? p[b + 1].v == p[a].v : p[b + 1].u == p[a].u)) ++b;
    // The isoparametric curve through the run, over its parameter range.
    const double fixed = along_u ? p[a].v : p[a].u;
    const int c = along_u ? s.num_control_points_v() : s.num_control_points_u();
    const std::vector<double>& fk = along_u ? s.knots_v() : s.knots_u();
    // General knots (the tolerance-driven fit's): the span from the knots, not from floor(u).
    const Cubic_basis bf =
        s.has_general_knots() ? clamped_cubic_basis(fk, fixed) : general_cubic_basis(fk.data(), fixed, c - 3);
    const int n = along_u ? s.num_control_points_u() : s.num_control_points_v();
    std::vector<Vec3> ctrl(n);
    for (int q = 0; q < n; ++q)
      for (int r = 0; r < 4; ++r)
        ctrl[q] += bf.N[0][r] * (along_u ? s.control_point(q, bf.first + r) : s.control_point(bf.first + r, q));
    const double x0 = along_u ? p[a].u : p[a].v, x1 = along_u ? p[b].u : p[b].v;
    auto seg = curve_segment(along_u ? s.knots_u() : s.knots_v(), ctrl, std::min(x0, x1), std::max(x0, x1));
    const double lo = std::min(x0, x1), hi = std::max(x0, x1), t0 = t[a];
    std::vector<double> knots(seg.first.size());
    for (std::size_t k = 0; k < knots.size(); ++k) knots[k] = t0 + (seg.first[k] - lo);
    if (x0 > x1) {
      std::reverse(seg.second.begin(), seg.second.end());
      for (std::size_t k = 0; k < knots.size(); ++k) knots[k] = t0 + (hi - seg.first[seg.first.size() - 1 - k]);
    }
    knots.front() = knots[1] = knots[2] = knots[3] = t[a];  // exactly the pcurve's knots at the run's ends
    for (std::size_t k = knots.size() - 4; k < knots.size(); ++k) knots[k] = t[b];
    if (out.control_points.empty()) {
      out.knots.assign(knots.begin(), knots.end() - 1);
      out.control_points = seg.second;
    } else {  // C0 join: one shared control point, the knot t[a] three times
      out.knots.insert(out.knots.end(), knots.begin() + 4, knots.end() - 1);
      out.control_points.insert(out.control_points.end(), seg.second.begin() + 1, seg.second.end());
    }
    a = b;
  }
  out.knots.push_back(t.back());
  return out;
}

} // namespace internal

//! The B-rep of `fitted = fit_bimonotone_partitions(m, layout, …)` (see the file comment);
//! `samples` ≥ 1 gap samples per mesh edge. Deterministic: ids follow the layout graph's
//! nodes and chains, faces the partitions, shells the components.
//! \throws Invalid_parameter when the counts differ, a chain has the same partition on
//!         both sides, or a chain's vertex is not on its partition's trimming curve
inline Partition_brep make_partition_brep(const Quad_mesh& m, const Bimonotone_layout& layout, const Partition_surfaces& fitted,
                                          int samples = 8) {
  const Quad_topology& t = m.topology;
  const std::size_t np = layout.patches.size();
  if (fitted.surfaces.size() != np || fitted.trims.size() != np)
    throw Invalid_parameter("make_partition_brep: " + std::to_string(np) + " partitions but " +
                            std::to_string(fitted.surfaces.size()) + " surfaces and " + std::to_string(fitted.trims.size()) +
                            " trimming curves");
  if (samples < 1) throw Invalid_parameter("make_partition_brep: samples must be >= 1");
  const Layout_graph g = compute_layout_graph(t, layout);
  Partition_brep brep;
  brep.diagonal = internal::brep_diagonal(m.points);
  for (const Bspline_surface& s : fitted.surfaces) brep.surfaces.push_back(s.to_clamped());

  // (u, v) of a vertex on partition p's surface: from its trimming curve.
  std::vector<index_t> slot(m.points.size(), null_index);
  auto with_slots = [&](std::size_t p, auto&& body) {
    const Trim_curve& tr = fitted.trims[p];
    for (std::size_t k = 0; k < tr.vertices.size(); ++k) slot[tr.vertices[k]] = static_cast<index_t>(k);
    body(tr);
    for (index_t v : tr.vertices) slot[v] = null_index;
  };

  brep.edges.resize(g.num_chains());
  for (std::size_t c = 0; c < g.num_chains(); ++c) {
    const Layout_chain& ch = g.chains[c];
    Partition_brep_edge& e = brep.edges[c];
    if (ch.left_region == ch.right_region)
      throw Invalid_parameter("make_partition_brep: chain " + std::to_string(c) + " has partition " +
                              std::to_string(ch.left_region) + " on both sides");
    e.start = ch.first_node;
    e.end = ch.last_node;
    e.faces = {ch.left_region, ch.right_region};
    e.owner = ch.left_region != null_index ? ch.left_region : ch.right_region;
    for (index_t h : ch.halfedges) e.mesh_vertices.push_back(t.origin(h));
    e.mesh_vertices.push_back(t.target(ch.halfedges.back()));
    for (int s = 0; s < 2; ++s) {
      if (e.faces[s] == null_index) continue;
      with_slots(static_cast<std::size_t>(e.faces[s]), [&](const Trim_curve& tr) {
        for (index_t v : e.mesh_vertices) {
          if (slot[v] == null_index)
            throw Invalid_parameter("make_partition_brep: vertex " + std::to_string(v) + " of chain " + std::to_string(c) +
                                    " is not on the trimming curve of partition " + std::to_string(e.faces[s]));
          e.pcurves[s].push_back(tr.points[slot[v]]);
        }
      });
    }
    const int os = e.faces[0] == e.owner ? 0 : 1;
    const std::vector<Parameter_point>& po = e.pcurves[os];
    e.parameters.assign(po.size(), 0.0);
    for (std::size_t k = 1; k < po.size(); ++k)
      e.parameters[k] = e.parameters[k - 1] + std::abs(po[k].u - po[k - 1].u) + std::abs(po[k].v - po[k - 1].v);
    e.curve = internal::iso_polyline_curve(brep.surfaces[e.owner], po, e.parameters);
    // The gap on the other face, sampled.
    const int other = 1 - os;
    if (e.faces[other] != null_index) {
      const Bspline_surface& so = brep.surfaces[e.owner];
      const Bspline_surface& sb = brep.surfaces[e.faces[other]];
      for (std::size_t k = 0; k + 1 < po.size(); ++k)
        for (int q = 0; q <= samples; ++q) {
          const double x = e.parameters[k] + (e.parameters[k + 1] - e.parameters[k]) * q / samples;
          const Parameter_point a = internal::pcurve_point(e.parameters, po, x),
                                b = internal::pcurve_point(e.parameters, e.pcurves[other], x);
          e.gap = std::max(e.gap, norm(sb.evaluate(b.u, b.v) - so.evaluate(a.u, a.v)));
        }
    }
  }

  // Vertices: the start of the first edge (in chain order) at each node, then the gaps.
  brep.vertices.assign(g.num_nodes(), Vec3{});
  brep.vertex_mesh_vertex = g.node_vertex;
  brep.vertex_gap.assign(g.num_nodes(), 0.0);
  std::vector<char> placed(g.num_nodes(), 0);
  for (const Partition_brep_edge& e : brep.edges) {
    if (!placed[e.start]) brep.vertices[e.start] = e.curve.control_points.front(), placed[e.start] = 1;
    if (!placed[e.end]) brep.vertices[e.end] = e.curve.control_points.back(), placed[e.end] = 1;
  }
  for (const Partition_brep_edge& e : brep.edges)
    for (int end = 0; end < 2; ++end) {
      const index_t n = end ? e.end : e.start;
      double& gap = brep.vertex_gap[n];
      gap = std::max(gap, norm((end ? e.curve.control_points.back() : e.curve.control_points.front()) - brep.vertices[n]));
      for (int s = 0; s < 2; ++s)
        if (e.faces[s] != null_index) {
          const Parameter_point q = end ? e.pcurves[s].back() : e.pcurves[s].front();
          gap = std::max(gap, norm(brep.surfaces[e.faces[s]].evaluate(q.u, q.v) - brep.vertices[n]));
        }
    }

  // Faces: each partition's boundary loop as one oriented edge per chain, from a node.
  const std::vector<double> volume = internal::component_volumes(m);
  std::vector<char> open(volume.size(), 0);
  for (const Partition_brep_edge& e : brep.edges)
    if (e.faces[0] == null_index || e.faces[1] == null_index) open[layout.patches[e.owner].component] = 1;
  brep.shells.resize(volume.size());
  for (std::size_t k = 0; k < volume.size(); ++k) {
    brep.shells[k].component = static_cast<index_t>(k);
    brep.shells[k].closed = !open[k];
  }
  brep.faces.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    const std::vector<index_t> loop = internal::partition_boundary_loop(m, layout, p);
    std::size_t first = 0;
    while (first < loop.size() && g.vertex_node[t.origin(loop[first])] == null_index) ++first;
    if (first == loop.size())
      throw Invalid_parameter("make_partition_brep: the boundary of partition " + std::to_string(p) + " has no node");
    Brep_face& f = brep.faces[p];
    const index_t comp = layout.patches[p].component;
    f.patch = static_cast<index_t>(p);
    f.same_sense = open[comp] || volume[comp] >= 0;
    for (std::size_t k = 0; k < loop.size();) {
      const index_t h = loop[(first + k) % loop.size()];
      const index_t c = g.edge_chain[t.edge(h)];
      const Layout_chain& ch = g.chains[c];
      const bool forward = ch.halfedges.front() == h;
      if (!forward && t.twin(h) != ch.halfedges.back())
        throw Invalid_parameter("make_partition_brep: the boundary of partition " + std::to_string(p) +
                                " enters chain " + std::to_string(c) + " in its middle");
      f.loop.push_back({c, forward});
      k += ch.halfedges.size();
    }
    brep.shells[comp].faces.push_back(static_cast<index_t>(p));
  }
  brep.shells.erase(std::remove_if(brep.shells.begin(), brep.shells.end(), [](const Brep_shell& s) { return s.faces.empty(); }),
                    brep.shells.end());
  return brep;
}

} // namespace quadpart

#endif
