//! \file fitting/fit_layout.h
//! `fit_layout`: the one fitting entry for a region layout of either kind
//! (layout/region_layout.h), with its deviation and its continuity measured.
//! - `Layout_kind::quad_patches`: one B-spline surface per structured patch (thesis 4.2.3;
//!   `fit_bspline_patches`, interpolation or least squares, boundary curves shared), the
//!   deviation both ways over every patch's whole grid (`compute_deviation`) and G0/G1
//!   across the patch boundaries (`measure_patch_continuity`).
//! - `Layout_kind::bimonotone_partitions`: one trimmed least-squares surface per partition
//!   over its bounding grid rectangle (thesis 3.7; `fit_bimonotone_partitions`), whose
//!   deviation is measured on the same two-way path with the partition's cells as the
//!   mask (`internal::Two_way_deviation`), and G0/G1 across the partition boundaries
//!   (`measure_partition_continuity`).
//! The result holds the surfaces in region order whatever the kind (`surfaces()`), the
//! trimming curves of trimmed regions (`trims()`, empty for quad patches), one deviation
//! report and one continuity report, and the kind's own details (`patches`: grids, shared
//! sides and boundary curves; `partitions`: per-partition parameters and residuals).
#ifndef QUADPART_FITTING_FIT_LAYOUT_H
#define QUADPART_FITTING_FIT_LAYOUT_H

#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/layout/region_layout.h>

#include <utility>
#include <vector>

namespace quadpart {

//! The options of both kinds; each applies to its own kind only.
struct Layout_fit_options {
  Fit_options patches;                //!< `Layout_kind::quad_patches` (keys `fit`, `control_ratio`, `fit_boundaries`)
  Bimonotone_fit_options partitions;  //!< `Layout_kind::bimonotone_partitions` (key `control_ratio`)
  //! Quad patches' deviation sampling (a partition's is `partitions.subdivision`/`split`,
  //! which also serve its parameter correction).
  Deviation_options deviation;
  //! θ per edge and the feature angle: fills continuity's `feature_*`/`smooth_*` split, and
  //! tells the smooth boundaries of `patches.g1` (key `g1`).
  Continuity_features features;
};

//! The fitted surfaces of a layout (region k ↔ `surfaces()[k]`).
struct Layout_surfaces {
  Layout_kind kind = Layout_kind::quad_patches;
  Patch_surfaces patches;         //!< quad patches; empty otherwise
  //! Bi-monotone partitions; empty otherwise. Its `deviation` is moved to `deviation`.
  Partition_surfaces partitions;
  Deviation_report deviation;     //!< both directions
  Patch_continuity continuity;    //!< G0/G1 across region boundaries

  const std::vector<Bspline_surface>& surfaces() const {
    return kind == Layout_kind::quad_patches ? patches.surfaces : partitions.surfaces;
  }
  //! The trimming curve of every region; empty when the surfaces are untrimmed (quad patches).
  const std::vector<Trim_curve>& trims() const { return partitions.trims; }
  bool trimmed() const { return kind == Layout_kind::bimonotone_partitions; }
};

//! Fits every region of `layout` and measures the result (see the file comment).
//! \throws what `fit_bspline_patches`, `fit_bimonotone_partitions` and the continuity
//!         measures throw: `Invalid_parameter` on bad options, `Invalid_input` naming the
//!         patch or partition that cannot be fitted (an invalid layout).
inline Layout_surfaces fit_layout(const Quad_mesh& mesh, const Patch_layout& layout,
                                  const Layout_fit_options& options = {}) {
  Layout_surfaces r;
  r.kind = layout.kind;
  if (layout.kind == Layout_kind::quad_patches) {
    r.patches = fit_bspline_patches(mesh, layout, options.patches, options.features);
    r.deviation = compute_deviation(mesh, r.patches.grids, r.patches.surfaces, options.deviation);
    r.continuity = measure_patch_continuity(mesh, layout, r.patches.grids, r.patches.surfaces, options.features);
  } else {
    r.partitions = fit_bimonotone_partitions(mesh, layout, options.partitions);
    r.deviation = std::move(r.partitions.deviation);
    r.partitions.deviation = {};
    r.continuity = measure_partition_continuity(mesh, layout, r.partitions.surfaces, options.features);
  }
  return r;
}

} // namespace quadpart

#endif
