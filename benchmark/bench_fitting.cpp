// Patch fitting throughput: data points fitted per second by two-stage interpolation
// (thesis 4.2.3) and by least-squares approximation (control_ratio 0.25, with and
// without smoothing), on square patches of growing size. Goal: >= 10^7 points/s for
// interpolation. Also the deviation measurement (CGAL AABB tree + Newton) per point.
//
// Then the bi-monotone fitting of thesis 3.7 (one L-shaped partition of a wavy k x k
// grid: thin-plate least squares, 3 parameter corrections, trims, deviation) and the
// layout fit with shared boundaries (approximate, G0) against the unshared one.
//
//   bench_fitting [--repeat N]
#include "bench_arguments.h"
#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace quadpart;
using Clock = std::chrono::steady_clock;

namespace {

Point_grid wavy_patch(int m, int n) {
  Point_grid g;
  g.m = m;
  g.n = n;
  g.points.reserve(static_cast<std::size_t>(m + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= m; ++i) g.points.push_back({double(i), double(j), std::sin(0.1 * i) * std::cos(0.13 * j)});
  return g;
}

// Best time per call over `repeat` rounds of enough calls to take ~50 ms.
template <typename F>
double best_seconds(int repeat, F&& f) {
  int calls = 1;
  for (;;) {
    auto t0 = Clock::now();
    for (int c = 0; c < calls; ++c) f();
    double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s > 0.05 || calls > (1 << 20)) break;
    calls *= 2;
  }
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    auto t0 = Clock::now();
    for (int c = 0; c < calls; ++c) f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count() / calls);
  }
  return best;
}

volatile double sink = 0;

} // namespace

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--repeat"});
  const int repeat = static_cast<int>(args.integer("--repeat", 5, 1));
  std::printf("%-10s %10s %14s %14s %14s\n", "patch", "points", "interp_pt/s", "approx_pt/s", "approx+s_pt/s");
  for (int size : {4, 8, 16, 32, 64, 128, 256, 512, 1024}) {
    Point_grid g = wavy_patch(size, size);
    const double points = static_cast<double>(g.points.size());
    double ti = best_seconds(repeat, [&] { sink = sink + interpolate_patch(g).control_points()[0].x; });
    double ta = best_seconds(repeat, [&] { sink = sink + approximate_patch(g).control_points()[0].x; });
    Approximation_options smooth;
    smooth.smoothing = 0.1;
    double ts = best_seconds(repeat, [&] { sink = sink + approximate_patch(g, smooth).control_points()[0].x; });
    char name[32];
    std::snprintf(name, sizeof name, "%dx%d", size, size);
    std::printf("%-10s %10.0f %14.3e %14.3e %14.3e\n", name, points, points / ti, points / ta, points / ts);
  }
  // Deviation on a 256 x 256 grid mesh (one patch): samples and vertices per second.
  {
    const int k = 256;
    Quad_mesh mesh = make_quad_mesh(make_open_grid(k, k));
    for (Vec3& p : mesh.points) p.z = std::sin(0.1 * p.x) * std::cos(0.13 * p.y);
    Patch_grid grid;
    grid.a = grid.b = k;
    for (index_t v = 0; v < static_cast<index_t>(mesh.points.size()); ++v) grid.vertices.push_back(v);
    std::vector<Bspline_surface> s = {interpolate_patch(gather_points(mesh, grid))};
    auto t0 = Clock::now();
    Deviation_report r = compute_deviation(mesh, {grid}, s);
    double sec = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("deviation %dx%d: %zu samples + %zu vertices in %.3f s (%.3e per s), max %.3e rel.\n", k, k,
                r.surface_to_mesh.count, r.mesh_to_surface.count, sec,
                (r.surface_to_mesh.count + r.mesh_to_surface.count) / sec, r.relative(r.both.max));
  }
  // Bi-monotone partition fitting: an L-shaped partition (the grid without its upper
  // right quarter) and the rest, on a wavy k x k grid.
  for (int k : {32, 64, 128, 256}) {
    Quad_mesh mesh = make_quad_mesh(make_open_grid(k, k));
    for (Vec3& p : mesh.points) p.z = std::sin(0.1 * p.x) * std::cos(0.13 * p.y);
    const Quad_topology& t = mesh.topology;
    Bimonotone_layout L;
    L.kind = Layout_kind::bimonotone_partitions;
    L.patches.resize(2);
    L.face_patch.assign(t.num_faces(), 0);
    L.face_i.assign(t.num_faces(), null_index);
    L.face_j.assign(t.num_faces(), null_index);
    L.face_frame.assign(t.num_faces(), 0);
    for (index_t f = 0; f < t.num_faces(); ++f) {
      int r = 0;  // the corner at the lowest vertex index is the cell's (i, j) corner
      for (int q = 1; q < 4; ++q)
        if (t.face_vertex(f, q) < t.face_vertex(f, r)) r = q;
      const index_t v = t.face_vertex(f, r);
      const int i = v % (k + 1), j = v / (k + 1);
      const int p = (i >= k / 2 && j >= k / 2) ? 1 : 0;
      L.face_patch[f] = p;
      Bimonotone_partition& P = L.patches[p];
      P.faces.push_back(f);
      L.face_i[f] = i - (p ? k / 2 : 0);
      L.face_j[f] = j - (p ? k / 2 : 0);
      L.face_frame[f] = static_cast<std::uint8_t>(r);
    }
    L.patches[0].a = L.patches[0].b = k;
    L.patches[1].a = L.patches[1].b = k - k / 2;
    auto t0 = Clock::now();
    Partition_surfaces r = fit_bimonotone_partitions(mesh, L);
    double sec = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("bimonotone %dx%d: %zu faces in %.3f s (%.3f s per 1e4 faces, %.3e points/s), both-ways max %.3e rel.\n", k,
                k, static_cast<std::size_t>(t.num_faces()), sec, sec * 1e4 / t.num_faces(), mesh.points.size() / sec,
                r.deviation.relative(r.deviation.both.max));
  }
  // Layout fit, approximate, shared boundaries (G0) or not, on a Catmull-Clark box.
  {
    Quad_mesh mesh = make_quad_mesh(catmull_clark(make_subdivided_box(8), 3));
    Patch_layout L = compute_patch_layout(mesh, trace_motorcycle_graph(mesh));
    for (bool share : {false, true}) {
      Fit_options o;
      o.method = Fit_method::approximate;
      o.share_boundaries = share;
      double sec = best_seconds(repeat, [&] { sink = sink + fit_bspline_patches(mesh, L, o).surfaces.size(); });
      std::printf("fit_bspline_patches approximate, share_boundaries=%d: %zu points in %.4f s (%.3e points/s)\n", share,
                  mesh.points.size(), sec, mesh.points.size() / sec);
    }
  }
  return 0;
}
