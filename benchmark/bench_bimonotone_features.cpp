// Feature detection of the bi-monotone pipeline (thesis 3.4.1, 3.4.2, 3.6.2) on real
// meshes: the per-face/per-edge inputs (normals, in-partition F_i, ‖n_a − n_b‖, θ), the
// feature regions, the feature curves and the screening of the EMG boundaries, each
// timed alone (best of --repeat runs), with ms per 10^4 faces for the three stages.
//
//   bench_bimonotone_features [--repeat N] [--data DIR]
#include "bench_arguments.h"
#include "bench_common.h"

#include <quadpart/bimonotone/detect_feature_curves.h>
#include <quadpart/bimonotone/detect_feature_regions.h>
#include <quadpart/bimonotone/screen_partition_boundaries.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/geometry/face_normals.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace quadpart;

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--repeat", "--data"});
  const int repeat = static_cast<int>(args.integer("--repeat", 5, 1));
  const std::string data = args.text("--data", QUADPART_DATA_DIR);
  std::printf("%-16s %7s %7s %7s %6s %9s %10s %9s %9s %14s\n", "mesh", "faces", "patches", "regions", "curves",
              "inputs_ms", "regions_ms", "curves_ms", "screen_ms", "ms/1e4 faces");
  for (const char* file : {"fandisk_pmp.off", "drillhole.off", "bolt.obj", "neptune.obj"}) {
    const Quad_mesh m = make_quad_mesh(read_polygon_soup(data + "/" + file));
    const Patch_layout emg = compute_patch_layout(m, trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40)));
    const Feature_detection_options o;
    std::vector<Vec3> n;
    std::vector<double> F, nd, theta;
    const double inputs_ms = best_ms(repeat, [&] {
      n = face_normals(m);
      F = face_nonflatness_in_patches(m, emg, n);
      nd = edge_normal_differences(m, n);
      theta = dihedral_angles(m.topology, n);
    });
    std::vector<Feature_region> regions;
    const double regions_ms = best_ms(repeat, [&] { regions = detect_feature_regions(m, emg, F, nd, o); });
    Feature_detection d;
    const double curves_ms = best_ms(repeat, [&] { d = detect_feature_curves(m, emg, regions, nd, theta, o); });
    std::vector<std::uint8_t> screened;
    const double screen_ms = best_ms(repeat, [&] { screened = screen_partition_boundaries(m, emg, nd, o.nonflatness); });
    const double faces = m.topology.num_faces();
    std::printf("%-16s %7.0f %7zu %7zu %6zu %9.2f %10.2f %9.2f %9.2f %14.4f\n", file, faces, emg.num_patches(),
                d.regions.size(), d.curves.size(), inputs_ms, regions_ms, curves_ms, screen_ms,
                (regions_ms + curves_ms + screen_ms) / (faces / 1e4));
  }
}
