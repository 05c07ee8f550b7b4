//! \file pipeline/pipeline_state.h
//! The state that the stages of the thesis pipelines (concept `PipelineStage`,
//! doc/concepts/PipelineStage.md) read and write: one state runs through every stage in
//! order; each stage documents which members it reads and which it writes; members a
//! pipeline never touches stay empty. The engine (pipeline/pipeline.h) knows only its
//! base, `Pipeline_state_base`, and takes the state type from its stages.
#ifndef QUADPART_PIPELINE_PIPELINE_STATE_H
#define QUADPART_PIPELINE_PIPELINE_STATE_H

#include <quadpart/bimonotone/detect_feature_curves.h>
#include <quadpart/cut/cut_mesh_recursively.h>
#include <quadpart/cut/merge_motorcycle_graphs.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/feature_curve_particles.h>
#include <quadpart/fitting/fit_layout.h>
#include <quadpart/layout/complete_layout.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/pipeline/pipeline_state_base.h>
#include <quadpart/progress.h>
#include <quadpart/structure/extract_feature_curves.h>
#include <quadpart/tracing/motorcycle_graph.h>
#include <quadpart/tracing/speed_policies.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace quadpart {

//! A motorcycle graph traced for comparison (report.json `reference`).
struct Reference_graph {
  double global_cost = 0.0;
  std::size_t paths = 0, patches = 0;
};

struct Pipeline_state;

//! What the cut-and-merge stages (4.3.2, 4.3.3) leave behind.
struct Cut_and_merge_state {
  //! The `pf` run that seeds the enumeration (Pf_seed_stage), also the fallback's and the
  //! last stage's comparison; null when unseeded.
  std::shared_ptr<Pipeline_state> pf_run;
  Motorcycle_graph pf_seed_graph;             //!< pf's graph (the seed)
  std::vector<index_t> pf_seeds;              //!< its paths' seeds at regular vertices (particles)
  std::vector<char> pf_seed_vertices;         //!< per vertex: a track of the seed graph ends there
  double pf_cost = 0.0;                       //!< G_W of pf's final graph
  bool took_pf = false;                       //!< the final graph is pf's (Pf_guard_stage)
  bool equals_pf = false;                     //!< the final graph has pf's edges
  double chi = 0.0;                           //!< χ of the cut (Mesh_cut_stage)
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
  Bimonotone_layout qrg_layout;               //!< after QRG (3.5); the current partitions are `Pipeline_state::layout`
};

//! What the fitting stage leaves behind: the surfaces of the current layout, either kind
//! (fitting/fit_layout.h: `patches` for quad patches, `partitions` for bi-monotone
//! partitions, one `deviation` and one `continuity` for both).
struct Fitting_state : Layout_surfaces {
  bool fitted = false;
};

//! The state of the thesis pipelines (pf, enum, bimonotone, with fitting), which share
//! their stages: the quad layout, then one block per pipeline. The members of
//! `Pipeline_state_base` (mesh, θ, cost, clock, failure, records, progress) come first.
struct Pipeline_state : Pipeline_state_base {
  // Quad layouts (motorcycle graphs and their patches).
  Motorcycle_graph graph;                          //!< the current motorcycle graph
  bool has_graph = false;
  //! The current layout: the patches of `graph` (`Layout_kind::quad_patches`), or, from
  //! the QRG stage on, the bi-monotone partitions (`Layout_kind::bimonotone_partitions`).
  Patch_layout layout;
  std::optional<Speed_control> speed_control;      //!< the speed `graph` was traced with; none: constant
  std::optional<Reference_graph> reference_mcg;    //!< plain MCG (Reference_mcg_stage)
  std::vector<Feature_curve> feature_curves;       //!< tracer seeds (4.2.2.3), user curves first
  std::size_t feature_curves_dropped = 0;
  std::size_t pf_operations = 0, removed_paths = 0;

  Cut_and_merge_state cut_and_merge;
  Bimonotone_state bimonotone;
  Fitting_state fitting;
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

//! Copies the patch id of every face (bi-monotone pipelines: the partition id) of a run
//! on `im.mesh` into `face_patch_map` (key: the FaceGraph's `face_descriptor`) of the
//! FaceGraph `im` was made from (`make_quad_mesh(g)`). Returns the number of patches.
template <typename FaceGraph, typename FacePatchMap>
std::size_t put_face_patches(const Indexed_quad_mesh<FaceGraph>& im, const Pipeline_state& s, FacePatchMap face_patch_map) {
  if (s.layout.face_patch.size() != im.faces.size())
    throw Invalid_parameter("put_face_patches: the state holds no layout of this mesh (run a pipeline on im.mesh first)");
  put_face_ids(im, face_patch_map, s.layout.face_patch);
  return s.layout.num_patches();
}

//! Writes whether every edge of `g` is a patch (partition) boundary or a mesh-boundary
//! edge into `edge_map` (key: `edge_descriptor`, value convertible from bool).
template <typename FaceGraph, typename EdgeIsPatchBoundaryMap>
void put_patch_boundaries(const Indexed_quad_mesh<FaceGraph>& im, const FaceGraph& g, const Pipeline_state& s,
                          EdgeIsPatchBoundaryMap edge_map) {
  if (s.layout.edge_is_patch_boundary.size() != static_cast<std::size_t>(im.mesh.topology.num_edges()))
    throw Invalid_parameter("put_patch_boundaries: the state holds no layout of this mesh (run a pipeline on im.mesh first)");
  put_edge_flags(im, g, edge_map, s.layout.edge_is_patch_boundary);
}

} // namespace quadpart

#endif
