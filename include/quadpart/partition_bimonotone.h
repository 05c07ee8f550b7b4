//! \file partition_bimonotone.h
//! The bi-monotone pipeline (thesis ch. 3, Fig. 3.2; doc/decisions.md pipeline `bimonotone`):
//! 1. `emg`: the extended motorcycle graph (3.3: constant speed, crease branching at T_ψ)
//!    and its patch layout (annuli split into disks);
//! 2. `feature_detection`: feature regions and feature curves inside the EMG partitions
//!    (3.4: T_Γ, T_φ, T_ρ);
//! 3. `qrg`: quadrivial region growing between the feature curves and the EMG edges
//!    (3.5: P_β);
//! 4. `screening`: EMG partition boundaries dominated by non-flat edges become feature
//!    curves too (3.6.2: T_Γ);
//! 5. `pci`: planar detection and merging (3.6.1: T_Γ0) and partition growing (3.6.3: P_β).
//! The measures (normals, F_i, edge normal differences, ζ, energy, planarity) come from a
//! `BimonotoneRegionTraits` model (bimonotone/bimonotone_region_traits.h).
//!
//! \code
//!   quadpart::Quad_mesh m = quadpart::make_quad_mesh(soup);
//!   quadpart::Bimonotone_partitioning r = quadpart::partition_bimonotone(m, {});
//!   // r.layout.face_patch, r.layout.checks.all(), r.stages[k].partitions ...
//! \endcode
#ifndef QUADPART_PARTITION_BIMONOTONE_H
#define QUADPART_PARTITION_BIMONOTONE_H

#include <quadpart/layout/region_layout.h>
#include <quadpart/bimonotone/bimonotone_region_traits.h>
#include <quadpart/bimonotone/detect_feature_curves.h>
#include <quadpart/bimonotone/improve_partition_configuration.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/quadrivial_region_growing.h>
#include <quadpart/bimonotone/screen_partition_boundaries.h>
#include <quadpart/exceptions.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/put_property_maps.h>
#include <quadpart/pipeline/bimonotone_stages.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadpart {

//! Options of the `bimonotone` pipeline: the options of its stages' algorithms (the keys
//! are bound by the stages, pipeline/bimonotone_stages.h), then the stage switches. T_Γ,
//! P_β and T_Γ0 are each read by two steps, which hold them apart: the key (e.g.
//! `Pipeline::set("shape", ...)`) sets both.
struct Bimonotone_partition_options {
  Crease_branching_options emg;            //!< T_ψ (3.3)
  Feature_detection_options detection;     //!< T_Γ, T_φ, T_ρ (3.4) and its readings
  Qrg_options qrg;                         //!< P_β (3.5) and the QRG readings (quadrivial_region_growing.h)
  Screening_options screen;                //!< T_Γ of the screening (3.6.2)
  Planar_detection_options planar;         //!< T_Γ0 of the planar flags (3.6.1)
  Partition_configuration_options improvement;  //!< P_β, T_Γ0 of PCI (3.6.1, 3.6.3) and its readings
  // Stage switches: a switched-off stage is skipped and listed nowhere.
  bool feature_detection = true;       //!< 3.4; off: QRG sees no feature curve
  bool screening = true;               //!< 3.6.2; off: no EMG boundary becomes a feature
  bool pci = true;                     //!< 3.6.1 merging and 3.6.3 growing; off: the QRG partitions
};

//! One entry of report.json's `stages` for this pipeline.
struct Bimonotone_stage {
  std::string name;            //!< "emg", "feature_detection", "qrg", "screening", "pci"
  std::size_t partitions = 0;  //!< partitions after the stage (EMG patches for the first two)
  double milliseconds = 0.0;
};

//! Everything the pipeline computed.
struct Bimonotone_partitioning {
  Motorcycle_graph graph;            //!< the EMG (3.3)
  Patch_layout emg_layout;           //!< its patches, each a structured disk
  Feature_detection features;        //!< feature regions and curves (3.4)
  std::vector<std::uint8_t> edge_is_screened;  //!< per edge: screened EMG boundary (3.6.2)
  Bimonotone_layout qrg_layout;      //!< after QRG (features: the detected curves)
  //! The final layout (after screening and PCI). Its `edge_is_feature` holds the
  //! detected curves and the screened EMG boundaries.
  Bimonotone_layout layout;
  std::vector<Bimonotone_stage> stages;
  std::vector<Vec3> face_normals;            //!< from the traits
  std::vector<double> face_nonflatness;      //!< F_i, from the traits
  std::vector<double> edge_normal_difference; //!< per edge, from the traits
  std::vector<double> theta;                 //!< θ(e), degrees (geometry/dihedral_angles.h)
};

//! The stages of the bi-monotone pipeline (thesis Fig. 3.2), each slot `Default` or a
//! replacement model of `PipelineStage` (pipeline/bimonotone_stages.h).
template <class Traits = Bimonotone_region_traits, class Emg = Default, class Features = Default, class Qrg = Default,
          class Screening = Default, class Pci = Default>
using Bimonotone_pipeline =
    Pipeline<typename Default::Get<Emg, Emg_partition_stage>::type, Region_measure_stage<Traits>,
             typename Default::Get<Features, Feature_detection_stage>::type,
             typename Default::Get<Qrg, Qrg_stage<Traits>>::type,
             typename Default::Get<Screening, Screening_stage>::type, Planar_detection_stage<Traits>,
             typename Default::Get<Pci, Pci_stage<Traits>>::type>;

//! The bi-monotone pipeline with the options `o` and the measures of `traits`.
template <class Traits = Bimonotone_region_traits>
Bimonotone_pipeline<Traits> make_bimonotone_pipeline(const Bimonotone_partition_options& o, const Traits& traits = Traits()) {
  Bimonotone_pipeline<Traits> p(Emg_partition_stage{}, Region_measure_stage<Traits>(traits),
                                Feature_detection_stage{}, Qrg_stage<Traits>(traits), Screening_stage{},
                                Planar_detection_stage<Traits>(traits), Pci_stage<Traits>(traits));
  p.template stage<0>().options = o.emg;
  p.template stage<2>().options = o.detection;
  p.template stage<3>().options = o.qrg;
  p.template stage<4>().options = o.screen;
  p.template stage<5>().options = o.planar;
  p.template stage<6>().options = o.improvement;
  p.template enable<2>(o.feature_detection), p.template enable<4>(o.screening), p.template enable<6>(o.pci);
  return p;
}

//! The result of a bi-monotone run from its state.
inline Bimonotone_partitioning bimonotone_partitioning(Pipeline_state&& s) {
  Bimonotone_state& b = s.bimonotone;
  Bimonotone_partitioning r{std::move(s.graph), std::move(b.emg_layout), std::move(b.features),
                            std::move(b.edge_is_screened), std::move(b.qrg_layout), std::move(s.layout), {},
                            std::move(b.face_normals), std::move(b.face_nonflatness),
                            std::move(b.edge_normal_difference), std::move(s.theta)};
  for (const Stage_record& x : s.stages) r.stages.push_back(Bimonotone_stage{x.name, x.patches, x.milliseconds});
  return r;
}

//! Runs the bi-monotone pipeline on a validated quad mesh.
//! \tparam Traits a model of `BimonotoneRegionTraits`
//! \throws Invalid_parameter for an option out of range (naming the key)
template <class Traits = Bimonotone_region_traits>
Bimonotone_partitioning partition_bimonotone(const Quad_mesh& m, const Bimonotone_partition_options& o,
                                             const Traits& traits = Traits()) {
  return bimonotone_partitioning(make_bimonotone_pipeline(o, traits).run(m));
}

//! The bi-monotone pipeline on any FaceGraph: writes the final partition id of every face
//! into `face_partition_map` (key `face_descriptor`) and whether every edge is a partition
//! boundary (or a mesh-boundary edge) into `edge_is_partition_boundary_map` (key
//! `edge_descriptor`, value convertible from bool). Returns the number of partitions.
//! \param np optional `vertex_point_map`
//! \throws as the `Quad_mesh` overload; Invalid_input when `g` is not a valid quad mesh
template <class Traits = Bimonotone_region_traits, typename FaceGraph, typename FacePartitionMap,
          typename EdgeIsPartitionBoundaryMap, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!std::is_same<FaceGraph, Quad_mesh>::value>>
std::size_t partition_bimonotone(const FaceGraph& g, FacePartitionMap face_partition_map,
                                 EdgeIsPartitionBoundaryMap edge_is_partition_boundary_map,
                                 const Bimonotone_partition_options& o = {},
                                 const NamedParameters& np = parameters::default_values(),
                                 const Traits& traits = Traits()) {
  return partition_into_maps(g, face_partition_map, edge_is_partition_boundary_map, np,
                             [&](const Quad_mesh& m) { return partition_bimonotone(m, o, traits).layout; });
}

}  // namespace quadpart

#endif
