//! \file partition_cut_and_merge.h
//! The enumeration pipeline `enum` (thesis 4.3, Fig. 4.28): cut-and-merge based
//! motorcycle-graph enumeration.
//! 1. Feature curves far from extraordinary vertices get two opposite particles at their
//!    middle (4.3.3; enumeration/feature_curve_particles.h: ρ, τ, ζ).
//! 2. Mesh cut (4.3.2): Boykov–Kolmogorov graph cuts, repeated until every sub-mesh's
//!    quasi-complexity U, measured on the input mesh restricted to the sub-mesh's
//!    vertices, is below χ (cut/cut_mesh_recursively.h, `Sub_mesh_complexity::restricted`).
//! 3. Enumeration and merging (4.3.1, 4.3.2): PMG, then CMG until the whole mesh has a
//!    valid motorcycle graph (cut/merge_motorcycle_graphs.h), selected by G_W (4.1); no
//!    enumeration reaches 2^(χ+2) graphs.
//! 4. Flat-boundary removal (4.3.4, "Flat boundary removal", as in 4.2.3; η):
//!    optimisation/remove_flat_paths.h, G_W never rises, the layout stays valid.
//!
//! Seeded by pf (`enum_seed` = pf, the default; `none` is the thesis alone): before 1,
//! the `pf` pipeline runs; the seeds of its paths at regular vertices join the particles
//! (pipeline/cut_and_merge_stages.h, `Pf_seed_stage`); in 3, its graph, as tracks of the
//! particles, is the start (or the settled CMG union when better) of a descent that
//! re-enumerates each sub-mesh with its boundary held and pf's tracks as the incumbent,
//! taking a step only when G_W falls; after 4, pf's final graph is taken when it is
//! still better (`Pf_guard_stage`). So G_W(enum) ≤ G_W(pf), and a merge that does not
//! settle needs no fallback.
//!
//! Whole-mesh enumeration (4.3.1) is the case where the whole mesh has U < χ: there is
//! one sub-mesh, no cut and no free particle, and the merge is one enumeration of the
//! whole mesh (χ up to 64 in the parameter table).
//!
//! Failure is never hidden: when the merge does not converge (CMG bound, `max_graphs`,
//! `time_limit_s`, a sub-mesh without valid tracks, or a union that fails the whole-mesh
//! checks), the result is the `pf` pipeline's layout (partition_path_flipping.h) with
//! `converged == false`, `fallback == "pf"` and the reason; the figures of the
//! enumeration that ran are kept, but the graph is not an enumeration result.
//!
//! \code
//!   quadpart::Cut_and_merge_options o;
//!   o.cut.chi = 24;                           // the algorithms' own options structs
//!   quadpart::Cut_and_merge_partition r = quadpart::partition_cut_and_merge(mesh, o);
//!   // r.converged, r.layout, r.junctions_before / after, r.merge.enumerations ...
//! \endcode
#ifndef QUADPART_PARTITION_CUT_AND_MERGE_H
#define QUADPART_PARTITION_CUT_AND_MERGE_H

#include <quadpart/cut/cut_mesh_recursively.h>
#include <quadpart/cut/merge_motorcycle_graphs.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/enumeration/feature_curve_particles.h>
#include <quadpart/exceptions.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/optimisation/remove_flat_paths.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/pipeline/cut_and_merge_stages.h>
#include <quadpart/pipeline/path_flipping_stages.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/tracing/speed_policies.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadpart {

//! Options of `enum`: the options of its stages' algorithms (the keys are bound by the
//! stages, pipeline/cut_and_merge_stages.h).
struct Cut_and_merge_options {
  Path_cost_parameters cost;                 //!< α, ε of F(W) (4.1), for every stage and the fallback
  Feature_particle_parameters particles;     //!< ρ, τ, ζ (4.3.3)
  //! `enum_seed`: pf's graph seeds the merge (its seeds join the particles, the descent
  //! starts from it, its final graph is taken when better) or, `none`, the thesis alone.
  Enumeration_seed_options seed;
  //! χ (4.3.2), c_i = length + 1 in U, the energy W_h, W_l, m_1, m_2, λ; U is measured on
  //! the input mesh restricted to each sub-mesh (`Sub_mesh_complexity::restricted`).
  //! `feature_particles` is not read: the particles of 4.3.3 are.
  Recursive_cut_options cut = internal::restricted_cut_options();
  //! B4′ (4.3.1, improved algorithm), `max_graphs` over all enumerations, `time_limit_s`
  //! for cut and merge together, `threads` of each enumeration, the bound on PMG + CMG
  //! iterations (`enumeration.cost`, `progress`: not read).
  Merge_options merge;
  Flat_path_removal_options removal;         //!< η of the flat-boundary removal (4.2.3; `cost`: not read)
  // Stage switches.
  bool feature_curves = true;                //!< place feature-curve particles (4.3.3)
  bool flat_path_removal = true;             //!< remove flat boundaries (η)
  //! Options of the `pf` seed and fallback, their own (ρ is that of 4.2.2.3; the keys `eta`,
  //! `feature_curve_angle`, `min_feature_length` of `Pipeline::set` reach them too). Its
  //! `cost` is not read: pf's G_W is measured with the α, ε above, as the enumeration's.
  Path_flipping_partition_options fallback;
};

//! One sub-mesh (the table of 4.3.2 and Fig. 4.24).
struct Cut_and_merge_sub_mesh {
  index_t faces = 0, vertices = 0;
  index_t depth = 0;
  double quasi_complexity = 0;      //!< U before merging (own particles only)
  index_t particles = 0;            //!< own particles (seeds in its vertex set)
  index_t junctions = 0;            //!< n_j of its base complex before merging
  Cut_stop stop = Cut_stop::simple_enough;
  std::string note;                 //!< why it was not cut further, when U ≥ χ
};

//! Result of `partition_cut_and_merge`.
struct Cut_and_merge_partition {
  Motorcycle_graph graph;
  Patch_layout layout;
  double global_cost = 0;           //!< G_W of `graph`
  bool converged = false;           //!< the enumeration produced `graph` (no fallback)
  std::string fallback;             //!< "" or "pf"
  std::string reason;               //!< why the fallback was taken
  double enumeration_cost = 0;      //!< G_W of the merged graph before flat-boundary removal
  std::size_t removed_paths = 0;    //!< flat boundaries removed
  index_t junctions_before = 0;     //!< n_j of the whole mesh's base complex (same particles)
  index_t junctions_after = 0;      //!< Σ n_j of the sub-meshes' base complexes
  std::vector<Cut_and_merge_sub_mesh> sub_meshes;
  std::vector<Cut_record> cuts;
  Merged_motorcycle_graph merge;    //!< enumerations per sub-mesh and iteration, status
  Feature_curve_particles feature_particles;
  Particle_set particles;           //!< the particles enumerated (4.3.3 and the seed's, after the extraordinary vertices')
  bool seeded = false;              //!< pf seeded the merge (`enum_seed` pf)
  double pf_cost = 0;               //!< G_W of pf's graph (seeded runs)
  bool took_pf = false;             //!< pf's final graph had the lower G_W and is the result
  bool equals_pf = false;           //!< the result has pf's edges (seeded runs)
  std::vector<double> theta;        //!< θ(e), degrees
  double t_cut_ms = 0, t_enum_ms = 0, t_flat_ms = 0, t_fallback_ms = 0;
};

//! The stages of `enum` (thesis Fig. 4.28), each slot `Default` or a replacement model
//! of `PipelineStage`, with the pf seed (`enum_seed`) after the particles and its guard
//! after the removal; `Fallback` runs when the merge does not converge.
template <class Particles = Default, class Cut = Default, class Merge = Default, class Removal = Default,
          class Fallback = Default>
using Cut_and_merge_pipeline =
    Pipeline<typename Default::Get<Particles, Feature_curve_particle_stage>::type, Pf_seed_stage<Path_flipping_pipeline<>>,
             typename Default::Get<Cut, Mesh_cut_stage>::type, typename Default::Get<Merge, Motorcycle_graph_merge_stage>::type,
             typename Default::Get<Removal, Flat_path_removal_stage>::type, Pf_guard_stage,
             typename Default::Get<Fallback, Fallback_stage<Path_flipping_pipeline<>>>::type>;

//! `enum` with the options `o`; the seed and the fallback are `pf` with `o.fallback` (α, ε: `o.cost`).
inline Cut_and_merge_pipeline<> make_cut_and_merge_pipeline(const Cut_and_merge_options& o) {
  Cut_and_merge_pipeline<> p;
  p.cost = o.cost;
  p.stage<0>().options = o.particles;
  p.stage<1>().options = o.seed;
  p.stage<1>().pipeline = make_path_flipping_pipeline(o.fallback);
  p.stage<2>().options = o.cut;
  p.stage<3>().options = o.merge;
  p.stage<4>().options = o.removal;
  p.stage<6>().pipeline = make_path_flipping_pipeline(o.fallback);
  p.enable<0>(o.feature_curves), p.enable<4>(o.flat_path_removal);
  return p;
}

//! The result of an `enum` run on `m` from its state.
inline Cut_and_merge_partition cut_and_merge_partition(const Quad_mesh& m, Pipeline_state&& s) {
  Cut_and_merge_state& c = s.cut_and_merge;
  Cut_and_merge_partition r;
  for (std::size_t k = 0; k < c.cut.sub_meshes.size(); ++k) {
    const Cut_sub_mesh& x = c.cut.sub_meshes[k];
    r.sub_meshes.push_back({static_cast<index_t>(x.face_to_parent.size()), static_cast<index_t>(x.vertices.size()),
                            x.depth, x.quasi_complexity, c.sub_mesh_particles[k], c.sub_mesh_junctions[k], x.stop, x.note});
  }
  r.graph = std::move(s.graph), r.layout = std::move(s.layout);
  r.global_cost = global_path_cost(r.graph, m.topology, s.theta, s.cost);
  r.converged = c.converged, r.fallback = c.fallback, r.reason = c.reason, r.enumeration_cost = c.enumeration_cost;
  r.removed_paths = c.converged ? s.removed_paths : 0;
  r.junctions_before = c.junctions_before, r.junctions_after = c.junctions_after, r.cuts = std::move(c.cut.cuts);
  r.merge = std::move(c.merge), r.feature_particles = std::move(c.feature_particles), r.theta = std::move(s.theta);
  r.particles = std::move(c.particles);
  r.seeded = r.merge.seeded, r.pf_cost = c.pf_cost, r.took_pf = c.took_pf, r.equals_pf = c.equals_pf;
  r.t_cut_ms = c.t_cut_ms, r.t_enum_ms = c.t_enum_ms, r.t_fallback_ms = c.t_fallback_ms;
  for (const Stage_record& x : s.stages)
    if (x.name == Flat_path_removal_stage::name) r.t_flat_ms = x.milliseconds;
  return r;
}

//! Runs `enum` on a validated quad mesh; `visitor` (pipeline/pipeline.h) sees the
//! stages and, with a `progress` member, every sub-mesh enumeration (progress.h).
//! \throws Invalid_parameter for bad options.
template <typename Visitor = Pipeline_visitor>
Cut_and_merge_partition partition_cut_and_merge(const Quad_mesh& m, const Cut_and_merge_options& o = {},
                                                Visitor&& visitor = Visitor()) {
  return cut_and_merge_partition(m, make_cut_and_merge_pipeline(o).run(m, visitor));
}

//! `enum` on any FaceGraph (as `partition_bimonotone`): writes the patch id of every face
//! into `face_patch_map` (key `face_descriptor`) and whether every edge is a patch
//! boundary (or a mesh-boundary edge) into `edge_is_patch_boundary_map` (key
//! `edge_descriptor`, value convertible from bool). Returns the number of patches; the
//! layout is the one of the `Quad_mesh` overload on `make_quad_mesh(g, np).mesh` (the
//! pf fallback's when the merge does not converge, as there).
//! \param np optional `vertex_point_map`
//! \throws as the `Quad_mesh` overload; Invalid_input when `g` is not a valid quad mesh
template <typename FaceGraph, typename FacePatchMap, typename EdgeIsPatchBoundaryMap,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!std::is_same<FaceGraph, Quad_mesh>::value>>
std::size_t partition_cut_and_merge(const FaceGraph& g, FacePatchMap face_patch_map,
                                    EdgeIsPatchBoundaryMap edge_is_patch_boundary_map,
                                    const Cut_and_merge_options& o = {},
                                    const NamedParameters& np = parameters::default_values()) {
  return partition_into_maps(g, face_patch_map, edge_is_patch_boundary_map, np,
                             [&o](const Quad_mesh& m) { return partition_cut_and_merge(m, o).layout; });
}

} // namespace quadpart

#endif
