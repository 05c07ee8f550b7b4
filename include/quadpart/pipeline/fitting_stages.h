//! \file fitting_stages.h
//! Fitting stages (concept `PipelineStage`): the last stage of every pipeline that wants
//! CAD surfaces. Both run the one fitting entry, `fit_layout` (fitting/fit_layout.h),
//! and differ only in their keys: each pipeline binds the options of its layout kind.
//! - `Patch_fitting_stage`: one bicubic B-spline per quad patch (4.2.3; keys `fit`,
//!   `control_ratio`, `fit_boundaries`, `fit_tolerance`, `g1`), the deviation both ways and G0/G1 across patch
//!   boundaries;
//! - `Bimonotone_fitting_stage`: trimmed least-squares surfaces per bi-monotone
//!   partition (3.7; keys `control_ratio`, `fit_tolerance`, `cad`).
//! Neither fits an invalid layout: the stage then sets `Pipeline_state::failure`.
#ifndef QUADPART_PIPELINE_FITTING_STAGES_H
#define QUADPART_PIPELINE_FITTING_STAGES_H

#include <quadpart/fitting/fit_layout.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/pipeline_state.h>

#include <string>
#include <vector>

namespace quadpart {

//! B-spline surfaces of the quad patches. Reads: layout. Writes: fitting (surfaces,
//! deviation, continuity); listed as "fitting" (patches = surfaces).
namespace internal {
inline Parameter_info control_ratio_info() {
  return {"control_ratio", "", "control points per data point", 1e-6, 1,
          "control points per data point along each side (fit=approximate; quad layouts only with fit_tolerance=0; "
          "bi-monotone partitions: the start of the tolerance fit)"};
}
inline Parameter_info fit_tolerance_info() {
  return {"fit_tolerance", "", "fraction of the bbox diagonal", 0, 1,
          "fit=approximate and bi-monotone partitions: knots are inserted where the fit deviates from the mesh (at "
          "its vertices, edge midpoints and face centres) more than this until every patch or partition meets it "
          "or reaches its data (0: the fixed control_ratio fit); quad "
          "layouts need fit_boundaries=shared unless 0; fit=interpolate passes through every vertex and does not "
          "use it"};
}
} // namespace internal

struct Patch_fitting_stage : Bound_parameters<Patch_fitting_stage, Fit_options> {
  static constexpr const char* name = "fitting";
  Fit_options options;  //!< interpolation by default (key `fit`)
  static const Bindings& bindings() {
    static const Bindings b = {
        {{"fit", "", "-", 0, 0, "B-spline fitting method"},
         &Fit_options::method,
         {{"interpolate", Fit_method::interpolate}, {"approximate", Fit_method::approximate}}},
        {internal::control_ratio_info(), &Fit_options::approximation, &Approximation_options::control_ratio},
        {{"fit_boundaries", "", "-", 0, 0,
          "shared: each boundary line fitted once and split at the patch corners on it, surfaces fitted with "
          "their boundary curves fixed (neighbours meet exactly, T-junction sides included); independent: each "
          "patch on its own"},
         &Fit_options::boundaries,
         {{"shared", Fit_boundaries::shared}, {"independent", Fit_boundaries::independent}}},
        {internal::fit_tolerance_info(), &Fit_options::tolerance},
        {{"g1", "", "-", 0, 0,
          "fit=approximate: tangent continuity across smooth layout boundaries (dihedral angle at most "
          "feature_angle): the cross-boundary tangents of both surfaces held in the plane normal to the mesh there"},
         &Fit_options::g1,
         {{"true", true}, {"false", false}}}};
    return b;
  }
  //! Every admitted value passes; `g1` with interpolation is refused by the fit itself
  //! (`check_g1_applies`), as the combination of two keys.
  void check() const {}
  bool applies(const Pipeline_state& s) const {
    return s.has_graph && s.layout.kind == Layout_kind::quad_patches && s.failure.empty();
  }
  void run(Pipeline_state& s, Stage_record& record) const {
    if (!s.layout.checks.all()) {
      s.failure = "the layout is not valid: no surface fitted";
      return;
    }
    Layout_fit_options o;
    o.patches = options;
    o.patches.progress = s.progress;
    // The smooth boundaries of `g1`: θ of the pipeline, the library's feature angle.
    if (options.g1) o.features = Continuity_features{&s.theta, Feature_coverage_options().angle};
    static_cast<Layout_surfaces&>(s.fitting) = fit_layout(*s.mesh, s.layout, o);
    s.fitting.fitted = true;
    record.name = name;
    record.patches = s.fitting.surfaces().size();
  }
};

//! Trimmed least-squares surfaces of the bi-monotone partitions (3.7). Reads:
//! layout (bi-monotone partitions). Writes: fitting (partitions, deviation, continuity);
//! listed as "fitting".
struct Bimonotone_fitting_stage : Bound_parameters<Bimonotone_fitting_stage, Bimonotone_fit_options> {
  static constexpr const char* name = "fitting";
  Bimonotone_fit_options options;
  static const Bindings& bindings() {
    static const Bindings b = {
        {{"fit", "", "-", 0, 0,
          "B-spline fitting method: bi-monotone partitions are fitted by least squares over their bounding grid "
          "and trimmed (thesis 3.7), interpolation applies to quad layouts only"},
         &Bimonotone_fit_options::method,
         {{"approximate", Fit_method::approximate}}},
        {internal::control_ratio_info(), &Bimonotone_fit_options::control_ratio},
        {internal::fit_tolerance_info(), &Bimonotone_fit_options::tolerance},
        {{"cad", "", "-", 0, 0,
          "brep: the CAD files hold one shell of trimmed faces per component sharing their edges (a pcurve on each "
          "face); surfaces: each partition's trimmed surface on its own"},
         &Bimonotone_fit_options::cad,
         {{"brep", Partition_cad::brep}, {"surfaces", Partition_cad::surfaces}}}};
    return b;
  }
  void check() const {}
  bool applies(const Pipeline_state& s) const {
    return s.layout.kind == Layout_kind::bimonotone_partitions && s.failure.empty();
  }
  void run(Pipeline_state& s, Stage_record& record) const {
    if (!s.layout.checks.all()) {
      s.failure = "the layout is not valid: no surface fitted";
      return;
    }
    Layout_fit_options o;
    o.partitions = options;
    static_cast<Layout_surfaces&>(s.fitting) = fit_layout(*s.mesh, s.layout, o);
    s.fitting.fitted = true;
    record.name = name;
    record.patches = s.fitting.surfaces().size();
  }
};

} // namespace quadpart

#endif
