// Every run-time key's effective default, per pipeline, and its range, against a
// transcription by hand of the parameter table of the project's design document
// (DESIGN.md, "Parameters"), so that a default changed in an options struct, a key bound
// to the wrong member or a range that drifts from what the stages accept fails here.
// The defaults live only in the options structs' member initialisers; the pipelines
// read them through their stages' bindings (pipeline/parameter_binding.h).
//
// Where the code deviates from the design table on purpose (outputs unchanged), the
// transcription says so next to the entry:
// - alpha, epsilon: pipeline-wide (`Pipeline::cost`), so every pipeline has them; the
//   table lists sc, pf, enum; the tool also exposes them for mcg and emg (their
//   report.json `global_cost` is G_W) and not for bimonotone.
// - fit: the bi-monotone fitting stage admits `approximate` only (thesis 3.7) and so
//   defaults to it; the table's `interpolate` is the quad layouts' default.
// - seed: bound by pf's path flipping only; QRG's seed (bimonotone) has no key, since
//   it counts only with a non-default seed choice.
// - g1: the table says fit=approximate; bound by the quad layouts' fitting only (the
//   bi-monotone partitions' trimmed least squares has no tangent constraint yet).
// - fit_boundaries: bound by the quad layouts' fitting only (the table says "with --fit").
// - features, refine: keys of the command-line tool (examples/quadpart/), not of a
//   library pipeline; the tool's manual table test covers them.
// The design table has no ranges: they are transcribed from what the algorithms accept
// (e.g. chi > 0 for the mesh cut, crease_angle < 180 for crease branching).
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/pipeline/fitting_stages.h>
#include <quadpart/pipeline/tracing_stages.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace quadpart;

// One row of the transcription: default per pipeline ("" = the key is not read there).
struct Design_row {
  std::string key;
  std::map<std::string, std::string> defaults;  // pipeline -> default as text
  std::string range;                            // as `range_text` writes it
};

// The pipelines of the table; `fit` and `fit_bimonotone` are the fitting stages (--fit).
const std::vector<std::string> pipelines = {"mcg", "emg", "sc", "pf", "enum", "bimonotone", "fit", "fit_bimonotone"};

std::vector<Design_row> transcription() {
  const std::string gamma_min = "9.5367431640625e-07";  // 2^-20, what speed control accepts
  return {
      {"gamma", {{"sc", "0.01"}, {"pf", "0.01"}}, "[" + gamma_min + ", 1]"},
      // deviation: pipeline-wide, see the file comment
      {"alpha",
       {{"mcg", "0.4"}, {"emg", "0.4"}, {"sc", "0.4"}, {"pf", "0.4"}, {"enum", "0.4"}, {"bimonotone", "0.4"},
        {"fit", "0.4"}, {"fit_bimonotone", "0.4"}},
       ">= 0"},
      {"epsilon",
       {{"mcg", "57.3"}, {"emg", "57.3"}, {"sc", "57.3"}, {"pf", "57.3"}, {"enum", "57.3"}, {"bimonotone", "57.3"},
        {"fit", "57.3"}, {"fit_bimonotone", "57.3"}},
       "[0, 180]"},
      {"crease_angle", {{"emg", "40"}, {"bimonotone", "40"}}, "[0, 180)"},
      {"feature_curve_angle", {{"pf", "23"}, {"enum", "45"}}, "[0, 180]"},
      {"min_feature_length", {{"pf", "8"}, {"enum", "8"}}, "[1, 1000000000]"},
      {"ev_clearance", {{"enum", "10"}}, "[0, 1000000000]"},
      {"eta", {{"pf", "0.1"}, {"enum", "0.1"}}, "any real"},
      {"search", {{"pf", "greedy"}}, "greedy, random"},
      {"seed", {{"pf", "1"}}, "[0, 4294967295]"},
      {"chi", {{"enum", "20"}}, "(0, 64]"},
      {"max_graphs", {{"enum", "1000000000"}}, "[1, 1000000000000000000]"},
      {"time_limit_s", {{"enum", "600"}}, "> 0"},
      {"threads", {{"enum", "1"}}, "[1, 1024]"},
      {"enum_seed", {{"enum", "pf"}}, "pf, none"},
      {"nonflatness", {{"bimonotone", "0.2"}}, "[0, 2]"},
      {"feature_length", {{"bimonotone", "6"}}, "[0, 1000000000]"},
      {"feature_neighbours", {{"bimonotone", "2"}}, "[0, 1000000000]"},
      {"shape", {{"bimonotone", "0.2"}}, ">= 0"},
      {"planarity", {{"bimonotone", "0.001"}}, "[0, 2]"},
      // deviation: bi-monotone partitions are fitted by least squares only, see the file comment
      {"fit", {{"fit", "interpolate"}, {"fit_bimonotone", "approximate"}}, ""},
      {"control_ratio", {{"fit", "0.25"}, {"fit_bimonotone", "0.25"}}, "[1e-06, 1]"},
      // deviation: the trimmed fit of bi-monotone partitions has no shared boundary lines
      // yet (issue "Watertight CAD", item 3), so only the quad layouts' fitting binds it
      {"fit_boundaries", {{"fit", "shared"}}, ""},
      {"fit_tolerance", {{"fit", "0.001"}, {"fit_bimonotone", "0.001"}}, "[0, 1]"},
      // deviation: quad layouts only, see the file comment
      {"g1", {{"fit", "false"}}, "true, false"},
      {"cad", {{"fit_bimonotone", "surfaces"}}, ""},
  };
}

// The table's keys that no pipeline binds yet (see the file comment).
const std::vector<std::string> not_built = {"features", "refine"};

template <class P, std::size_t... I>
void check_stages(const P& p, std::index_sequence<I...>) {
  (p.template stage<I>().check(), ...);
}

// A pipeline seen through its keys.
struct Keyed {
  std::function<const Parameter_info*(const std::string&)> parameter;
  std::function<Parameter_value(const std::string&)> get;
  std::function<std::vector<std::string>()> keys;
  // Sets `key` to `value` on a fresh pipeline and runs every stage's check().
  std::function<void(const std::string&, const std::string&)> set_and_check;
};

template <class P>
Keyed keyed(const P& prototype) {
  auto p = std::make_shared<P>(prototype);
  return {[p](const std::string& k) { return p->parameter(k); }, [p](const std::string& k) { return p->get(k); },
          [p] { return p->keys(); },
          [prototype](const std::string& k, const std::string& v) {
            P q = prototype;
            q.set(k, v);
            check_stages(q, std::make_index_sequence<P::size>());
          }};
}

std::map<std::string, Keyed> library_pipelines() {
  return {{"mcg", keyed(Pipeline<Eppstein_tracing_stage>())},
          {"emg", keyed(Pipeline<Emg_tracing_stage>())},
          {"sc", keyed(Pipeline<Speed_control_tracing_stage>())},
          {"pf", keyed(Path_flipping_pipeline<>())},
          {"enum", keyed(Cut_and_merge_pipeline<>())},
          {"bimonotone", keyed(Bimonotone_pipeline<>())},
          {"fit", keyed(Pipeline<Patch_fitting_stage>())},
          {"fit_bimonotone", keyed(Pipeline<Bimonotone_fitting_stage>())}};
}

// The end of a range nudged inside when the end itself is excluded.
std::string inside(const Parameter_info& info, double end, bool open, double towards) {
  if (info.kind == Parameter_kind::integer) return std::to_string(static_cast<long long>(end) + (open ? (towards > end ? 1 : -1) : 0));
  return internal::shortest_number(open ? std::nextafter(end, towards) : end);
}

} // namespace

BOOST_AUTO_TEST_SUITE(pipeline)
BOOST_AUTO_TEST_SUITE(parameter_defaults)

BOOST_AUTO_TEST_CASE(every_default_and_range_matches_the_transcribed_table) {
  const std::map<std::string, Keyed> ps = library_pipelines();
  std::set<std::string> transcribed;
  for (const Design_row& row : transcription()) {
    transcribed.insert(row.key);
    for (const std::string& name : pipelines) {
      BOOST_TEST_CONTEXT("key " << row.key << ", pipeline " << name) {
        const Keyed& p = ps.at(name);
        const auto d = row.defaults.find(name);
        const Parameter_info* info = p.parameter(row.key);
        BOOST_TEST((info != nullptr) == (d != row.defaults.end()));
        if (!info || d == row.defaults.end()) continue;
        BOOST_TEST(value_text(p.get(row.key)) == d->second);
        if (info->kind == Parameter_kind::choice) continue;
        BOOST_TEST(range_text(*info) == row.range);
      }
    }
  }
  // No pipeline binds a key the transcription lacks, nor one of the table's unbuilt keys.
  for (const auto& kv : ps)
    for (const std::string& key : kv.second.keys()) {
      BOOST_TEST_CONTEXT("pipeline " << kv.first) { BOOST_TEST(transcribed.count(key) == 1, "untranscribed key " << key); }
    }
  for (const std::string& key : not_built)
    for (const auto& kv : ps) BOOST_TEST(kv.second.parameter(key) == nullptr, key << " bound by " << kv.first);
}

BOOST_AUTO_TEST_CASE(feature_angle_is_the_coverage_option) {
  const auto& b = feature_coverage_bindings();
  BOOST_TEST(b.size() == 1u);
  BOOST_TEST(b.front().key() == "feature_angle");
  BOOST_TEST(value_text(b.front().value(Feature_coverage_options())) == "45");
  BOOST_TEST(range_text(b.front().info()) == "[0, 180]");
}

// A value the range admits is never refused by a stage's check(); one just outside it is
// refused when it is set, naming the key.
BOOST_AUTO_TEST_CASE(every_admitted_value_passes_the_stages) {
  for (const auto& kv : library_pipelines()) {
    const Keyed& p = kv.second;
    for (const std::string& key : p.keys()) {
      const Parameter_info& info = *p.parameter(key);
      BOOST_TEST_CONTEXT("pipeline " << kv.first << ", key " << key) {
        if (info.kind == Parameter_kind::choice) {
          for (const std::string& c : info.choices) BOOST_CHECK_NO_THROW(p.set_and_check(key, c));
          BOOST_CHECK_THROW(p.set_and_check(key, "no_such_choice"), Invalid_parameter);
          continue;
        }
        const double lo = std::isfinite(info.min) ? info.min : -1e300, hi = std::isfinite(info.max) ? info.max : 1e300;
        BOOST_CHECK_NO_THROW(p.set_and_check(key, inside(info, lo, info.min_open, hi)));
        BOOST_CHECK_NO_THROW(p.set_and_check(key, inside(info, hi, info.max_open, lo)));
        if (std::isfinite(info.min)) {
          const double below = info.min_open ? info.min : std::nextafter(info.min, -HUGE_VAL);
          const std::string text = info.kind == Parameter_kind::integer ? std::to_string(static_cast<long long>(info.min) - 1)
                                                                        : internal::shortest_number(below);
          BOOST_CHECK_THROW(p.set_and_check(key, text), Invalid_parameter);
        }
        BOOST_CHECK_THROW(p.set_and_check(key, "x"), Invalid_parameter);
      }
    }
  }
}

// Two stages that read one key (T_Γ, P_β, T_Γ0, η of enum and its fallback) get it from
// one `Pipeline::set`, parsed once.
BOOST_AUTO_TEST_CASE(a_key_reaches_every_stage_that_reads_it) {
  Bimonotone_pipeline<> b;
  b.set("nonflatness", 0.3);
  b.set("shape", 0.6);
  b.set("planarity", 0.01);
  BOOST_TEST(b.stage<2>().options.nonflatness == 0.3);
  BOOST_TEST(b.stage<4>().options.nonflatness == 0.3);
  BOOST_TEST(b.stage<3>().options.shape == 0.6);
  BOOST_TEST(b.stage<6>().options.shape == 0.6);
  BOOST_TEST(b.stage<5>().options.planarity == 0.01);
  BOOST_TEST(b.stage<6>().options.planarity == 0.01);
  Cut_and_merge_pipeline<> c;
  c.set("eta", 0.7);
  BOOST_TEST(c.stage<Flat_path_removal_stage>().options.eta == 0.7);
  // The fallback (stage 6) and the pf seed (stage 1) get the same η; pf's own ρ until it is set.
  BOOST_TEST(c.stage<6>().pipeline.stage<Flat_path_removal_stage>().options.eta == 0.7);
  BOOST_TEST(c.stage<1>().pipeline.stage<Flat_path_removal_stage>().options.eta == 0.7);
  BOOST_TEST(c.stage<6>().pipeline.stage<Feature_curve_extraction_stage>().options.curves.angle == 23.0);
  BOOST_TEST(c.stage<1>().pipeline.stage<Feature_curve_extraction_stage>().options.curves.angle == 23.0);
  c.set("feature_curve_angle", 30.0);
  BOOST_TEST(c.stage<Feature_curve_particle_stage>().options.angle == 30.0);
  BOOST_TEST(c.stage<1>().pipeline.stage<Feature_curve_extraction_stage>().options.curves.angle == 30.0);
  BOOST_TEST(c.stage<6>().pipeline.stage<Feature_curve_extraction_stage>().options.curves.angle == 30.0);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
