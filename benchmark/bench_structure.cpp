// Reading, validation/topology and base complex on every real mesh and on generated
// boxes of 10^4..10^6 faces. Prints separatrices and ordinary junctions n_j per mesh
// and times as ratios against reading the file in the same process.
//
//   bench_structure [--repeat N] [--data DIR]
#include "bench_arguments.h"
#include "bench_common.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/structure/base_complex.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace quadpart;


void row(const std::string& name, const Polygon_soup& soup, double read_ms, int repeat) {
  Quad_mesh m;
  double topo_ms = best_ms(repeat, [&] { m = make_quad_mesh(soup); });
  Base_complex bc;
  double bc_ms = best_ms(repeat, [&] { bc = compute_base_complex(m); });
  std::size_t truncated = 0;
  for (const Separatrix& s : bc.separatrices) truncated += s.end == Separatrix_end::self_crossing;
  std::printf("%-24s %8d %8d %5zu %8zu %8zu %6zu %8d %9.2f %9.2f %9.2f %8.3f %8.3f\n", name.c_str(),
              m.topology.num_vertices(), m.topology.num_faces(),
              static_cast<std::size_t>(std::count_if(
                  soup.points.begin(), soup.points.end(), [&, v = index_t(0)](const Vec3&) mutable {
                    return m.topology.is_extraordinary(v++);
                  })),
              bc.separatrices.size(), bc.junctions.size(), truncated, bc.num_patches, read_ms, topo_ms, bc_ms,
              read_ms > 0 ? topo_ms / read_ms : 0.0, read_ms > 0 ? bc_ms / read_ms : 0.0);
}

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--repeat", "--data"});
  const int repeat = static_cast<int>(args.integer("--repeat", 3, 1));
  const std::string data = args.text("--data", QUADPART_DATA_DIR);
  const char* files[] = {"fandisk_pmp.off", "fandisk_qex.obj", "drillhole.off", "bolt.obj", "joint.obj",
                         "botijo_miq.obj", "chair.obj", "lamp.obj", "bunny_qex.obj", "gargoyle_quadriflow.obj",
                         "halftunnel.off", "olympic.obj", "3holes.obj", "neptune.obj"};
  std::printf("%-24s %8s %8s %5s %8s %8s %6s %8s %9s %9s %9s %8s %8s\n", "mesh", "V", "F", "EVs", "separ.",
              "n_j", "self-x", "patches", "read_ms", "topo_ms", "bc_ms", "topo/rd", "bc/rd");
  for (const char* f : files) {
    const std::string path = data + "/" + f;
    Polygon_soup soup;
    double read_ms = best_ms(repeat, [&] { soup = read_polygon_soup(path); });
    row(f, soup, read_ms, repeat);
  }
  for (int k : {41, 130, 409}) {  // 6k^2 faces: about 10^4, 10^5, 10^6
    Polygon_soup soup = make_subdivided_box(k);
    row("box k=" + std::to_string(k), soup, 0.0, repeat);
  }
  return 0;
}
