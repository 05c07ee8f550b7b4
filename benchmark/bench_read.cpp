// Reading speed: quadpart::read_polygon_soup against CGAL::IO::read_polygon_soup (the
// reader used before, the baseline) in the same process, in MB/s, on a generated box
// of 6 k^2 faces written as ASCII OFF, ASCII OBJ and binary PLY, and on neptune.obj.
//
//   bench_read [--k N] [--repeat N] [--data DIR] [--tmp DIR]
#include "bench_arguments.h"
#include "bench_common.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/io/write_polygon_soup.h>
#include <quadpart/mesh/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace quadpart;
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

namespace {

//! Best-of-N process CPU time in milliseconds (the machine may be shared: wall time
//! then measures the neighbours too).
template <typename F>
double best_cpu_ms(int repeat, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    timespec a{}, b{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
    f();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
    best = std::min(best, (b.tv_sec - a.tv_sec) * 1e3 + (b.tv_nsec - a.tv_nsec) / 1e6);
  }
  return best;
}

void row(const std::string& name, const std::string& path, int repeat) {
  const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::size_t faces = 0;
  const double ours_cpu = best_cpu_ms(repeat, [&] { faces = read_polygon_soup(path).polygons.size(); });
  const double ours = best_ms(repeat, [&] { faces = read_polygon_soup(path).polygons.size(); });
  std::size_t cgal_faces = 0;
  const double cgal = best_ms(repeat, [&] {
    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> polygons;
    CGAL::IO::read_polygon_soup(path, points, polygons);
    cgal_faces = polygons.size();
  });
  const double cgal_cpu = best_cpu_ms(1, [&] {
    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> polygons;
    CGAL::IO::read_polygon_soup(path, points, polygons);
  });
  std::printf("%-22s %7.1f %8zu %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %7.2f%s\n", name.c_str(), mb, faces, ours, cgal,
              mb / (ours / 1e3), mb / (cgal / 1e3), mb / (ours_cpu / 1e3), mb / (cgal_cpu / 1e3), cgal / ours,
              faces == cgal_faces ? "" : "  (face counts differ)");
}

} // namespace

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--k", "--repeat", "--data", "--tmp"});
  const int k = static_cast<int>(args.integer("--k", 400, 1));
  const int repeat = static_cast<int>(args.integer("--repeat", 3, 1));
  const std::string data = args.text("--data", QUADPART_DATA_DIR);
  const std::string tmp = args.text("--tmp", std::filesystem::temp_directory_path().string());

  const Polygon_soup box = make_subdivided_box(k);
  const std::string stem = tmp + "/bench_read_box" + std::to_string(k);
  write_off(stem + ".off", box);
  {
    std::ofstream o(stem + ".obj");
    o.precision(17);
    for (const Vec3& p : box.points) o << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& f : box.polygons) o << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << ' ' << f[3] + 1 << '\n';
  }
  {
    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> polygons;
    for (const Vec3& p : box.points) points.emplace_back(p.x, p.y, p.z);
    for (const auto& f : box.polygons) polygons.emplace_back(f.begin(), f.end());
    CGAL::IO::write_polygon_soup(stem + ".ply", points, polygons, CGAL::parameters::use_binary_mode(true));
  }

  std::printf("%-22s %7s %8s %9s %9s %9s %9s %9s %9s %7s\n", "file", "MB", "faces", "ours_ms", "cgal_ms", "ours_MB/s",
              "cgal_MB/s", "ours_cpu", "cgal_cpu", "speedup");
  std::printf("%-22s %7s %8s %9s %9s %9s %9s %9s %9s %7s\n", "", "", "", "wall", "wall", "wall", "wall", "MB/s", "MB/s",
              "wall");
  const std::string box_name = "box k=" + std::to_string(k);
  row(box_name + " .off", stem + ".off", repeat);
  row(box_name + " .obj", stem + ".obj", repeat);
  row(box_name + " .ply (bin)", stem + ".ply", repeat);
  if (std::filesystem::exists(data + "/neptune.obj")) row("neptune.obj", data + "/neptune.obj", repeat);
  for (const char* ext : {".off", ".obj", ".ply"}) std::filesystem::remove(stem + ext);
  return 0;
}
