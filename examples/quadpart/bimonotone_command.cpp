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

#include <quadpart/fitting/fit_layout.h>
#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/io/partition_brep.h>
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
#include <chrono>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace cli {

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

  Layout_surfaces fitted;
  Partition_brep brep;
  const Bimonotone_fit_options& fit_options = setup.bimonotone_fitting.stage<Bimonotone_fitting_stage>().options;
  const bool as_brep = fit_options.cad == Partition_cad::brep;
  if (fit && L.checks.all()) {
    Layout_fit_options fo;
    fo.partitions = fit_options;
    fo.features = Continuity_features{&r.theta, setup.tool.coverage.angle};
    fitted = fit_layout(m, L, fo);
    if (as_brep && !fitted.surfaces().empty()) brep = make_partition_brep(m, L, fitted.partitions);
  }
  auto t3 = Clock::now();

  // Counts shared with the other pipelines (doc/command_line.md, report.json).
  const Quad_topology& t = m.topology;
  std::size_t curve_edges = 0, screened_edges = 0;
  for (index_t e = 0; e < t.num_edges(); ++e) {
    curve_edges += r.features.edge_is_feature[e] ? 1 : 0;
    screened_edges += (!r.edge_is_screened.empty() && r.edge_is_screened[e]) ? 1 : 0;
  }
  const double emg_cost = global_path_cost(r.graph, t, r.theta, setup.bimonotone.cost);

  ordered_json report;
  report["schema_version"] = 1;
  report["input"] = input_json(input);
  report["pipeline"] = setup.pipeline;
  report["parameters"] = parameters_json(setup);
  // The bi-monotone partitions are not bounded by motorcycle tracks: `paths` and
  // `global_cost` are those of the EMG the pipeline starts from, and so are the annulus
  // split and the completion (doc/command_line.md).
  const auto [feature_total, feature_on_boundary] =
      add_layout_report(report, L, r.emg_layout, r.graph.num_paths(), emg_cost, r.theta, setup.tool.coverage.angle);
  // read: parsing the file; mesh (added): refinement and validation into the index mesh.
  report["timings_ms"] = {{"read", in.read_ms},
                          {"mesh", ms_between(t0, t1) - in.read_ms},
                          {"partition", ms_between(t1, t2)},
                          {"fit", ms_between(t2, t3)}};
  if (in.refinement != Refinement::none) report["refine"] = refinement_json(in);
  if (fit && !L.checks.all()) {
    report["fit"] = {{"method", "approximate"}, {"error", "the layout is not valid: no surface fitted"}};
  } else if (fit) {
    ordered_json f = fit_json(fitted, "approximate");
    if (as_brep && !fitted.surfaces().empty()) {  // added 2026-12-20 (cad=brep)
      const double d = brep.diagonal > 0 ? brep.diagonal : 1;
      f["brep"] = {{"vertices", brep.vertices.size()},
                   {"edges", brep.edges.size()},
                   {"faces", brep.faces.size()},
                   {"closed_shells", brep.num_closed_shells()},
                   {"open_shells", brep.shells.size() - brep.num_closed_shells()},
                   {"boundary_edges", brep.num_boundary_edges()},
                   {"max_edge_gap", brep.max_edge_gap()},
                   {"max_edge_gap_relative", brep.max_edge_gap() / d},
                   {"max_vertex_gap", brep.max_vertex_gap()},
                   {"max_vertex_gap_relative", brep.max_vertex_gap() / d}};
    }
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
                          {"qrg_partitions", r.qrg_layout.num_patches()}};

  make_directory(dir);
  write_refinement(dir, in);
  write_layout_files(dir, m, L, ascii);
  if (fit && !fitted.surfaces().empty()) {
    if (as_brep) {
      write_iges(dir + "/surfaces.igs", brep);
      write_step(dir + "/surfaces.step", brep);
    } else {
      write_iges(dir + "/surfaces.igs", fitted.surfaces(), fitted.trims());
      write_step(dir + "/surfaces.step", fitted.surfaces(), fitted.trims());
    }
    write_deviation_ply(dir + "/deviation.ply", m, fitted.deviation);
  }
  write_json(dir + "/report.json", report);

  std::cout << path << ": pipeline bimonotone, " << L.num_patches() << " bi-monotone partitions (EMG "
            << r.emg_layout.num_patches() << " patches, QRG " << r.qrg_layout.num_patches() << "), "
            << r.features.curves.size() << " feature curves, " << feature_on_boundary << "/" << feature_total
            << " feature edges on partition boundaries, " << (L.checks.all() ? "valid" : "INVALID");
  if (fit && !fitted.surfaces().empty())
    std::cout << "; " << fitted.surfaces().size() << " trimmed B-spline surfaces, deviation rms " << fitted.deviation.both.rms
              << " max " << fitted.deviation.both.max << " ("
              << 100 * fitted.deviation.relative(fitted.deviation.both.max) << "% of the bounding-box diagonal)";
  std::cout << "; wrote " << dir << "/\n";
  return L.checks.all() ? 0 : 1;
}

} // namespace cli

