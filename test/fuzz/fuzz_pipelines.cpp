// Fuzz target (b): bytes -> a small quad soup (fuzz_soup.h) -> make_quad_mesh -> one
// pipeline as `quadpart partition` runs it (mcg, emg, sc, pf, enum with small limits,
// bimonotone) -> B-spline fitting -> IGES and STEP into memory.
//   byte 0: pipeline (% 6); byte 1: bit 0 fit, bit 1 fit=approximate, bit 2 search=random;
//   then the soup (fuzz_soup.h).
// Invalid_input / Invalid_parameter are answers; any other exception, a signal, a leak,
// a hang or a failed property is a finding.
#include "fuzz_soup.h"
#include "partition_command.h"  // the command-line tool's pipeline runner (examples/)

#include <quadpart/exceptions.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/io/write_iges.h>
#include <quadpart/io/write_step.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>

#include <sstream>

namespace {

void check_face_ids(const std::vector<quadpart::index_t>& ids, std::size_t faces, std::size_t count) {
  fuzz::require(ids.size() == faces, "one patch id per face");
  for (quadpart::index_t id : ids) fuzz::require(id >= 0 && static_cast<std::size_t>(id) < count, "patch id in range");
}

void run(const std::uint8_t* data, std::size_t size) {
  using namespace quadpart;
  fuzz::Byte_reader in(data, size);
  const std::string pipeline = pipeline_names()[in.byte() % pipeline_names().size()];
  const std::uint8_t flags = in.byte();
  const bool fit = flags & 1, approximate = (flags & 2) != 0;
  Polygon_soup soup = fuzz::decode_soup(in);
  if (soup.polygons.size() > fuzz::max_soup_faces) return;
  const Quad_mesh m = make_quad_mesh(std::move(soup));

  std::ostringstream iges, step;
  if (pipeline == "bimonotone") {
    Bimonotone_partitioning r = partition_bimonotone(m, Bimonotone_partition_options{});
    const Bimonotone_layout& L = r.layout;
    check_face_ids(L.face_partition, m.topology.num_faces(), L.num_partitions());
    if (fit && L.checks.all()) {
      Partition_surfaces s = fit_bimonotone_partitions(m, L, Bimonotone_fit_options{});
      write_iges(iges, s.surfaces, s.trims);
      write_step(step, s.surfaces, s.trims);
    }
    return;
  }
  Parameter_values params;
  if (pipeline == "enum") {  // small limits: one input stays well below the hang timeout
    params.set("max_graphs", "2000");
    params.set("time_limit_s", "2");
  }
  if (pipeline == "pf" && (flags & 4)) params.set("search", "random");
  const std::vector<double> theta = dihedral_angles(m);
  cli::Partition_result r = cli::run_motorcycle_pipeline(m, theta, pipeline, params);
  const Patch_layout& L = r.layout;
  check_face_ids(L.face_patch, m.topology.num_faces(), L.num_patches());
  fuzz::require(std::isfinite(r.global_cost), "G_W finite");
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
