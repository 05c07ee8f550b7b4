// Cut-and-merge enumeration (thesis 4.3.2, Table 4.1) per stage on the real meshes:
// feature-curve particles + n_j, mesh cut (t_cut), PMG/CMG (t_enum, graphs, iterations),
// flat-boundary removal, against the pf pipeline's G_W. One run each (the stages are
// deterministic; the cut of neptune alone takes tens of seconds).
//
//   bench_cut_and_merge [--chi X] [MESH...]      (default: chi 20 and 40 on the CAD meshes, neptune at 20)
#include "bench_arguments.h"
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

void row(const std::string& file, double chi) {
  const Quad_mesh m = make_quad_mesh(read_polygon_soup(std::string(QUADPART_DATA_DIR) + "/" + file));
  Cut_and_merge_options o;
  o.cut.chi = chi;
  const auto t0 = std::chrono::steady_clock::now();
  const Cut_and_merge_partition r = partition_cut_and_merge(m, o);
  const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const Path_flipping_partition pf = partition_path_flipping(m);
  const double t_pf = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  std::uint64_t most = 0;
  for (const Sub_mesh_enumeration& e : r.merge.enumerations) most = std::max(most, e.graphs);
  std::printf("%-22s chi %2.0f F %6d | n_j %5d -> %4d, n_G %3zu, cuts %3zu | %s%s | iterations %2d, graphs %9llu (max/sub-mesh %llu)"
              " | G_W enum %9.3f (merged %9.3f), pf %9.3f | patches %4zu (pf %4zu) | t_cut %8.1f ms, t_enum %8.1f ms,"
              " t_flat %6.1f ms, total %8.1f ms (%.3f s per 1e4 faces), pf %7.1f ms\n",
              file.c_str(), chi, m.topology.num_faces(), r.junctions_before, r.junctions_after, r.sub_meshes.size(),
              r.cuts.size(), r.converged ? "converged" : "FALLBACK ", r.converged ? "" : r.reason.c_str(),
              r.merge.iterations, static_cast<unsigned long long>(r.merge.graphs),
              static_cast<unsigned long long>(most), r.global_cost, r.enumeration_cost,
              global_path_cost(pf.graph, m.topology, pf.theta), r.layout.num_patches(), pf.layout.num_patches(),
              r.t_cut_ms, r.t_enum_ms, r.t_flat_ms, total, total / 1000 / (m.topology.num_faces() / 1e4), t_pf);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--chi"}, "MESH");
  const std::vector<double> chis = args.reals("--chi");
  const std::vector<std::string> files = args.positional();
  if (files.empty()) {
    for (const char* f : {"fandisk_pmp.off", "fandisk_qex.obj", "drillhole.off", "joint.obj", "bolt.obj", "chair.obj",
                          "lamp.obj"})
      for (double chi : chis.empty() ? std::vector<double>{20, 40} : chis) row(f, chi);
    for (double chi : chis.empty() ? std::vector<double>{20} : chis) row("neptune.obj", chi);
    return 0;
  }
  for (const std::string& f : files)
    for (double chi : chis.empty() ? std::vector<double>{20} : chis) row(f, chi);
}
