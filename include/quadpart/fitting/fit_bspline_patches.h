//! \file fitting/fit_bspline_patches.h
//! One B-spline surface per structured patch of a layout (thesis 4.2.3, "B-spline
//! Surface Fitting"): interpolation by two-stage curve blending (the thesis' method,
//! the default) or least-squares approximation with a reduced control grid, whose
//! patches share the boundary control points of every side they share whole (G0).
#ifndef QUADPART_FITTING_FIT_BSPLINE_PATCHES_H
#define QUADPART_FITTING_FIT_BSPLINE_PATCHES_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/boundary_lines.h>
#include <quadpart/fitting/fit_boundary_curves.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/fitting/point_grid.h>
#include <quadpart/fitting/shared_sides.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/progress.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace quadpart {

//! How the boundary curves of neighbouring patches are made to agree.
enum class Fit_boundaries {
  //! Each boundary line fitted once as a curve and split at the patch corners on it
  //! (fitting/fit_boundary_curves.h); every surface fitted with its four boundary
  //! curves fixed, so neighbours share their boundary curves, T-junction sides included.
  shared,
  //! Every patch fitted on its own (`share_boundaries` still applies to least squares).
  independent
};

struct Fit_options {
  Fit_method method = Fit_method::interpolate;
  //! Key `fit_boundaries`.
  Fit_boundaries boundaries = Fit_boundaries::shared;
  Interpolation_options interpolation;   //!< free ends by default (thesis 4.2.3)
  Approximation_options approximation;   //!< `control_ratio` and the other least-squares options
  //! `approximate` only: two patches that share a whole side (`find_shared_sides`: no
  //! T-junction on it) share its boundary control points, so they meet exactly (G0).
  //! Each such side is fitted once as a least-squares clamped cubic through its two
  //! corner vertices (`internal::approximate_boundary_curve`), then every patch is fitted
  //! with those curves as `fixed_boundary`; corners shared by several patches are the
  //! corner vertex itself, so they coincide too. Sides on the mesh boundary or with a
  //! T-junction stay free (their G0 gap is measured by `measure_patch_continuity`).
  //! Needs `Knot_form::clamped` and, along a shared side, the same control count on both
  //! patches: `control_ratio` guarantees it (the count depends on the side's edge count),
  //! explicit `control_points_u`/`_v` may not. Interpolating patches already meet at the
  //! shared data points (two-stage blending makes a boundary curve depend on its side's
  //! data only), so the flag does not apply to them.
  bool share_boundaries = true;
  //! `shared` only: knots of the two opposite boundary curves of a least-squares patch
  //! closer than this (relative to the side's parameter length) are merged into one.
  double knot_merge_tolerance = 1e-12;
  //! `shared` only: boundary lines continue through a node only where the mesh edges
  //! turn by less than this (degrees; fitting/boundary_lines.h), else the curves meet
  //! there with a C0 joint.
  double line_turn_angle = 25;
  //! Called after every fitted patch (stage "fitting"; `done` of `total` patches).
  Progress_callback progress;
};

//! The surfaces, the grids they were fitted to (patch p ↔ surfaces[p]) and the sides
//! that pairs of patches share whole.
struct Patch_surfaces {
  std::vector<Patch_grid> grids;
  std::vector<Bspline_surface> surfaces;
  std::vector<Shared_side> shared_sides;
  //! `Fit_boundaries::shared`: the lines and their curves (the sides of every patch as
  //! pieces of them); empty otherwise.
  Boundary_lines lines;
  Boundary_curves boundary_curves;
};

namespace internal {
inline void report_fitted(const Fit_options& o, std::size_t done, std::size_t total) {
  if (!o.progress) return;
  Progress_event e;
  e.stage = "fitting";
  e.done = done;
  e.total = total;
  e.detail = std::to_string(done) + " of " + std::to_string(total) + " patches";
  o.progress(e);
}
//! `Fit_boundaries::shared`: boundary curves first, then every surface with them fixed.
inline void fit_with_shared_boundaries(const Quad_mesh& m, const Patch_layout& layout, const Fit_options& options,
                                       const std::vector<Point_grid>& data, Patch_surfaces& out) {
  const Approximation_options& ao = options.approximation;
  if (options.method == Fit_method::approximate && ao.knot_form != Knot_form::clamped)
    throw Invalid_parameter("fit_bspline_patches: fit_boundaries=shared needs Knot_form::clamped approximation");
  out.lines = compute_boundary_lines(m, layout, out.grids, options.line_turn_angle);
  Boundary_curve_options bo;
  bo.method = options.method;
  bo.end_condition = options.interpolation.end_condition;
  bo.control_ratio = ao.control_ratio;
  bo.min_control_points = ao.min_control_points;
  bo.smoothing = ao.smoothing;
  out.boundary_curves = fit_boundary_curves(m, out.lines, out.grids, bo);
  for (std::size_t p = 0; p < data.size(); ++p) {
    std::array<Bspline_curve, 4> b = out.boundary_curves.sides[p];
    if (options.method == Fit_method::interpolate) {
      out.surfaces.push_back(interpolate_patch(data[p], b, options.interpolation));
    } else {
      // Opposite sides get one knot vector, the union of theirs; it is the surface's.
      make_compatible(b[2], b[3], options.knot_merge_tolerance * data[p].m);
      make_compatible(b[0], b[1], options.knot_merge_tolerance * data[p].n);
      Approximation_options po = ao;
      po.control_points_u = po.control_points_v = 0;
      po.knots_u = b[2].knots();
      po.knots_v = b[0].knots();
      for (int s = 0; s < 4; ++s) po.fixed_boundary[s] = b[s].control_points();
      out.surfaces.push_back(approximate_patch(data[p], po));
    }
    report_fitted(options, out.surfaces.size(), data.size());
  }
}

} // namespace internal

//! Fits every patch of `layout`.
//! \throws Invalid_input when a patch is not a structured grid (an invalid layout is
//!         never fitted silently)
//! \throws Invalid_parameter when `approximation.fixed_boundary` is set (boundaries are
//!         per patch), or with `share_boundaries` when the knot form is not clamped or two
//!         patches choose different control counts along a shared side
inline Patch_surfaces fit_bspline_patches(const Quad_mesh& m, const Patch_layout& layout, const Fit_options& options = {}) {
  const Approximation_options& ao = options.approximation;
  for (const auto& f : ao.fixed_boundary)
    if (f) throw Invalid_parameter("fit_bspline_patches: approximation.fixed_boundary is per patch and cannot be set for a layout");
  // Huge or tiny coordinates: fitted to the mesh scaled by a power of two, scaled back.
  const double scale = safe_scale(m.points);
  if (scale != 1) {
    Patch_surfaces r = fit_bspline_patches(internal::scaled_mesh(m, scale), layout, options);
    internal::unscale_surfaces(r.surfaces, scale, "fit_bspline_patches");
    for (auto& sides : r.boundary_curves.sides)
      for (Bspline_curve& c : sides)
        for (Vec3& q : c.control_points()) q = internal::unscale(q, scale);
    for (Bspline_curve& c : r.boundary_curves.lines)
      for (Vec3& q : c.control_points()) q = internal::unscale(q, scale);
    return r;
  }
  Patch_surfaces out;
  out.grids.reserve(layout.patches.size());
  out.surfaces.reserve(layout.patches.size());
  std::vector<Point_grid> data;
  data.reserve(layout.patches.size());
  for (std::size_t p = 0; p < layout.patches.size(); ++p) {
    const Patch& patch = layout.patches[p];
    if (!patch.structured)
      throw Invalid_input("patch " + std::to_string(p) + " is not a structured grid and cannot be fitted");
    Patch_grid g;
    g.a = patch.a;
    g.b = patch.b;
    g.vertices = patch.vertices;
    data.push_back(gather_points(m, g));
    out.grids.push_back(std::move(g));
  }
  out.shared_sides = find_shared_sides(out.grids);
  if (options.boundaries == Fit_boundaries::shared) {
    internal::fit_with_shared_boundaries(m, layout, options, data, out);
    return out;
  }
  if (options.method == Fit_method::interpolate) {
    for (const Point_grid& d : data) {
      out.surfaces.push_back(interpolate_patch(d, options.interpolation));
      internal::report_fitted(options, out.surfaces.size(), data.size());
    }
    return out;
  }
  std::vector<Approximation_options> per_patch(data.size(), ao);
  if (options.share_boundaries && !out.shared_sides.empty()) {
    if (ao.knot_form != Knot_form::clamped)
      throw Invalid_parameter("fit_bspline_patches: share_boundaries needs Knot_form::clamped approximation");
    auto count_along = [&](index_t p, Side side) {
      const auto c = internal::control_grid_size(data[p].m, data[p].n, ao);
      return side == Side::u_min || side == Side::u_max ? c.second : c.first;
    };
    for (const Shared_side& sh : out.shared_sides) {
      const int c0 = count_along(sh.patch[0], sh.side[0]), c1 = count_along(sh.patch[1], sh.side[1]);
      if (c0 != c1)
        throw Invalid_parameter("fit_bspline_patches: patches " + std::to_string(sh.patch[0]) + " and " +
                                std::to_string(sh.patch[1]) + " share a whole side but choose " + std::to_string(c0) +
                                " and " + std::to_string(c1) +
                                " control points along it (use control_ratio, or share_boundaries = false)");
      // The side's data points, from the first patch, in its increasing parameter.
      std::vector<Vec3> pts;
      for (index_t v : side_vertices(out.grids[sh.patch[0]], sh.side[0])) pts.push_back(m.points[v]);
      std::vector<Vec3> curve = internal::approximate_boundary_curve(pts, c0, ao.smoothing);
      per_patch[sh.patch[0]].fixed_boundary[static_cast<int>(sh.side[0])] = curve;
      if (sh.reversed) std::reverse(curve.begin(), curve.end());
      per_patch[sh.patch[1]].fixed_boundary[static_cast<int>(sh.side[1])] = std::move(curve);
    }
  }
  for (std::size_t p = 0; p < data.size(); ++p) {
    out.surfaces.push_back(approximate_patch(data[p], per_patch[p]));
    internal::report_fitted(options, out.surfaces.size(), data.size());
  }
  return out;
}

} // namespace quadpart

#endif
