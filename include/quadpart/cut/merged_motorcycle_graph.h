//! \file cut/merged_motorcycle_graph.h
//! The options and the result of `merge_motorcycle_graphs` (cut/merge_motorcycle_graphs.h,
//! thesis 4.3.2 PMG/CMG, and the seeded descent): per sub-mesh enumeration the figures of
//! Table 4.1, how the merge ended, the merged graph.
#ifndef QUADPART_CUT_MERGED_MOTORCYCLE_GRAPH_H
#define QUADPART_CUT_MERGED_MOTORCYCLE_GRAPH_H

#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/enumeration/motorcycle_graph_validity.h>
#include <quadpart/progress.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <cstdint>
#include <string>
#include <vector>

namespace quadpart {

//! Options of `merge_motorcycle_graphs`.
struct Merge_options {
  //! Rule (B4′), cost (α, ε), threads and branch-and-bound of every sub-mesh
  //! enumeration; `max_graphs` and `time_limit_s` bound all enumerations together.
  Enumeration_options enumeration;
  //! Bound on the PMG/CMG sweeps (1 = PMG, then CMG sweeps), and on the sweeps of the
  //! seeded descent.
  index_t max_iterations = 32;
  //! χ of the cut (4.3.2): no enumeration runs with U above χ + 2 or reaches more than
  //! 2^(χ+2) graphs; the descent holds tracks until U ≤ χ (file comment). 64: no bound.
  double chi = 64;
  //! The seeded descent does not enumerate a sub-mesh again whose boundary and tracks are
  //! those of its last enumeration, and offers that enumeration's optimum again
  //! (cut/internal/descend_sub_meshes.h). false: every sub-mesh is enumerated in every
  //! sweep; the result is the same, with more graphs (tests compare the two).
  bool reuse_unchanged_sub_meshes = true;
  //! Called after every sub-mesh enumeration (stage "enumeration"; `done` counts the
  //! enumerations, `total` is the number of sub-meshes, `graphs` all graphs so far).
  Progress_callback progress;
};

//! One enumeration of one sub-mesh (a cell of Table 4.1: mc#_k of iteration i#).
struct Sub_mesh_enumeration {
  index_t sub_mesh = 0;
  index_t iteration = 0;     //!< 1 = PMG, ≥ 2 = CMG, then the descent's sweeps
  bool descent = false;      //!< an enumeration of the seeded descent (boundary held)
  index_t held = 0;          //!< separatrices held at their current coordinates (descent)
  bool improved = false;     //!< descent: the sub-mesh's tracks were replaced
  //! descent: not enumerated again, since its boundary and tracks are those of its last
  //! enumeration (whose optimum was offered again); `graphs` is 0
  bool cached = false;
  //! descent: cut short by its share of `max_graphs` (half of what was left), enumerated
  //! again with more tracks held (`graphs` counts both runs)
  bool retried = false;
  index_t separatrices = 0;  //!< particles enumerated (own and free)
  index_t free_in = 0;       //!< free particles entering
  index_t free_out = 0;      //!< tracks of the optimum going beyond the cut
  double quasi_complexity = 0;  //!< U of the separatrices enumerated (free ones included, held ones not)
  //! Graphs evaluated: complete coordinate vectors reached one by one (pruned subtrees
  //! and the incumbent excluded).
  std::uint64_t graphs = 0;
  double cost = 0;           //!< G_W of the sub-mesh optimum
  double t_enum_ms = 0;
};

//! How a merge ended.
enum class Merge_status : std::uint8_t {
  converged,          //!< no free particle left; whole-mesh tracks valid
  max_iterations,     //!< CMG did not settle within `max_iterations`
  max_graphs,         //!< the graph budget ran out
  time_limit,         //!< the time budget ran out
  no_valid_tracks,    //!< a sub-mesh with its free particles has no valid tracks
  invalid_whole_graph //!< settled, but the union fails A1–A4 or the layout checks
};

inline const char* merge_status_name(Merge_status s) {
  switch (s) {
  case Merge_status::converged: return "converged";
  case Merge_status::max_iterations: return "max_iterations";
  case Merge_status::max_graphs: return "max_graphs";
  case Merge_status::time_limit: return "time_limit_s";
  case Merge_status::no_valid_tracks: return "no_valid_tracks";
  default: return "invalid_whole_graph";
  }
}

//! The merged graph and the figures of Table 4.1.
struct Merged_motorcycle_graph {
  Merge_status status = Merge_status::converged;
  std::string message;                     //!< why, when not converged
  bool converged() const { return status == Merge_status::converged; }
  //! The union of the tracks (complete only when the sub-meshes settled).
  Motorcycle_graph graph;
  //! x on the whole mesh's base complex (with the same particles), when every track
  //! ends at a junction of it; empty otherwise.
  std::vector<index_t> whole_coordinates;
  Track_validity whole_validity;           //!< A1–A4 of `whole_coordinates`
  //! The end vertices of the tracks: extra candidate positions of the whole mesh's
  //! coordinates (`whole_coordinates`; a crack on a cut, a head-on meeting of the seed).
  std::vector<char> entry_vertex;
  bool layout_valid = false;               //!< `compute_patch_layout(graph).checks.all()`
  std::vector<Sub_mesh_enumeration> enumerations;  //!< in the order run
  index_t iterations = 0;                  //!< sweeps that enumerated something
  std::uint64_t graphs = 0;                //!< over all enumerations
  index_t free_particles = 0;              //!< free particles whose sub-mesh has not taken them in
  double t_enum_ms = 0;
  //! PMG/CMG: whether its sweeps settled into a valid union, and if not why.
  bool cmg_settled = false;
  Merge_status cmg_status = Merge_status::converged;
  std::string cmg_message;
  double cmg_cost = 0;                     //!< G_W of the settled union
  //! The seed: given, its tracks are tracks of `particles` (valid A1–A4), its G_W.
  bool seeded = false, seed_in_search_space = false;
  double seed_cost = 0;
  bool started_from_seed = false;          //!< the descent started from the seed
  //! Particles without a track in the seed where none is valid (removed paths): left out
  //! of the descent and the result (`whole_coordinates` are those of the others).
  index_t removed_particles = 0;
  std::vector<index_t> seeds;              //!< the seeds of the particles of the result (`whole_coordinates`' order)
  index_t descent_moves = 0;               //!< sub-mesh steps of the descent that lowered G_W
  index_t descent_skipped = 0;             //!< descent enumerations not run: max_graphs was spent
  std::uint64_t most_graphs = 0;           //!< the largest `graphs` of one enumeration
  std::uint64_t graph_bound = 0;           //!< 2^(χ+2): no enumeration may reach more
};

} // namespace quadpart

#endif
