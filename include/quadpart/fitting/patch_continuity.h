//! \file fitting/patch_continuity.h
//! Continuity of fitted surfaces across the patch layout (issue "B-spline surfaces",
//! item 3): along every mesh edge that separates two patches, T-junction sides
//! included, the G0 gap |S_P − S_Q| and the G1 angle defect between the two unit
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
  //! points; the rest of `shared_edges` lie on sides with a T-junction.
  Deviation_statistics whole_side_g0, whole_side_g1_deg;
  std::size_t whole_side_edges = 0;
};

//! \pre `surfaces[p]` was fitted to `grids[p]`, the grid of `layout.patches[p]`.
inline Patch_continuity measure_patch_continuity(const Quad_mesh& m, const Patch_layout& layout,
                                                 const std::vector<Patch_grid>& grids,
                                                 const std::vector<Bspline_surface>& surfaces) {
  const Quad_topology& t = m.topology;
  if (grids.size() != layout.patches.size() || surfaces.size() != grids.size())
    throw Invalid_parameter("measure_patch_continuity: one grid and one surface per patch are needed");
  // Huge or tiny coordinates: gaps on the mesh scaled by a power of two, scaled back.
  const double scale = safe_scale(m.points);
  if (scale != 1) {
    Patch_continuity c = measure_patch_continuity(internal::scaled_mesh(m, scale), layout, grids,
                                                  internal::scaled_surfaces(surfaces, scale));
    internal::unscale(c.g0, scale);
    internal::unscale(c.whole_side_g0, scale);
    return c;
  }
  // Grid coordinates of every vertex in every patch that holds it.
  std::vector<std::unordered_map<index_t, std::pair<int, int>>> where(grids.size());
  for (std::size_t p = 0; p < grids.size(); ++p)
    for (int j = 0; j <= grids[p].b; ++j)
      for (int i = 0; i <= grids[p].a; ++i) where[p][grids[p].vertex(i, j)] = {i, j};
  const std::vector<Vec3> face_n = face_normals(m);
  std::set<std::tuple<index_t, int, index_t, int>> whole;
  for (const Shared_side& sh : find_shared_sides(grids)) {
    whole.emplace(sh.patch[0], static_cast<int>(sh.side[0]), sh.patch[1], static_cast<int>(sh.side[1]));
    whole.emplace(sh.patch[1], static_cast<int>(sh.side[1]), sh.patch[0], static_cast<int>(sh.side[0]));
  }
  // The side of patch p that holds both grid points (−1 when none does).
  auto side_of = [&](std::size_t p, std::pair<int, int> x, std::pair<int, int> y) {
    if (x.first == 0 && y.first == 0) return static_cast<int>(Side::u_min);
    if (x.first == grids[p].a && y.first == grids[p].a) return static_cast<int>(Side::u_max);
    if (x.second == 0 && y.second == 0) return static_cast<int>(Side::v_min);
    if (x.second == grids[p].b && y.second == grids[p].b) return static_cast<int>(Side::v_max);
    return -1;
  };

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
      auto ia = where[P[s]].find(v0), ib = where[P[s]].find(v1);
      if (ia == where[P[s]].end() || ib == where[P[s]].end()) { ok = false; break; }
      a[s] = ia->second;
      b[s] = ib->second;
    }
    if (!ok) continue;
    ++c.shared_edges;
    const bool on_whole_side = whole.count(std::make_tuple(P[0], side_of(P[0], a[0], b[0]), P[1], side_of(P[1], a[1], b[1]))) > 0;
    c.whole_side_edges += on_whole_side;
    for (int k = 0; k <= 4; ++k) {
      const double w = k / 4.0;
      Vec3 S[2], N[2];
      for (int s = 0; s < 2; ++s) {
        const Bspline_surface& srf = surfaces[P[s]];
        const Patch_grid& g = grids[P[s]];
        const double i = (1 - w) * a[s].first + w * b[s].first, j = (1 - w) * a[s].second + w * b[s].second;
        Surface_derivatives d = srf.derivatives(i * srf.u_max() / g.a, j * srf.v_max() / g.b);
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
    }
  }
  return c;
}

} // namespace quadpart

#endif
