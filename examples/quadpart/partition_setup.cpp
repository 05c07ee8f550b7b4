// `--set key=value` for `quadpart partition`: each key parsed once against its binding
// and set through `Pipeline::set` (or the tool's own bindings); report.json `parameters`,
// `--help` and the manual's table read the same bindings (partition_setup.h).
#include "cli.h"
#include "partition_setup.h"

#include <quadpart/exceptions.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>

namespace cli {

using quadpart::Parameter_binding;
using quadpart::Parameter_info;
using quadpart::Parameter_kind;
using quadpart::Parameter_value;

const std::vector<std::string>& pipeline_names() {
  static const std::vector<std::string> names = {"mcg", "emg", "sc", "pf", "enum", "bimonotone"};
  return names;
}

namespace {

//! The order of the keys in report.json, `--help` and the manual.
const std::vector<std::string>& key_order() {
  static const std::vector<std::string> k = {
      "feature_angle", "gamma",     "alpha",        "epsilon",        "crease_angle",       "feature_curve_angle",
      "min_feature_length", "ev_clearance", "eta",  "search",         "seed",               "chi",
      "max_graphs",    "time_limit_s", "threads",   "enum_seed",      "nonflatness",    "feature_length",     "feature_neighbours",
      "shape",         "planarity", "fit",          "control_ratio",  "fit_boundaries",     "fit_tolerance",      "g1",     "cad",
      "features",
      "refine"};
  return k;
}

const quadpart::Parameter_bindings<Tool_options>& tool_bindings() {
  static const quadpart::Parameter_bindings<Tool_options> b = [] {
    using quadpart::Refinement;
    quadpart::Parameter_bindings<Tool_options> list;
    const auto& coverage = quadpart::feature_coverage_bindings().front();
    list.emplace_back(coverage.info(), &Tool_options::coverage, &quadpart::Feature_coverage_options::angle);
    list.emplace_back(Parameter_info{"features", "4.2.2.3 (user feature lines)", "file", 0, 0,
                                     "file of feature edges, one per line as two 0-based vertex indices"},
                      &Tool_options::features);
    list.emplace_back(
        Parameter_info{"refine", "(input preparation)", "-", 0, 0,
                       "one refinement of a quad-dominant mesh into quads before partitioning (every n-gon into n quads)"},
        &Tool_options::refine,
        std::vector<std::pair<std::string, Refinement>>{
            {"none", Refinement::none}, {"linear", Refinement::linear}, {"catmull_clark", Refinement::catmull_clark}});
    return list;
  }();
  return b;
}

bool is_cost_key(const std::string& key) { return quadpart::find_binding(quadpart::path_cost_bindings(), key) != nullptr; }

//! Calls `f` on the library pipeline of `name`.
template <class Setup, class F>
decltype(auto) with_partition(Setup& s, const std::string& name, F&& f) {
  if (name == "mcg") return f(s.mcg);
  if (name == "emg") return f(s.emg);
  if (name == "sc") return f(s.sc);
  if (name == "pf") return f(s.pf);
  if (name == "enum") return f(s.enumeration);
  return f(s.bimonotone);
}
template <class Setup, class F>
decltype(auto) with_fitting(Setup& s, const std::string& name, F&& f) {
  if (name == "bimonotone") return f(s.bimonotone_fitting);
  return f(s.fitting);
}

std::string printable(const std::string& text) { return quadpart::internal::printable(text); }

} // namespace

Partition_setup::Owner Partition_setup::owner(const std::string& name, const std::string& key) const {
  Owner o;
  if (const auto* b = quadpart::find_binding(tool_bindings(), key)) {
    if (key != "features" || name == "pf") o.info = &b->info(), o.tool = true;
    return o;
  }
  if (!(name == "bimonotone" && is_cost_key(key)))
    o.info = with_partition(*this, name, [&](const auto& p) { return p.parameter(key); });
  if (!o.info && !is_cost_key(key)) {
    o.info = with_fitting(*this, name, [&](const auto& p) { return p.parameter(key); });
    o.fitting = o.info != nullptr;
  }
  return o;
}

void Partition_setup::set(const std::string& key, const std::string& value) {
  Owner here = owner(pipeline, key);
  const Parameter_info* info = here.info;
  for (const std::string& other : pipeline_names())
    if (!info) info = owner(other, key).info;
  if (!info) throw quadpart::Invalid_parameter("unknown parameter '" + printable(key) +
                                               "' (see 'quadpart partition --help' for the keys)");
  const Parameter_value v = quadpart::parse_parameter(*info, value);  // the one parse
  if (!here.info || (here.fitting && !fit))
    throw quadpart::Invalid_parameter("parameter '" + key + "' has no effect on pipeline '" + pipeline + "'" +
                                      (fit ? "" : " without --fit"));
  if (here.tool) quadpart::find_binding(tool_bindings(), key)->assign(tool, v);
  else if (here.fitting) with_fitting(*this, pipeline, [&](auto& p) { p.set(key, v); });
  else with_partition(*this, pipeline, [&](auto& p) { p.set(key, v); });
}

Parameter_value Partition_setup::get(const std::string& key) const {
  const Owner o = owner(pipeline, key);
  if (!o.info) throw quadpart::Invalid_parameter("parameter '" + key + "' has no effect on pipeline '" + pipeline + "'");
  if (o.tool) return quadpart::find_binding(tool_bindings(), key)->value(tool);
  if (o.fitting) return with_fitting(*this, pipeline, [&](const auto& p) { return p.get(key); });
  return with_partition(*this, pipeline, [&](const auto& p) { return p.get(key); });
}

std::vector<std::string> Partition_setup::keys() const {
  std::vector<std::string> k;
  for (const std::string& key : key_order()) {
    const Owner o = owner(pipeline, key);
    if (o.info && (!o.fitting || fit)) k.push_back(key);
  }
  return k;
}

Partition_setup make_partition_setup(const std::string& pipeline, const std::vector<std::string>& sets, bool fit) {
  const auto& names = pipeline_names();
  if (std::find(names.begin(), names.end(), pipeline) == names.end())
    throw quadpart::Invalid_parameter("unknown pipeline '" + pipeline + "' (mcg, emg, sc, pf, enum or bimonotone)");
  Partition_setup s;
  s.pipeline = pipeline;
  s.fit = fit;
  for (const std::string& a : sets) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw quadpart::Invalid_parameter("expected key=value, got '" + printable(a) + "'");
    s.set(a.substr(0, eq), a.substr(eq + 1));
  }
  // Keys that contradict each other (g1 with fit=interpolate): exit 2 before any work.
  if (fit && pipeline != "bimonotone") quadpart::check_g1_applies(s.fitting.stage<quadpart::Patch_fitting_stage>().options);
  return s;
}

nlohmann::ordered_json parameters_json(const Partition_setup& setup) {
  nlohmann::ordered_json pj = nlohmann::ordered_json::object();
  for (const std::string& key : setup.keys()) {
    const Parameter_value v = setup.get(key);
    if (v.kind == Parameter_kind::real) pj[key] = v.real;
    else if (v.kind == Parameter_kind::integer) pj[key] = v.integer;
    else if (v.kind == Parameter_kind::choice || !v.text.empty()) pj[key] = v.text;  // a path only when given
  }
  return pj;
}

namespace {

//! One row of the table: a key over every pipeline.
struct Key_row {
  const Parameter_info* info = nullptr;
  std::vector<std::pair<std::string, std::string>> defaults, ranges;  //!< (pipeline, text), applying pipelines
  bool fitting = false;
};

std::vector<Key_row> key_rows() {
  static const std::map<std::string, Partition_setup> setups = [] {
    std::map<std::string, Partition_setup> m;
    for (const std::string& p : pipeline_names()) m[p].pipeline = p, m[p].fit = true;
    return m;
  }();
  std::vector<Key_row> rows;
  for (const std::string& key : key_order()) {
    Key_row r;
    for (const std::string& p : pipeline_names()) {
      const Partition_setup& s = setups.at(p);
      const Partition_setup::Owner o = s.owner(p, key);
      if (!o.info) continue;
      if (!r.info) r.info = o.info;
      r.fitting = o.fitting;
      const Parameter_value v = s.get(key);
      r.defaults.emplace_back(p, v.kind == Parameter_kind::path && v.text.empty() ? "none" : quadpart::value_text(v));
      r.ranges.emplace_back(p, quadpart::range_text(*o.info));
    }
    if (r.info) rows.push_back(r);
  }
  return rows;
}

//! "0.1" when every pipeline agrees, else "23 (pf), 45 (enum)".
std::string per_pipeline(const std::vector<std::pair<std::string, std::string>>& values) {
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const auto& v : values) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == v.second; });
    if (it == groups.end()) groups.push_back({v.second, {v.first}});
    else it->second.push_back(v.first);
  }
  if (groups.size() == 1) return groups.front().first;
  std::string text;
  for (const auto& g : groups) {
    std::string names;
    for (const std::string& n : g.second) names += (names.empty() ? "" : ", ") + n;
    text += (text.empty() ? "" : "; ") + g.first + " (" + names + ")";
  }
  return text;
}

std::string pipelines_of(const Key_row& r) {
  if (r.fitting) return "with --fit";
  if (r.defaults.size() == pipeline_names().size()) return "all";
  std::string names;
  for (const auto& d : r.defaults) names += (names.empty() ? "" : ", ") + d.first;
  return names;
}

} // namespace

std::string parameter_help() {
  std::ostringstream out;
  out << "Parameters (--set key=value): key [unit] default; range; pipelines: meaning\n";
  for (const Key_row& r : key_rows())
    out << "  " << r.info->key << " [" << r.info->unit << "] " << per_pipeline(r.defaults) << "; "
        << per_pipeline(r.ranges) << "; " << pipelines_of(r) << ": " << r.info->help << "\n";
  return out.str();
}

std::string parameter_markdown() {
  std::ostringstream out;
  out << "| key | symbol, section | unit | default | range | pipelines | meaning |\n";
  out << "|---|---|---|---|---|---|---|\n";
  for (const Key_row& r : key_rows())
    out << "| `" << r.info->key << "` | " << r.info->symbol << " | " << r.info->unit << " | " << per_pipeline(r.defaults)
        << " | " << per_pipeline(r.ranges) << " | " << pipelines_of(r) << " | " << r.info->help << " |\n";
  return out.str();
}

} // namespace cli
