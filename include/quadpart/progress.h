//! \file progress.h
//! Progress of long work (enumeration, path flipping, fitting), reported through a
//! pipeline's visitor (pipeline/pipeline.h): a visitor with a member
//! `void progress(const quadpart::Progress_event&)` receives the events of every stage
//! that reports them; visitors without it receive none. Progress never changes a result.
//!
//! \code
//!   struct Show {
//!     bool stage_started(const char*, const quadpart::Pipeline_state&) { return true; }
//!     void stage_finished(const quadpart::Stage_record&, const quadpart::Pipeline_state&) {}
//!     void progress(const quadpart::Progress_event& e) { std::cerr << e.stage << ' ' << e.done << '\n'; }
//!   };
//!   quadpart::partition_cut_and_merge(mesh, options, Show{});
//! \endcode
#ifndef QUADPART_PROGRESS_H
#define QUADPART_PROGRESS_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace quadpart {

//! One step of a stage's work.
struct Progress_event {
  std::string stage;          //!< the reporting stage's name ("enumeration", "path_flipping", "fitting")
  std::size_t done = 0;       //!< units of work done (sub-mesh enumerations, operations, patches)
  std::size_t total = 0;      //!< units in all, 0 when not known in advance
  std::uint64_t graphs = 0;   //!< enumeration: motorcycle graphs enumerated so far
  double global_cost = 0.0;   //!< path flipping: G_W after the step
  std::string detail;         //!< a short human-readable line
};

//! What stages call; empty when nobody listens.
using Progress_callback = std::function<void(const Progress_event&)>;

} // namespace quadpart

#endif
