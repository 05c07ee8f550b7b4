// The pipelines of `quadpart partition` (doc/command_line.md) configured from `--set`:
// every key goes through `Pipeline::set` of the library pipeline that owns it (parsed
// once, against the key's binding) or through the bindings of the tool's own options.
// mcg, emg and sc are one-stage pipelines; with --fit the fitting stage runs as a second
// pipeline on the partition's state.
#ifndef QUADPART_CLI_PARTITION_SETUP_H
#define QUADPART_CLI_PARTITION_SETUP_H

#include <quadpart/mesh/refine_polygon_soup.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/pipeline/fitting_stages.h>
#include <quadpart/pipeline/parameter_binding.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/tracing_stages.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace cli {

//! The pipelines of the tool, in the order of doc/command_line.md.
const std::vector<std::string>& pipeline_names();

//! The tool's own keys: input preparation and a report metric.
struct Tool_options {
  quadpart::Feature_coverage_options coverage;               //!< `feature_angle`
  quadpart::Refinement refine = quadpart::Refinement::none;  //!< `refine`
  std::string features;                                      //!< `features` (pf): a file of feature edges
};

//! Every pipeline of the tool, configured for one run of `pipeline` (only that one runs).
struct Partition_setup {
  std::string pipeline;
  bool fit = false;
  Tool_options tool;
  quadpart::Pipeline<quadpart::Eppstein_tracing_stage> mcg;
  quadpart::Pipeline<quadpart::Emg_tracing_stage> emg;
  quadpart::Pipeline<quadpart::Speed_control_tracing_stage> sc;
  quadpart::Path_flipping_pipeline<> pf;
  quadpart::Cut_and_merge_pipeline<> enumeration;
  quadpart::Bimonotone_pipeline<> bimonotone;
  quadpart::Pipeline<quadpart::Patch_fitting_stage> fitting;                  //!< quad layouts, with --fit
  quadpart::Pipeline<quadpart::Bimonotone_fitting_stage> bimonotone_fitting;  //!< with --fit

  //! Where the tool's pipelines read (and report) a key. The bimonotone pipeline does not
  //! expose α, ε: its EMG is completed with their defaults (report.json `global_cost` of
  //! the EMG), as the parameter table lists them for the motorcycle-graph pipelines only.
  struct Owner {
    const quadpart::Parameter_info* info = nullptr;
    bool tool = false;      //!< a key of `Tool_options`
    bool fitting = false;   //!< a key of the fitting stage (applies with --fit only)
  };
  //! The owner of `key` in pipeline `name` (info null: none).
  Owner owner(const std::string& name, const std::string& key) const;
  //! Parses `value` once and sets it where `pipeline` reads it.
  //! \throws quadpart::Invalid_parameter for an unknown key, a bad value, or a key that has
  //! no effect on the pipeline (or none without --fit)
  void set(const std::string& key, const std::string& value);
  //! The effective value of a key `pipeline` reads.
  quadpart::Parameter_value get(const std::string& key) const;
  //! Every key that applies to `pipeline` (with --fit: fitting too), in the table's order.
  std::vector<std::string> keys() const;
};

//! Validated setup of `pipeline` with the `--set` assignments `sets` (key=value).
Partition_setup make_partition_setup(const std::string& pipeline, const std::vector<std::string>& sets, bool fit);

//! report.json `parameters`: every effective value, typed.
nlohmann::ordered_json parameters_json(const Partition_setup& setup);

} // namespace cli

#endif
