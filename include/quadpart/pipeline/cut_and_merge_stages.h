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
#include <quadpart/pipeline/pipeline.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! Feature-curve particles (4.3.3; keys `feature_curve_angle` ρ, `min_feature_length` τ,
//! `ev_clearance` ζ). Reads: θ. Writes: cut_and_merge.feature_particles. Not listed.
struct Feature_curve_particle_stage {
  static constexpr const char* name = "feature_particles";
  Feature_particle_parameters options;  //!< ρ = 45°, τ = 8, ζ = 10
  static std::vector<std::string> keys() { return {"feature_curve_angle", "min_feature_length", "ev_clearance"}; }
  void set(const std::string& key, const Parameter_values& v) {
    if (key == "feature_curve_angle") options.angle = internal::parameter_real(v, key);
    else if (key == "min_feature_length") options.min_length = static_cast<std::size_t>(internal::parameter_integer(v, key));
    else options.ev_clearance = static_cast<index_t>(internal::parameter_integer(v, key));
  }
  void check() const {}
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record&) const {
    s.cut_and_merge.feature_particles = place_feature_curve_particles(s.topology(), s.theta, options);
  }
};

//! Recursive mesh cut (4.3.2; key `chi`), U measured on the input mesh restricted to
//! each sub-mesh's vertices (`Sub_mesh_complexity::restricted`). Reads:
//! cut_and_merge.feature_particles. Writes: cut_and_merge.particles, cut, n_j before and
//! after, per sub-mesh particles and junctions, t_cut_ms. Not listed.
struct Mesh_cut_stage {
  static constexpr const char* name = "mesh_cut";
  struct Options {
    double chi = 20;                    //!< χ, bits
    bool count_start_position = false;  //!< c_i = length + 1 in U (cut/cut_mesh_recursively.h)
    Mesh_cut_options energy;            //!< W_h, W_l, m_1, m_2, λ
  } options;
  static std::vector<std::string> keys() { return {"chi"}; }
  void set(const std::string& key, const Parameter_values& v) { options.chi = internal::parameter_real(v, key); }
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
    Recursive_cut_options co;
    co.chi = options.chi;
    co.count_start_position = options.count_start_position;
    co.energy = options.energy;
    co.complexity = Sub_mesh_complexity::restricted;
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
struct Motorcycle_graph_merge_stage {
  static constexpr const char* name = "enumeration";
  struct Options {
    std::uint64_t max_graphs = 1000000000;
    double time_limit_s = 600;
    unsigned threads = 1;
    index_t max_iterations = 32;                         //!< bound on PMG + CMG iterations
    Enumeration_rule rule = Enumeration_rule::b4_prime;  //!< B4′ (4.3.1, improved algorithm)
  } options;
  static std::vector<std::string> keys() { return {"max_graphs", "time_limit_s", "threads"}; }
  void set(const std::string& key, const Parameter_values& v) {
    if (key == "max_graphs") options.max_graphs = static_cast<std::uint64_t>(internal::parameter_integer(v, key));
    else if (key == "time_limit_s") options.time_limit_s = internal::parameter_real(v, key);
    else options.threads = static_cast<unsigned>(internal::parameter_integer(v, key));
  }
  void check() const {
    if (!(options.time_limit_s > 0)) throw Invalid_parameter("time_limit_s must be positive");
    if (options.threads == 0) throw Invalid_parameter("threads must be at least 1");
  }
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record& record) const {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    Cut_and_merge_state& c = s.cut_and_merge;
    Merge_options mo;
    mo.enumeration.rule = options.rule;
    mo.enumeration.cost = s.cost;
    mo.enumeration.threads = options.threads;
    mo.enumeration.max_graphs = options.max_graphs;
    const double left = options.time_limit_s - std::chrono::duration<double>(Clock::now() - s.start).count();
    mo.enumeration.time_limit_s = left > 0 ? left : 1e-9;
    mo.max_iterations = options.max_iterations;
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
  //! Keys forwarded to P (default: `eta`, as the thesis' pipelines share η).
  static std::vector<std::string> keys() { return {"eta"}; }
  void set(const std::string& key, const Parameter_values& v) { pipeline.set(key, v.get(key, "")); }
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
