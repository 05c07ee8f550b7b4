// The pf pipeline (thesis 4.2) per stage on the CAD meshes, on neptune.obj and on a
// generated 10^6-face box: milliseconds per stage and per 10^4 faces, G_W per stage,
// and the ratio of the whole pipeline to plain MCG tracing (Eppstein, 2.2.1) measured
// in the same process (bench_common.h's best-of-N), which factors out machine load.
//
//   bench_path_flipping [--data DIR] [--repeat N]
#include "bench_arguments.h"
#include "bench_common.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_path_flipping.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace quadpart;

void row(const std::string& name, const Polygon_soup& soup, int repeat) {
  Quad_mesh m = make_quad_mesh(soup);
  const double mcg = best_ms(repeat, [&] { trace_motorcycle_graph(m); });
  Path_flipping_partition pf;
  Path_flipping_partition_options o;
  o.trace_reference = false; // the pipeline alone
  const double total = best_ms(repeat, [&] { pf = partition_path_flipping(m, o); });
  const double per = 1e4 / m.topology.num_faces();
  std::printf("%-18s %8d %9.1f %8.2f %8.1f %6.1fx", name.c_str(), m.topology.num_faces(), total, total * per, mcg,
              total / mcg);
  for (const Pipeline_stage& s : pf.stages)
    std::printf("  %s %.1f ms (%.1fx) G_W %.1f", s.name.c_str(), s.milliseconds, s.milliseconds / mcg, s.global_cost);
  std::printf("  patches %zu\n", pf.layout.num_patches());
}

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--data", "--repeat"});
  const std::string data = args.text("--data", QUADPART_DATA_DIR);
  const int repeat = static_cast<int>(args.integer("--repeat", 3, 1));
  std::printf("%-18s %8s %9s %8s %8s %7s  stages (ms, ratio to mcg)\n", "mesh", "faces", "total_ms", "ms/1e4f",
              "mcg_ms", "pf/mcg");
  for (const char* f : {"fandisk_pmp.off", "fandisk_qex.obj", "drillhole.off", "bolt.obj", "joint.obj", "chair.obj",
                        "lamp.obj", "neptune.obj"})
    row(f, read_polygon_soup(data + "/" + f), repeat);
  row("box k=409", make_subdivided_box(409), 1);
  return 0;
}
