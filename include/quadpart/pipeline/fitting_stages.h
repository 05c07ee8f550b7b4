//! \file fitting_stages.h
//! Fitting stages (concept `PipelineStage`): the last stage of every pipeline that wants
//! CAD surfaces.
//! - `Patch_fitting_stage`: one bicubic B-spline per quad patch (4.2.3; keys `fit`,
//!   `control_ratio`), the deviation both ways and G0/G1 across patch boundaries;
//! - `Bimonotone_fitting_stage`: trimmed least-squares surfaces per bi-monotone
//!   partition (3.7; key `control_ratio`).
//! Neither fits an invalid layout: the stage then sets `Pipeline_state::failure`.
#ifndef QUADPART_PIPELINE_FITTING_STAGES_H
#define QUADPART_PIPELINE_FITTING_STAGES_H

#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/pipeline/pipeline.h>

#include <string>
#include <vector>

namespace quadpart {

//! B-spline surfaces of the quad patches. Reads: layout. Writes: fitting (surfaces,
//! deviation, continuity); listed as "fitting" (patches = surfaces).
struct Patch_fitting_stage {
  static constexpr const char* name = "fitting";
  Fit_options options;  //!< interpolation by default (doc/decisions.md key `fit`)
  static std::vector<std::string> keys() { return {"fit", "control_ratio"}; }
  void set(const std::string& key, const Parameter_values& v) {
    if (key == "fit") options.method = v.get(key, "") == "approximate" ? Fit_method::approximate : Fit_method::interpolate;
    else options.approximation.control_ratio = internal::parameter_real(v, key);
  }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return s.has_graph && s.failure.empty(); }
  void run(Pipeline_state& s, Stage_record& record) const {
    if (!s.layout.checks.all()) {
      s.failure = "the layout is not valid: no surface fitted";
      return;
    }
    Fitting_state& f = s.fitting;
    Fit_options o = options;
    o.progress = s.progress;
    f.patches = fit_bspline_patches(*s.mesh, s.layout, o);
    f.deviation = compute_deviation(*s.mesh, f.patches.grids, f.patches.surfaces);
    f.continuity = measure_patch_continuity(*s.mesh, s.layout, f.patches.grids, f.patches.surfaces);
    f.fitted = true;
    record.name = name;
    record.patches = f.patches.surfaces.size();
  }
};

//! Trimmed least-squares surfaces of the bi-monotone partitions (3.7). Reads:
//! bimonotone.layout. Writes: fitting.partitions; listed as "fitting".
struct Bimonotone_fitting_stage {
  static constexpr const char* name = "fitting";
  Bimonotone_fit_options options;
  static std::vector<std::string> keys() { return {"control_ratio"}; }
  void set(const std::string& key, const Parameter_values& v) { options.control_ratio = internal::parameter_real(v, key); }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return s.bimonotone.has_layout && s.failure.empty(); }
  void run(Pipeline_state& s, Stage_record& record) const {
    if (!s.bimonotone.layout.checks.all()) {
      s.failure = "the layout is not valid: no surface fitted";
      return;
    }
    s.fitting.partitions = fit_bimonotone_partitions(*s.mesh, s.bimonotone.layout, options);
    s.fitting.fitted = true;
    record.name = name;
    record.patches = s.fitting.partitions.surfaces.size();
  }
};

} // namespace quadpart

#endif
