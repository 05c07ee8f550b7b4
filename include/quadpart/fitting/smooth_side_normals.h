//! \file fitting/smooth_side_normals.h
//! `smooth_side_normals`: the target normals of tangent continuity (G1, key `g1`; issue
//! "Watertight CAD", item 4) along the patch sides that lie on smooth layout boundaries,
//! those whose mesh dihedral angle θ is at most the feature angle (the split of
//! `fit.continuity`, fitting/patch_continuity.h). The thesis fits every patch on its own
//! (4.2.3) and leaves the surfaces' continuity to the shared data; here the least squares
//! of the patches (3.7, 4.2.3) are told which tangent plane to meet along such a side,
//! the same plane on both sides, so that their normals agree there
//! (fitting/internal/cross_tangent_constraints.h).
//!
//! An edge's normal is the normalised sum of the unit normals of its two faces, one in
//! each patch; a side's grid point gets the normalised sum of the normals of the side's
//! edges at it. Both patches along a boundary see the same edges, hence the same field.
//! A grid point gets the zero vector (no target) when a side edge at it is a mesh boundary
//! edge, lies above the feature angle, or has a face without a normal.
#ifndef QUADPART_FITTING_SMOOTH_SIDE_NORMALS_H
#define QUADPART_FITTING_SMOOTH_SIDE_NORMALS_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/boundary_lines.h>
#include <quadpart/fitting/point_grid.h>
#include <quadpart/fitting/shared_sides.h>
#include <quadpart/geometry/face_normals.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace quadpart {

//! Per patch, per `Side`: the side's field (one normal per grid point of the side, in
//! increasing parameter, `Approximation_options::cross_tangent_normals`), empty when no
//! grid point of the side has a target. `theta`: θ(e) in degrees per mesh edge
//! (geometry/dihedral_angles.h); `feature_angle`: degrees, edges above it are features.
//! \throws Invalid_parameter when `theta` does not have one angle per edge
inline std::vector<std::array<std::vector<Vec3>, 4>> smooth_side_normals(const Quad_mesh& m,
                                                                        const std::vector<Patch_grid>& grids,
                                                                        const std::vector<double>& theta,
                                                                        double feature_angle) {
  const Quad_topology& t = m.topology;
  if (theta.size() != static_cast<std::size_t>(t.num_edges()))
    throw Invalid_parameter("smooth_side_normals: " + std::to_string(theta.size()) + " dihedral angles for " +
                            std::to_string(t.num_edges()) + " edges");
  const std::vector<Vec3> face_n = face_normals(m);
  std::vector<std::array<std::vector<Vec3>, 4>> out(grids.size());
  for (std::size_t p = 0; p < grids.size(); ++p)
    for (int s = 0; s < 4; ++s) {
      const std::vector<index_t> sv = side_vertices(grids[p], static_cast<Side>(s));
      const int L = static_cast<int>(sv.size()) - 1;
      // Edge normals; the zero vector marks an edge without a target.
      std::vector<Vec3> en(static_cast<std::size_t>(std::max(L, 0)));
      bool any = false;
      for (int i = 0; i < L; ++i) {
        const index_t h = internal::halfedge_between(t, sv[i], sv[i + 1]);
        if (h == null_index) continue;
        const index_t e = t.edge(h);
        if (t.is_boundary_edge(e) || !(theta[e] <= feature_angle)) continue;
        const Vec3 a = face_n[t.face(h)], b = face_n[t.face(t.twin(h))];
        if (norm(a) == 0 || norm(b) == 0) continue;
        const Vec3 sum = a + b;
        const double l = norm(sum);
        if (l > 0) en[i] = (1.0 / l) * sum, any = true;
      }
      if (!any) continue;
      std::vector<Vec3>& field = out[p][s];
      field.assign(static_cast<std::size_t>(L) + 1, Vec3());
      for (int i = 0; i <= L; ++i) {
        const bool left = i > 0, right = i < L;
        if ((left && norm(en[i - 1]) == 0) || (right && norm(en[i]) == 0)) continue;
        Vec3 sum;
        if (left) sum += en[i - 1];
        if (right) sum += en[i];
        const double l = norm(sum);
        if (l > 0) field[i] = (1.0 / l) * sum;
      }
    }
  return out;
}

} // namespace quadpart

#endif
