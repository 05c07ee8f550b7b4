// Fuzz target (c): bytes -> a feature-edge file (`--set features=FILE`) ->
// read_feature_edges -> the edges given to pf on a small generated box, as
// `quadpart partition --pipeline pf` does. Invalid_input (a bad file) and
// Invalid_parameter (an index that is no vertex, a pair that is no edge) are answers.
#include "fuzz_common.h"

#include <quadpart/exceptions.h>
#include <quadpart/io/read_feature_edges.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/structure/extract_feature_curves.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quadpart;
  static const Quad_mesh box = make_quad_mesh(make_subdivided_box(3));  // 56 vertices, 54 faces
  const std::string path = fuzz::temporary_file(data, size, "txt");
  std::vector<std::pair<index_t, index_t>> edges;
  try {
    edges = read_feature_edges(path);
  } catch (const Invalid_input&) {
    return 0;
  }
  for (const auto& e : edges) fuzz::require(e.first >= 0 && e.second >= 0, "indices are not negative");
  try {
    (void)feature_curves_from_edges(box.topology, edges);
  } catch (const Invalid_parameter&) {
    return 0;
  }
  if (edges.size() > 64) return 0;  // the whole pipeline only on short files: many executions
  Path_flipping_partition_options o;
  o.features.feature_edges = edges;
  const Path_flipping_partition r = partition_path_flipping(box, o);
  fuzz::require(r.layout.face_patch.size() == static_cast<std::size_t>(box.topology.num_faces()), "a patch per face");
  return 0;
}
