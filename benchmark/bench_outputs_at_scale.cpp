// The command-line tool's work at scale, phase by phase, on a generated 10^6-face box
// (issue "I/O at the speed of the algorithm"): reading the OFF file, building the mesh,
// partitioning (mcg, pf), writing the outputs (patch_id.txt, patches.ply binary and,
// for comparison, ASCII, layout.obj, layout.json with the tool's own writer), with the
// peak resident memory of each phase and in bytes per face. Speeds are given as
// ratios to the partition measured in the same process, which factors out machine
// load: the tool's whole run is read + mesh + partition + write, so "total/partition" <= 2
// for pf means the user waits at most as long for input and output as for the algorithm
// (the pf partition is the tool's; the mcg one is the bare trace and layout, without the
// dihedral angles and the report, so its ratio is only a bound from above).
//
//   bench_outputs_at_scale [--k K] [--dir DIR]     (K = 409: 1,003,686 faces)
#include "bench_arguments.h"

#include "../examples/quadpart/write_layout_json.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/io/write_patch_layout.h>
#include <quadpart/io/write_polygon_soup.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Peak resident set (VmHWM, kB) since the last reset; Linux only (-1 elsewhere).
long peak_kb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}
// Resets the peak to the current resident set (Linux >= 4.0: clear_refs 5).
void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

struct Phase {
  std::string name;
  double ms;
  long peak_kb;
  double mb;  // bytes read or written, in MB (0: none)
};

double file_mb(const std::string& path) { return static_cast<double>(std::filesystem::file_size(path)) / 1e6; }

void print(const std::string& pipeline, const std::vector<Phase>& phases, double faces, double partition_ms) {
  double total = 0;
  long peak = 0;
  for (const Phase& p : phases) {
    total += p.ms;
    peak = std::max(peak, p.peak_kb);
    std::printf("%-5s %-26s %9.1f %8.2f %9.1f %9.1f %8.1f\n", pipeline.c_str(), p.name.c_str(), p.ms,
                p.ms / partition_ms, p.mb, p.mb > 0 ? p.mb / (p.ms / 1e3) : 0.0, p.peak_kb * 1024.0 / faces);
  }
  std::printf("%-5s %-26s %9.1f %8.2f %9s %9s %8.1f   (peak %.0f MB)\n", pipeline.c_str(), "total", total,
              total / partition_ms, "", "", peak * 1024.0 / faces, peak / 1024.0);
}

void run(const std::string& pipeline, const std::string& off, const std::string& dir) {
  std::vector<Phase> phases;
  // As the tool reads: flat quads, the faces parsed beside the vertices on two threads.
  reset_peak();
  auto t = Clock::now();
  Quad_soup soup = read_quad_soup(off, 2);
  phases.push_back({"read OFF", ms_since(t), peak_kb(), file_mb(off)});

  reset_peak();
  t = Clock::now();
  Quad_mesh m = make_quad_mesh(std::move(soup));
  phases.push_back({"mesh (validation)", ms_since(t), peak_kb(), 0});

  reset_peak();
  t = Clock::now();
  Patch_layout L;
  if (pipeline == "mcg") {
    L = compute_patch_layout(m, trace_motorcycle_graph(m));
  } else {
    L = partition_path_flipping(m).layout;  // as the tool runs it, with the MCG reference
  }
  const double partition_ms = ms_since(t);
  phases.push_back({"partition", partition_ms, peak_kb(), 0});
  const double faces = m.topology.num_faces();

  auto write_phase = [&](const std::string& name, const std::string& file, auto&& write) {
    reset_peak();
    const auto t0 = Clock::now();
    write(dir + "/" + file);
    phases.push_back({name, ms_since(t0), peak_kb(), file_mb(dir + "/" + file)});
  };
  write_phase("write patch_id.txt", "patch_id.txt", [&](const std::string& path) {
    internal::write_file_atomically(path, [&](std::ostream& out) {
      for (index_t id : L.face_patch) out << id << '\n';
    });
  });
  write_phase("write patches.ply", "patches.ply", [&](const std::string& path) { write_patches_ply(path, m, L.face_patch); });
  write_phase("write layout.obj", "layout.obj",
              [&](const std::string& path) { write_layout_obj(path, m, L.edge_is_patch_boundary); });
  write_phase("write layout.json", "layout.json", [&](const std::string& path) { cli::write_layout_json(path, L); });
  print(pipeline, phases, faces, partition_ms);
  // Not part of the tool's run: the ASCII option of patches.ply, for comparison.
  reset_peak();
  t = Clock::now();
  write_patches_ply(dir + "/patches_ascii.ply", m, L.face_patch, Ply_format::ascii);
  const double ascii_ms = ms_since(t);
  std::printf("%-5s %-26s %9.1f %8.2f %9.1f %9.1f %8.1f   (--ascii, not in the total)\n", pipeline.c_str(),
              "write patches.ply ASCII", ascii_ms, ascii_ms / partition_ms, file_mb(dir + "/patches_ascii.ply"),
              file_mb(dir + "/patches_ascii.ply") / (ascii_ms / 1e3), peak_kb() * 1024.0 / faces);
  std::printf("%-5s %zu patches, %.0f faces\n", pipeline.c_str(), L.num_patches(), faces);
}

} // namespace

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--k", "--dir"});
  const int k = static_cast<int>(args.integer("--k", 409, 1));
  const std::string dir = args.text("--dir", (std::filesystem::temp_directory_path() / "quadpart_bench_outputs").string());
  std::filesystem::create_directories(dir);
  const std::string off = dir + "/box.off";
  write_off(off, make_subdivided_box(k));
  std::printf("generated box k=%d: %s (%.1f MB)\n", k, off.c_str(), file_mb(off));
  std::printf("%-5s %-26s %9s %8s %9s %9s %8s\n", "pipe", "phase", "ms", "/part", "MB", "MB/s", "B/face");
  for (const char* pipeline : {"mcg", "pf"}) run(pipeline, off, dir);
  return 0;
}
