//! \file fitting/fit_bspline_patches.h
//! One B-spline surface per structured patch of a layout (thesis 4.2.3, "B-spline
//! Surface Fitting"): interpolation by two-stage curve blending (the thesis' method,
//! the default) or least-squares approximation with a reduced control grid.
#ifndef QUADPART_FITTING_FIT_BSPLINE_PATCHES_H
#define QUADPART_FITTING_FIT_BSPLINE_PATCHES_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/fitting/point_grid.h>
#include <quadpart/layout/patch_layout.h>

#include <string>
#include <vector>

namespace quadpart {

enum class Fit_method { interpolate, approximate };

struct Fit_options {
  Fit_method method = Fit_method::interpolate;
  Interpolation_options interpolation;   //!< free ends by default (thesis 4.2.3)
  Approximation_options approximation;   //!< `control_ratio` 0.25 by default
};

//! The surfaces, the grids they were fitted to (patch p ↔ surfaces[p]) and, when
//! computed, their deviation from the mesh.
struct Patch_surfaces {
  std::vector<Patch_grid> grids;
  std::vector<Bspline_surface> surfaces;
};

//! Fits every patch of `layout`. \throws Invalid_input when a patch is not a
//! structured grid (an invalid layout is never fitted silently).
inline Patch_surfaces fit_bspline_patches(const Quad_mesh& m, const Patch_layout& layout, const Fit_options& options = {}) {
  Patch_surfaces out;
  out.grids.reserve(layout.patches.size());
  out.surfaces.reserve(layout.patches.size());
  for (std::size_t p = 0; p < layout.patches.size(); ++p) {
    const Patch& patch = layout.patches[p];
    if (!patch.structured)
      throw Invalid_input("patch " + std::to_string(p) + " is not a structured grid and cannot be fitted");
    Patch_grid g;
    g.a = patch.a;
    g.b = patch.b;
    g.vertices = patch.vertices;
    Point_grid data = gather_points(m, g);
    out.surfaces.push_back(options.method == Fit_method::interpolate ? interpolate_patch(data, options.interpolation)
                                                                     : approximate_patch(data, options.approximation));
    out.grids.push_back(std::move(g));
  }
  return out;
}

} // namespace quadpart

#endif
