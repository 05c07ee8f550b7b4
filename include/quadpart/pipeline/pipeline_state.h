//! \file pipeline_state.h
//! The layout state that the stages of a pipeline (pipeline/pipeline.h, concept
//! `PipelineStage`, doc/concepts/PipelineStage.md) read and write. One state runs
//! through every stage in order; each stage documents which members it reads and
//! which it writes. Members a pipeline never touches stay empty.
#ifndef QUADPART_PIPELINE_PIPELINE_STATE_H
#define QUADPART_PIPELINE_PIPELINE_STATE_H

#include <quadpart/bimonotone/bimonotone_layout.h>
#include <quadpart/bimonotone/detect_feature_curves.h>
#include <quadpart/cut/cut_mesh_recursively.h>
#include <quadpart/cut/merge_motorcycle_graphs.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/feature_curve_particles.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/layout/complete_layout.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/progress.h>
#include <quadpart/structure/extract_feature_curves.h>
#include <quadpart/tracing/motorcycle_graph.h>
#include <quadpart/tracing/speed_policies.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace quadpart {

//! One entry of a pipeline's stage list (report.json `stages`): written by the stage
//! that wants to be listed; the pipeline adds the time.
struct Stage_record {
  std::string name;              //!< empty: the stage is not listed
  double global_cost = 0.0;      //!< G_W after the stage (quad layouts)
  std::size_t paths = 0;         //!< motorcycle paths after the stage
  std::size_t patches = 0;       //!< patches (quad layouts) or partitions (bi-monotone)
  double milliseconds = 0.0;
};

//! A motorcycle graph traced for comparison (report.json `reference`).
struct Reference_graph {
  double global_cost = 0.0;
  std::size_t paths = 0, patches = 0;
};

//! What the cut-and-merge stages (4.3.2, 4.3.3) leave behind.
struct Cut_and_merge_state {
  Feature_curve_particles feature_particles;  //!< 4.3.3 (Feature_curve_particle_stage)
  Particle_set particles;                     //!< EV and feature seeds (Mesh_cut_stage)
  Recursive_cut_result cut;                   //!< sub-meshes (Mesh_cut_stage)
  index_t junctions_before = 0;               //!< n_j of the whole mesh's base complex
  index_t junctions_after = 0;                //!< Σ n_j of the sub-meshes' base complexes
  std::vector<index_t> sub_mesh_junctions;    //!< n_j per sub-mesh
  std::vector<index_t> sub_mesh_particles;    //!< own particles per sub-mesh
  double t_cut_ms = 0.0;
  Merged_motorcycle_graph merge;              //!< PMG/CMG (Motorcycle_graph_merge_stage)
  double t_enum_ms = 0.0;
  bool converged = false;                     //!< the merge produced `Pipeline_state::graph`
  double enumeration_cost = 0.0;              //!< G_W of the merged graph
  std::string fallback;                       //!< "" or the fallback's name (Fallback_stage)
  std::string reason;                         //!< why the fallback ran
  double t_fallback_ms = 0.0;
};

//! What the bi-monotone stages (ch. 3) leave behind.
struct Bimonotone_state {
  Patch_layout emg_layout;                    //!< the EMG partitions (3.3)
  std::vector<Vec3> face_normals;             //!< from the region traits
  std::vector<double> face_nonflatness;       //!< F_i, from the traits
  std::vector<double> edge_normal_difference; //!< per edge, from the traits
  Feature_detection features;                 //!< 3.4
  std::vector<std::uint8_t> edge_is_screened; //!< 3.6.2, per edge
  Bimonotone_layout qrg_layout;               //!< after QRG (3.5)
  Bimonotone_layout layout;                   //!< the current partitions
  bool has_layout = false;
};

//! What the fitting stages leave behind.
struct Fitting_state {
  Patch_surfaces patches;          //!< quad patches (Patch_fitting_stage)
  Deviation_report deviation;      //!< both directions, quad patches
  Patch_continuity continuity;     //!< G0/G1 across patch boundaries
  Partition_surfaces partitions;   //!< trimmed bi-monotone surfaces (Bimonotone_fitting_stage)
  bool fitted = false;
};

//! The shared state of a pipeline run. It points to the mesh it ran on (`mesh`): a state
//! must not outlive that `Quad_mesh`.
struct Pipeline_state {
  const Quad_mesh* mesh = nullptr;                 //!< the input, validated
  std::vector<double> theta;                       //!< θ(e) in degrees (the region traits may replace it)
  Path_cost_parameters cost;                       //!< α, ε of F(W) (keys `alpha`, `epsilon`)
  std::chrono::steady_clock::time_point start;     //!< when the run began (time limits)

  // Quad layouts (motorcycle graphs and their patches).
  Motorcycle_graph graph;                          //!< the current motorcycle graph
  bool has_graph = false;
  Patch_layout layout;                             //!< patches of `graph`
  std::optional<Speed_control> speed_control;      //!< the speed `graph` was traced with; none: constant
  std::optional<Reference_graph> reference_mcg;    //!< plain MCG (Reference_mcg_stage)
  std::vector<Feature_curve> feature_curves;       //!< tracer seeds (4.2.2.3), user curves first
  std::size_t feature_curves_dropped = 0;
  std::size_t pf_operations = 0, removed_paths = 0;

  Cut_and_merge_state cut_and_merge;
  Bimonotone_state bimonotone;
  Fitting_state fitting;

  //! A stage that could not produce its result says why here; later stages whose
  //! `applies` needs that result are skipped until a stage that recovers (e.g.
  //! `Fallback_stage`) clears it.
  std::string failure;
  std::string stopped_before;                      //!< the stage a visitor stopped before, if any
  std::vector<Stage_record> stages;
  //! Set by `Pipeline::run` when its visitor has `progress(const Progress_event&)`
  //! (progress.h); stages that run long report through it. Empty otherwise.
  Progress_callback progress;

  const Quad_topology& topology() const { return mesh->topology; }
};

//! Sets `state.graph` and its layout, completed (layout/complete_layout.h: regions that
//! are no structured disk get extra fixed paths, which G_W counts), and a record with
//! G_W, paths and patches. `layout.completion` sums what completion added over the
//! stages so far.
inline void set_graph(Pipeline_state& s, Motorcycle_graph g, Stage_record& record, const char* name) {
  const Layout_completion before = s.layout.completion;
  s.graph = std::move(g);
  s.has_graph = true;
  s.layout = Patch_layout();  // release the previous layout before building the next (peak memory)
  s.layout = compute_patch_layout(*s.mesh, s.graph);
  s.layout.completion = before;
  complete_layout(*s.mesh, s.graph, s.layout, s.theta, s.cost);
  record.name = name;
  record.global_cost = global_path_cost(s.graph, s.topology(), s.theta, s.cost);
  record.paths = s.graph.num_paths();
  record.patches = s.layout.num_patches();
}

//! Calls `f(speed)` with the speed policy `state.graph` was traced with.
template <typename F>
decltype(auto) with_tracing_speed(const Pipeline_state& s, F&& f) {
  if (s.speed_control) return f(*s.speed_control);
  return f(Constant_speed{});
}

} // namespace quadpart

#endif
