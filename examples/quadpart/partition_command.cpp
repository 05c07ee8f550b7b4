// `quadpart partition`: runs a pipeline and writes report.json, patch_id.txt,
// patches.ply, layout.obj and layout.json (doc/command_line.md).
#include "cli.h"
#include "cli_common.h"
#include "input_mesh.h"
#include "partition_setup.h"
#include "progress_line.h"
#include "write_layout_json.h"

#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/fitting/fit_layout.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/io/read_feature_edges.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/io/write_deviation_ply.h>
#include <quadpart/io/patch_brep.h>
#include <quadpart/io/write_iges.h>
#include <quadpart/io/write_patch_layout.h>
#include <quadpart/io/write_step.h>
#include <quadpart/layout/complete_layout.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace cli {

using nlohmann::ordered_json;

struct Partition_result {
  quadpart::Motorcycle_graph graph;
  quadpart::Patch_layout layout;
  double global_cost = 0;
  ordered_json stages = ordered_json::array();
  ordered_json enumeration;  //!< report.json's `enumeration` block (enum only)
  ordered_json reference;    //!< report.json's `reference` block (pf only)
  bool has_layout = false;
};

static double ms_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

//! A one-stage pipeline (mcg, emg, sc): its graph, layout and stage.
template <class P, class Visitor>
static void run_tracing_pipeline(const P& p, const quadpart::Quad_mesh& m, Visitor&& visitor, Partition_result& r) {
  quadpart::Pipeline_state s = p.run(m, visitor);
  r.graph = std::move(s.graph);
  r.layout = std::move(s.layout);
  const quadpart::Stage_record& x = s.stages.front();
  r.global_cost = x.global_cost;
  r.stages.push_back({{"name", x.name}, {"global_cost", x.global_cost}, {"paths", x.paths}, {"patches", x.patches}});
}

//! Graphs evaluated per second of enumeration (report.json `graphs_per_s`); 0 without time.
static double graphs_per_s(std::uint64_t graphs, double ms) { return ms > 0 ? double(graphs) / (ms / 1000.0) : 0.0; }

//! The partition of `setup.pipeline` (all but bimonotone).
static Partition_result run_motorcycle_pipeline(const quadpart::Quad_mesh& m, Partition_setup& setup, Progress_line& line) {
  using namespace quadpart;
  using Progress_visitor = Progress_visitor_t<Progress_event, Pipeline_state, Stage_record>;
  const std::string& pipeline = setup.pipeline;
  Partition_result r;
  // Every layout is completed (layout/complete_layout.h): regions that are no structured
  // disk after the annulus split get extra fixed paths (report.json `completion`).
  line.show("quadpart: " + pipeline + " ...");
  if (pipeline == "mcg") {
    run_tracing_pipeline(setup.mcg, m, Progress_visitor{&line}, r);
  } else if (pipeline == "emg") {
    run_tracing_pipeline(setup.emg, m, Progress_visitor{&line}, r);
  } else if (pipeline == "sc") {
    run_tracing_pipeline(setup.sc, m, Progress_visitor{&line}, r);
  } else if (pipeline == "enum") {
    // Cut-and-merge enumeration (thesis 4.3): feature-curve particles, mesh cut until
    // U < chi, PMG/CMG, flat-boundary removal. A chi above the whole mesh's U gives the
    // whole-mesh enumeration of 4.3.1. When the merge does not converge (CMG bound,
    // max_graphs, time_limit_s, ...) the pf layout is written with
    // enumeration.converged = false and enumeration.fallback = "pf".
    Cut_and_merge_partition cm = cut_and_merge_partition(m, setup.enumeration.run(m, Progress_visitor{&line}));
    r.graph = std::move(cm.graph);
    r.layout = std::move(cm.layout);
    r.has_layout = true;
    r.global_cost = cm.global_cost;
    ordered_json subs = ordered_json::array();
    for (std::size_t k = 0; k < cm.sub_meshes.size(); ++k) {
      const Cut_and_merge_sub_mesh& s = cm.sub_meshes[k];
      ordered_json e = ordered_json::array();
      for (const Sub_mesh_enumeration& x : cm.merge.enumerations)
        if (x.sub_mesh == static_cast<index_t>(k))
          e.push_back({{"iteration", x.iteration}, {"graphs", x.graphs}, {"particles", x.separatrices},
                       {"free_in", x.free_in}, {"free_out", x.free_out}, {"t_enum_ms", x.t_enum_ms},
                       {"graphs_per_s", graphs_per_s(x.graphs, x.t_enum_ms)}, {"descent", x.descent},
                       {"held", x.held}, {"improved", x.improved}, {"cached", x.cached}, {"retried", x.retried}, {"quasi_complexity", x.quasi_complexity}});
      subs.push_back({{"faces", s.faces}, {"vertices", s.vertices}, {"depth", s.depth},
                      {"quasi_complexity", s.quasi_complexity}, {"particles", s.particles},
                      {"junctions", s.junctions}, {"note", s.note.empty() ? ordered_json() : ordered_json(s.note)},
                      {"enumerations", e}});
    }
    ordered_json iterations = ordered_json::array();
    for (index_t it = 1; it <= cm.merge.iterations; ++it) {
      std::uint64_t graphs = 0;
      double t = 0;
      ordered_json per = ordered_json::object();
      for (const Sub_mesh_enumeration& x : cm.merge.enumerations)
        if (x.iteration == it) graphs += x.graphs, t += x.t_enum_ms, per[std::to_string(x.sub_mesh)] = x.graphs;
      iterations.push_back({{"iteration", it}, {"graphs", graphs}, {"t_enum_ms", t}, {"graphs_per_submesh", per},
                            {"graphs_per_s", graphs_per_s(graphs, t)}});
    }
    double t_cut = 0;
    for (const Cut_record& c : cm.cuts) t_cut += c.t_cut_ms;
    // A fallback is no enumeration result: "graphs" counts what the enumeration ran.
    r.enumeration = {{"graphs", cm.merge.graphs},
                     {"submeshes", cm.sub_meshes.size()},
                     {"converged", cm.converged},
                     {"fallback", cm.fallback.empty() ? ordered_json() : ordered_json(cm.fallback)},
                     {"reason", cm.reason.empty() ? ordered_json() : ordered_json(cm.reason)},
                     {"junctions_before", cm.junctions_before},
                     {"junctions_after", cm.junctions_after},
                     {"cuts", cm.cuts.size()},
                     {"iterations", iterations},
                     {"sub_meshes", subs},
                     {"feature_curves", cm.feature_particles.curves.size()},
                     {"feature_particles", cm.feature_particles.seeds.size()},
                     {"enumeration_global_cost", cm.converged ? ordered_json(cm.enumeration_cost) : ordered_json()},
                     {"removed_paths", cm.removed_paths},
                     {"whole_tracks_valid", cm.converged && cm.merge.whole_validity.valid()},
                     {"t_cut_ms", cm.t_cut_ms},
                     {"t_cut_graph_cuts_ms", t_cut},
                     {"t_enum_ms", cm.t_enum_ms},
                     {"t_flat_ms", cm.t_flat_ms},
                     {"t_fallback_ms", cm.t_fallback_ms},
                     {"graphs_per_s", graphs_per_s(cm.merge.graphs, cm.t_enum_ms)},
                     {"most_graphs", cm.merge.most_graphs},
                     {"graph_bound", cm.merge.graph_bound},
                     {"seed", cm.seeded ? "pf" : "none"},
                     {"pf_global_cost", cm.seeded ? ordered_json(cm.pf_cost) : ordered_json()},
                     {"pf_in_search_space", cm.merge.seed_in_search_space},
                     {"equals_pf", cm.equals_pf},
                     {"took_pf", cm.took_pf},
                     {"cmg_settled", cm.merge.cmg_settled},
                     {"cmg_reason", cm.merge.cmg_settled ? ordered_json() : ordered_json(cm.merge.cmg_message)},
                     {"cmg_global_cost", cm.merge.cmg_settled ? ordered_json(cm.merge.cmg_cost) : ordered_json()},
                     {"started_from_pf", cm.merge.started_from_seed},
                     {"descent_steps", cm.merge.descent_moves}, {"descent_skipped", cm.merge.descent_skipped}};
    r.stages.push_back({{"name", "enumeration"}, {"global_cost", cm.converged ? cm.enumeration_cost : cm.global_cost},
                        {"paths", cm.converged ? cm.merge.graph.num_paths() : r.graph.num_paths()},
                        {"patches", cm.converged ? compute_patch_layout(m, cm.merge.graph).num_patches()
                                                 : r.layout.num_patches()}});
    r.stages.push_back({{"name", cm.converged ? (cm.took_pf ? "pf_guard" : "flat_path_removal") : "fallback_pf"},
                        {"global_cost", cm.global_cost}, {"paths", r.graph.num_paths()}, {"patches", r.layout.num_patches()}});
    return r;
  } else if (pipeline == "pf") {
    // Thesis 4.2: feature-curve seeds + SC, greedy (or random) path flipping, flat-path removal.
    if (!setup.tool.features.empty())  // the file is read here, by the tool, not by a stage
      setup.pf.stage<Feature_curve_extraction_stage>().options.feature_edges = read_feature_edges(setup.tool.features);
    Path_flipping_partition pf = path_flipping_partition(setup.pf.run(m, Progress_visitor{&line}));
    r.graph = std::move(pf.graph);
    r.layout = std::move(pf.layout);
    r.has_layout = true;
    for (const Pipeline_stage& st : pf.stages)
      r.stages.push_back({{"name", st.name}, {"global_cost", st.global_cost}, {"paths", st.paths},
                          {"patches", st.patches}, {"ms", st.milliseconds}});
    r.reference = {{"mcg", {{"global_cost", pf.reference_cost}, {"patches", pf.reference_patches},
                            {"paths", pf.reference_paths}}}};
    r.global_cost = global_path_cost(r.graph, m.topology, pf.theta, setup.pf.cost);
    return r;
  } else {
    throw Not_available("pipeline " + pipeline + " is not available yet");
  }
  return r;
}

void validate_partition_arguments(const std::string& pipeline, const std::vector<std::string>& sets, bool fit) {
  (void)make_partition_setup(pipeline, sets, fit);
}

int run_partition_command(const std::string& path, const std::string& pipeline,
                                 const std::vector<std::string>& sets, bool fit, const std::string& dir, bool ascii) {
  using namespace quadpart;
  using Clock = std::chrono::steady_clock;
  Partition_setup setup = make_partition_setup(pipeline, sets, fit);
  check_output_folder(dir);  // before any work: exit 2 naming the reason
  if (pipeline == "bimonotone") return run_bimonotone_command(path, setup, dir, ascii);

  auto t0 = Clock::now();
  Input_mesh in = read_input_mesh(path, setup.tool.refine);
  const Quad_mesh& m = in.mesh;
  const Quad_mesh_report& input = in.report;
  auto t1 = Clock::now();
  std::vector<double> theta = dihedral_angles(m);
  Progress_line line;
  Partition_result r = run_motorcycle_pipeline(m, setup, line);
  auto t2 = Clock::now();
  Layout_surfaces fitted;
  Patch_brep brep;
  std::string method;
  if (fit && r.layout.checks.all()) {
    method = setup.get("fit").text;
    Layout_fit_options fo;
    fo.patches = setup.fitting.stage<Patch_fitting_stage>().options;
    fo.features = Continuity_features{&theta, setup.tool.coverage.angle};
    line.show("quadpart: fitting " + std::to_string(r.layout.num_patches()) + " patches ...");
    fo.patches.progress = [&line](const Progress_event& e) { line.show("quadpart: fitting: " + e.detail, false); };
    fitted = fit_layout(m, r.layout, fo);
    brep = make_patch_brep(m, r.layout, fitted.patches);
  }
  auto t3 = Clock::now();

  const Patch_layout& L = r.layout;

  ordered_json report;
  report["schema_version"] = 1;
  report["input"] = input_json(input);
  report["pipeline"] = pipeline;
  report["parameters"] = parameters_json(setup);
  const auto [feature_total, feature_on_boundary] =
      add_layout_report(report, L, L, r.graph.num_paths(), r.global_cost, theta, setup.tool.coverage.angle);
  // read: parsing the file; mesh (added): refinement and validation into the index mesh.
  report["timings_ms"] = {{"read", in.read_ms},
                          {"mesh", ms_between(t0, t1) - in.read_ms},
                          {"partition", ms_between(t1, t2)},
                          {"fit", ms_between(t2, t3)}};
  if (in.refinement != Refinement::none) report["refine"] = refinement_json(in);
  if (fit && !r.layout.checks.all()) {
    report["fit"] = {{"method", setup.get("fit").text}, {"error", "the layout is not valid: no surface fitted"}};
  } else if (fit) {
    // fit.rms / fit.max: the union of both directions (doc/command_line.md).
    ordered_json f = fit_json(fitted, method);
    // The B-rep of surfaces.step / surfaces.igs (io/patch_brep.h).
    const double d = brep.diagonal > 0 ? brep.diagonal : 1;
    f["brep"] = {{"vertices", brep.vertices.size()},
                 {"edges", brep.edges.size()},
                 {"faces", brep.faces.size()},
                 {"closed_shells", brep.num_closed_shells()},
                 {"open_shells", brep.shells.size() - brep.num_closed_shells()},
                 {"boundary_edges", brep.num_boundary_edges()},
                 {"max_edge_gap", brep.max_edge_gap()},  // added 2026-12-20 (pcurves, issue 17)
                 {"max_edge_gap_relative", brep.max_edge_gap() / d},
                 {"max_vertex_gap", brep.max_vertex_gap()},
                 {"max_vertex_gap_relative", brep.max_vertex_gap() / d}};
    report["fit"] = f;
  }
  report["stages"] = r.stages;
  if (!r.enumeration.is_null()) report["enumeration"] = r.enumeration;
  if (!r.reference.is_null()) report["reference"] = r.reference;

  make_directory(dir);
  write_refinement(dir, in);
  write_layout_files(dir, m, L, ascii);
  if (fit && !fitted.surfaces().empty()) {
    write_iges(dir + "/surfaces.igs", brep);
    write_step(dir + "/surfaces.step", brep);
    write_deviation_ply(dir + "/deviation.ply", m, fitted.deviation);
  }
  write_json(dir + "/report.json", report);

  line.clear();
  std::cout << path << ": pipeline " << pipeline << ", " << L.num_patches() << " patches, " << r.graph.num_paths()
            << " paths, " << L.t_junctions << " T-junctions, G_W = " << r.global_cost << ", "
            << feature_on_boundary << "/" << feature_total << " feature edges on patch boundaries, "
            << (L.checks.all() ? "valid" : "INVALID");
  if (fit && !fitted.surfaces().empty())
    std::cout << "; " << fitted.surfaces().size() << " B-spline surfaces (" << method << "), deviation rms "
              << fitted.deviation.both.rms << " max " << fitted.deviation.both.max << " ("
              << 100 * fitted.deviation.relative(fitted.deviation.both.max)
              << "% of the bounding-box diagonal)";
  std::cout << "; wrote " << dir << "/\n";
  return L.checks.all() ? 0 : 1;
}

} // namespace cli

