// Fuzz target (b): bytes -> a small quad soup (fuzz_soup.h) -> make_quad_mesh -> one
// pipeline with the library calls and default parameters `quadpart partition` uses
// (mcg, emg, sc, pf, enum with small limits, bimonotone) -> B-spline fitting, deviation
// and continuity -> IGES and STEP into memory.
//   byte 0: pipeline (% 6); byte 1: bit 0 fit, bit 1 fit=approximate, bit 2 search=random;
//   then the soup (fuzz_soup.h).
// Invalid_input / Invalid_parameter are answers; any other exception, a signal, a leak,
// a hang or a failed property is a finding.
#include "fuzz_soup.h"

#include <quadpart/exceptions.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/io/write_iges.h>
#include <quadpart/io/write_step.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <cmath>
#include <sstream>

namespace {

void check_face_ids(const std::vector<quadpart::index_t>& ids, std::size_t faces, std::size_t count) {
  fuzz::require(ids.size() == faces, "one patch id per face");
  for (quadpart::index_t id : ids) fuzz::require(id >= 0 && static_cast<std::size_t>(id) < count, "patch id in range");
}

void run(const std::uint8_t* data, std::size_t size) {
  using namespace quadpart;
  fuzz::Byte_reader in(data, size);
  static const std::vector<std::string> pipelines = {"mcg", "emg", "sc", "pf", "enum", "bimonotone"};
  const std::string pipeline = pipelines[in.byte() % pipelines.size()];
  const std::uint8_t flags = in.byte();
  const bool fit = flags & 1, approximate = (flags & 2) != 0;
  Polygon_soup soup = fuzz::decode_soup(in);
  if (soup.polygons.size() > fuzz::max_soup_faces) return;
  const Quad_mesh m = make_quad_mesh(std::move(soup));

  std::ostringstream iges, step;
  if (pipeline == "bimonotone") {
    Bimonotone_partitioning r = partition_bimonotone(m, Bimonotone_partition_options{});
    const Bimonotone_layout& L = r.layout;
    check_face_ids(L.face_patch, m.topology.num_faces(), L.num_patches());
    if (fit && L.checks.all()) {
      Partition_surfaces s = fit_bimonotone_partitions(m, L, Bimonotone_fit_options{});
      write_iges(iges, s.surfaces, s.trims);
      write_step(step, s.surfaces, s.trims);
    }
    return;
  }
  Motorcycle_graph graph;
  Patch_layout layout;
  const std::vector<double> theta = dihedral_angles(m);
  if (pipeline == "mcg") {
    graph = trace_motorcycle_graph(m);
  } else if (pipeline == "emg") {
    graph = trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching());
  } else if (pipeline == "sc") {
    graph = trace_motorcycle_graph(m, {}, Speed_control(theta, 0.01));
  } else if (pipeline == "pf") {
    Path_flipping_partition_options o;
    if (flags & 4) o.flipping.search = Pf_search::random;
    Path_flipping_partition r = partition_path_flipping(m, o);
    graph = std::move(r.graph);
    layout = std::move(r.layout);
  } else {
    Cut_and_merge_options o;  // small limits: one input stays well below the hang timeout
    o.merge.enumeration.max_graphs = 2000;
    o.merge.enumeration.time_limit_s = 2;
    Cut_and_merge_partition r = partition_cut_and_merge(m, o);
    graph = std::move(r.graph);
    layout = std::move(r.layout);
  }
  if (pipeline == "mcg" || pipeline == "emg" || pipeline == "sc") layout = compute_patch_layout(m, graph);
  const double cost = global_path_cost(graph, m.topology, theta, Path_cost_parameters{});
  const Patch_layout& L = layout;
  check_face_ids(L.face_patch, m.topology.num_faces(), L.num_patches());
  fuzz::require(std::isfinite(cost), "G_W finite");
  if (fit && L.checks.all()) {
    Fit_options fo;
    fo.method = approximate ? Fit_method::approximate : Fit_method::interpolate;
    Patch_surfaces s = fit_bspline_patches(m, L, fo);
    const Deviation_report d = compute_deviation(m, s.grids, s.surfaces);
    const Patch_continuity c = measure_patch_continuity(m, L, s.grids, s.surfaces);
    fuzz::require(!(d.both.max < 0) && !(c.g0.max < 0), "deviations are not negative");
    write_iges(iges, s.surfaces);
    write_step(step, s.surfaces);
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    run(data, size);
  } catch (const quadpart::Invalid_input&) {
  } catch (const quadpart::Invalid_parameter&) {
  }
  return 0;
}
