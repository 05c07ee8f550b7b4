// Fuzz target (d): bytes -> `--set key=value` assignments (one a line, at most 8) ->
// Parameter_values::set, then what the command-line tool and the library pipelines do
// with them: require_used_by and report.json's typed `parameters` for every pipeline,
// and Pipeline::set on the three thesis pipelines. Invalid_parameter is the answer.
#include "fuzz_common.h"

#include "cli_common.h"  // report.json `parameters` (examples/quadpart/cli_common.cpp)

#include <quadpart/exceptions.h>
#include <quadpart/parameter_table.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

template <typename P>
void offer(const std::string& key, const std::string& value) {
  P p;
  try {
    p.set(key, value);
  } catch (const quadpart::Invalid_parameter&) {
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quadpart;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> assignments;
  for (std::size_t start = 0; start <= text.size() && assignments.size() < 8;) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    assignments.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  Parameter_values values;
  for (const std::string& a : assignments) {
    try {
      values.set(a);
    } catch (const Invalid_parameter&) {
      continue;
    }
    const std::string key = a.substr(0, a.find('='));
    const std::string value = a.substr(a.find('=') + 1);
    const Parameter_spec* spec = find_parameter(key);
    fuzz::require(spec != nullptr, "a key that was set is in the table");
    fuzz::require(values.get(key, "pf") == value, "the value is kept as given");
    if (spec->kind == Parameter_kind::real) {
      const double x = values.get_real(key, "pf");
      fuzz::require(std::isfinite(x) && x >= spec->min && x <= spec->max, "a real within its range");
    } else if (spec->kind == Parameter_kind::integer) {
      const double x = static_cast<double>(values.get_integer(key, "pf"));
      fuzz::require(x >= spec->min && x <= spec->max, "an integer within its range");
    }
    if (spec->kind == Parameter_kind::path) continue;  // Pipeline::set would read the file
    offer<Path_flipping_pipeline<>>(key, value);
    offer<Cut_and_merge_pipeline<>>(key, value);
    offer<Bimonotone_pipeline<>>(key, value);
  }
  for (const std::string& pipeline : pipeline_names())
    for (bool fit : {false, true}) {
      try {
        values.require_used_by(pipeline, fit);
      } catch (const Invalid_parameter&) {
      }
      (void)cli::json_text(cli::parameters_json(values, pipeline, fit));  // as report.json is written
    }
  return 0;
}
