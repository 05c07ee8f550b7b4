// The three thesis pipelines on a mesh of any FaceGraph type: shared by
// example_surface_mesh.cpp, example_polyhedron.cpp and example_openmesh.cpp.
#ifndef QUADPART_EXAMPLES_EXAMPLE_PIPELINES_H
#define QUADPART_EXAMPLES_EXAMPLE_PIPELINES_H

#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/pipeline/pipeline.h>

#include <CGAL/boost/graph/properties.h>

#include <iostream>
#include <string>

//! Runs pf, enum and bimonotone on `mesh`, writes each face's patch id into a dynamic
//! property map of the mesh, and returns 0 when every layout is valid (1 otherwise).
template <typename Mesh>
int run_thesis_pipelines(const Mesh& mesh, const std::string& type) {
  // Validation and the index tables, once (throws Invalid_input naming the element).
  const quadpart::Indexed_quad_mesh<Mesh> im = quadpart::make_quad_mesh(mesh);
  auto patch = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  auto boundary = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  int status = 0;
  auto report = [&](const char* name, const quadpart::Pipeline_state& s, bool valid) {
    const std::size_t n = quadpart::put_face_patches(im, s, patch);
    quadpart::put_patch_boundaries(im, mesh, s, boundary);
    std::size_t boundary_edges = 0, faces_in_patch_0 = 0;
    for (auto e : edges(mesh)) boundary_edges += get(boundary, e) ? 1 : 0;
    for (auto f : faces(mesh)) faces_in_patch_0 += get(patch, f) == 0 ? 1 : 0;
    std::cout << type << ", " << name << ": " << n << " patches, " << boundary_edges << " boundary edges, "
              << faces_in_patch_0 << " faces in patch 0, " << (valid ? "valid" : "INVALID") << "\n";
    if (!valid || n == 0) status = 1;
  };

  // The function form (README): any FaceGraph in, the caller's property maps out.
  {
    quadpart::Path_flipping_partition_options o;
    o.removal.eta = 0.3;  // parameter eta (4.2.3)
    const std::size_t n = quadpart::partition_path_flipping(mesh, patch, boundary, o);
    const std::size_t m = quadpart::partition_cut_and_merge(mesh, patch, boundary);
    std::cout << type << ", partition_path_flipping: " << n << " patches, partition_cut_and_merge: " << m
              << " patches\n";
    if (n == 0 || m == 0) status = 1;
  }

  // The stage-by-stage form: keys set at run time, the whole state of each run.
  quadpart::Pipeline_state pf = quadpart::Path_flipping_pipeline<>().run(im.mesh);
  report("pf", pf, pf.layout.checks.all());

  quadpart::Cut_and_merge_pipeline<> enumeration;
  enumeration.set("chi", 24.0);
  quadpart::Pipeline_state en = enumeration.run(im.mesh);
  report(en.cut_and_merge.converged ? "enum" : "enum (pf fallback)", en, en.layout.checks.all());

  quadpart::Bimonotone_pipeline<> bimonotone;
  bimonotone.set("shape", 0.6);  // P_beta: larger partitions (thesis 3.5)
  quadpart::Pipeline_state bm = bimonotone.run(im.mesh);
  report("bimonotone", bm, bm.layout.checks.all());
  return status;
}

//! The generated mesh every example runs on: an L-shaped block, one Catmull-Clark step.
inline quadpart::Polygon_soup example_mesh() { return quadpart::make_l_shape(1); }

#endif
