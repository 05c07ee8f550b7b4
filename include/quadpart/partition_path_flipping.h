//! \file partition_path_flipping.h
//! The path-flipping pipeline `pf` (thesis 4.2; doc/decisions.md, "pf stages"):
//! 1. `tracing`: feature curves (4.2.2.3, extracted with ρ and τ, plus the user's
//!    feature edges) as fixed paths and seeds of the speed-control tracer (SC, 4.2.2.1);
//! 2. `path_flipping`: greedy (or seeded random) PF search (4.2.2.2);
//! 3. `flat_path_removal`: removal of paths with F(W) > η (4.2.3).
//! Each stage can be switched off; G_W never rises from one stage to the next. The plain
//! MCG (Eppstein, 2.2.1) is traced too, as the `reference` of report.json.
//!
//! \code
//!   quadpart::Quad_mesh m = quadpart::make_quad_mesh(soup);
//!   quadpart::Path_flipping_partition r = quadpart::partition_path_flipping(m);
//!   // r.layout.face_patch, r.stages[i].global_cost, r.reference_cost ...
//!   // or on any FaceGraph, writing the caller's property maps:
//!   std::size_t n = quadpart::partition_path_flipping(surface_mesh, face_patch_map, edge_boundary_map);
//! \endcode
#ifndef QUADPART_PARTITION_PATH_FLIPPING_H
#define QUADPART_PARTITION_PATH_FLIPPING_H

#include <quadpart/exceptions.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/optimisation/flip_paths.h>
#include <quadpart/optimisation/remove_flat_paths.h>
#include <quadpart/optimisation/trace_with_feature_curves.h>
#include <quadpart/pipeline/path_flipping_stages.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/tracing_stages.h>
#include <quadpart/structure/extract_feature_curves.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <chrono>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadpart {

//! Options of `pf`: the options of its stages' algorithms (the keys are bound by the
//! stages, pipeline/path_flipping_stages.h and tracing_stages.h).
struct Path_flipping_partition_options {
  Path_cost_parameters cost;  //!< α, ε of F(W) (4.1), for every stage
  //! ρ, τ (4.2.2.3), `extract` (seed the tracer with extracted curves), the user's
  //! `feature_edges` (vertex pairs), and the tagging of 4.2.2.3: "edges of H sharing a
  //! quad element with feature curve edges can be tagged" (left out of H, so that no two
  //! curves run one quad apart), the thesis' "can" kept as `curves.tag_neighbours`. Off
  //! here, following 4.2.3 (discussion of Fig. 4.14): the deviation where a crease is
  //! spread over two parallel edge lines "can be eliminated by ... not tagging the
  //! neighborhood of the feature curves", and such creases end up on patch boundaries on
  //! both lines (feature coverage θ > 45°, tagged → untagged: drillhole 0.920 → 0.989 with
  //! 43 → 62 patches against MCG's 46; chair 0.56 → 0.88, neptune 0.76 → 0.85; ≥ 0.95 on
  //! all five CAD meshes). Untagged curves close off a non-disk region on a few meshes
  //! (olympic, neptune); the tracing then drops the curves next to it
  //! (optimisation/trace_with_feature_curves.h).
  Feature_curve_extraction_options features;
  Speed_control_tracing_options tracing;  //!< γ of SC (4.2.2.1), the tracer's options, the curve fallback
  Path_flipping_options flipping;         //!< `search`, `seed` (its `cost`, `progress`: not read)
  Flat_path_removal_options removal;      //!< η of the flat-path removal (4.2.3; its `cost`: not read)
  // Stage switches.
  bool path_flipping = true;
  bool flat_path_removal = true;
  bool trace_reference = true;  //!< also trace the plain MCG
};

//! One entry of report.json's `stages`.
struct Pipeline_stage {
  std::string name; //!< "tracing", "path_flipping" or "flat_path_removal"
  double global_cost = 0.0;
  std::size_t paths = 0, patches = 0;
  double milliseconds = 0.0;
};

struct Path_flipping_partition {
  Motorcycle_graph graph;
  Patch_layout layout;
  std::vector<Pipeline_stage> stages;
  std::vector<Feature_curve> feature_curves; //!< the curves given to the tracer (user ones first)
  //! Extracted curves left out because their integration gave an invalid layout.
  std::size_t feature_curves_dropped = 0;
  double reference_cost = 0.0;               //!< G_W of the plain MCG
  std::size_t reference_paths = 0, reference_patches = 0;
  std::vector<double> theta;                 //!< θ(e), degrees
  std::size_t pf_operations = 0, removed_paths = 0;
};

//! Options of `feature_coverage` (report.json `feature_edges`, key `feature_angle`).
struct Feature_coverage_options {
  double angle = 45.0;  //!< degrees: edges with θ above it count as feature edges
};

//! The key `feature_angle`, a report metric: `Feature_coverage_options::angle`.
inline const Parameter_bindings<Feature_coverage_options>& feature_coverage_bindings() {
  static const Parameter_bindings<Feature_coverage_options> b = {
      {{"feature_angle", "(report metric)", "deg", 0, 180,
        "edges with dihedral angle above it count as feature edges in report.json"},
       &Feature_coverage_options::angle}};
  return b;
}

//! Share of the edges with θ > `o.angle` that lie on a patch boundary (report.json
//! `feature_edges`); 1 when there is none.
inline double feature_coverage(const Quad_topology& t, const std::vector<double>& theta, const Patch_layout& L,
                               const Feature_coverage_options& o = {}) {
  std::size_t total = 0, on = 0;
  for (index_t e = 0; e < t.num_edges(); ++e)
    if (theta[e] > o.angle) {
      ++total;
      on += L.edge_is_patch_boundary[e] ? 1 : 0;
    }
  return total == 0 ? 1.0 : double(on) / double(total);
}

//! The stages of `pf` (thesis 4.2, doc/decisions.md "pf stages"), each slot `Default` or a
//! replacement model of `PipelineStage`.
template <class FeatureCurves = Default, class Tracing = Default, class Flipping = Default, class Removal = Default>
using Path_flipping_pipeline =
    Pipeline<Reference_mcg_stage, typename Default::Get<FeatureCurves, Feature_curve_extraction_stage>::type,
             typename Default::Get<Tracing, Speed_control_tracing_stage>::type,
             typename Default::Get<Flipping, Path_flipping_stage>::type,
             typename Default::Get<Removal, Flat_path_removal_stage>::type>;

//! `pf` with the options `o`.
inline Path_flipping_pipeline<> make_path_flipping_pipeline(const Path_flipping_partition_options& o) {
  Path_flipping_pipeline<> p;
  p.cost = o.cost;
  p.stage<1>().options = o.features;
  p.stage<2>().options = o.tracing;
  p.stage<3>().options = o.flipping;
  p.stage<4>().options = o.removal;
  p.enable<0>(o.trace_reference), p.enable<3>(o.path_flipping), p.enable<4>(o.flat_path_removal);
  return p;
}

//! The result of a `pf` run from its state.
inline Path_flipping_partition path_flipping_partition(Pipeline_state&& s) {
  Path_flipping_partition r;
  r.graph = std::move(s.graph), r.layout = std::move(s.layout), r.theta = std::move(s.theta);
  r.feature_curves = std::move(s.feature_curves), r.feature_curves_dropped = s.feature_curves_dropped;
  if (s.reference_mcg)
    r.reference_cost = s.reference_mcg->global_cost, r.reference_paths = s.reference_mcg->paths,
    r.reference_patches = s.reference_mcg->patches;
  for (const Stage_record& x : s.stages)
    r.stages.push_back(Pipeline_stage{x.name, x.global_cost, x.paths, x.patches, x.milliseconds});
  r.pf_operations = s.pf_operations, r.removed_paths = s.removed_paths;
  return r;
}

//! Runs the `pf` pipeline on a validated quad mesh; `visitor` (pipeline/pipeline.h) sees
//! the stages and, with a `progress` member, every path-flipping operation (progress.h).
//! \throws Invalid_parameter for bad options.
template <typename Visitor = Pipeline_visitor>
Path_flipping_partition partition_path_flipping(const Quad_mesh& m, const Path_flipping_partition_options& o = {},
                                                Visitor&& visitor = Visitor()) {
  return path_flipping_partition(make_path_flipping_pipeline(o).run(m, visitor));
}

//! The `pf` pipeline on any FaceGraph (as `partition_bimonotone`, in the manner of CGAL's
//! PMP): writes the patch id of every face into `face_patch_map` (key `face_descriptor`)
//! and whether every edge is a patch boundary (or a mesh-boundary edge) into
//! `edge_is_patch_boundary_map` (key `edge_descriptor`, value convertible from bool).
//! Returns the number of patches; the layout is the one of the `Quad_mesh` overload on
//! `make_quad_mesh(g, np).mesh`.
//! \param np optional `vertex_point_map`
//! \throws as the `Quad_mesh` overload; Invalid_input when `g` is not a valid quad mesh
template <typename FaceGraph, typename FacePatchMap, typename EdgeIsPatchBoundaryMap,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!std::is_same<FaceGraph, Quad_mesh>::value>>
std::size_t partition_path_flipping(const FaceGraph& g, FacePatchMap face_patch_map,
                                    EdgeIsPatchBoundaryMap edge_is_patch_boundary_map,
                                    const Path_flipping_partition_options& o = {},
                                    const NamedParameters& np = parameters::default_values()) {
  return partition_into_maps(g, face_patch_map, edge_is_patch_boundary_map, np,
                             [&o](const Quad_mesh& m) { return partition_path_flipping(m, o).layout; });
}

} // namespace quadpart

#endif
