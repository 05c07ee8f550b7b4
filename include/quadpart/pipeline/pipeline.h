//! \file pipeline.h
//! A pipeline whose stages are template parameters (concept `PipelineStage`,
//! doc/concepts/PipelineStage.md). The three pipelines of the thesis are short lists
//! of stages over it (partition_path_flipping.h, partition_cut_and_merge.h,
//! partition_bimonotone.h); a user composes others the same way:
//!
//! \code
//!   quadpart::Pipeline<quadpart::Speed_control_tracing_stage, quadpart::Flat_path_removal_stage,
//!                      quadpart::Path_flipping_stage, quadpart::Patch_fitting_stage> p;
//!   p.set("eta", 0.3);              // reaches Flat_path_removal_stage, the key's owner
//!   quadpart::Pipeline_state s = p.run(mesh);   // the state type of its stages
//! \endcode
//!
//! Parameters: a stage binds run-time keys to members of its options
//! (pipeline/parameter_binding.h); `set` parses a value once against the key's binding and
//! hands it to every stage that owns the key. `alpha` and `epsilon` (F(W), 4.1) belong to
//! the pipeline itself (`cost`), since every stage that measures G_W uses them. A key no
//! stage of this pipeline owns is an `Invalid_parameter` naming the key and the stages,
//! never ignored. Options without a key are reached at compile time through `stage<S>()`.
#ifndef QUADPART_PIPELINE_PIPELINE_H
#define QUADPART_PIPELINE_PIPELINE_H

#include <quadpart/exceptions.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/pipeline/parameter_binding.h>
#include <quadpart/pipeline/pipeline_state_base.h>
#include <quadpart/progress.h>

#include <CGAL/Default.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadpart {

//! `CGAL::Default`, resolved by `Default::Get<Stage, Default_stage>` as in CGAL's
//! Heat_method_3, for the stage slots of the thesis pipelines.
using CGAL::Default;

//! Visitor of a pipeline run (the default does nothing): `stage_started` may return
//! false to stop before the stage (`stopped_before` of the state names it). A visitor
//! may also have `void progress(const Progress_event&)` (progress.h): it then receives
//! the progress of the stages that run long (enumeration, path flipping).
struct Pipeline_visitor {
  template <typename State>
  bool stage_started(const char* /*name*/, const State& /*state*/) { return true; }
  template <typename State>
  void stage_finished(const Stage_record& /*record*/, const State& /*state*/) {}
};

namespace internal {
// The state type a stage runs on: its `state_type` when it declares one, otherwise the
// parameter of its `applies(const State&) const`.
template <typename M>
struct applies_parameter {};
template <typename C, typename R, typename A>
struct applies_parameter<R (C::*)(const A&) const> { using type = A; };
template <typename C, typename R, typename A>
struct applies_parameter<R (C::*)(const A&) const noexcept> { using type = A; };
template <typename S, typename = void>
struct stage_state_from_applies {};
template <typename S>
struct stage_state_from_applies<S, std::void_t<typename applies_parameter<decltype(&S::applies)>::type>> {
  using type = typename applies_parameter<decltype(&S::applies)>::type;
};
template <typename S, typename = void>
struct stage_state : stage_state_from_applies<S> {};
template <typename S>
struct stage_state<S, std::void_t<typename S::state_type>> { using type = typename S::state_type; };
} // namespace internal

//! The state type stage `S` reads and writes (doc/concepts/PipelineStage.md).
template <typename S>
using stage_state_t = typename internal::stage_state<S>::type;

namespace internal {
template <typename S, typename = void>
struct is_pipeline_stage : std::false_type {};
template <typename S>
struct is_pipeline_stage<
    S, std::void_t<stage_state_t<S>, decltype(static_cast<const char*>(S::name)),
                   decltype(std::vector<std::string>(std::declval<const S&>().keys())),
                   decltype(static_cast<const Parameter_info*>(
                       std::declval<const S&>().parameter(std::declval<const std::string&>()))),
                   decltype(std::declval<S&>().set(std::declval<const std::string&>(),
                                                   std::declval<const Parameter_value&>())),
                   decltype(Parameter_value(std::declval<const S&>().get(std::declval<const std::string&>()))),
                   decltype(std::declval<const S&>().check()),
                   decltype(bool(std::declval<const S&>().applies(std::declval<const stage_state_t<S>&>()))),
                   decltype(std::declval<const S&>().run(std::declval<stage_state_t<S>&>(),
                                                         std::declval<Stage_record&>()))>>
    : std::bool_constant<std::is_copy_constructible<S>::value &&
                         std::is_base_of<Pipeline_state_base, stage_state_t<S>>::value> {};

template <typename V, typename = void>
struct has_progress : std::false_type {};
template <typename V>
struct has_progress<V, std::void_t<decltype(std::declval<V&>().progress(std::declval<const Progress_event&>()))>>
    : std::true_type {};

template <typename T, typename... Ts>
constexpr std::size_t index_of() {
  constexpr bool same[] = {std::is_same<T, Ts>::value..., false};
  std::size_t i = 0, hits = 0, at = sizeof...(Ts);
  for (; i < sizeof...(Ts); ++i)
    if (same[i]) ++hits, at = i;
  return hits == 1 ? at : sizeof...(Ts);
}

} // namespace internal

//! The pipeline-wide keys: α and ε of F(W) (thesis 4.1), members of `Path_cost_parameters`.
inline const Parameter_bindings<Path_cost_parameters>& path_cost_bindings() {
  static const Parameter_bindings<Path_cost_parameters> b = {
      {{"alpha", "alpha, 4.1", "-", 0, HUGE_VAL,
        "weight of the flat-edge count D(W) in the path cost F(W) = -C(W) + alpha D(W)"},
       &Path_cost_parameters::alpha},
      {{"epsilon", "epsilon, 4.1", "deg", 0, 180, "edges with dihedral angle at most epsilon count as flat in D(W)"},
       &Path_cost_parameters::epsilon}};
  return b;
}

//! True when `S` models `PipelineStage` (doc/concepts/PipelineStage.md).
template <typename S>
constexpr bool is_pipeline_stage() { return internal::is_pipeline_stage<S>::value; }

//! A pipeline of stages run in order on one state (`State`, the state type of its stages).
template <typename... Stages>
class Pipeline {
  static_assert(sizeof...(Stages) > 0, "a pipeline needs at least one stage");
  static_assert((is_pipeline_stage<Stages>() && ...), "every stage must model PipelineStage");

public:
  //! The state the stages share: the state type of the first stage, which every other
  //! stage must run on too (a type derived from `Pipeline_state_base`).
  using State = stage_state_t<std::tuple_element_t<0, std::tuple<Stages...>>>;
  static_assert((std::is_same<State, stage_state_t<Stages>>::value && ...),
                "every stage of a pipeline must run on the same state type");
  static constexpr std::size_t size = sizeof...(Stages);

  Pipeline() { enabled_.fill(true); }
  explicit Pipeline(Stages... stages) : stages_(std::move(stages)...) { enabled_.fill(true); }

  //! The I-th stage (compile-time access to its `options`).
  template <std::size_t I> auto& stage() { return std::get<I>(stages_); }
  template <std::size_t I> const auto& stage() const { return std::get<I>(stages_); }
  //! The stage of type S (S must occur once).
  template <typename S> S& stage() { return std::get<index<S>()>(stages_); }
  template <typename S> const S& stage() const { return std::get<index<S>()>(stages_); }
  //! Switches a stage off or on; a switched-off stage is skipped and listed nowhere.
  template <std::size_t I> void enable(bool on) { enabled_[I] = on; }
  template <typename S> void enable(bool on) { enabled_[index<S>()] = on; }

  //! α and ε of F(W) for every stage (4.1).
  Path_cost_parameters cost;

  //! Parses `value` once against the binding of `key` and sets it in every stage that owns
  //! the key (α and ε: in `cost`).
  //! \throws Invalid_parameter for a key no stage owns, or a value that does not parse or
  //! lies outside the key's range
  void set(const std::string& key, const std::string& value) {
    const Parameter_info* info = parameter(key);
    if (!info) {
      std::string names;
      std::apply([&](const auto&... s) { ((names += (names.empty() ? "" : ", ") + std::string(s.name)), ...); },
                 stages_);
      throw Invalid_parameter("parameter '" + internal::printable(key) + "' is read by none of this pipeline's stages (" +
                              names + ")");
    }
    set(key, parse_parameter(*info, value));
  }
  //! Sets a value parsed by `parse_parameter(*parameter(key), ...)`.
  void set(const std::string& key, const Parameter_value& v) {
    if (const auto* b = find_binding(path_cost_bindings(), key)) b->assign(cost, v);
    std::apply([&](auto&... s) { ((s.parameter(key) ? s.set(key, v) : void()), ...); }, stages_);
  }
  void set(const std::string& key, double value) { set(key, internal::shortest_number(value)); }
  void set(const std::string& key, const char* value) { set(key, std::string(value)); }
  void set(const std::string& key, int value) { set(key, std::to_string(value)); }

  //! The binding documentation of `key` (range, unit, ...), or null when no stage owns it.
  const Parameter_info* parameter(const std::string& key) const {
    if (const auto* b = find_binding(path_cost_bindings(), key)) return &b->info();
    const Parameter_info* info = nullptr;
    std::apply([&](const auto&... s) { ((info = info ? info : s.parameter(key)), ...); }, stages_);
    return info;
  }
  //! The effective value of `key` (the first stage owning it; α, ε: `cost`).
  //! \throws Invalid_parameter for a key no stage owns
  Parameter_value get(const std::string& key) const {
    if (const auto* b = find_binding(path_cost_bindings(), key)) return b->value(cost);
    Parameter_value v;
    bool found = false;
    std::apply([&](const auto&... s) { ((!found && s.parameter(key) ? (v = s.get(key), found = true) : false), ...); },
               stages_);
    if (!found) throw Invalid_parameter("parameter '" + internal::printable(key) + "' is read by none of this pipeline's stages");
    return v;
  }

  //! Every key some stage (or the pipeline) reads.
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& b : path_cost_bindings()) k.push_back(b.key());
    std::apply([&](const auto&... s) { ((append(k, s.keys())), ...); }, stages_);
    return k;
  }

  //! Runs the stages in order on `m` (a validated quad mesh, `make_quad_mesh`).
  //! \throws Invalid_parameter from a stage's `check()` before anything runs; what the stages throw
  template <typename Visitor = Pipeline_visitor>
  State run(const Quad_mesh& m, Visitor&& visitor = Visitor()) const {
    std::apply([](const auto&... s) { (s.check(), ...); }, stages_);
    State state;
    state.mesh = &m;
    state.start = std::chrono::steady_clock::now();
    state.cost = cost;
    state.theta = dihedral_angles(m);
    if constexpr (internal::has_progress<std::remove_reference_t<Visitor>>::value)
      state.progress = [&visitor](const Progress_event& e) { visitor.progress(e); };
    run_from<0>(state, visitor);
    state.progress = nullptr;  // the visitor may not outlive the run
    return state;
  }

private:
  template <typename S>
  static constexpr std::size_t index() {
    constexpr std::size_t i = internal::index_of<S, Stages...>();
    static_assert(i < sizeof...(Stages), "the stage type must occur exactly once in the pipeline");
    return i;
  }
  static void append(std::vector<std::string>& out, const std::vector<std::string>& more) {
    for (const std::string& k : more)
      if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  }
  template <std::size_t I, typename Visitor>
  void run_from(State& state, Visitor& visitor) const {
    if constexpr (I < sizeof...(Stages)) {
      const auto& s = std::get<I>(stages_);
      if (enabled_[I] && s.applies(state)) {
        if (!visitor.stage_started(s.name, state)) {
          state.stopped_before = s.name;
          return;
        }
        const auto t0 = std::chrono::steady_clock::now();
        Stage_record record;
        s.run(state, record);
        record.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (!record.name.empty()) state.stages.push_back(record);
        visitor.stage_finished(record, state);
      }
      run_from<I + 1>(state, visitor);
    }
  }

  std::tuple<Stages...> stages_;
  std::array<bool, sizeof...(Stages)> enabled_{};
};

} // namespace quadpart

#endif
