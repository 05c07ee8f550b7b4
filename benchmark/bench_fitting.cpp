// Patch fitting throughput: data points fitted per second by two-stage interpolation
// (thesis 4.2.3) and by least-squares approximation (control_ratio 0.25, with and
// without smoothing), on square patches of growing size. Goal: >= 10^7 points/s for
// interpolation. Also the deviation measurement (CGAL AABB tree + Newton) per point.
//
//   bench_fitting [--repeat N]
#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/interpolate_patch.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/make_quad_meshes.h>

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
  int repeat = 5;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::max(1, std::atoi(argv[++i]));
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
  return 0;
}
