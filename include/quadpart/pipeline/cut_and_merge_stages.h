//! \file cut_and_merge_stages.h
//! Stages of cut-and-merge enumeration (thesis 4.3; concept `PipelineStage`):
//! - `Feature_curve_particle_stage`: two opposite particles at the middle of feature
//!   curves far from extraordinary vertices (4.3.3: ρ, τ, ζ);
//! - `Mesh_cut_stage`: Boykov–Kolmogorov mesh cuts until every sub-mesh's
//!   quasi-complexity U is below χ (4.3.2);
//! - `Motorcycle_graph_merge_stage`: PMG, then CMG, until the whole mesh has a valid
//!   motorcycle graph, selected by G_W (4.3.1, 4.3.2); when it does not converge it
//!   sets `Pipeline_state::failure`;
//! - `Pf_seed_stage<P>`: runs the `pf` pipeline P first; its graph before flat-path
//!   removal seeds the merge (its paths' seeds become particles, its tracks the start
//!   of the descent, cut/merge_motorcycle_graphs.h), key `enum_seed`;
//! - `Pf_guard_stage`: after flat-path removal, pf's final graph when its G_W is lower;
//! - `Fallback_stage<P>`: runs pipeline P when an earlier stage failed, and says so.
#ifndef QUADPART_PIPELINE_CUT_AND_MERGE_STAGES_H
#define QUADPART_PIPELINE_CUT_AND_MERGE_STAGES_H

#include <quadpart/cut/cut_mesh_recursively.h>
#include <quadpart/cut/merge_motorcycle_graphs.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/optimisation/integrate_feature_curves.h>
#include <quadpart/enumeration/feature_curve_particles.h>
#include <quadpart/pipeline/path_flipping_stages.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/pipeline_state.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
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

//! What seeds the enumeration (key `enum_seed`).
enum class Enumeration_seed : std::uint8_t {
  pf,   //!< the `pf` pipeline's graph: its seeds are particles, its tracks the start (G_W(enum) ≤ G_W(pf))
  none  //!< the thesis (4.3): the particles of the extraordinary vertices and of 4.3.3 only
};

//! The options of `Pf_seed_stage`.
struct Enumeration_seed_options {
  Enumeration_seed seed = Enumeration_seed::pf;  //!< `enum_seed`
};

namespace internal {
//! A visitor for an inner pf run (the seed, the fallback) that passes its progress to
//! the enclosing pipeline's callback and nothing else.
struct Progress_forwarder {
  const Progress_callback* to;
  bool stage_started(const char*, const Pipeline_state&) { return true; }
  void stage_finished(const Stage_record&, const Pipeline_state&) {}
  void progress(const Progress_event& e) {
    if (*to) (*to)(e);
  }
};
//! The keys of `enum` that reach its `pf` runs (seed and fallback) too.
inline bool forwarded_to_pf(const std::string& key) {
  return key == "eta" || key == "feature_curve_angle" || key == "min_feature_length";
}
} // namespace internal

//! Runs the `pf` pipeline P (4.2) when `enum_seed` is `pf`. Its graph seeds the merge; the seeds of its paths at regular
//! vertices (feature curves and their continuations, 4.2.2.3) join the particles; the
//! run itself is kept for `Pf_guard_stage` and `Fallback_stage`. The keys `eta`,
//! `feature_curve_angle`, `min_feature_length` reach P too (P's own ρ, 23°, holds until
//! the key is set). Reads: θ, cost. Writes: cut_and_merge.pf_*. Not listed.
template <typename P>
struct Pf_seed_stage {
  static constexpr const char* name = "pf_seed";
  P pipeline;
  Enumeration_seed_options options;
  static const Parameter_bindings<Enumeration_seed_options>& bindings() {
    static const Parameter_bindings<Enumeration_seed_options> b = {
        {{"enum_seed", "(4.3, seed)", "-", 0, 0, "pf: path flipping's graph seeds the enumeration; none: the thesis' particles only"},
         &Enumeration_seed_options::seed,
         {{"pf", Enumeration_seed::pf}, {"none", Enumeration_seed::none}}}};
    return b;
  }
  static std::vector<std::string> keys() { return {"enum_seed", "eta", "feature_curve_angle", "min_feature_length"}; }
  const Parameter_info* parameter(const std::string& key) const {
    if (const auto* b = find_binding(bindings(), key)) return &b->info();
    return internal::forwarded_to_pf(key) ? pipeline.parameter(key) : nullptr;
  }
  void set(const std::string& key, const Parameter_value& v) {
    if (const auto* b = find_binding(bindings(), key)) b->assign(options, v);
    else pipeline.set(key, v);
  }
  Parameter_value get(const std::string& key) const {
    if (const auto* b = find_binding(bindings(), key)) return b->value(options);
    return pipeline.get(key);
  }
  void check() const {}
  bool applies(const Pipeline_state&) const { return options.seed == Enumeration_seed::pf; }
  void run(Pipeline_state& s, Stage_record&) const {
    P p = pipeline;
    p.cost = s.cost;
    Cut_and_merge_state& c = s.cut_and_merge;
    c.pf_run = std::make_shared<Pipeline_state>(p.run(*s.mesh, internal::Progress_forwarder{&s.progress}));
    c.pf_seed_graph = c.pf_run->graph;
    const Quad_topology& t = s.topology();
    c.pf_cost = global_path_cost(c.pf_run->graph, t, s.theta, s.cost);
    c.pf_seed_vertices.assign(t.num_vertices(), 0);
    for (const Motorcycle_path& w : c.pf_seed_graph.paths) {
      if (w.halfedges.empty() && w.mid_edge_halfedge == null_index) continue;
      c.pf_seed_vertices[w.vertices.back()] = 1;
      const index_t h = w.halfedges.empty() ? w.mid_edge_halfedge : w.halfedges.front(), v = t.origin(h);
      if (!t.is_extraordinary(v) && !t.is_boundary_edge(t.edge(h))) c.pf_seeds.push_back(h);
    }
    // Every seed vertex stops the separatrices that reach it (cut/sub_mesh_base_complex.h),
    // while pf's fixed paths (feature curves), which may cross, and its paths over the
    // 4.3.3 particles' seeds run on: such a path goes on as the particle leaving that
    // vertex along it.
    std::vector<char> stop(t.num_vertices(), 0);
    for (index_t v = 0; v < t.num_vertices(); ++v) stop[v] = t.is_extraordinary(v);
    for (index_t h : c.feature_particles.seeds) stop[t.origin(h)] = 1;
    for (index_t h : c.pf_seeds) stop[t.origin(h)] = 1;
    // Where two fixed paths cross (a track may not cross another, A2), both go on as new particles.
    std::vector<unsigned char> inside(t.num_vertices(), 0);
    for (const Motorcycle_path& w : c.pf_seed_graph.paths)
      for (std::size_t q = 1; q < w.halfedges.size(); ++q)
        if (++inside[w.vertices[q]] > 1) stop[w.vertices[q]] = 1;
    for (const Motorcycle_path& w : c.pf_seed_graph.paths)
      for (std::size_t q = 1; q < w.halfedges.size(); ++q)
        if (stop[w.vertices[q]] && !t.is_boundary_edge(t.edge(w.halfedges[q]))) c.pf_seeds.push_back(w.halfedges[q]);
    std::sort(c.pf_seeds.begin(), c.pf_seeds.end());
    c.pf_seeds.erase(std::unique(c.pf_seeds.begin(), c.pf_seeds.end()), c.pf_seeds.end());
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
    std::vector<index_t> feature = c.feature_particles.seeds;  // 4.3.3, then the seed's (Pf_seed_stage)
    for (index_t h : c.pf_seeds)
      if (std::find(feature.begin(), feature.end(), h) == feature.end()) feature.push_back(h);
    c.chi = options.chi;
    c.particles = make_particle_set(m, feature);
    c.junctions_before = static_cast<index_t>(
        compute_sub_mesh_base_complex(m, {}, 0, c.particles.seeds, c.particles.stop_vertex).junctions.size());
    Recursive_cut_options co = options;
    co.feature_particles = feature;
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
//! run, covering cut and merge —, `threads`), then the seeded descent when pf seeds the
//! run. Reads: cut_and_merge.particles, cut, χ, the seed, θ, cost. Writes: on convergence graph, layout (constant speed), cut_and_merge.merge,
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
    mo.chi = c.chi;
    c.merge = merge_motorcycle_graphs(*s.mesh, s.theta, c.particles, c.cut.vertex_sub_mesh,
                                      static_cast<index_t>(c.cut.sub_meshes.size()), mo,
                                      c.pf_run ? &c.pf_seed_graph : nullptr, c.pf_seed_vertices);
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

//! After the merge and flat-path removal (seeded runs): when pf's final graph has the
//! lower G_W, it is the result (cut_and_merge.took_pf), so that G_W(enum) ≤ G_W(pf);
//! cut_and_merge.equals_pf tells whether the final graph has pf's edges. Not listed.
struct Pf_guard_stage : No_parameters {
  static constexpr const char* name = "pf_guard";
  void check() const {}
  bool applies(const Pipeline_state& s) const {
    return s.cut_and_merge.pf_run && s.failure.empty() && s.cut_and_merge.converged;
  }
  void run(Pipeline_state& s, Stage_record&) const {
    Cut_and_merge_state& c = s.cut_and_merge;
    const Pipeline_state& pf = *c.pf_run;
    // The enumeration's fixed-point sums and pf's floating-point one differ by rounding.
    if (c.pf_cost < global_path_cost(s.graph, s.topology(), s.theta, s.cost) - 1e-9) {
      s.graph = pf.graph, s.layout = pf.layout, s.speed_control = pf.speed_control;
      c.took_pf = true;
    }
    c.equals_pf = s.graph.edge_on_graph == pf.graph.edge_on_graph;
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
  //! Keys forwarded to P (`eta`, as the thesis' pipelines share η; ρ and τ, as the seed's
  //! pf run has them: a seeded run's fallback is that run).
  static std::vector<std::string> keys() { return {"eta", "feature_curve_angle", "min_feature_length"}; }
  const Parameter_info* parameter(const std::string& key) const {
    return internal::forwarded_to_pf(key) ? pipeline.parameter(key) : nullptr;
  }
  void set(const std::string& key, const Parameter_value& v) { pipeline.set(key, v); }
  Parameter_value get(const std::string& key) const { return pipeline.get(key); }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return !s.failure.empty(); }
  void run(Pipeline_state& s, Stage_record& record) const {
    const auto t0 = std::chrono::steady_clock::now();
    P p = pipeline;
    p.cost = s.cost;
    // The fallback's progress goes to the enclosing pipeline's visitor.
    // A seeded run has run P already (Pf_seed_stage, same keys).
    Pipeline_state f = s.cut_and_merge.pf_run ? std::move(*s.cut_and_merge.pf_run) : p.run(*s.mesh, internal::Progress_forwarder{&s.progress});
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
