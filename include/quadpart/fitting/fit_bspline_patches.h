//! \file fitting/fit_bspline_patches.h
//! One B-spline surface per structured patch of a layout (thesis 4.2.3, "B-spline
//! Surface Fitting"): interpolation by two-stage curve blending (the thesis' method,
//! the default) or least-squares approximation with a reduced control grid, whose
//! patches share the boundary control points of every side they share whole (G0), and
//! optionally meet with tangent continuity (G1) across smooth layout boundaries (key `g1`;
//! fitting/smooth_side_normals.h, fitting/internal/cross_tangent_constraints.h).
#ifndef QUADPART_FITTING_FIT_BSPLINE_PATCHES_H
#define QUADPART_FITTING_FIT_BSPLINE_PATCHES_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/boundary_lines.h>
#include <quadpart/fitting/fit_boundary_curves.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/fitting/internal/knot_refinement.h>
#include <quadpart/fitting/internal/mesh_samples.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/fitting/point_grid.h>
#include <quadpart/fitting/shared_sides.h>
#include <quadpart/fitting/smooth_side_normals.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/progress.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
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
  //! Key `fit_tolerance`: `approximate` with `Fit_boundaries::shared` only (interpolation
  //! passes through every data point and ignores it). Relative to the bounding-box
  //! diagonal; 0 turns it off (the fixed `control_ratio` fit). Otherwise the fit starts
  //! coarse, every boundary line with knots at the patch corners on it only and every
  //! surface with the knots of its boundary curves only (`control_ratio` is not used), and
  //! refines where the surfaces deviate from the mesh (at its vertices, edge midpoints
  //! and face centres; `internal::fit_to_tolerance`) until every patch meets the tolerance
  //! or has reached its data.
  double tolerance = 1e-3;
  //! Key `g1`: `approximate` with `Fit_boundaries::shared` only. Along every patch side on
  //! a smooth layout boundary (θ at most the feature angle of the `Continuity_features`
  //! given to the fit) the first interior control row is constrained so that the
  //! cross-boundary tangents lie in the plane normal to the mesh's normal there
  //! (fitting/smooth_side_normals.h), with the tolerance fit in every round (inserted knots
  //! move the Greville abscissae, the constraints follow them).
  bool g1 = false;
  //! Called after every fitted patch (stage "fitting"; `done` of `total` patches; with a
  //! tolerance, the first fit of every patch).
  Progress_callback progress;
};

//! What the tolerance-driven fit (`Fit_options::tolerance`) reached.
struct Tolerance_fit {
  bool used = false;      //!< false: no tolerance applied (interpolation, or tolerance 0)
  double asked = 0;       //!< the tolerance, relative to the bounding-box diagonal
  //! max over patches of the largest distance at the samples the deviation takes
  //! (fitting/deviation.h, `subdivision` 2): a vertex's surface point to the vertex, an
  //! edge midpoint's or face centre's surface point to the mesh (taken exactly when above
  //! the tolerance, bounded by a point of the mesh below it); relative to the diagonal. An
  //! upper bound on the deviation's max (`Deviation_report::both`).
  double reached = 0;
  int rounds = 0;         //!< refinement rounds (refits after the first fit)
  int patches_at_data = 0;  //!< patches above the tolerance that reached their data
  //! Per patch: the largest sample distance (relative) as `reached`.
  std::vector<double> patch_deviation;
};

//! What the tangent-continuity constraints (`Fit_options::g1`) did.
struct G1_fit {
  bool used = false;                 //!< `g1` asked (and applied)
  std::size_t sides_constrained = 0; //!< patch sides with at least one constrained control point
  std::size_t control_points = 0;    //!< constrained control points (one equation each; corners count twice)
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
  Tolerance_fit tolerance;
  G1_fit g1;
};

//! `Fit_options::g1` needs `fit=approximate` and `fit_boundaries=shared`.
//! \throws Invalid_parameter naming the key otherwise
inline void check_g1_applies(const Fit_options& options) {
  if (!options.g1) return;
  if (options.method != Fit_method::approximate)
    throw Invalid_parameter("parameter 'g1': tangent continuity is a constraint of the least squares: it needs "
                            "fit=approximate (fit=interpolate passes through every vertex)");
  if (options.boundaries != Fit_boundaries::shared)
    throw Invalid_parameter("parameter 'g1': tangent continuity needs fit_boundaries=shared (both sides of a "
                            "boundary share its curve)");
}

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
//! The least-squares surface of patch p with its boundary curves `b` fixed, `extra_u`,
//! `extra_v` (patch parameters) inserted into the curves along u and along v first; `d`
//! holds `subdivision` data points per grid edge.
inline Bspline_surface approximate_with_boundaries(const Point_grid& d, std::array<Bspline_curve, 4> b,
                                                  const Fit_options& options, const std::vector<double>& extra_u,
                                                  const std::vector<double>& extra_v, int subdivision = 1,
                                                  const std::array<std::vector<Vec3>, 4>* g1 = nullptr) {
  // `d` may be a finer grid than the patch's (`half_grid`: subdivision 2); the
  // tolerance is relative to the patch's parameter length.
  const double tu = options.knot_merge_tolerance * (d.m / subdivision),
               tv = options.knot_merge_tolerance * (d.n / subdivision);
  for (int s : {2, 3}) insert_new_knots(b[s], extra_u, tu);
  for (int s : {0, 1}) insert_new_knots(b[s], extra_v, tv);
  // Opposite sides get one knot vector, the union of theirs; it is the surface's.
  make_compatible(b[2], b[3], tu);
  make_compatible(b[0], b[1], tv);
  Approximation_options po = options.approximation;
  po.control_points_u = po.control_points_v = 0;
  po.knots_u = b[2].knots();
  po.knots_v = b[0].knots();
  for (int s = 0; s < 4; ++s) po.fixed_boundary[s] = b[s].control_points();
  if (g1) po.cross_tangent_normals = *g1;
  return approximate_patch(d, po);
}

//! `Fit_boundaries::shared` with `fit=approximate` and a tolerance T (absolute): the fit
//! starts coarse (each line's curve with knots at its patch corners only, each surface
//! with its boundary curves' knots only) and repeats, until no knot is added:
//! - every line: the spans of its curve that hold a sample farther than T get a knot at
//!   their midpoint; a line refined is refined for every patch on it (the sides are
//!   pieces of the line, so neighbours keep sharing their boundary curves exactly, G0);
//! - every patch: the u and v spans of the surface that hold an interior sample farther
//!   than T get a knot at their midpoint (the patch's own knots; its boundary curves get
//!   them by knot insertion, shape unchanged);
//! then all lines and surfaces are refitted. The samples are those the deviation takes
//! (fitting/deviation.h): vertices, edge midpoints and face centres of the flat mesh
//! (`internal::half_grid`), and they are the least-squares data too (thesis 4.2.3 fits
//! the vertices; the least squares of 3.7 fits the mesh): a smooth surface through the
//! vertices of a crease or of a strongly curved patch still misses the flat facets between
//! them, which is where `fit.max` was (fandisk_pmp: 6.6e-3 of the diagonal at face
//! centres beside a 45° crease inside a patch, with every vertex within 1.3e-3). A face's
//! sample is the point of its triangles nearest to its bilinear centre: fitted to the
//! bilinear centre, the fit ended as far from the mesh as that centre is at non-planar
//! quads (up to 5.1e-3 on botijo_miq, 4.0e-3 on drillhole, next to patch corners and in
//! patches one face wide). A vertex sample is measured to its vertex, the others to the
//! mesh (`internal::sample_distance`).
//! A line's spans of at most half a vertex spacing and a surface's of at most one vertex
//! spacing (two half-grid spacings) are never split (`internal::split_marked_spans`):
//! there a patch has reached its data. (Shorter surface spans leave spans without data,
//! which the ridge of `internal::coons_and_correction` holds near the Coons net.)
//! Sequential and in a fixed order: deterministic.
inline void fit_to_tolerance(const Quad_mesh& m, const Fit_options& options, const std::vector<Point_grid>& data,
                             Boundary_curve_options bo, Patch_surfaces& out,
                             const std::vector<std::array<std::vector<Vec3>, 4>>& g1) {
  const double diagonal = bbox_diagonal(m.points), T = options.tolerance * diagonal;
  const std::size_t np = data.size(), nl = out.lines.lines.size();
  std::vector<std::vector<double>> line_knots(nl), extra_u(np), extra_v(np);
  Tolerance_fit& tf = out.tolerance;
  tf.used = true;
  tf.asked = options.tolerance;
  bo.midpoints = true;
  std::vector<Point_grid> half(np);
  for (std::size_t p = 0; p < np; ++p) half[p] = half_grid(data[p]);
  std::vector<Point_grid> line_points(nl), line_half(nl);  // a line's vertices as a grid of one row
  for (std::size_t l = 0; l < nl; ++l) {
    line_points[l].m = out.lines.lines[l].edges();
    for (index_t v : out.lines.lines[l].vertices) line_points[l].points.push_back(m.points[v]);
    line_half[l].m = 2 * line_points[l].m;
    line_half[l].points = with_midpoints(line_points[l].points);
  }
  const Mesh_distance to_mesh(m, Quad_split::both_diagonals);
  const int max_rounds = 64;  // halving spans of at most 2^62 data points
  for (int round = 0;; ++round) {
    out.boundary_curves = fit_boundary_curves(m, out.lines, out.grids, bo, line_knots);
    out.surfaces.clear();
    for (std::size_t p = 0; p < np; ++p) {
      out.surfaces.push_back(
          approximate_with_boundaries(half[p], out.boundary_curves.sides[p], options, extra_u[p], extra_v[p], 2,
                                      g1.empty() ? nullptr : &g1[p]));
      if (round == 0) report_fitted(options, out.surfaces.size(), np);
    }
    bool refined = false;
    for (std::size_t l = 0; l < nl; ++l) {
      const Boundary_line& line = out.lines.lines[l];
      const Bspline_curve& c = out.boundary_curves.lines[l];
      if (line.closed || c.num_control_points() == 0) continue;
      std::vector<char> marked(c.knots().size(), 0);
      bool any = false;
      for (int I = 0; I <= 2 * line.edges(); ++I)
        if (sample_distance(line_half[l], line_points[l], I, 0, c.evaluate(0.5 * I), T, to_mesh) > T)
          mark_spans(c.knots(), 0.5 * I, marked), any = true;
      if (!any) continue;
      std::vector<double> add = split_marked_spans(c.knots(), marked, 0.5);
      if (add.empty()) continue;
      line_knots[l].insert(line_knots[l].end(), add.begin(), add.end());
      std::sort(line_knots[l].begin(), line_knots[l].end());
      refined = true;
    }
    tf.patch_deviation.assign(np, 0.0);
    tf.patches_at_data = 0;
    for (std::size_t p = 0; p < np; ++p) {
      const Point_grid& d = data[p];
      const Bspline_surface& s = out.surfaces[p];
      const std::vector<double>&ku = s.knots_u(), &kv = s.knots_v();
      std::vector<char> mu(ku.size(), 0), mv(kv.size(), 0);
      double worst = 0;
      bool any = false;
      const int M = 2 * d.m, N = 2 * d.n;
      for (int J = 0; J <= N; ++J)
        for (int I = 0; I <= M; ++I) {
          const double u = I == M ? s.u_max() : I * s.u_max() / M, v = J == N ? s.v_max() : J * s.v_max() / N;
          const double e = sample_distance(half[p], d, I, J, s.evaluate(u, v), T, to_mesh);
          worst = std::max(worst, e);
          if (e <= T || I == 0 || J == 0 || I == M || J == N) continue;  // the boundary: its line's
          mark_spans(ku, u, mu);
          mark_spans(kv, v, mv);
          any = true;
        }
      tf.patch_deviation[p] = diagonal > 0 ? worst / diagonal : 0.0;
      tf.patches_at_data += worst > T;
      if (!any) continue;
      const std::vector<double> au = split_marked_spans(ku, mu, s.u_max() / d.m),
                                av = split_marked_spans(kv, mv, s.v_max() / d.n);
      for (auto [add, into] : {std::pair{&au, &extra_u[p]}, std::pair{&av, &extra_v[p]}}) {
        if (add->empty()) continue;
        into->insert(into->end(), add->begin(), add->end());
        std::sort(into->begin(), into->end());
        refined = true;
      }
    }
    tf.reached = *std::max_element(tf.patch_deviation.begin(), tf.patch_deviation.end());
    if (!refined || round + 1 == max_rounds) {
      tf.rounds = round;
      return;
    }
  }
}

//! `Fit_boundaries::shared`: boundary curves first, then every surface with them fixed.
inline void fit_with_shared_boundaries(const Quad_mesh& m, const Patch_layout& layout, const Fit_options& options,
                                       const std::vector<Point_grid>& data, Patch_surfaces& out,
                                       const std::vector<std::array<std::vector<Vec3>, 4>>& g1) {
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
  if (options.method == Fit_method::approximate && options.tolerance > 0 && !data.empty()) {
    fit_to_tolerance(m, options, data, bo, out, g1);
    return;
  }
  out.boundary_curves = fit_boundary_curves(m, out.lines, out.grids, bo);
  for (std::size_t p = 0; p < data.size(); ++p) {
    std::array<Bspline_curve, 4> b = out.boundary_curves.sides[p];
    if (options.method == Fit_method::interpolate) {
      out.surfaces.push_back(interpolate_patch(data[p], b, options.interpolation));
    } else {
      out.surfaces.push_back(
          approximate_with_boundaries(data[p], std::move(b), options, {}, {}, 1, g1.empty() ? nullptr : &g1[p]));
    }
    report_fitted(options, out.surfaces.size(), data.size());
  }
}

} // namespace internal

//! Fits every patch of `layout`.
//! \throws Invalid_input when a patch is not a structured grid (an invalid layout is
//!         never fitted silently)
//! `features` (θ per edge and the feature angle) tells smooth from feature boundaries for
//! `Fit_options::g1` and is needed with it only.
//! \throws Invalid_parameter when `approximation.fixed_boundary` is set (boundaries are
//!         per patch), or with `share_boundaries` when the knot form is not clamped or two
//!         patches choose different control counts along a shared side, or with `g1` unless
//!         `fit=approximate`, `fit_boundaries=shared` and θ is given
inline Patch_surfaces fit_bspline_patches(const Quad_mesh& m, const Patch_layout& layout, const Fit_options& options = {},
                                          const Continuity_features& features = {}) {
  const Approximation_options& ao = options.approximation;
  for (const auto& f : ao.fixed_boundary)
    if (f) throw Invalid_parameter("fit_bspline_patches: approximation.fixed_boundary is per patch and cannot be set for a layout");
  // Huge or tiny coordinates: fitted to the mesh scaled by a power of two, scaled back.
  const double scale = safe_scale(m.points);
  if (scale != 1) {
    Patch_surfaces r = fit_bspline_patches(internal::scaled_mesh(m, scale), layout, options, features);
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
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance))
    throw Invalid_parameter("fit_bspline_patches: the tolerance must be a number >= 0");
  if (options.method == Fit_method::approximate && options.boundaries == Fit_boundaries::independent &&
      options.tolerance > 0)
    throw Invalid_parameter("fit_bspline_patches: a fit tolerance needs fit_boundaries=shared (set the tolerance "
                            "to 0 for the fixed control_ratio fit of independent patches)");
  if (options.g1) {
    check_g1_applies(options);
    if (!features.theta)
      throw Invalid_parameter("g1: the dihedral angles and the feature angle (Continuity_features) are needed to "
                              "tell smooth boundaries");
  }
  out.shared_sides = find_shared_sides(out.grids);
  if (options.boundaries == Fit_boundaries::shared) {
    std::vector<std::array<std::vector<Vec3>, 4>> g1;
    if (options.g1) g1 = smooth_side_normals(m, out.grids, *features.theta, features.angle);
    internal::fit_with_shared_boundaries(m, layout, options, data, out, g1);
    if (options.g1) {
      out.g1.used = true;
      for (std::size_t p = 0; p < g1.size(); ++p) {
        const Bspline_surface& srf = out.surfaces[p];
        if (!srf.has_general_knots()) continue;
        for (int s = 0; s < 4; ++s) {
          std::array<std::vector<Vec3>, 4> one;
          one[s] = g1[p][s];
          const std::size_t k =
              internal::cross_tangent_constraints(srf.knots_u(), srf.knots_v(), srf.control_points(), one).size();
          out.g1.control_points += k;
          out.g1.sides_constrained += k > 0;
        }
      }
    }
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
