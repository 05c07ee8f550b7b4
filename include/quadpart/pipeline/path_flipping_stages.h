//! \file path_flipping_stages.h
//! Stages of the path-flipping pipeline (thesis 4.2; concept `PipelineStage`):
//! - `Feature_curve_extraction_stage`: feature curves (4.2.2.3: ρ, τ) and the user's
//!   feature edges, handed to the next tracing stage as seeds;
//! - `Path_flipping_stage`: greedy or seeded random PF search (4.2.2.2);
//! - `Flat_path_removal_stage`: removal of paths with F(W) > η (4.2.3, also 4.3.4).
//! Path flipping and flat-path removal re-trace with the speed the graph was traced with.
#ifndef QUADPART_PIPELINE_PATH_FLIPPING_STAGES_H
#define QUADPART_PIPELINE_PATH_FLIPPING_STAGES_H

#include <quadpart/io/read_feature_edges.h>
#include <quadpart/optimisation/flip_paths.h>
#include <quadpart/optimisation/remove_flat_paths.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/structure/extract_feature_curves.h>

#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! Feature curves of 4.2.2.3 (keys `feature_curve_angle` ρ, `min_feature_length` τ,
//! `features` = a file of user feature edges). Reads: θ. Writes: feature_curves (user
//! curves first, then the extracted ones in extraction order). Not listed.
struct Feature_curve_extraction_stage {
  static constexpr const char* name = "feature_curves";
  struct Options {
    double angle = 23.0;          //!< ρ, degrees
    std::size_t min_length = 8;   //!< τ, edges
    //! Tagging of the edges sharing a quad with a curve (4.2.2.3, "can be tagged"); off
    //! by default, as 4.2.3 recommends: see `Path_flipping_partition_options::tag_feature_neighbours`.
    bool tag_neighbours = false;
    bool extract = true;          //!< false: only the user's feature edges
    std::vector<std::pair<index_t, index_t>> feature_edges;  //!< user feature edges (vertex pairs)
  } options;
  static std::vector<std::string> keys() { return {"feature_curve_angle", "min_feature_length", "features"}; }
  void set(const std::string& key, const Parameter_values& v) {
    if (key == "feature_curve_angle") options.angle = internal::parameter_real(v, key);
    else if (key == "min_feature_length") options.min_length = static_cast<std::size_t>(internal::parameter_integer(v, key));
    else options.feature_edges = read_feature_edges(v.get(key, ""));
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
      Feature_curve_parameters fp;
      fp.angle = options.angle;
      fp.min_length = options.min_length;
      fp.tag_neighbours = options.tag_neighbours;
      std::vector<Feature_curve> extracted = extract_feature_curves(t, s.theta, fp, used);
      s.feature_curves.insert(s.feature_curves.end(), extracted.begin(), extracted.end());
    }
  }
};

//! Greedy or seeded random path flipping (4.2.2.2; keys `search`, `seed`). Reads: graph,
//! θ, cost, speed. Writes: graph, layout, pf_operations; listed as "path_flipping".
struct Path_flipping_stage {
  static constexpr const char* name = "path_flipping";
  struct Options {
    Pf_search search = Pf_search::greedy;
    std::uint32_t seed = 1;
    Right_hand_rule right_hand_rule = Right_hand_rule::from_right_continues;
  } options;
  static std::vector<std::string> keys() { return {"search", "seed"}; }
  void set(const std::string& key, const Parameter_values& v) {
    if (key == "search") options.search = v.get(key, "") == "random" ? Pf_search::random : Pf_search::greedy;
    else options.seed = static_cast<std::uint32_t>(internal::parameter_integer(v, key));
  }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return s.has_graph && s.failure.empty(); }
  void run(Pipeline_state& s, Stage_record& record) const {
    Path_flipping_options po;
    po.cost = s.cost;
    po.search = options.search;
    po.seed = options.seed;
    po.right_hand_rule = options.right_hand_rule;
    po.progress = s.progress;
    Path_flipping_result pr = with_tracing_speed(
        s, [&](const auto& speed) { return flip_paths(*s.mesh, s.theta, speed, std::move(s.graph), po); });
    s.pf_operations = pr.operations;
    set_graph(s, std::move(pr.graph), record, name);
  }
};

//! Flat-path removal (4.2.3; key `eta`): G_W never rises, the layout stays valid.
//! Reads: graph, θ, cost, speed. Writes: graph, layout, removed_paths; listed as
//! "flat_path_removal".
struct Flat_path_removal_stage {
  static constexpr const char* name = "flat_path_removal";
  struct Options {
    double eta = 0.1;  //!< η
    Right_hand_rule right_hand_rule = Right_hand_rule::from_right_continues;
  } options;
  static std::vector<std::string> keys() { return {"eta"}; }
  void set(const std::string& key, const Parameter_values& v) { options.eta = internal::parameter_real(v, key); }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return s.has_graph && s.failure.empty(); }
  void run(Pipeline_state& s, Stage_record& record) const {
    Flat_path_removal_options fo;
    fo.cost = s.cost;
    fo.eta = options.eta;
    fo.right_hand_rule = options.right_hand_rule;
    Flat_path_removal_result fr = with_tracing_speed(
        s, [&](const auto& speed) { return remove_flat_paths(*s.mesh, s.theta, speed, std::move(s.graph), fo); });
    s.removed_paths = fr.removed;
    set_graph(s, std::move(fr.graph), record, name);
  }
};

} // namespace quadpart

#endif
