//! \file fitting/internal/scaled_geometry.h
//! Fitting and distances on a mesh whose coordinates are scaled into the safe range of
//! mesh/safe_scale.h (a power of two, exact), with results scaled back to the
//! input's units. Only used when the mesh's coordinates are huge or tiny.
#ifndef QUADPART_FITTING_INTERNAL_SCALED_GEOMETRY_H
#define QUADPART_FITTING_INTERNAL_SCALED_GEOMETRY_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/safe_scale.h>

#include <cmath>
#include <string>
#include <vector>

namespace quadpart {
namespace internal {

//! x / s for the power of two s, exactly while the result is a normal double (s may be
//! a subnormal power of two, whose reciprocal overflows).
inline double unscale(double x, double s) { return std::ldexp(x, -std::ilogb(s)); }
inline Vec3 unscale(const Vec3& p, double s) { return {unscale(p.x, s), unscale(p.y, s), unscale(p.z, s)}; }

inline Quad_mesh scaled_mesh(const Quad_mesh& m, double s) {
  Quad_mesh out{m.topology, m.points};
  for (Vec3& p : out.points) p *= s;
  return out;
}

inline std::vector<Bspline_surface> scaled_surfaces(std::vector<Bspline_surface> surfaces, double s) {
  for (Bspline_surface& b : surfaces)
    for (int l = 0; l < b.num_control_points_v(); ++l)
      for (int k = 0; k < b.num_control_points_u(); ++k) b.control_point(k, l) *= s;
  return surfaces;
}

//! Control points back in the input's units.
//! \throws Invalid_input naming `who` when one lies beyond the largest double (input
//!         coordinates within a few percent of it): such a surface cannot be represented
inline void unscale_surfaces(std::vector<Bspline_surface>& surfaces, double s, const char* who) {
  for (std::size_t p = 0; p < surfaces.size(); ++p) {
    Bspline_surface& b = surfaces[p];
    for (int l = 0; l < b.num_control_points_v(); ++l)
      for (int k = 0; k < b.num_control_points_u(); ++k) {
        Vec3& c = b.control_point(k, l);
        c = unscale(c, s);
        if (!is_finite(c))
          throw Invalid_input(std::string(who) + ": surface " + std::to_string(p) +
                              " has a control point beyond the largest double: the mesh's coordinates are too "
                              "close to it (about 1.8e308) to fit surfaces; scale the mesh down");
      }
  }
}

} // namespace internal
} // namespace quadpart

#endif
