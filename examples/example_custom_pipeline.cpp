// A custom pipeline (doc/concepts/PipelineStage.md): stages of the thesis composed in an
// order none of its pipelines uses: feature curves and speed control, then flat-path
// removal *before* path flipping, then least-squares fitting; plus a stage of our own.
//   example_custom_pipeline
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/pipeline/fitting_stages.h>
#include <quadpart/pipeline/path_flipping_stages.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/tracing_stages.h>

#include <iostream>
#include <string>
#include <vector>

// A user stage (concept PipelineStage): counts T-junctions of the current layout and
// lists itself with them in `patches`.
struct T_junction_count_stage : quadpart::No_parameters {
  static constexpr const char* name = "t_junctions";
  void check() const {}
  bool applies(const quadpart::Pipeline_state& s) const { return s.has_graph; }
  void run(quadpart::Pipeline_state& s, quadpart::Stage_record& record) const {
    record.name = name;
    record.patches = s.layout.t_junctions;
  }
};

// Prints every stage as it ends.
struct Progress {
  bool stage_started(const char* name, const quadpart::Pipeline_state&) {
    std::cout << "  " << name << " ...\n";
    return true;
  }
  void stage_finished(const quadpart::Stage_record& r, const quadpart::Pipeline_state&) {
    if (r.name.empty()) return;
    std::cout << "  " << r.name << ": " << r.patches << (r.name == "t_junctions" ? " T-junctions" : " patches");
    if (r.paths > 0) std::cout << ", " << r.paths << " paths, G_W " << r.global_cost;
    std::cout << " (" << r.milliseconds << " ms)\n";
  }
};

int main() {
  using namespace quadpart;
  const Quad_mesh mesh = make_quad_mesh(make_l_shape(1));
  Pipeline<Feature_curve_extraction_stage, Speed_control_tracing_stage, Flat_path_removal_stage, Path_flipping_stage,
           T_junction_count_stage, Patch_fitting_stage>
      p;
  p.set("feature_curve_angle", 30.0);  // rho, reaches Feature_curve_extraction_stage
  p.set("eta", -0.5);                  // eta, reaches Flat_path_removal_stage
  p.set("fit", "approximate");         // least squares with shared boundary control points
  p.stage<Path_flipping_stage>().options.search = Pf_search::random;  // compile-time access
  try {
    p.set("shape", 0.5);  // P_beta: no stage of this pipeline reads it
    std::cerr << "an unused key was accepted\n";
    return 1;
  } catch (const Invalid_parameter& e) {
    std::cout << "as expected: " << e.what() << "\n";
  }
  Progress progress;
  const Pipeline_state s = p.run(mesh, progress);
  if (!s.failure.empty() || !s.layout.checks.all() || !s.fitting.fitted) {
    std::cerr << "custom pipeline failed: " << s.failure << "\n";
    return 1;
  }
  std::cout << s.layout.num_patches() << " patches, " << s.fitting.patches.surfaces.size()
            << " B-spline surfaces, deviation max " << s.fitting.deviation.both.max << " ("
            << 100 * s.fitting.deviation.relative(s.fitting.deviation.both.max) << "% of the diagonal)\n";
  return 0;
}
