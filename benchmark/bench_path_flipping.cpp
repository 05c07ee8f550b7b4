// The pf pipeline (thesis 4.2) per stage on neptune.obj, on the CAD meshes and on a
// generated 10^6-face box: milliseconds per stage and per 10^4 faces, G_W per stage.
//
//   bench_path_flipping [--data DIR]
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/make_quad_meshes.h>
#include <quadpart/partition_path_flipping.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

using namespace quadpart;

void row(const std::string& name, const Polygon_soup& soup) {
  Quad_mesh m = make_quad_mesh(soup);
  auto t0 = std::chrono::steady_clock::now();
  Path_flipping_partition pf = partition_path_flipping(m);
  double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const double per = 1e4 / m.topology.num_faces();
  std::printf("%-20s %8d %8.1f %9.3f", name.c_str(), m.topology.num_faces(), total, total * per);
  for (const Pipeline_stage& s : pf.stages) std::printf("  %s %.1f ms G_W %.1f", s.name.c_str(), s.milliseconds, s.global_cost);
  std::printf("  patches %zu\n", pf.layout.num_patches());
}

int main(int argc, char** argv) {
  std::string data = QUADPART_DATA_DIR;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--data")) data = argv[++i];
  std::printf("%-20s %8s %8s %9s  stages\n", "mesh", "faces", "total_ms", "ms/1e4f");
  for (const char* f : {"fandisk_pmp.off", "fandisk_qex.obj", "drillhole.off", "bolt.obj", "joint.obj", "neptune.obj"})
    row(f, read_polygon_soup(data + "/" + f));
  row("box k=409", make_subdivided_box(409));
  return 0;
}
