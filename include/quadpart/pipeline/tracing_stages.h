//! \file tracing_stages.h
//! Motorcycle-graph tracing stages (concept `PipelineStage`, doc/concepts/PipelineStage.md):
//! - `Reference_mcg_stage`: Eppstein's MCG (2.2.1) for comparison only;
//! - `Eppstein_tracing_stage`: the MCG as the current graph (pipeline `mcg`);
//! - `Emg_tracing_stage`: the extended motorcycle graph with crease branching (3.3, `emg`);
//! - `Speed_control_tracing_stage`: speed control (4.2.2.1, `sc`), seeded with the
//!   state's feature curves when an earlier stage put some there (4.2.2.3).
#ifndef QUADPART_PIPELINE_TRACING_STAGES_H
#define QUADPART_PIPELINE_TRACING_STAGES_H

#include <quadpart/optimisation/trace_with_feature_curves.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/pipeline_state.h>
#include <quadpart/structure/extract_feature_curves.h>
#include <quadpart/tracing/crease_branching.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <string>
#include <vector>

namespace quadpart {

//! Traces the plain MCG and keeps only its figures. Reads: mesh, θ, cost. Writes:
//! `reference_mcg`. Not listed in `stages`.
struct Reference_mcg_stage : No_parameters {
  static constexpr const char* name = "reference_mcg";
  void check() const {}
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record&) const {
    const Motorcycle_graph g = trace_motorcycle_graph(*s.mesh);
    s.reference_mcg = Reference_graph{global_path_cost(g, s.topology(), s.theta, s.cost), g.num_paths(),
                                      compute_patch_layout(*s.mesh, g).num_patches()};
  }
};

//! Eppstein's MCG (2.2.1) as the current graph. Writes: graph, layout, speed (constant);
//! listed as "tracing".
struct Eppstein_tracing_stage : No_parameters {
  static constexpr const char* name = "tracing";
  Tracing_options options;  //!< the tracer's options (2.2.1)
  void check() const {}
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record& record) const {
    s.speed_control.reset();
    set_graph(s, trace_motorcycle_graph(*s.mesh, options), record, name);
  }
};

//! The extended motorcycle graph (3.3): constant speed, a particle branches where the
//! turning angle exceeds T_ψ (key `crease_angle`). Writes: graph, layout; listed as "tracing".
struct Emg_tracing_stage : Bound_parameters<Emg_tracing_stage, Crease_branching_options> {
  static constexpr const char* name = "tracing";
  Crease_branching_options options;  //!< T_ψ (3.3)
  static const Bindings& bindings() {
    static const Bindings b = {{{"crease_angle", "T_psi, 3.3", "deg", 0, 180,
                                 "turning angle above which an EMG particle branches", false, true},
                                &Crease_branching_options::crease_angle}};
    return b;
  }
  void check() const { (void)Crease_branching(options); }
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record& record) const {
    s.speed_control.reset();
    set_graph(s, trace_motorcycle_graph(*s.mesh, {}, Constant_speed{}, Crease_branching(options)), record, name);
  }
};

//! Speed control (4.2.2.1, key `gamma`). When the state holds feature curves (from
//! `Feature_curve_extraction_stage`), they are fixed paths and seeds of the tracer
//! (4.2.2.3); a curve whose integration leaves a region that is no structured disk is
//! dropped (optimisation/trace_with_feature_curves.h). Reads: θ, feature_curves.
//! Writes: graph, layout, speed_control, feature_curves (the kept ones),
//! feature_curves_dropped; listed as "tracing".
struct Speed_control_tracing_stage;
//! The options of `Speed_control_tracing_stage`: those of its three algorithms.
struct Speed_control_tracing_options {
  Speed_control_options speed;             //!< γ (4.2.2.1)
  Tracing_options tracing;                 //!< the tracer's (its fixed paths: the feature curves)
  Feature_curve_tracing_options fallback;  //!< which curves are dropped when the layout fails
};

struct Speed_control_tracing_stage : Bound_parameters<Speed_control_tracing_stage, Speed_control_tracing_options> {
  static constexpr const char* name = "tracing";
  Speed_control_tracing_options options;
  static const Bindings& bindings() {
    static const Bindings b = {{{"gamma", "gamma, 4.2.2.1", "-", 1.0 / double(Speed_control::unit), 1,
                                 "lowest particle speed of speed control"},
                                &Speed_control_tracing_options::speed, &Speed_control_options::gamma}};
    return b;
  }
  void check() const { (void)Speed_control({}, options.speed); }
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record& record) const {
    s.speed_control.emplace(s.theta, options.speed);
    Feature_curve_tracing ft = trace_with_feature_curves(*s.mesh, std::move(s.feature_curves), options.tracing,
                                                         *s.speed_control, options.fallback);
    s.feature_curves = std::move(ft.curves);
    s.feature_curves_dropped = ft.num_dropped();
    set_graph(s, std::move(ft.graph), record, name);
  }
};

} // namespace quadpart

#endif
