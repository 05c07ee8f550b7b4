// Fitting and CAD export: the pf pipeline with a fitting stage writes interpolating
// B-spline patches to IGES and STEP; the bi-monotone pipeline with its fitting stage
// writes trimmed least-squares surfaces.   example_fit_export [OUT_DIR]   (default: .)
#include <quadpart/io/write_iges.h>
#include <quadpart/io/write_step.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/pipeline/fitting_stages.h>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace quadpart;
  const std::string dir = argc > 1 ? argv[1] : ".";
  const Quad_mesh mesh = make_quad_mesh(make_l_shape(1));

  // pf + fitting: the thesis' stages with one more at the end.
  Pipeline<Reference_mcg_stage, Feature_curve_extraction_stage, Speed_control_tracing_stage, Path_flipping_stage,
           Flat_path_removal_stage, Patch_fitting_stage>
      pf;
  const Pipeline_state s = pf.run(mesh);
  if (!s.fitting.fitted) return std::cerr << "pf: " << s.failure << "\n", 1;
  write_iges(dir + "/pf_surfaces.igs", s.fitting.patches.surfaces);
  write_step(dir + "/pf_surfaces.step", s.fitting.patches.surfaces);
  std::cout << "pf: " << s.layout.num_patches() << " patches, " << s.fitting.patches.surfaces.size()
            << " surfaces, deviation rms " << s.fitting.deviation.both.rms << ", G1 angle max "
            << s.fitting.continuity.g1_deg.max << " deg -> " << dir << "/pf_surfaces.{igs,step}\n";

  // bimonotone + trimmed fitting.
  Pipeline<Emg_partition_stage, Region_measure_stage<>, Feature_detection_stage, Qrg_stage<>, Screening_stage,
           Planar_detection_stage<>, Pci_stage<>, Bimonotone_fitting_stage>
      bm;
  const Pipeline_state b = bm.run(mesh);
  if (!b.fitting.fitted) return std::cerr << "bimonotone: " << b.failure << "\n", 1;
  const Partition_surfaces& f = b.fitting.partitions;
  write_iges(dir + "/bimonotone_surfaces.igs", f.surfaces, f.trims);
  write_step(dir + "/bimonotone_surfaces.step", f.surfaces, f.trims);
  std::cout << "bimonotone: " << b.layout.num_patches() << " partitions, " << f.surfaces.size()
            << " trimmed surfaces, deviation rms " << f.deviation.both.rms << " -> " << dir
            << "/bimonotone_surfaces.{igs,step}\n";
  return 0;
}
