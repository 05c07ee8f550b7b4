//! \file pipeline/pipeline_state_base.h
//! What every pipeline state holds, whatever its stages (pipeline/pipeline.h): the input
//! and its dihedral angles, the cost parameters of F(W), the clock, the failure of a
//! stage, the stage records and the progress callback. A pipeline's state type derives
//! from it and adds what its stages read and write: the thesis pipelines share
//! `Pipeline_state` (pipeline/pipeline_state.h); a custom pipeline may bring its own
//! (doc/concepts/PipelineStage.md, "The state").
#ifndef QUADPART_PIPELINE_PIPELINE_STATE_BASE_H
#define QUADPART_PIPELINE_PIPELINE_STATE_BASE_H

#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/progress.h>

#include <chrono>
#include <cstddef>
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

//! The members `Pipeline::run` sets and reads. It points to the mesh it ran on (`mesh`):
//! a state must not outlive that `Quad_mesh`.
struct Pipeline_state_base {
  const Quad_mesh* mesh = nullptr;                 //!< the input, validated
  std::vector<double> theta;                       //!< θ(e) in degrees (the region traits may replace it)
  Path_cost_parameters cost;                       //!< α, ε of F(W) (keys `alpha`, `epsilon`)
  std::chrono::steady_clock::time_point start;     //!< when the run began (time limits)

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

} // namespace quadpart

#endif
