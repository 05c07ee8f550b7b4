//! \file fitting/patch_continuity.h
//! Continuity of fitted surfaces across a layout, quad patches or bi-monotone partitions
//! (issue "B-spline surfaces", item 3): along every mesh edge that separates two regions,
//! T-junction sides included, the G0 gap |S_P − S_Q| and the G1 angle defect between the two unit
//! normals, sampled at 5 points of each edge. Normals are oriented like the mesh face
//! on their side (a patch's grid frame may run either way), so the G1 defect is the
//! unsigned angle between the surfaces' front sides: large where a feature curve lies
//! on the boundary, as it should.
#ifndef QUADPART_FITTING_PATCH_CONTINUITY_H
#define QUADPART_FITTING_PATCH_CONTINUITY_H

#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/point_grid.h>
#include <quadpart/fitting/shared_sides.h>
#include <quadpart/geometry/face_normals.h>
#include <quadpart/layout/patch_layout.h>

#include <cmath>
#include <set>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace quadpart {

struct Patch_continuity {
  Deviation_statistics g0;      //!< gap between the two surfaces (mesh units)
  Deviation_statistics g1_deg;  //!< angle between their oriented normals, degrees
  std::size_t shared_edges = 0; //!< mesh edges between two patches
  //! The same, restricted to the edges of sides that the two patches share whole
  //! (`find_shared_sides`), where least-squares patches share their boundary control
  //! points; the rest of `shared_edges` lie on sides with a T-junction. Quad patches only.
  Deviation_statistics whole_side_g0, whole_side_g1_deg;
  std::size_t whole_side_edges = 0;
  //! The same, split by the mesh's dihedral angle θ(e) at the edge (issue "Watertight
  //! CAD", item 4): `feature` above the feature angle, `smooth` at or below it, where the
  //! surfaces should meet with G1. Filled when θ is given.
  Deviation_statistics feature_g0, feature_g1_deg, smooth_g0, smooth_g1_deg;
  std::size_t feature_edges = 0, smooth_edges = 0;
};

//! How edges are told apart as feature or smooth boundaries: θ(e) in degrees per edge
//! (geometry/dihedral_angles.h) and the angle above which an edge is a feature
//! (report.json's `feature_angle`, `Feature_coverage_options::angle`).
struct Continuity_features {
  const std::vector<double>* theta = nullptr;  //!< none: no split
  double angle = 0.0;
};

namespace internal {

//! Where each vertex of each region lies on that region's grid, and the grid's extent.
struct Region_grid_points {
  std::vector<std::unordered_map<index_t, std::pair<int, int>>> where;
  std::vector<std::pair<int, int>> extent;  //!< (a, b): the surface spans [0, u_max] × [0, v_max] over [0, a] × [0, b]
};

//! G0/G1 along every mesh edge between two regions, sampled at 5 points of the edge,
//! surface p evaluated at (i u_max / a, j v_max / b) for grid point (i, j);
//! `whole(P0, a0, b0, P1, a1, b1)` tells whether the edge lies on a side shared whole.
template <class Whole>
Patch_continuity measure_region_continuity(const Quad_mesh& m, const Patch_layout& layout, const Region_grid_points& g,
                                           const std::vector<Bspline_surface>& surfaces, Whole whole,
                                           const Continuity_features& features) {
  const Quad_topology& t = m.topology;
  const std::vector<Vec3> face_n = face_normals(m);
  Patch_continuity c;
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (t.is_boundary_edge(e) || !layout.edge_is_patch_boundary[e]) continue;
    const index_t h = t.edge_halfedge(e);
    const index_t f[2] = {t.face(h), t.face(t.twin(h))};
    const index_t P[2] = {layout.face_patch[f[0]], layout.face_patch[f[1]]};
    if (P[0] == P[1]) continue;  // flagged but inside one patch: no layout to measure
    const index_t v0 = t.origin(h), v1 = t.target(h);
    std::pair<int, int> a[2], b[2];
    bool ok = true;
    for (int s = 0; s < 2; ++s) {
      auto ia = g.where[P[s]].find(v0), ib = g.where[P[s]].find(v1);
      if (ia == g.where[P[s]].end() || ib == g.where[P[s]].end()) { ok = false; break; }
      a[s] = ia->second;
      b[s] = ib->second;
    }
    if (!ok) continue;
    ++c.shared_edges;
    const bool on_whole_side = whole(P[0], a[0], b[0], P[1], a[1], b[1]);
    c.whole_side_edges += on_whole_side;
    const bool split = features.theta != nullptr, feature = split && (*features.theta)[e] > features.angle;
    if (split) ++(feature ? c.feature_edges : c.smooth_edges);
    for (int k = 0; k <= 4; ++k) {
      const double w = k / 4.0;
      Vec3 S[2], N[2];
      for (int s = 0; s < 2; ++s) {
        const Bspline_surface& srf = surfaces[P[s]];
        const std::pair<int, int>& ext = g.extent[P[s]];
        const double i = (1 - w) * a[s].first + w * b[s].first, j = (1 - w) * a[s].second + w * b[s].second;
        Surface_derivatives d = srf.derivatives(i * srf.u_max() / ext.first, j * srf.v_max() / ext.second);
        S[s] = d.S;
        N[s] = cross(d.Su, d.Sv);
        const double l = norm(N[s]);
        if (l > 0) N[s] *= 1.0 / l;
        if (dot(N[s], face_n[f[s]]) < 0) N[s] = -N[s];
      }
      const double gap = norm(S[0] - S[1]), angle = std::atan2(norm(cross(N[0], N[1])), dot(N[0], N[1])) * 180.0 / M_PI;
      c.g0.add(gap);
      c.g1_deg.add(angle);
      if (on_whole_side) {
        c.whole_side_g0.add(gap);
        c.whole_side_g1_deg.add(angle);
      }
      if (split) {
        (feature ? c.feature_g0 : c.smooth_g0).add(gap);
        (feature ? c.feature_g1_deg : c.smooth_g1_deg).add(angle);
      }
    }
  }
  return c;
}

inline void unscale(Patch_continuity& c, double scale) {
  unscale(c.g0, scale);
  unscale(c.whole_side_g0, scale);
  unscale(c.feature_g0, scale);
  unscale(c.smooth_g0, scale);
}

} // namespace internal

//! G0/G1 across the boundaries of a quad-patch layout.
//! \pre `surfaces[p]` was fitted to `grids[p]`, the grid of `layout.patches[p]`.
inline Patch_continuity measure_patch_continuity(const Quad_mesh& m, const Patch_layout& layout,
                                                 const std::vector<Patch_grid>& grids,
                                                 const std::vector<Bspline_surface>& surfaces,
                                                 const Continuity_features& features = {}) {
  if (grids.size() != layout.patches.size() || surfaces.size() != grids.size())
    throw Invalid_parameter("measure_patch_continuity: one grid and one surface per patch are needed");
  // Huge or tiny coordinates: gaps on the mesh scaled by a power of two, scaled back.
  const double scale = safe_scale(m.points);
  if (scale != 1) {
    Patch_continuity c = measure_patch_continuity(internal::scaled_mesh(m, scale), layout, grids,
                                                  internal::scaled_surfaces(surfaces, scale), features);
    internal::unscale(c, scale);
    return c;
  }
  // Grid coordinates of every vertex in every patch that holds it.
  internal::Region_grid_points g;
  g.where.resize(grids.size());
  for (std::size_t p = 0; p < grids.size(); ++p) {
    g.extent.emplace_back(grids[p].a, grids[p].b);
    for (int j = 0; j <= grids[p].b; ++j)
      for (int i = 0; i <= grids[p].a; ++i) g.where[p][grids[p].vertex(i, j)] = {i, j};
  }
  std::set<std::tuple<index_t, int, index_t, int>> whole;
  for (const Shared_side& sh : find_shared_sides(grids)) {
    whole.emplace(sh.patch[0], static_cast<int>(sh.side[0]), sh.patch[1], static_cast<int>(sh.side[1]));
    whole.emplace(sh.patch[1], static_cast<int>(sh.side[1]), sh.patch[0], static_cast<int>(sh.side[0]));
  }
  // The side of patch p that holds both grid points (−1 when none does).
  auto side_of = [&](index_t p, std::pair<int, int> x, std::pair<int, int> y) {
    if (x.first == 0 && y.first == 0) return static_cast<int>(Side::u_min);
    if (x.first == grids[p].a && y.first == grids[p].a) return static_cast<int>(Side::u_max);
    if (x.second == 0 && y.second == 0) return static_cast<int>(Side::v_min);
    if (x.second == grids[p].b && y.second == grids[p].b) return static_cast<int>(Side::v_max);
    return -1;
  };
  return internal::measure_region_continuity(
      m, layout, g, surfaces,
      [&](index_t p0, std::pair<int, int> a0, std::pair<int, int> b0, index_t p1, std::pair<int, int> a1,
          std::pair<int, int> b1) {
        return whole.count(std::make_tuple(p0, side_of(p0, a0, b0), p1, side_of(p1, a1, b1))) > 0;
      },
      features);
}

//! G0/G1 across the boundaries of a bi-monotone layout (`Layout_kind::bimonotone_partitions`)
//! whose partition p was fitted as `surfaces[p]` over its grid rectangle [0, a] × [0, b]
//! (fitting/fit_bimonotone_partitions.h). `whole_side_*` stay empty.
inline Patch_continuity measure_partition_continuity(const Quad_mesh& m, const Patch_layout& layout,
                                                     const std::vector<Bspline_surface>& surfaces,
                                                     const Continuity_features& features = {}) {
  const Quad_topology& t = m.topology;
  if (surfaces.size() != layout.patches.size())
    throw Invalid_parameter("measure_partition_continuity: one surface per partition is needed");
  if (layout.face_i.size() != static_cast<std::size_t>(t.num_faces()))
    throw Invalid_parameter("measure_partition_continuity: the layout has no grid cells for this mesh");
  const double scale = safe_scale(m.points);
  if (scale != 1) {
    Patch_continuity c = measure_partition_continuity(internal::scaled_mesh(m, scale), layout,
                                                      internal::scaled_surfaces(surfaces, scale), features);
    internal::unscale(c, scale);
    return c;
  }
  static constexpr int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
  internal::Region_grid_points g;
  g.where.resize(layout.patches.size());
  for (std::size_t p = 0; p < layout.patches.size(); ++p) {
    const Patch& P = layout.patches[p];
    g.extent.emplace_back(P.a, P.b);
    for (index_t f : P.faces) {
      if (layout.face_i[f] == null_index) continue;
      for (int k = 0; k < 4; ++k)
        g.where[p][t.face_vertex(f, (layout.face_frame[f] + k) % 4)] = {static_cast<int>(layout.face_i[f]) + ci[k],
                                                                         static_cast<int>(layout.face_j[f]) + cj[k]};
    }
  }
  return internal::measure_region_continuity(
      m, layout, g, surfaces,
      [](index_t, std::pair<int, int>, std::pair<int, int>, index_t, std::pair<int, int>, std::pair<int, int>) {
        return false;
      },
      features);
}

} // namespace quadpart

#endif
