// `quadpart partition MESH --pipeline bimonotone`: the bi-monotone pipeline of thesis
// ch. 3 (EMG, feature detection, QRG, screening, PCI) and, with --fit, least-squares
// B-spline surfaces trimmed to each partition (3.7). Writes the same five files as the
// other pipelines (doc/command_line.md); see doc/command_line.md for how
// the report's keys read for partitions that are not a×b grids.
#include "cli.h"
#include "cli_common.h"
#include "input_mesh.h"
#include "partition_setup.h"
#include "write_layout_json.h"

#include <quadpart/fitting/fit_bimonotone_partitions.h>
#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/io/write_deviation_ply.h>
#include <quadpart/io/write_iges.h>
#include <quadpart/io/write_patch_layout.h>
#include <quadpart/io/write_step.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace cli {

//! Corner vertices of a partition: grid points where its boundary turns, i.e. where
//! one or three of the four surrounding cells belong to it, or two diagonal ones.
//! Sorted by grid point (j, then i).
static std::vector<quadpart::index_t> bimonotone_partition_corners(const quadpart::Quad_mesh& m,
                                                                  const quadpart::Bimonotone_partition& P) {
  using quadpart::index_t;
  std::map<std::pair<index_t, index_t>, bool> cell;
  std::map<std::pair<index_t, index_t>, index_t> vertex_at;  // key (j, i) of grid points
  for (std::size_t k = 0; k < P.faces.size(); ++k) {
    const index_t i = P.face_i[k], j = P.face_j[k];
    cell[{i, j}] = true;
    // Grid point (i+di, j+dj) is corner k0 + {0,1,2,3} of the face (layout convention).
    const std::array<std::pair<int, int>, 4> offset{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
    for (int c = 0; c < 4; ++c) {
      const index_t h = m.topology.face_halfedge(P.faces[k], (P.face_frame[k] + c) % 4);
      vertex_at[{j + offset[c].second, i + offset[c].first}] = m.topology.origin(h);
    }
  }
  auto in = [&](long i, long j) {
    return i >= 0 && j >= 0 && cell.count({static_cast<index_t>(i), static_cast<index_t>(j)}) != 0;
  };
  std::vector<index_t> corners;
  for (const auto& kv : vertex_at) {
    const long j = kv.first.first, i = kv.first.second;
    const bool a = in(i - 1, j - 1), b = in(i, j - 1), c = in(i - 1, j), d = in(i, j);
    const int n = a + b + c + d;
    if (n == 1 || n == 3 || (n == 2 && a == d)) corners.push_back(kv.second);
  }
  return corners;
}

//! layout.json of the bi-monotone pipeline (doc/command_line.md), compact and streamed.
static void write_bimonotone_layout_json(const std::string& path, const quadpart::Quad_mesh& m,
                                         const quadpart::Bimonotone_layout& L) {
  quadpart::internal::write_file_atomically(path, [&](std::ostream& out) {
    Compact_json_writer w(out);
    w.raw("{\"schema_version\":1,\"face_fields\":[\"face\",\"i\",\"j\"],\"corner_order\":")
        .string("grid points where the partition boundary turns, sorted by (j, i)")
        .raw(",\"size\":")
        .string("a x b is the extent of the partition's grid; its faces fill one segment of every row and column")
        .raw(",\"patches\":[");
    for (std::size_t p = 0; p < L.partitions.size(); ++p) {
      const quadpart::Bimonotone_partition& P = L.partitions[p];
      w.raw(p ? ",{\"id\":" : "{\"id\":").number(p).raw(",\"structured\":false,\"bimonotone\":true,\"planar\":");
      w.boolean(P.planar).raw(",\"a\":").number(P.width).raw(",\"b\":").number(P.height).raw(",\"corners\":[");
      const std::vector<quadpart::index_t> corners = bimonotone_partition_corners(m, P);
      for (std::size_t c = 0; c < corners.size(); ++c) w.raw(c ? "," : "").number(corners[c]);
      w.raw("],\"faces\":[");
      for (std::size_t k = 0; k < P.faces.size(); ++k)
        w.raw(k ? ",[" : "[").number(P.faces[k]).raw(",").number(P.face_i[k]).raw(",").number(P.face_j[k]).raw("]");
      w.raw("]}");
    }
    w.raw("]}\n");
    w.flush();
  });
}

//! Runs the pipeline and writes DIR; returns the exit code (0 valid, 1 invalid layout).
int run_bimonotone_command(const std::string& path, Partition_setup& setup, const std::string& dir, bool ascii) {
  using namespace quadpart;
  using Clock = std::chrono::steady_clock;
  using ordered_json = nlohmann::ordered_json;
  auto ms_between = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const bool fit = setup.fit;
  auto t0 = Clock::now();
  Input_mesh in = read_input_mesh(path, setup.tool.refine);
  const Quad_mesh& m = in.mesh;
  const Quad_mesh_report& input = in.report;
  auto t1 = Clock::now();
  Bimonotone_partitioning r = bimonotone_partitioning(setup.bimonotone.run(m));
  auto t2 = Clock::now();
  const Bimonotone_layout& L = r.layout;

  Partition_surfaces fitted;
  if (fit && L.checks.all()) {
    fitted = fit_bimonotone_partitions(m, L, setup.bimonotone_fitting.stage<Bimonotone_fitting_stage>().options);
  }
  auto t3 = Clock::now();

  // Counts shared with the other pipelines (doc/command_line.md, report.json).
  const Quad_topology& t = m.topology;
  std::vector<int> degree(t.num_vertices(), 0);
  for (index_t h = 0; h < t.num_halfedges(); ++h) degree[t.origin(h)] += L.edge_is_partition_boundary[t.edge(h)];
  std::size_t t_junctions = 0;
  for (index_t v = 0; v < t.num_vertices(); ++v)
    if (!t.is_isolated(v) && degree[v] == 3 && !t.is_extraordinary(v) && !t.is_boundary_vertex(v)) ++t_junctions;
  const double feature_angle = setup.tool.coverage.angle;
  std::size_t feature_total = 0, feature_on_boundary = 0, curve_edges = 0, screened_edges = 0;
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (r.theta[e] > feature_angle) {
      ++feature_total;
      feature_on_boundary += L.edge_is_partition_boundary[e] ? 1 : 0;
    }
    curve_edges += r.features.edge_is_feature[e] ? 1 : 0;
    screened_edges += (!r.edge_is_screened.empty() && r.edge_is_screened[e]) ? 1 : 0;
  }
  const double emg_cost = global_path_cost(r.graph, t, r.theta, setup.bimonotone.cost);

  ordered_json report;
  report["schema_version"] = 1;
  report["input"] = input_json(input);
  report["pipeline"] = setup.pipeline;
  report["parameters"] = parameters_json(setup);
  report["patches"] = L.num_partitions();
  report["t_junctions"] = t_junctions;
  // The bi-monotone partitions are not bounded by motorcycle tracks: `paths` and
  // `global_cost` are those of the EMG the pipeline starts from (doc/command_line.md).
  report["paths"] = r.graph.num_paths();
  report["global_cost"] = emg_cost;
  report["feature_edges"] = {{"angle_deg", feature_angle}, {"total", feature_total}, {"on_boundary", feature_on_boundary}};
  report["valid"] = L.checks.all();
  report["checks"] = {{"bimonotone", L.checks.bimonotone},
                      {"no_interior_extraordinary_vertex", L.checks.no_interior_extraordinary_vertex},
                      {"no_feature_edge_inside", L.checks.no_feature_edge_inside}};
  // Completion of the EMG the partitions start from (layout/complete_layout.h).
  report["annuli_split"] = r.emg_layout.annuli_split;
  report["completion"] = completion_json(r.emg_layout.completion);
  // read: parsing the file; mesh (added): refinement and validation into the index mesh.
  report["timings_ms"] = {{"read", in.read_ms},
                          {"mesh", ms_between(t0, t1) - in.read_ms},
                          {"partition", ms_between(t1, t2)},
                          {"fit", ms_between(t2, t3)}};
  if (in.refinement != Refinement::none) report["refine"] = refinement_json(in);
  if (fit && !L.checks.all()) {
    report["fit"] = {{"method", "approximate"}, {"error", "the layout is not valid: no surface fitted"}};
  } else if (fit) {
    ordered_json f = {{"method", "approximate"}, {"trimmed", true}, {"surfaces", fitted.surfaces.size()}};
    add_deviation_json(f, fitted.deviation);
    report["fit"] = f;
  }
  ordered_json stages = ordered_json::array();
  for (const Bimonotone_stage& s : r.stages)
    stages.push_back({{"name", s.name}, {"patches", s.partitions}, {"ms", s.milliseconds}});
  report["stages"] = stages;
  report["reference"] = {{"emg", {{"global_cost", emg_cost}, {"patches", r.emg_layout.num_patches()},
                                  {"paths", r.graph.num_paths()}}}};
  report["bimonotone"] = {{"feature_regions", r.features.regions.size()},
                          {"feature_curves", r.features.curves.size()},
                          {"feature_curve_edges", curve_edges},
                          {"screened_edges", screened_edges},
                          {"qrg_partitions", r.qrg_layout.num_partitions()}};

  make_directory(dir);
  write_refinement(dir, in);
  write_patch_ids(dir + "/patch_id.txt", L.face_partition);
  write_patches_ply(dir + "/patches.ply", m, L.face_partition,
                    ascii ? Ply_format::ascii : Ply_format::binary_little_endian);
  write_layout_obj(dir + "/layout.obj", m, L.edge_is_partition_boundary);
  write_bimonotone_layout_json(dir + "/layout.json", m, L);
  if (fit && !fitted.surfaces.empty()) {
    write_iges(dir + "/surfaces.igs", fitted.surfaces, fitted.trims);
    write_step(dir + "/surfaces.step", fitted.surfaces, fitted.trims);
    write_deviation_ply(dir + "/deviation.ply", m, fitted.deviation);
  }
  write_json(dir + "/report.json", report);

  std::cout << path << ": pipeline bimonotone, " << L.num_partitions() << " bi-monotone partitions (EMG "
            << r.emg_layout.num_patches() << " patches, QRG " << r.qrg_layout.num_partitions() << "), "
            << r.features.curves.size() << " feature curves, " << feature_on_boundary << "/" << feature_total
            << " feature edges on partition boundaries, " << (L.checks.all() ? "valid" : "INVALID");
  if (fit && !fitted.surfaces.empty())
    std::cout << "; " << fitted.surfaces.size() << " trimmed B-spline surfaces, deviation rms " << fitted.deviation.both.rms
              << " max " << fitted.deviation.both.max << " ("
              << 100 * fitted.deviation.relative(fitted.deviation.both.max) << "% of the bounding-box diagonal)";
  std::cout << "; wrote " << dir << "/\n";
  return L.checks.all() ? 0 : 1;
}

} // namespace cli

