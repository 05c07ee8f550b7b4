// Findings of the fuzz targets (test/fuzz, issue 15) in the feature-edge reader and the
// `--set` parser, each refused with a typed error naming what is wrong.
#include "common/mesh_types.h"

#include <quadpart/io/read_feature_edges.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/pipeline/parameter_binding.h>

#include <boost/test/unit_test.hpp>

#include <fstream>
#include <string>

using namespace quadpart;

namespace {

template <typename E, typename F>
bool throws_naming(F&& f, const std::string& part) {
  try {
    f();
  } catch (const E& e) {
    return std::string(e.what()).find(part) != std::string::npos;
  }
  return false;
}

} // namespace

BOOST_AUTO_TEST_SUITE(io)
BOOST_AUTO_TEST_SUITE(fuzz_findings)

// "4294967296 1" was read as the edge 0 1 (the index wrapped around to 32 bits).
BOOST_AUTO_TEST_CASE(feature_index_beyond_32_bits_is_refused) {
  const std::string path = quadpart_test::output_dir() + "/feature_index_beyond_32_bits.txt";
  std::ofstream(path) << "0 1\n4294967296 1\n";
  BOOST_TEST(throws_naming<Invalid_input>([&] { read_feature_edges(path); }, "line 2: vertex index 4294967296"));
  std::ofstream(path) << "0 2147483647\n";
  BOOST_TEST(read_feature_edges(path).size() == 1u);
}

// A directory opened as a file read as an empty feature file: no feature, no error.
BOOST_AUTO_TEST_CASE(feature_file_that_is_a_directory_is_refused) {
  BOOST_TEST(throws_naming<Invalid_input>([] { read_feature_edges(quadpart_test::output_dir()); }, "is a directory"));
}

// "seed=\0om" passed validation (strtoll stopped at the NUL) and then made the report's
// std::stoll throw std::invalid_argument: an internal error. Values are parsed once now
// (pipeline/parameter_binding.h), the whole text or nothing.
BOOST_AUTO_TEST_CASE(values_with_an_embedded_nul_are_refused) {
  Path_flipping_pipeline<> p;
  const std::string nul(1, '\0');
  BOOST_TEST(throws_naming<Invalid_parameter>([&] { p.set("seed", nul + "om"); }, "not an integer"));
  BOOST_TEST(throws_naming<Invalid_parameter>([&] { p.set("seed", "1" + nul + "2"); }, "not an integer"));
  BOOST_TEST(throws_naming<Invalid_parameter>([&] { p.set("alpha", "0.5" + nul); }, "not a finite number"));
  Parameter_info path{"features", "", "file", 0, 0, "a file"};
  path.kind = Parameter_kind::path;
  BOOST_TEST(throws_naming<Invalid_parameter>([&] { parse_parameter(path, "a" + nul + "b"); }, "NUL"));
  BOOST_TEST(p.get("seed").integer == 1);
  p.set("seed", "12");
  BOOST_TEST(p.get("seed").integer == 12);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
