//! \file parameter_table.h
//! The run-time parameter table of doc/decisions.md ("Parameters"): every key, its unit,
//! default and the pipelines that read it. The command-line tool's `--set key=value`
//! goes through `Parameter_values::set`, which rejects unknown keys and bad values
//! (never ignores them), and report.json records `effective()` for the pipeline.
#ifndef QUADPART_PARAMETER_TABLE_H
#define QUADPART_PARAMETER_TABLE_H

#include <quadpart/exceptions.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace quadpart {

//! The pipelines of the command-line tool (doc/decisions.md).
inline const std::vector<std::string>& pipeline_names() {
  static const std::vector<std::string> names = {"mcg", "emg", "sc", "pf", "enum", "bimonotone"};
  return names;
}

enum class Parameter_kind { real, integer, choice, path };

struct Parameter_spec {
  std::string key;
  std::string symbol;  //!< thesis symbol and section
  std::string unit;
  Parameter_kind kind;
  std::string default_value;           //!< for all pipelines unless overridden below
  std::map<std::string, std::string> default_by_pipeline;
  std::vector<std::string> pipelines;  //!< "all", "fit" or pipeline names
  double min = -HUGE_VAL, max = HUGE_VAL;  //!< closed range for numbers
  std::vector<std::string> choices;    //!< for Parameter_kind::choice
  std::string help;
};

//! the parameter table (doc/manual.md) (keys are stable; defaults may change with evidence).
//! Deviation: `alpha` and `epsilon` also apply to mcg and emg, whose report.json gives
//! `global_cost` G_W too (the table lists them for sc, pf and enum only).
inline const std::vector<Parameter_spec>& parameter_table() {
  using K = Parameter_kind;
  static const std::vector<Parameter_spec> table = {
      {"feature_angle", "(report metric)", "deg", K::real, "45", {}, {"all"}, 0, 180, {},
       "edges with dihedral angle above it count as feature edges in report.json"},
      {"gamma", "gamma, 4.2.2.1", "-", K::real, "0.01", {}, {"sc", "pf"}, 1e-6, 1, {},
       "lowest particle speed of speed control"},
      {"alpha", "alpha, 4.1", "-", K::real, "0.4", {}, {"mcg", "emg", "sc", "pf", "enum"}, 0, HUGE_VAL, {},
       "weight of the flat-edge count D(W) in the path cost F(W) = -C(W) + alpha D(W)"},
      {"epsilon", "epsilon, 4.1", "deg", K::real, "57.3", {}, {"mcg", "emg", "sc", "pf", "enum"}, 0, 180, {},
       "edges with dihedral angle at most epsilon count as flat in D(W)"},
      {"crease_angle", "T_psi, 3.3", "deg", K::real, "40", {}, {"emg", "bimonotone"}, 0, 180, {},
       "turning angle above which an EMG particle branches"},
      {"feature_curve_angle", "rho, 4.2.2.3 / 4.3.3", "deg", K::real, "23", {{"enum", "45"}}, {"pf", "enum"}, 0, 180, {},
       "dihedral angle above which an edge may belong to a feature curve"},
      {"min_feature_length", "tau, 4.2.2.3 / 4.3.3", "edges", K::integer, "8", {}, {"pf", "enum"}, 1, 1e9, {},
       "feature curves shorter than this are discarded"},
      {"ev_clearance", "zeta, 4.3.3", "edges", K::integer, "10", {}, {"enum"}, 0, 1e9, {},
       "feature-curve particles keep this distance from extraordinary vertices"},
      {"eta", "eta, 4.2.3", "cost", K::real, "0.1", {}, {"pf", "enum"}, -HUGE_VAL, HUGE_VAL, {},
       "paths with cost above eta are candidates for flat-path removal"},
      {"search", "4.2.2.2", "-", K::choice, "greedy", {}, {"pf"}, 0, 0, {"greedy", "random"},
       "path-flipping search strategy"},
      {"seed", "", "integer", K::integer, "1", {}, {"pf"}, 0, 4294967295.0, {}, "seed of the random search"},
      {"chi", "chi, 4.3.2", "bits", K::real, "20", {}, {"enum"}, 0, 64, {},
       "sub-meshes are cut until their quasi-complexity is below chi"},
      {"max_graphs", "", "count", K::integer, "1000000000", {}, {"enum"}, 1, 1e18, {},
       "limit on enumerated motorcycle graphs"},
      {"time_limit_s", "", "s", K::real, "600", {}, {"enum"}, 0, HUGE_VAL, {}, "limit on enumeration time"},
      {"threads", "", "count", K::integer, "1", {}, {"enum"}, 1, 1024, {}, "threads of the enumerator"},
      {"nonflatness", "T_Gamma, 3.4.1", "-", K::real, "0.2", {}, {"bimonotone"}, 0, 2, {},
       "faces with non-flatness above it are non-flat"},
      {"feature_length", "T_phi, 3.4.1", "faces", K::integer, "6", {}, {"bimonotone"}, 0, 1e9, {},
       "non-flat regions shorter than this are not feature regions"},
      {"feature_neighbours", "T_rho, 3.4.2", "edges", K::integer, "2", {}, {"bimonotone"}, 0, 1e9, {},
       "edges this close to a feature curve are tagged as its neighbours"},
      {"shape", "P_beta, 3.5", "-", K::real, "0.2", {}, {"bimonotone"}, 0, HUGE_VAL, {},
       "shape control of quadrivial region growing (zeta <= P_beta)"},
      {"planarity", "T_Gamma0, 3.6.1", "-", K::real, "0.001", {}, {"bimonotone"}, 0, 2, {},
       "partitions with non-flatness below it are planar"},
      {"fit", "", "-", K::choice, "interpolate", {{"bimonotone", "approximate"}}, {"fit"}, 0, 0, {"interpolate", "approximate"},
       "B-spline fitting method (bi-monotone partitions: least squares only, thesis 3.7)"},
      {"control_ratio", "", "control points per data point", K::real, "0.25", {}, {"fit"}, 1e-6, 1, {},
       "control points per data point along each side (fit=approximate)"},
      {"features", "4.2.2.3 (user feature lines)", "file", K::path, "", {}, {"pf"}, 0, 0, {},
       "file of feature edges, one per line as two 0-based vertex indices"},
      {"refine", "(input preparation)", "-", K::choice, "none", {}, {"all"}, 0, 0, {"none", "linear", "catmull_clark"},
       "one refinement of a quad-dominant mesh into quads before partitioning (every n-gon into n quads)"},
  };
  return table;
}

namespace internal {
//! `text` with control characters shown as \xNN: a NUL would end an error message.
inline std::string printable(const std::string& text) {
  std::string shown;
  for (unsigned char c : text) {
    if (c >= 0x20 && c != 0x7f) {
      shown += static_cast<char>(c);
    } else {
      const char hex[] = "0123456789abcdef";
      shown += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
  }
  return shown;
}
} // namespace internal

inline const Parameter_spec* find_parameter(const std::string& key) {
  for (const Parameter_spec& p : parameter_table())
    if (p.key == key) return &p;
  return nullptr;
}

//! Values given by the user on top of the defaults, validated on entry.
class Parameter_values {
public:
  //! Sets `key` to `value`; throws `Invalid_parameter` for an unknown key or a value
  //! that does not parse or lies outside the key's range.
  void set(const std::string& key, const std::string& value) {
    const Parameter_spec* p = find_parameter(key);
    if (!p)
      throw Invalid_parameter("unknown parameter '" + internal::printable(key) +
                              "' (see 'quadpart partition --help' for the keys)");
    validate(*p, value);
    values_[key] = value;
  }
  //! Parses "key=value".
  void set(const std::string& assignment) {
    auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Invalid_parameter("expected key=value, got '" + internal::printable(assignment) + "'");
    set(assignment.substr(0, eq), assignment.substr(eq + 1));
  }
  bool is_set(const std::string& key) const { return values_.count(key) != 0; }

  //! The effective value of `key` for `pipeline` (user value or default).
  std::string get(const std::string& key, const std::string& pipeline) const {
    auto it = values_.find(key);
    if (it != values_.end()) return it->second;
    const Parameter_spec* p = find_parameter(key);
    if (!p) throw Invalid_parameter("unknown parameter '" + key + "'");
    auto d = p->default_by_pipeline.find(pipeline);
    return d != p->default_by_pipeline.end() ? d->second : p->default_value;
  }
  double get_real(const std::string& key, const std::string& pipeline) const {
    return std::strtod(get(key, pipeline).c_str(), nullptr);
  }
  long long get_integer(const std::string& key, const std::string& pipeline) const {
    return std::strtoll(get(key, pipeline).c_str(), nullptr, 10);
  }

  //! Throws `Invalid_parameter` when a key the user set is read by neither the
  //! pipeline nor (with `fit`) the fitting step: an option is never silently ignored.
  void require_used_by(const std::string& pipeline, bool fit) const {
    for (const auto& kv : values_) {
      if (!applies(*find_parameter(kv.first), pipeline, fit))
        throw Invalid_parameter("parameter '" + kv.first + "' has no effect on pipeline '" + pipeline + "'" +
                                (fit ? "" : " without --fit"));
    }
  }

  //! Every key that applies to `pipeline` (and fitting when `fit`), with its effective value.
  std::vector<std::pair<const Parameter_spec*, std::string>> effective(const std::string& pipeline, bool fit) const {
    std::vector<std::pair<const Parameter_spec*, std::string>> out;
    for (const Parameter_spec& p : parameter_table())
      if (applies(p, pipeline, fit) && !(p.kind == Parameter_kind::path && !is_set(p.key)))
        out.emplace_back(&p, get(p.key, pipeline));
    return out;
  }

  static bool applies(const Parameter_spec& p, const std::string& pipeline, bool fit) {
    for (const std::string& q : p.pipelines)
      if (q == "all" || q == pipeline || (fit && q == "fit")) return true;
    return false;
  }

private:
  static void validate(const Parameter_spec& p, const std::string& v) {
    auto bad = [&](const std::string& why) {
      throw Invalid_parameter("bad value '" + internal::printable(v) + "' for parameter '" + p.key + "': " + why);
    };
    switch (p.kind) {
      case Parameter_kind::real: {
        char* end = nullptr;
        errno = 0;
        double x = std::strtod(v.c_str(), &end);
        // The whole value must parse: an embedded NUL is not the end (found by fuzzing).
        if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE || !std::isfinite(x)) bad("not a finite number");
        if (x < p.min || x > p.max)
          bad("outside [" + std::to_string(p.min) + ", " + std::to_string(p.max) + "] (" + p.unit + ")");
        break;
      }
      case Parameter_kind::integer: {
        char* end = nullptr;
        errno = 0;
        long long x = std::strtoll(v.c_str(), &end, 10);
        if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE) bad("not an integer");
        if (static_cast<double>(x) < p.min || static_cast<double>(x) > p.max)
          bad("outside [" + std::to_string(static_cast<long long>(p.min)) + ", " +
              std::to_string(static_cast<long long>(p.max)) + "]");
        break;
      }
      case Parameter_kind::choice:
        if (std::find(p.choices.begin(), p.choices.end(), v) == p.choices.end()) {
          std::string list;
          for (const auto& c : p.choices) list += (list.empty() ? "" : ", ") + c;
          bad("expected one of " + list);
        }
        break;
      case Parameter_kind::path:
        if (v.empty()) bad("empty path");
        if (v.find('\0') != std::string::npos) bad("a NUL character in the path");
        break;
    }
  }
  std::map<std::string, std::string> values_;
};

} // namespace quadpart

#endif
