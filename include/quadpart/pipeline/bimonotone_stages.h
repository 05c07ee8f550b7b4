//! \file bimonotone_stages.h
//! Stages of the bi-monotone pipeline (thesis ch. 3, Fig. 3.2; concept `PipelineStage`).
//! The measures come from a `BimonotoneRegionTraits` model (bimonotone/bimonotone_region_traits.h),
//! held by the stages that use it:
//! - `Emg_partition_stage`: the EMG (3.3) and its patches, the partitions to start from;
//! - `Region_measure_stage<Traits>`: face normals, F_i, edge normal differences, θ;
//! - `Feature_detection_stage`: feature regions and curves (3.4: T_Γ, T_φ, T_ρ);
//! - `Qrg_stage<Traits>`: quadrivial region growing (3.5: P_β);
//! - `Screening_stage`: EMG boundaries dominated by non-flat edges become features (3.6.2);
//! - `Planar_detection_stage<Traits>`: planar partitions flagged (3.6.1, T_Γ0);
//! - `Pci_stage<Traits>`: planar merging and partition growing (3.6.1, 3.6.3).
#ifndef QUADPART_PIPELINE_BIMONOTONE_STAGES_H
#define QUADPART_PIPELINE_BIMONOTONE_STAGES_H

#include <quadpart/bimonotone/bimonotone_region_traits.h>
#include <quadpart/bimonotone/detect_feature_curves.h>
#include <quadpart/bimonotone/improve_partition_configuration.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/quadrivial_region_growing.h>
#include <quadpart/bimonotone/screen_partition_boundaries.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/pipeline_state.h>
#include <quadpart/pipeline/tracing_stages.h>
#include <quadpart/tracing/crease_branching.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <cmath>
#include <string>
#include <vector>

namespace quadpart {

namespace internal {
inline void require_bimonotone_input(const Pipeline_state& s, const char* stage) {
  if (s.bimonotone.emg_layout.face_patch.empty())
    throw Invalid_parameter(std::string("stage '") + stage + "' needs the EMG partitions of Emg_partition_stage before it");
}
inline void set_partitions(Stage_record& record, const char* name, std::size_t partitions) {
  record.name = name;
  record.patches = partitions;
}
} // namespace internal

//! The EMG (3.3: constant speed, crease branching at T_ψ, key `crease_angle`) and its
//! patch layout (annuli split into disks). Writes: graph, layout, bimonotone.emg_layout,
//! per-edge feature and screening flags (all 0); listed as "emg".
struct Emg_partition_stage : Emg_tracing_stage {  // options, bindings, check, applies: T_ψ
  static constexpr const char* name = "emg";
  void run(Pipeline_state& s, Stage_record& record) const {
    Stage_record graph_record;  // the graph's G_W is report.json's `reference.emg`, not a stage
    Emg_tracing_stage::run(s, graph_record);
    Bimonotone_state& b = s.bimonotone;
    b.emg_layout = s.layout;
    const index_t ne = s.topology().num_edges();
    b.features.edge_is_feature.assign(ne, 0);
    b.edge_is_screened.assign(ne, 0);
    internal::set_partitions(record, name, b.emg_layout.num_patches());
  }
};

//! The traits' measures: face normals, F_i, edge normal differences, and θ from those
//! normals. Writes: bimonotone.face_normals, face_nonflatness, edge_normal_difference, θ.
//! Not listed.
template <class Traits = Bimonotone_region_traits>
struct Region_measure_stage : No_parameters {
  static_assert(check_bimonotone_region_traits<Traits>(), "Traits must model BimonotoneRegionTraits");
  static constexpr const char* name = "region_measures";
  Traits traits;
  explicit Region_measure_stage(const Traits& t = Traits()) : traits(t) {}
  void check() const {}
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record&) const {
    Bimonotone_state& b = s.bimonotone;
    b.face_normals = traits.face_normals(*s.mesh);
    b.face_nonflatness = traits.face_nonflatness(*s.mesh, b.face_normals);
    b.edge_normal_difference = traits.edge_normal_differences(*s.mesh, b.face_normals);
    s.theta = dihedral_angles(s.topology(), b.face_normals);
  }
};

//! Feature regions and curves inside the EMG partitions (3.4; keys `nonflatness` T_Γ,
//! `feature_length` T_φ, `feature_neighbours` T_ρ). Reads: bimonotone.emg_layout and the
//! measures, θ. Writes: bimonotone.features; listed as "feature_detection" (EMG patches).
namespace internal {
//! T_Γ: one threshold of 3.4.1, read again by the screening of 3.6.2.
inline Parameter_info nonflatness_info() {
  return {"nonflatness", "T_Gamma, 3.4.1", "-", 0, 2, "faces with non-flatness above it are non-flat"};
}
//! P_β of QRG (3.5) and of partition growing (3.6.3).
inline Parameter_info shape_info() {
  return {"shape", "P_beta, 3.5", "-", 0, HUGE_VAL, "shape control of quadrivial region growing (zeta <= P_beta)"};
}
//! T_Γ0 of planar detection and merging (3.6.1).
inline Parameter_info planarity_info() {
  return {"planarity", "T_Gamma0, 3.6.1", "-", 0, 2, "partitions with non-flatness below it are planar"};
}
} // namespace internal

struct Feature_detection_stage : Bound_parameters<Feature_detection_stage, Feature_detection_options> {
  static constexpr const char* name = "feature_detection";
  Feature_detection_options options;
  static const Bindings& bindings() {
    using O = Feature_detection_options;
    static const Bindings b = {
        {internal::nonflatness_info(), &O::nonflatness},
        {{"feature_length", "T_phi, 3.4.1", "faces", 0, 1e9, "non-flat regions shorter than this are not feature regions"},
         &O::feature_length},
        {{"feature_neighbours", "T_rho, 3.4.2", "edges", 0, 1e9,
          "edges this close to a feature curve are tagged as its neighbours"},
         &O::feature_neighbours}};
    return b;
  }
  void check() const {
    if (!(options.nonflatness >= 0.0) || !std::isfinite(options.nonflatness))
      throw Invalid_parameter("nonflatness (T_Gamma) must be a non-negative number, got " +
                              std::to_string(options.nonflatness));
  }
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record& record) const {
    internal::require_bimonotone_input(s, name);
    Bimonotone_state& b = s.bimonotone;
    b.features = detect_features(*s.mesh, b.emg_layout, b.face_nonflatness, b.edge_normal_difference, s.theta, options);
    if (b.features.edge_is_feature.empty()) b.features.edge_is_feature.assign(s.topology().num_edges(), 0);
    internal::set_partitions(record, name, b.emg_layout.num_patches());
  }
};

//! Quadrivial region growing (3.5, Algorithm 1; key `shape` P_β) between the feature
//! curves and the EMG edges. Reads: bimonotone.emg_layout, features. Writes:
//! bimonotone.qrg_layout and layout (now bi-monotone partitions); listed as "qrg". `options.seed` counts only with
//! `Qrg_seed_choice::random`, not the default: it has no key, so that no key is ever
//! silently without effect.
template <class Traits = Bimonotone_region_traits>
struct Qrg_stage : Bound_parameters<Qrg_stage<Traits>, Qrg_options> {
  static constexpr const char* name = "qrg";
  Qrg_options options;
  Traits traits;
  explicit Qrg_stage(const Traits& t = Traits()) : traits(t) {}
  using Bindings = Parameter_bindings<Qrg_options>;
  static const Bindings& bindings() {
    static const Bindings b = {{internal::shape_info(), &Qrg_options::shape}};
    return b;
  }
  void check() const {
    if (!(options.shape >= 0.0)) throw Invalid_parameter("shape (P_beta) must be non-negative, got " + std::to_string(options.shape));
  }
  bool applies(const Pipeline_state&) const { return true; }
  void run(Pipeline_state& s, Stage_record& record) const {
    internal::require_bimonotone_input(s, name);
    Bimonotone_state& b = s.bimonotone;
    b.qrg_layout = grow_quadrivial_regions(*s.mesh, b.emg_layout, b.features.edge_is_feature, options, traits);
    s.layout = b.qrg_layout;
    internal::set_partitions(record, name, b.qrg_layout.num_patches());
  }
};

//! Screening of the EMG partition boundaries (3.6.2; key `nonflatness` T_Γ): a side with
//! more than half non-flat edges becomes a feature curve, which every later partition
//! keeps on its boundary. Reads: bimonotone.emg_layout, edge normal differences, layout.
//! Writes: bimonotone.edge_is_screened, layout (its features now include the screened
//! edges); listed as "screening".
struct Screening_stage;
//! The options of `Screening_stage`.
struct Screening_options {
  double nonflatness = Feature_detection_options().nonflatness;  //!< T_Γ: the threshold of 3.4.1
};
struct Screening_stage : Bound_parameters<Screening_stage, Screening_options> {
  static constexpr const char* name = "screening";
  Screening_options options;
  static const Bindings& bindings() {
    static const Bindings b = {{internal::nonflatness_info(), &Screening_options::nonflatness}};
    return b;
  }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return s.layout.kind == Layout_kind::bimonotone_partitions; }
  void run(Pipeline_state& s, Stage_record& record) const {
    internal::require_bimonotone_input(s, name);
    Bimonotone_state& b = s.bimonotone;
    const index_t ne = s.topology().num_edges();
    b.edge_is_screened = screen_partition_boundaries(*s.mesh, b.emg_layout, b.edge_normal_difference, options.nonflatness);
    std::vector<std::uint8_t> feature = b.features.edge_is_feature;
    for (index_t e = 0; e < ne; ++e)
      if (b.edge_is_screened[e]) feature[e] = 1;
    s.layout = make_bimonotone_layout(*s.mesh, std::move(s.layout.face_patch), feature);
    internal::set_partitions(record, name, s.layout.num_patches());
  }
};

//! Planar partitions (3.6.1, the detection half; key `planarity` T_Γ0). Reads:
//! layout (bi-monotone partitions), face normals. Writes: each partition's `planar` flag. Not listed.
//! The options of `Planar_detection_stage`.
struct Planar_detection_options {
  double planarity = Partition_configuration_options().planarity;  //!< T_Γ0: PCI's (3.6.1)
};
template <class Traits = Bimonotone_region_traits>
struct Planar_detection_stage : Bound_parameters<Planar_detection_stage<Traits>, Planar_detection_options> {
  static constexpr const char* name = "planar_detection";
  Planar_detection_options options;
  Traits traits;
  explicit Planar_detection_stage(const Traits& t = Traits()) : traits(t) {}
  using Bindings = Parameter_bindings<Planar_detection_options>;
  static const Bindings& bindings() {
    static const Bindings b = {{internal::planarity_info(), &Planar_detection_options::planarity}};
    return b;
  }
  void check() const {
    if (!(options.planarity >= 0.0) || !std::isfinite(options.planarity))
      throw Invalid_parameter("planarity (T_Gamma0) must be a non-negative number, got " + std::to_string(options.planarity));
  }
  bool applies(const Pipeline_state& s) const { return s.layout.kind == Layout_kind::bimonotone_partitions; }
  void run(Pipeline_state& s, Stage_record&) const {
    for (Bimonotone_partition& p : s.layout.patches)
      p.planar = traits.is_planar(s.bimonotone.face_normals, p.faces, options.planarity);
  }
};

//! Partition configuration improvement (3.6.1 planar merging, 3.6.3 growing in energy
//! order; keys `shape` P_β, `planarity` T_Γ0), with the detected and screened curves as
//! barriers. Reads: layout (bi-monotone partitions) and measures. Writes: layout; listed as "pci".
template <class Traits = Bimonotone_region_traits>
struct Pci_stage : Bound_parameters<Pci_stage<Traits>, Partition_configuration_options> {
  static constexpr const char* name = "pci";
  Partition_configuration_options options;
  Traits traits;
  explicit Pci_stage(const Traits& t = Traits()) : traits(t) {}
  using Bindings = Parameter_bindings<Partition_configuration_options>;
  static const Bindings& bindings() {
    using O = Partition_configuration_options;
    static const Bindings b = {{internal::shape_info(), &O::shape}, {internal::planarity_info(), &O::planarity}};
    return b;
  }
  void check() const {}
  bool applies(const Pipeline_state& s) const { return s.layout.kind == Layout_kind::bimonotone_partitions; }
  void run(Pipeline_state& s, Stage_record& record) const {
    Bimonotone_state& b = s.bimonotone;
    s.layout = improve_partition_configuration(*s.mesh, s.layout, b.face_nonflatness, b.face_normals, options, traits);
    internal::set_partitions(record, name, s.layout.num_patches());
  }
};

} // namespace quadpart

#endif
