// Partition configuration improvement, PCI (thesis 3.6.1, 3.6.3), on real meshes after the
// bi-monotone pipeline's EMG, feature detection, QRG and screening: best-of-3 milliseconds,
// per 10^4 faces, and partitions before and after (the thesis: 2.9 s for a 13,181-face
// fandisk).
//
//   bench_bimonotone_pci [--data DIR]
#include "bench_arguments.h"
#include <quadpart/bimonotone/improve_partition_configuration.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>

#include "bench_common.h"

#include <cstdio>
#include <cstring>
#include <string>

using namespace quadpart;

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--data"});
  const std::string data = args.text("--data", QUADPART_DATA_DIR);
  std::printf("%-16s %8s %8s %8s %10s %12s\n", "mesh", "faces", "before", "after", "PCI ms", "ms/1e4 faces");
  for (const char* file : {"fandisk_pmp.off", "drillhole.off", "bolt.obj", "neptune.obj"}) {
    const Quad_mesh m = make_quad_mesh(read_polygon_soup(data + "/" + file));
    Bimonotone_partition_options po;
    po.pci = false;  // the pipeline up to screening; PCI is timed here
    const Bimonotone_partitioning r = partition_bimonotone(m, po);
    Bimonotone_layout out;
    const double ms = best_ms(3, [&] {
      out = improve_partition_configuration(m, r.layout, r.face_nonflatness, r.face_normals);
    });
    std::printf("%-16s %8d %8zu %8zu %10.2f %12.3f%s\n", file, m.topology.num_faces(), r.layout.num_patches(),
                out.num_patches(), ms, ms * 1e4 / m.topology.num_faces(), out.checks.all() ? "" : "  CHECKS FAIL");
  }
  return 0;
}
