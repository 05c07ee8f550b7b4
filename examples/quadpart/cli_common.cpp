// Small helpers of the command-line tool: output folders, JSON files, shapes.
#include "cli_common.h"
#include "write_layout_json.h"

#include <quadpart/exceptions.h>
#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/io/write_patch_layout.h>
#include <quadpart/io/write_polygon_soup.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_dominant_mesh.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <future>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace cli {

std::string json_text(const nlohmann::ordered_json& j) {
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

namespace {

namespace fs = std::filesystem;

std::string writable_problem(const fs::path& dir) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return std::strerror(errno);
  return {};
}

} // namespace

void check_output_folder(const std::string& dir) {
  if (dir.empty()) throw Output_location_error("the output folder is an empty path");
  std::error_code ec;
  fs::path p(dir);
  fs::file_status st = fs::status(p, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw Output_location_error("'" + dir + "' exists and is not a folder");
    std::string why = writable_problem(p);
    if (!why.empty()) throw Output_location_error("output folder '" + dir + "' is not writable: " + why);
    return;
  }
  // The nearest existing ancestor must be a writable folder.
  for (fs::path a = p.parent_path();; a = a.parent_path()) {
    if (a.empty()) a = ".";
    fs::file_status sa = fs::status(a, ec);
    if (!fs::exists(sa)) {
      if (a == "." || a == a.root_path()) return;
      continue;
    }
    if (!fs::is_directory(sa))
      throw Output_location_error("cannot create output folder '" + dir + "': '" + a.string() + "' is a file");
    std::string why = writable_problem(a);
    if (!why.empty())
      throw Output_location_error("cannot create output folder '" + dir + "': '" + a.string() + "' is not writable: " + why);
    return;
  }
}

void check_output_file(const std::string& file) {
  if (file.empty()) throw Output_location_error("the output file is an empty path");
  std::error_code ec;
  fs::path p(file);
  if (fs::is_directory(fs::status(p, ec))) throw Output_location_error("'" + file + "' is a folder, not a file");
  fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  fs::file_status sp = fs::status(parent, ec);
  if (!fs::exists(sp)) throw Output_location_error("cannot write '" + file + "': folder '" + parent.string() + "' does not exist");
  if (!fs::is_directory(sp)) throw Output_location_error("cannot write '" + file + "': '" + parent.string() + "' is a file");
  std::string why = writable_problem(parent);
  if (!why.empty()) throw Output_location_error("cannot write '" + file + "': folder '" + parent.string() + "' is not writable: " + why);
}

void make_directory(const std::string& dir) {
  check_output_folder(dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw Output_location_error("cannot create output folder '" + dir + "': " +
                                (ec ? ec.message() : std::string("not a folder")));
  // Permissions can pass the checks above and still refuse (read-only file systems, ACLs).
  const std::string probe = (fs::path(dir) / (".quadpart-probe." + std::to_string(::getpid()))).string();
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw Output_location_error("output folder '" + dir + "' is not writable: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

void write_json(const std::string& path, const nlohmann::ordered_json& j) {
  quadpart::internal::write_file_atomically(path, [&](std::ostream& out) { out << json_text(j) << '\n'; });
}

//! report.json `completion`: the regions layout completion cut, by kind, and what it added.
nlohmann::ordered_json completion_json(const quadpart::Layout_completion& c) {
  return {{"regions_cut", c.regions_cut()},
          {"annuli", c.annuli},
          {"cylinders", c.cylinders},
          {"multiply_connected", c.multiply_connected},
          {"handles", c.handles},
          {"closed", c.closed},
          {"other", c.other},
          {"failed", c.failed},
          {"paths_added", c.paths_added},
          {"edges_added", c.edges_added}};
}

//! report.json `input` (doc/command_line.md), shared by every pipeline.
nlohmann::ordered_json input_json(const quadpart::Quad_mesh_report& input) {
  return {{"vertices", input.vertices},
          {"faces", input.faces},
          {"extraordinary_vertices", input.extraordinary_vertices},
          {"boundary_loops", input.boundary_loops},
          {"genus", input.genus},
          {"components", input.components}};
}

//! The deviation keys of report.json `fit`, appended to `fit`: `rms` and `max` of the
//! union of both directions (doc/command_line.md), the bbox diagonal, relative values, each direction.
void add_deviation_json(nlohmann::ordered_json& fit, const quadpart::Deviation_report& d) {
  fit["rms"] = d.both.rms;
  fit["max"] = d.both.max;
  fit["bbox_diagonal"] = d.bbox_diagonal;
  fit["relative"] = {{"rms", d.relative(d.both.rms)}, {"max", d.relative(d.both.max)}};
  fit["surface_to_mesh"] = {{"rms", d.surface_to_mesh.rms}, {"max", d.surface_to_mesh.max}};
  fit["mesh_to_surface"] = {{"rms", d.mesh_to_surface.rms}, {"max", d.mesh_to_surface.max}};
}

//! patch_id.txt: one id per input face, in input order.
std::pair<std::size_t, std::size_t> add_layout_report(nlohmann::ordered_json& report, const quadpart::Patch_layout& L,
                                                      const quadpart::Patch_layout& completed, std::size_t paths,
                                                      double global_cost, const std::vector<double>& theta,
                                                      double feature_angle) {
  std::size_t total = 0, on_boundary = 0;
  for (std::size_t e = 0; e < theta.size(); ++e)
    if (theta[e] > feature_angle) {
      ++total;
      on_boundary += L.edge_is_patch_boundary[e] ? 1 : 0;
    }
  report["patches"] = L.num_patches();
  report["t_junctions"] = L.t_junctions;
  report["paths"] = paths;
  report["global_cost"] = global_cost;
  report["feature_edges"] = {{"angle_deg", feature_angle}, {"total", total}, {"on_boundary", on_boundary}};
  report["valid"] = L.checks.all();
  report["checks"] = layout_checks_json(L);
  report["annuli_split"] = completed.annuli_split;
  report["completion"] = completion_json(completed.completion);
  report["boundary_t_junctions"] = L.boundary_t_junctions;
  return {total, on_boundary};
}

nlohmann::ordered_json continuity_json(const quadpart::Patch_continuity& c, bool whole_sides) {
  using nlohmann::ordered_json;
  auto stats = [](const quadpart::Deviation_statistics& d) { return ordered_json{{"rms", d.rms}, {"max", d.max}}; };
  ordered_json j = {{"shared_edges", c.shared_edges}, {"g0_gap", stats(c.g0)}, {"g1_angle_deg", stats(c.g1_deg)}};
  if (whole_sides)
    j["whole_sides"] = {{"edges", c.whole_side_edges},
                        {"g0_gap", stats(c.whole_side_g0)},
                        {"g1_angle_deg", stats(c.whole_side_g1_deg)}};
  // Added 2026-12-19: the same split into feature and smooth boundaries.
  j["feature"] = {{"edges", c.feature_edges}, {"g0_gap", stats(c.feature_g0)}, {"g1_angle_deg", stats(c.feature_g1_deg)}};
  j["smooth"] = {{"edges", c.smooth_edges}, {"g0_gap", stats(c.smooth_g0)}, {"g1_angle_deg", stats(c.smooth_g1_deg)}};
  return j;
}

nlohmann::ordered_json fit_json(const quadpart::Layout_surfaces& s, const std::string& method) {
  nlohmann::ordered_json f = {{"method", method}};
  if (s.trimmed()) f["trimmed"] = true;
  f["surfaces"] = s.surfaces().size();
  add_deviation_json(f, s.deviation);
  f["continuity"] = continuity_json(s.continuity, !s.trimmed());
  // Control points per surface (in region order) and in total; with fit=approximate on
  // quad patches and on bi-monotone partitions the tolerance-driven fit's result
  // (doc/command_line.md).
  std::vector<long long> controls;
  long long total_controls = 0;
  for (const quadpart::Bspline_surface& b : s.surfaces()) {
    controls.push_back(static_cast<long long>(b.num_control_points_u()) * b.num_control_points_v());
    total_controls += controls.back();
  }
  f["control_points"] = controls;
  f["control_points_total"] = total_controls;
  const quadpart::Tolerance_fit& t = s.patches.tolerance;
  if (!s.trimmed() && t.used)
    f["tolerance"] = {{"asked", t.asked}, {"reached", t.reached}, {"rounds", t.rounds},
                      {"patches_at_data", t.patches_at_data}};
  const quadpart::Partition_tolerance& pt = s.partitions.tolerance;
  if (s.trimmed() && pt.used)
    f["tolerance"] = {{"asked", pt.asked}, {"reached", pt.reached}, {"rounds", pt.rounds},
                      {"partitions_at_data", pt.partitions_at_data}};
  // Tangent-continuity constraints (key g1; added 2026-12-20, issue 17 item 4): only when asked.
  const quadpart::G1_fit& g1 = s.patches.g1;
  if (!s.trimmed() && g1.used)
    f["g1"] = {{"asked", true}, {"sides_constrained", g1.sides_constrained}, {"control_points", g1.control_points}};
  return f;
}

//! The layout files of DIR for either kind of layout (doc/command_line.md): patch_id.txt,
//! patches.ply, layout.obj and layout.json. The largest, patches.ply, is written on a thread
//! of its own, side by side with the others (at 10^6 faces writing is a quarter of the
//! run); each file's bytes do not depend on it.
void write_layout_files(const std::string& dir, const quadpart::Quad_mesh& m, const quadpart::Patch_layout& L,
                        bool ascii) {
  using namespace quadpart;
  auto ply = std::async(std::launch::async, [&] {
    write_patches_ply(dir + "/patches.ply", m, L.face_patch, ascii ? Ply_format::ascii : Ply_format::binary_little_endian);
  });
  try {
    write_patch_ids(dir + "/patch_id.txt", L.face_patch);
    write_layout_obj(dir + "/layout.obj", m, L.edge_is_patch_boundary);
    write_layout_json(dir + "/layout.json", L);
  } catch (...) {
    ply.wait();
    throw;
  }
  ply.get();  // its exception, if any
}

void write_patch_ids(const std::string& path, const std::vector<quadpart::index_t>& face_patch) {
  quadpart::internal::write_file_atomically(path, [&](std::ostream& out) {
    for (quadpart::index_t id : face_patch) out << id << '\n';
  });
}

void write_off(const std::string& path, const quadpart::Polygon_soup& soup) {
  // The file's extension decides (.obj, .ply; anything else: OFF).
  const std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  if (ext == ".obj" || ext == ".OBJ") quadpart::write_obj(path, soup);
  else if (ext == ".ply" || ext == ".PLY") quadpart::write_ply(path, soup);
  else quadpart::write_off(path, soup);
}

//! The shapes of `quadpart generate` (k = 0: the shape's default resolution).
quadpart::Polygon_soup generate_shape(const std::string& shape, int k) {
  using namespace quadpart;
  if (k < 0) throw Invalid_parameter("--k must be at least 0");
  if (shape == "box") return make_subdivided_box(k ? k : 8);
  if (shape == "grid") return make_open_grid(k ? k : 10, k ? k : 10);
  if (shape == "torus") return make_structured_torus(k ? 2 * k : 24, k ? k : 12);
  if (shape == "lshape") return make_l_shape(k ? k : 2);
  if (shape == "cross") return make_voxel_cross(k ? k : 2);
  if (shape == "sample") {
    // An L-shaped block of 4x4x4-voxel cubes: flat faces split into grids, sharp 90-degree
    // creases, valence-3 and -5 extraordinary vertices; one Catmull-Clark-free surface.
    const int n = k ? k : 4;
    std::vector<Voxel> voxels;
    for (int x = 0; x < 2 * n; ++x)
      for (int y = 0; y < 2 * n; ++y)
        for (int z = 0; z < n; ++z)
          if (x < n || y < n) voxels.push_back({x, y, z});
    return make_voxel_surface(voxels, 0);
  }
  if (shape == "quad_dominant") {
    // The sample block with some quads split into triangles and some coplanar pairs
    // merged into hexagons (partition it with --set refine=linear or catmull_clark).
    return make_quad_dominant_mesh(generate_shape("sample", k ? k : 3));
  }
  throw Invalid_parameter("unknown shape '" + shape + "' (box, grid, torus, lshape, cross, sample, quad_dominant)");
}

} // namespace cli
