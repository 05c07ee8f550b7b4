// Fuzz target (a): bytes -> an OFF, OBJ or PLY file (ASCII or binary) -> read_polygon_soup
// -> the checks of `quadpart check` (make_quad_mesh with its report).
// The first byte picks the extension (byte % 3: off, obj, ply); the rest is the file.
// Invalid_input is the answer to a bad file; any other exception, a signal, a leak or a
// failed property is a finding.
#include "fuzz_common.h"

#include <quadpart/exceptions.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/make_quad_mesh.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const extensions[] = {"off", "obj", "ply"};
  const std::string path = fuzz::temporary_file(data + 1, size - 1, extensions[data[0] % 3]);
  quadpart::Polygon_soup soup;
  try {
    soup = quadpart::read_polygon_soup(path);
  } catch (const quadpart::Invalid_input&) {
    return 0;
  }
  fuzz::require(!soup.polygons.empty(), "a soup that was read holds a face");
  for (const auto& poly : soup.polygons)
    for (quadpart::index_t v : poly)
      fuzz::require(v >= 0 && static_cast<std::size_t>(v) < soup.points.size(), "face indices in range");

  const quadpart::Quad_mesh_report checked = quadpart::check_quad_mesh(soup);
  quadpart::Quad_mesh_report built;
  bool valid = true;
  try {
    const quadpart::Quad_mesh m = quadpart::make_quad_mesh(soup, &built);
    fuzz::require(m.topology.num_faces() == static_cast<quadpart::index_t>(soup.polygons.size()), "face count kept");
    fuzz::require(m.topology.num_vertices() == static_cast<quadpart::index_t>(soup.points.size()), "vertex count kept");
  } catch (const quadpart::Invalid_input&) {
    valid = false;
  }
  fuzz::require(valid == checked.valid && built.valid == checked.valid, "check and make_quad_mesh agree");
  fuzz::require(checked.valid == checked.message.empty(), "a message exactly when invalid");
  return 0;
}
