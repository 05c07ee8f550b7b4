//! \file path_flipping_stages.h
//! Stages of the path-flipping pipeline (thesis 4.2; concept `PipelineStage`):
//! - `Feature_curve_extraction_stage`: feature curves (4.2.2.3: ρ, τ) and the user's
//!   feature edges (read by the caller), handed to the next tracing stage as seeds;
//! - `Path_flipping_stage`: greedy or seeded random PF search (4.2.2.2);
//! - `Flat_path_removal_stage`: removal of paths with F(W) > η (4.2.3, also 4.3.4).
//! Path flipping and flat-path removal re-trace with the speed the graph was traced with.
#ifndef QUADPART_PIPELINE_PATH_FLIPPING_STAGES_H
#define QUADPART_PIPELINE_PATH_FLIPPING_STAGES_H

#include <quadpart/structure/extract_feature_curves.h>
#include <quadpart/optimisation/flip_paths.h>
#include <quadpart/optimisation/remove_flat_paths.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/pipeline_state.h>
#include <quadpart/structure/extract_feature_curves.h>

#include <string>
#include <utility>
#include <vector>

namespace quadpart {

namespace internal {
//! ρ and τ: the same keys and meaning in 4.2.2.3 (pf) and 4.3.3 (enum).
inline Parameter_info feature_curve_angle_info() {
  return {"feature_curve_angle", "rho, 4.2.2.3 / 4.3.3", "deg", 0, 180,
          "dihedral angle above which an edge may belong to a feature curve"};
}
inline Parameter_info min_feature_length_info() {
  return {"min_feature_length", "tau, 4.2.2.3 / 4.3.3", "edges", 1, 1e9, "feature curves shorter than this are discarded"};
}
inline Feature_curve_parameters untagged_feature_curves() {
  Feature_curve_parameters p;
  p.tag_neighbours = false;
  return p;
}
} // namespace internal

//! The options of `Feature_curve_extraction_stage`.
struct Feature_curve_extraction_options {
  //! ρ, τ and the tagging of the edges sharing a quad with a curve (4.2.2.3, "can be
  //! tagged"): off here, as 4.2.3 recommends (see `Path_flipping_partition_options`).
  Feature_curve_parameters curves = internal::untagged_feature_curves();
  bool extract = true;  //!< false: only the user's feature edges
  std::vector<std::pair<index_t, index_t>> feature_edges;  //!< user feature edges (vertex pairs, 4.2.2.3)
};

//! Feature curves of 4.2.2.3 (keys `feature_curve_angle` ρ, `min_feature_length` τ) and
//! the user's feature edges (`options.feature_edges`, e.g. io/read_feature_edges.h).
//! Reads: θ. Writes: feature_curves (user curves first, then the extracted ones in
//! extraction order). Not listed.
struct Feature_curve_extraction_stage : Bound_parameters<Feature_curve_extraction_stage, Feature_curve_extraction_options> {
  static constexpr const char* name = "feature_curves";
  Feature_curve_extraction_options options;
  static const Bindings& bindings() {
    using O = Feature_curve_extraction_options;
    using F = Feature_curve_parameters;
    static const Bindings b = {{internal::feature_curve_angle_info(), &O::curves, &F::angle},
                               {internal::min_feature_length_info(), &O::curves, &F::min_length}};
    return b;
  }
  void check() const {}
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record&) const {
    const Quad_topology& t = s.topology();
    s.feature_curves.clear();
    if (!options.feature_edges.empty()) s.feature_curves = feature_curves_from_edges(t, options.feature_edges);
    if (options.extract) {
      std::vector<std::uint8_t> used(t.num_edges(), 0);
      for (const Feature_curve& c : s.feature_curves)
        for (index_t h : c.halfedges) used[t.edge(h)] = 1;
      std::vector<Feature_curve> extracted = extract_feature_curves(t, s.theta, options.curves, used);
      s.feature_curves.insert(s.feature_curves.end(), extracted.begin(), extracted.end());
    }
  }
};

//! Greedy or seeded random path flipping (4.2.2.2; keys `search`, `seed`). Reads: graph,
//! θ, cost, speed. Writes: graph, layout, pf_operations; listed as "path_flipping".
//! `options.cost` and `options.progress` are not read: the pipeline's α, ε
//! (`Pipeline::cost`) and its visitor are.
struct Path_flipping_stage : Bound_parameters<Path_flipping_stage, Path_flipping_options> {
  static constexpr const char* name = "path_flipping";
  Path_flipping_options options;
  static const Bindings& bindings() {
    using O = Path_flipping_options;
    static const Bindings b = {
        {{"search", "4.2.2.2", "-", 0, 0, "path-flipping search strategy"},
         &O::search,
         {{"greedy", Pf_search::greedy}, {"random", Pf_search::random}}},
        {{"seed", "", "integer", 0, 4294967295.0, "seed of the random search"}, &O::seed}};
    return b;
  }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return s.has_graph && s.failure.empty(); }
  void run(Pipeline_state& s, Stage_record& record) const {
    Path_flipping_options po = options;
    po.cost = s.cost;
    po.progress = s.progress;
    Path_flipping_result pr = with_tracing_speed(
        s, [&](const auto& speed) { return flip_paths(*s.mesh, s.theta, speed, std::move(s.graph), po); });
    s.pf_operations = pr.operations;
    set_graph(s, std::move(pr.graph), record, name);
  }
};

//! Flat-path removal (4.2.3; key `eta`): G_W never rises, the layout stays valid.
//! Reads: graph, θ, cost, speed. Writes: graph, layout, removed_paths; listed as
//! "flat_path_removal". `options.cost` is not read: the pipeline's α, ε are.
struct Flat_path_removal_stage : Bound_parameters<Flat_path_removal_stage, Flat_path_removal_options> {
  static constexpr const char* name = "flat_path_removal";
  Flat_path_removal_options options;
  static const Bindings& bindings() {
    static const Bindings b = {{{"eta", "eta, 4.2.3", "cost", -HUGE_VAL, HUGE_VAL,
                                 "paths with cost above eta are candidates for flat-path removal"},
                                &Flat_path_removal_options::eta}};
    return b;
  }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return s.has_graph && s.failure.empty(); }
  void run(Pipeline_state& s, Stage_record& record) const {
    Flat_path_removal_options fo = options;
    fo.cost = s.cost;
    Flat_path_removal_result fr = with_tracing_speed(
        s, [&](const auto& speed) { return remove_flat_paths(*s.mesh, s.theta, speed, std::move(s.graph), fo); });
    s.removed_paths = fr.removed;
    set_graph(s, std::move(fr.graph), record, name);
  }
};

} // namespace quadpart

#endif
