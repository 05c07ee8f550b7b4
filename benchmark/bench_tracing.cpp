// Motorcycle-graph tracing and patch layout (mcg, sc) on generated meshes of about
// 10^4, 10^5 and 10^6 faces and on neptune.obj: faces per second for tracing plus
// layout alone, and for the whole partition with the topology built from the soup.
// Times are the best of --repeat runs; ratios are against reading the mesh file (for
// real meshes) in the same process.
//
//   bench_tracing [--repeat N] [--data DIR]
#include "bench_arguments.h"
#include "bench_common.h"

#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

using namespace quadpart;


void row(const std::string& name, const Polygon_soup& soup, double read_ms, int repeat) {
  Quad_mesh m;
  double topo_ms = best_ms(repeat, [&] { m = make_quad_mesh(soup); });
  const double F = m.topology.num_faces();
  std::vector<double> theta;
  double theta_ms = best_ms(repeat, [&] { theta = dihedral_angles(m); });
  for (const char* pipeline : {"mcg", "sc"}) {
    std::size_t patches = 0;
    Motorcycle_graph g;
    const bool sc = std::strcmp(pipeline, "sc") == 0;
    double trace_ms = best_ms(repeat, [&] {
      g = sc ? trace_motorcycle_graph(m, {}, Speed_control(theta)) : trace_motorcycle_graph(m);
    });
    double layout_ms = best_ms(repeat, [&] { patches = compute_patch_layout(m, g).num_patches(); });
    double tl = trace_ms + layout_ms;
    double whole = topo_ms + theta_ms + tl;
    std::printf("%-22s %-4s %9.0f %7zu %9.2f %9.2f %9.2f %9.2f %12.3g %12.3g %8s\n", name.c_str(), pipeline, F,
                patches, topo_ms, trace_ms, layout_ms, whole, F / (tl * 1e-3), F / (whole * 1e-3),
                read_ms > 0 ? std::to_string(tl / read_ms).substr(0, 5).c_str() : "-");
  }
}

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--repeat", "--data"});
  const int repeat = static_cast<int>(args.integer("--repeat", 3, 1));
  const std::string data = args.text("--data", QUADPART_DATA_DIR);
  std::printf("%-22s %-4s %9s %7s %9s %9s %9s %9s %12s %12s %8s\n", "mesh", "pipe", "faces", "patches", "topo_ms",
              "trace_ms", "layout_ms", "whole_ms", "faces/s t+l", "faces/s all", "t+l/read");
  for (int k : {41, 130, 409}) row("box k=" + std::to_string(k), make_subdivided_box(k), 0, repeat);
  // Catmull-Clark refined voxel cross: EVs of valence 3 and 6, about 10^4..10^6 faces.
  for (int s : {3, 5, 6}) row("cross cc=" + std::to_string(s), make_voxel_cross(s), 0, repeat);
  const std::string path = data + "/neptune.obj";
  Polygon_soup soup;
  double read_ms = best_ms(repeat, [&] { soup = read_polygon_soup(path); });
  row("neptune.obj", soup, read_ms, repeat);
  row("neptune cc=2", catmull_clark(soup, 2), 0, repeat);
  return 0;
}
