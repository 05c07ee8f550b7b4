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
//!   insertion (`snapped_piece`, fitting/bspline_curve.h) and joined with C0 knots at the turns, its
//!   parameter the pcurve's (the run's length in u or v), so S_owner(pcurve(t)) = C(t).
//! The surfaces are least-squares fits, so on the other face S(pcurve(t)) differs from
//! C(t) by the two fits' difference there: `Brep_edge::gap` (io/brep.h) is that distance,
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
#include <quadpart/io/brep.h>
#include <quadpart/layout/layout_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace quadpart {

using Partition_brep = Brep;  //!< the B-rep of io/brep.h, `trimmed`
using Partition_brep_edge = Brep_edge;

namespace internal {

//! The exact 3D curve S(pcurve(t)) of an axis-parallel pcurve on the clamped surface `s`.
inline Bspline_curve iso_polyline_curve(const Bspline_surface& s, const std::vector<Parameter_point>& p,
                                        const std::vector<double>& t) {
  std::vector<double> out_knots;
  std::vector<Vec3> out_ctrl;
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
    const Bspline_curve piece =
        snapped_piece(Bspline_curve(along_u ? s.knots_u() : s.knots_v(), std::move(ctrl)), std::min(x0, x1), std::max(x0, x1));
    const std::vector<double>& pk = piece.knots();
    std::vector<Vec3> pc = piece.control_points();
    const double lo = std::min(x0, x1), hi = std::max(x0, x1), t0 = t[a];
    std::vector<double> knots(pk.size());
    for (std::size_t k = 0; k < knots.size(); ++k) knots[k] = t0 + (pk[k] - lo);
    if (x0 > x1) {
      std::reverse(pc.begin(), pc.end());
      for (std::size_t k = 0; k < knots.size(); ++k) knots[k] = t0 + (hi - pk[pk.size() - 1 - k]);
    }
    knots.front() = knots[1] = knots[2] = knots[3] = t[a];  // exactly the pcurve's knots at the run's ends
    for (std::size_t k = knots.size() - 4; k < knots.size(); ++k) knots[k] = t[b];
    if (out_ctrl.empty()) {
      out_knots.assign(knots.begin(), knots.end() - 1);
      out_ctrl = pc;
    } else {  // C0 join: one shared control point, the knot t[a] three times
      out_knots.insert(out_knots.end(), knots.begin() + 4, knots.end() - 1);
      out_ctrl.insert(out_ctrl.end(), pc.begin() + 1, pc.end());
    }
    a = b;
  }
  out_knots.push_back(t.back());
  return Bspline_curve(std::move(out_knots), std::move(out_ctrl));
}

} // namespace internal

//! The B-rep of `fitted = fit_bimonotone_partitions(m, layout, …)` (see the file comment);
//! `samples` ≥ 1 gap samples per mesh edge (32: with the tolerance fit's finer knots, 8 missed the largest
//! gap by 3 % on 3holes, against what OpenCASCADE measures). Deterministic: ids follow the layout graph's
//! nodes and chains, faces the partitions, shells the components.
//! \throws Invalid_parameter when the counts differ, a chain has the same partition on
//!         both sides, or a chain's vertex is not on its partition's trimming curve
inline Partition_brep make_partition_brep(const Quad_mesh& m, const Bimonotone_layout& layout, const Partition_surfaces& fitted,
                                          int samples = 32) {
  const Quad_topology& t = m.topology;
  const std::size_t np = layout.patches.size();
  if (fitted.surfaces.size() != np || fitted.trims.size() != np)
    throw Invalid_parameter("make_partition_brep: " + std::to_string(np) + " partitions but " +
                            std::to_string(fitted.surfaces.size()) + " surfaces and " + std::to_string(fitted.trims.size()) +
                            " trimming curves");
  if (samples < 1) throw Invalid_parameter("make_partition_brep: samples must be >= 1");
  const Layout_graph g = compute_layout_graph(t, layout);
  Partition_brep brep;
  brep.trimmed = true;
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
  }
  internal::place_brep_vertices(brep, g.num_nodes());
  brep.vertex_mesh_vertex = g.node_vertex;
  internal::measure_brep_gaps(brep, samples);

  // Faces: each partition's boundary loop as one oriented edge per chain, from a node.
  brep.faces.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    const std::vector<index_t> loop = internal::partition_boundary_loop(m, layout, p);
    std::size_t first = 0;
    while (first < loop.size() && g.vertex_node[t.origin(loop[first])] == null_index) ++first;
    if (first == loop.size())
      throw Invalid_parameter("make_partition_brep: the boundary of partition " + std::to_string(p) + " has no node");
    Brep_face& f = brep.faces[p];
    for (std::size_t k = 0; k < loop.size();) {
      const index_t h = loop[(first + k) % loop.size()];
      const index_t c = g.edge_chain[t.edge(h)];
      const Layout_chain& ch = g.chains[c];
      const bool forward = ch.halfedges.front() == h;
      if (!forward && t.twin(h) != ch.halfedges.back())
        throw Invalid_parameter("make_partition_brep: the boundary of partition " + std::to_string(p) +
                                " enters chain " + std::to_string(c) + " in its middle");
      f.loop.push_back({c, forward, forward ? 0 : 1});  // forward: the partition is on the chain's left
      k += ch.halfedges.size();
    }
  }
  std::vector<index_t> component(np);
  for (std::size_t p = 0; p < np; ++p) component[p] = layout.patches[p].component;
  internal::make_brep_shells(brep, m, component);
  return brep;
}

} // namespace quadpart

#endif
