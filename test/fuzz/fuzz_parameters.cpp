// Fuzz target (d): bytes -> `--set key=value` assignments (one a line, at most 8) -> the
// command-line tool's setup of every pipeline (examples/quadpart/partition_setup.cpp:
// each key parsed once against its binding and set through `Pipeline::set`), with and
// without --fit, and report.json's typed `parameters`; then `Pipeline::set` on the three
// thesis pipelines directly. Invalid_parameter is the answer.
#include "fuzz_common.h"

#include "cli_common.h"      // json_text (examples/quadpart/cli_common.cpp)
#include "partition_setup.h"  // report.json `parameters`

#include <quadpart/exceptions.h>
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
    const quadpart::Parameter_info& info = *p.parameter(key);
    const quadpart::Parameter_value v = p.get(key);
    fuzz::require(v.kind == info.kind, "the value has the key's kind");
    if (v.kind == quadpart::Parameter_kind::real)
      fuzz::require(std::isfinite(v.real) && v.real >= info.min && v.real <= info.max, "a real within its range");
    if (v.kind == quadpart::Parameter_kind::integer)
      fuzz::require(double(v.integer) >= info.min && double(v.integer) <= info.max, "an integer within its range");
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
  for (const std::string& pipeline : cli::pipeline_names())
    for (bool fit : {false, true}) {
      try {
        const cli::Partition_setup s = cli::make_partition_setup(pipeline, assignments, fit);
        (void)cli::json_text(cli::parameters_json(s));  // as report.json is written
      } catch (const Invalid_parameter&) {
      }
    }
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = a.substr(0, eq), value = a.substr(eq + 1);
    offer<Path_flipping_pipeline<>>(key, value);
    offer<Cut_and_merge_pipeline<>>(key, value);
    offer<Bimonotone_pipeline<>>(key, value);
  }
  return 0;
}
