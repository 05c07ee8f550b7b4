//! \file cut_and_merge_stages.h
//! Stages of cut-and-merge enumeration (thesis 4.3; concept `PipelineStage`):
//! - `Feature_curve_particle_stage`: two opposite particles at the middle of feature
//!   curves far from extraordinary vertices (4.3.3: ρ, τ, ζ);
//! - `Mesh_cut_stage`: Boykov–Kolmogorov mesh cuts until every sub-mesh's
//!   quasi-complexity U is below χ (4.3.2);
//! - `Motorcycle_graph_merge_stage`: PMG, then CMG, until the whole mesh has a valid
//!   motorcycle graph, selected by G_W (4.3.1, 4.3.2); when it does not converge it
//!   sets `Pipeline_state::failure`;
//! - `Fallback_stage<P>`: runs pipeline P when an earlier stage failed, and says so.
#ifndef QUADPART_PIPELINE_CUT_AND_MERGE_STAGES_H
#define QUADPART_PIPELINE_CUT_AND_MERGE_STAGES_H

#include <quadpart/cut/cut_mesh_recursively.h>
#include <quadpart/cut/merge_motorcycle_graphs.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/feature_curve_particles.h>
#include <quadpart/pipeline/path_flipping_stages.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/pipeline_state.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! Feature-curve particles (4.3.3; keys `feature_curve_angle` ρ, `min_feature_length` τ,
//! `ev_clearance` ζ). Reads: θ. Writes: cut_and_merge.feature_particles. Not listed.
struct Feature_curve_particle_stage : Bound_parameters<Feature_curve_particle_stage, Feature_particle_parameters> {
  static constexpr const char* name = "feature_particles";
  Feature_particle_parameters options;  //!< ρ, τ, ζ (4.3.3)
  static const Bindings& bindings() {
    using O = Feature_particle_parameters;
    static const Bindings b = {
        {internal::feature_curve_angle_info(), &O::angle},
        {internal::min_feature_length_info(), &O::min_length},
        {{"ev_clearance", "zeta, 4.3.3", "edges", 0, 1e9,
          "feature-curve particles keep this distance from extraordinary vertices"},
         &O::ev_clearance}};
    return b;
  }
  void check() const {}
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record&) const {
    s.cut_and_merge.feature_particles = place_feature_curve_particles(s.topology(), s.theta, options);
  }
};

namespace internal {
inline Recursive_cut_options restricted_cut_options() {
  Recursive_cut_options o;
  o.complexity = Sub_mesh_complexity::restricted;
  return o;
}
} // namespace internal

//! Recursive mesh cut (4.3.2; key `chi`), U measured on the input mesh restricted to
//! each sub-mesh's vertices (`Sub_mesh_complexity::restricted`, the default here). Reads:
//! cut_and_merge.feature_particles. Writes: cut_and_merge.particles, cut, n_j before and
//! after, per sub-mesh particles and junctions, t_cut_ms. Not listed.
//! `options.feature_particles` is not read: the particles of the state are.
struct Mesh_cut_stage : Bound_parameters<Mesh_cut_stage, Recursive_cut_options> {
  static constexpr const char* name = "mesh_cut";
  Recursive_cut_options options = internal::restricted_cut_options();  //!< χ, energy, ...
  static const Bindings& bindings() {
    static const Bindings b = {{{"chi", "chi, 4.3.2", "bits", 0, 64,
                                 "sub-meshes are cut until their quasi-complexity is below chi", true},
                                &Recursive_cut_options::chi}};
    return b;
  }
  void check() const {
    if (!(options.chi > 0)) throw Invalid_parameter("chi must be positive");
  }
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record&) const {
    const auto t0 = std::chrono::steady_clock::now();
    const Quad_mesh& m = *s.mesh;
    const Quad_topology& t = m.topology;
    Cut_and_merge_state& c = s.cut_and_merge;
    c.particles = make_particle_set(m, c.feature_particles.seeds);
    c.junctions_before = static_cast<index_t>(
        compute_sub_mesh_base_complex(m, {}, 0, c.particles.seeds, c.particles.stop_vertex).junctions.size());
    Recursive_cut_options co = options;
    co.feature_particles = c.feature_particles.seeds;
    c.cut = cut_mesh_recursively(m, co);
    const index_t parts = static_cast<index_t>(c.cut.sub_meshes.size());
    for (index_t k = 0; k < parts; ++k) {
      const std::vector<index_t> seeds = seeds_in_part(t, c.particles, c.cut.vertex_sub_mesh, k);
      c.sub_mesh_particles.push_back(static_cast<index_t>(seeds.size()));
      c.sub_mesh_junctions.push_back(static_cast<index_t>(
          compute_sub_mesh_base_complex(m, c.cut.vertex_sub_mesh, k, seeds, c.particles.stop_vertex).junctions.size()));
      c.junctions_after += c.sub_mesh_junctions.back();
    }
    c.t_cut_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
};

//! PMG and CMG (4.3.2; keys `max_graphs`, `time_limit_s` — counted from the start of the
//! run, covering cut and merge —, `threads`). Reads: cut_and_merge.particles and cut,
//! θ, cost. Writes: on convergence graph, layout (constant speed), cut_and_merge.merge,
//! converged, enumeration_cost, listed as "enumeration"; otherwise `failure`.
//! `options.enumeration.cost` and `options.progress` are not read: the pipeline's α, ε
//! and its visitor are; `time_limit_s` is what is left of it when the stage starts.
struct Motorcycle_graph_merge_stage : Bound_parameters<Motorcycle_graph_merge_stage, Merge_options> {
  static constexpr const char* name = "enumeration";
  Merge_options options;  //!< rule B4′, max_graphs, time_limit_s, threads, max_iterations
  static const Bindings& bindings() {
    using O = Merge_options;
    using E = Enumeration_options;
    static const Bindings b = {
        {{"max_graphs", "", "count", 1, 1e18, "limit on enumerated motorcycle graphs"}, &O::enumeration, &E::max_graphs},
        {{"time_limit_s", "", "s", 0, HUGE_VAL, "limit on enumeration time", true}, &O::enumeration, &E::time_limit_s},
        {{"threads", "", "count", 1, 1024, "threads of the enumerator"}, &O::enumeration, &E::threads}};
    return b;
  }
  void check() const {
    if (!(options.enumeration.time_limit_s > 0)) throw Invalid_parameter("time_limit_s must be positive");
    if (options.enumeration.threads == 0) throw Invalid_parameter("threads must be at least 1");
  }
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record& record) const {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    Cut_and_merge_state& c = s.cut_and_merge;
    Merge_options mo = options;
    mo.enumeration.cost = s.cost;
    const double left = options.enumeration.time_limit_s - std::chrono::duration<double>(Clock::now() - s.start).count();
    mo.enumeration.time_limit_s = left > 0 ? left : 1e-9;
    mo.progress = s.progress;
    c.merge = merge_motorcycle_graphs(*s.mesh, s.theta, c.particles, c.cut.vertex_sub_mesh,
                                      static_cast<index_t>(c.cut.sub_meshes.size()), mo);
    c.t_enum_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (c.merge.converged()) {
      c.converged = true;
      s.speed_control.reset();
      set_graph(s, c.merge.graph, record, name);
      c.enumeration_cost = record.global_cost;
    } else {
      s.failure = std::string(merge_status_name(c.merge.status)) + ": " + c.merge.message;
    }
  }
};

//! Runs pipeline `P` on the mesh when an earlier stage failed (`Pipeline_state::failure`)
//! and takes its graph and layout; records the fallback's name and the reason, and
//! clears the failure. The keys it owns (`keys` of the template argument list) are
//! forwarded to P; α and ε are the enclosing pipeline's. Listed as "fallback_" + name.
template <typename P>
struct Fallback_stage {
  static constexpr const char* name = "fallback";
  P pipeline;                       //!< configured through `stage<...>()` or the keys below
  std::string fallback_name = "pf";
  //! Keys forwarded to P (`eta`, as the thesis' pipelines share η).
  static std::vector<std::string> keys() { return {"eta"}; }
  const Parameter_info* parameter(const std::string& key) const { return key == "eta" ? pipeline.parameter(key) : nullptr; }
  void set(const std::string& key, const Parameter_value& v) { pipeline.set(key, v); }
  Parameter_value get(const std::string& key) const { return pipeline.get(key); }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return !s.failure.empty(); }
  void run(Pipeline_state& s, Stage_record& record) const {
    const auto t0 = std::chrono::steady_clock::now();
    P p = pipeline;
    p.cost = s.cost;
    // The fallback's progress goes to the enclosing pipeline's visitor.
    struct Forward {
      const Progress_callback* to;
      bool stage_started(const char*, const Pipeline_state&) { return true; }
      void stage_finished(const Stage_record&, const Pipeline_state&) {}
      void progress(const Progress_event& e) {
        if (*to) (*to)(e);
      }
    };
    Pipeline_state f = p.run(*s.mesh, Forward{&s.progress});
    s.cut_and_merge.fallback = fallback_name;
    s.cut_and_merge.reason = std::move(s.failure);
    s.failure.clear();
    s.speed_control = f.speed_control;
    s.feature_curves = std::move(f.feature_curves);
    s.feature_curves_dropped = f.feature_curves_dropped;
    s.layout.completion = f.layout.completion;  // what completion added inside the fallback
    set_graph(s, std::move(f.graph), record, name);
    record.name = "fallback_" + fallback_name;
    s.cut_and_merge.t_fallback_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
};

} // namespace quadpart

#endif
