// The three thesis pipelines as lists of stages (pipeline/pipeline.h) give the same
// output as the functions they replaced (issue 9): fingerprints of graph, layout, costs
// and stage lists on generated and real meshes, recorded from the functions as they were
// just before they became stage lists (with the pf and bi-monotone defaults of issues 4
// and 7). A change of algorithm that changes an output must update its fingerprint here,
// deliberately; the message prints the new value.
#include "common/fingerprint.h"
#include "common/mesh_types.h"

#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>

#include <boost/test/unit_test.hpp>

#include <string>
#include <vector>

namespace {

using namespace quadpart;
using quadpart_test::Fingerprint;

std::uint64_t fingerprint(const Path_flipping_partition& r) {
  Fingerprint f;
  f.add(r.graph), f.add(r.layout);
  for (const Pipeline_stage& s : r.stages) f.add(s.name.data(), s.name.size()), f.add_value(s.global_cost), f.add_value(s.paths), f.add_value(s.patches);
  f.add_value(r.reference_cost), f.add_value(r.reference_paths), f.add_value(r.reference_patches);
  f.add_value(r.feature_curves.size()), f.add_value(r.feature_curves_dropped), f.add_value(r.pf_operations), f.add_value(r.removed_paths);
  for (const Feature_curve& c : r.feature_curves) f.add(c.halfedges);
  return f.value();
}

std::uint64_t fingerprint(const Cut_and_merge_partition& r) {
  Fingerprint f;
  f.add(r.graph), f.add(r.layout);
  f.add_value(r.global_cost), f.add_value(r.converged), f.add(r.fallback.data(), r.fallback.size());
  f.add_value(r.enumeration_cost), f.add_value(r.removed_paths), f.add_value(r.junctions_before), f.add_value(r.junctions_after);
  f.add_value(r.sub_meshes.size());
  for (const Cut_and_merge_sub_mesh& s : r.sub_meshes)
    f.add_value(s.faces), f.add_value(s.vertices), f.add_value(s.depth), f.add_value(s.quasi_complexity),
        f.add_value(s.particles), f.add_value(s.junctions);
  f.add_value(r.merge.graphs), f.add_value(r.merge.enumerations.size()), f.add_value(r.feature_particles.seeds.size());
  return f.value();
}

std::uint64_t fingerprint(const Bimonotone_partitioning& r) {
  Fingerprint f;
  f.add(r.graph), f.add(r.emg_layout), f.add(r.features.edge_is_feature), f.add(r.edge_is_screened);
  f.add(r.qrg_layout), f.add(r.layout);
  for (const Bimonotone_stage& s : r.stages) f.add(s.name.data(), s.name.size()), f.add_value(s.partitions);
  f.add(r.face_nonflatness), f.add(r.theta);
  return f.value();
}

std::vector<std::pair<std::string, Polygon_soup>> generated() {
  return {{"box4", make_subdivided_box(4)}, {"lshape2", make_l_shape(2)}, {"stair1", make_stair(1)}, {"ring1", make_voxel_ring(1)}};
}

std::uint64_t expected(const std::vector<std::pair<std::string, std::uint64_t>>& table, const std::string& name) {
  for (const auto& e : table)
    if (e.first == name) return e.second;
  BOOST_FAIL("no recorded fingerprint for " << name);
  return 0;
}

const std::vector<std::pair<std::string, std::uint64_t>>& pf_fingerprints() {
  static const std::vector<std::pair<std::string, std::uint64_t>> t = {
      {"box4", 0xcbf862934bd4fd15ull},
      {"lshape2", 0x53c19c60c7f4412full},
      {"stair1", 0x382632e74b350cabull},
      {"ring1", 0xfcb2b75ca34504ecull},
      {"fandisk_pmp.off", 0x2f3151c8535d3cacull},
      {"fandisk_qex.obj", 0x5954701e519dd6daull},
      {"drillhole.off", 0x630c81e3d19f983cull},
      {"bolt.obj", 0xd46b5cab97a164c8ull},
      {"joint.obj", 0x56e815a90e04f68aull},
      {"botijo_miq.obj", 0x1dbe6c39f2a560ddull},
      {"chair.obj", 0xea2234a14d8d2f14ull},
      {"lamp.obj", 0x603af41df134aad8ull},
      {"bunny_qex.obj", 0xf2b98eaa6e906bf4ull},
      {"gargoyle_quadriflow.obj", 0xdf79d46447d75655ull},
      {"halftunnel.off", 0xa6f85e6bdf970907ull},
      {"olympic.obj", 0x82f9eea58b3a2295ull},
      {"3holes.obj", 0xa34cf8afded315a8ull},
      {"neptune.obj", 0x4878ad316897e896ull},
  };
  return t;
}
const std::vector<std::pair<std::string, std::uint64_t>>& enum_fingerprints() {
  static const std::vector<std::pair<std::string, std::uint64_t>> t = {
      {"box4", 0x27a2061eb1afd941ull},
      {"lshape2", 0x1328364cc8262b64ull},
      {"stair1", 0x4602e2ad3be2713cull},
      {"ring1", 0xaaf5f3d6aaee7117ull},
      {"fandisk_pmp.off", 0xd428fcf010d72c60ull},
      {"drillhole.off", 0xa76ddda6cdb75b2dull},
      {"chair.obj", 0xdba4d9c90ececbc0ull},
      {"lamp.obj", 0xb8093d9e0e0e2d6dull},
      {"fandisk_pmp (fallback)", 0xc9a5d9f7e8db0b70ull},
  };
  return t;
}
const std::vector<std::pair<std::string, std::uint64_t>>& bimonotone_fingerprints() {
  static const std::vector<std::pair<std::string, std::uint64_t>> t = {
      {"box4", 0x600d63bab384e419ull},
      {"lshape2", 0xa3a74838eee18926ull},
      {"stair1", 0xd3708c81a898b4ffull},
      {"ring1", 0xc1ef058efe0cc5ecull},
      {"fandisk_pmp.off", 0x57bf61c5c477a70bull},
      {"fandisk_qex.obj", 0xfd2d360aa7391fc1ull},
      {"drillhole.off", 0x9a0b6fdd9e4aad3dull},
      {"bolt.obj", 0x6e1db77010e8193eull},
      {"joint.obj", 0x3d5064ccd45a41efull},
      {"botijo_miq.obj", 0x4d6a7c8713528d99ull},
      {"chair.obj", 0x130e6fc77b3854faull},
      {"lamp.obj", 0x99597966efff0c13ull},
      {"bunny_qex.obj", 0xfb3e27f0f8ccb439ull},
      {"gargoyle_quadriflow.obj", 0x3794662192f4ff36ull},
      {"halftunnel.off", 0x7a5cda465c2e8b40ull},
      {"olympic.obj", 0x6e18ec19886897full},
      {"3holes.obj", 0x5442e63392ea4f1cull},
      {"neptune.obj", 0x847800e79b09ee2dull},
      {"fandisk_pmp (no screening, no pci)", 0x7a749b81095d8cecull},
  };
  return t;
}

} // namespace

BOOST_AUTO_TEST_SUITE(pipeline)
BOOST_AUTO_TEST_SUITE(thesis_pipelines)

BOOST_AUTO_TEST_CASE(pf_same_as_before) {
  auto check = [](const std::string& name, const Quad_mesh& m) {
    const std::uint64_t a = fingerprint(partition_path_flipping(m));
    BOOST_CHECK_MESSAGE(a == expected(pf_fingerprints(), name), "pf differs on " << name << ": 0x" << std::hex << a);
  };
  for (auto& g : generated()) check(g.first, make_quad_mesh(g.second));
  for (const auto& r : quadpart_test::real_meshes()) check(r.file, make_quad_mesh(quadpart_test::read_real_mesh(r.file)));
}

BOOST_AUTO_TEST_CASE(enum_same_as_before) {
  auto check = [](const std::string& name, const Quad_mesh& m, const Cut_and_merge_options& o) {
    const std::uint64_t a = fingerprint(partition_cut_and_merge(m, o));
    BOOST_CHECK_MESSAGE(a == expected(enum_fingerprints(), name), "enum differs on " << name << ": 0x" << std::hex << a);
  };
  // The thesis' enumeration (enum_seed = none) is unchanged; the pf-seeded default is
  // tested in test/cut/test_cut_and_merge.cpp.
  Cut_and_merge_options o;
  o.seed.seed = Enumeration_seed::none;
  for (auto& g : generated()) check(g.first, make_quad_mesh(g.second), o);
  for (const char* f : {"fandisk_pmp.off", "drillhole.off", "chair.obj", "lamp.obj"})
    check(f, make_quad_mesh(quadpart_test::read_real_mesh(f)), o);
  Cut_and_merge_options tiny = o;  // the pf fallback
  tiny.merge.enumeration.max_graphs = 1;
  const Quad_mesh fandisk = make_quad_mesh(quadpart_test::read_real_mesh("fandisk_pmp.off"));
  BOOST_TEST(!partition_cut_and_merge(fandisk, tiny).converged);
  check("fandisk_pmp (fallback)", fandisk, tiny);
}

BOOST_AUTO_TEST_CASE(bimonotone_same_as_before) {
  auto check = [](const std::string& name, const Quad_mesh& m, const Bimonotone_partition_options& o) {
    const std::uint64_t a = fingerprint(partition_bimonotone(m, o));
    BOOST_CHECK_MESSAGE(a == expected(bimonotone_fingerprints(), name),
                        "bimonotone differs on " << name << ": 0x" << std::hex << a);
  };
  Bimonotone_partition_options o;
  for (auto& g : generated()) check(g.first, make_quad_mesh(g.second), o);
  for (const auto& r : quadpart_test::real_meshes()) check(r.file, make_quad_mesh(quadpart_test::read_real_mesh(r.file)), o);
  Bimonotone_partition_options off = o;
  off.screening = false, off.pci = false;
  check("fandisk_pmp (no screening, no pci)", make_quad_mesh(quadpart_test::read_real_mesh("fandisk_pmp.off")), off);
}

// The stage lists themselves: a thesis pipeline built from its options equals the
// pipeline type run with the same keys set at run time.
BOOST_AUTO_TEST_CASE(keys_reach_their_stages) {
  const Quad_mesh m = make_quad_mesh(make_l_shape(2));
  Path_flipping_partition_options o;
  o.removal.eta = -3, o.features.curves.angle = 30, o.tracing.speed.gamma = 0.05;
  Path_flipping_pipeline<> p;
  p.set("eta", -3.0), p.set("feature_curve_angle", 30.0), p.set("gamma", 0.05);
  BOOST_TEST(fingerprint(partition_path_flipping(m, o)) != fingerprint(partition_path_flipping(m)));
  Fingerprint a, b;
  const Pipeline_state s = p.run(m), t = make_path_flipping_pipeline(o).run(m);
  a.add(s.graph), a.add(s.layout), b.add(t.graph), b.add(t.layout);
  BOOST_TEST(a.value() == b.value());
  BOOST_CHECK_THROW(p.set("chi", 10.0), Invalid_parameter);  // enum's key: no pf stage reads it

  Bimonotone_partition_options bo;
  bo.qrg.shape = 0.6, bo.improvement.shape = 0.6;
  Bimonotone_pipeline<> q;
  q.set("shape", 0.6);  // reaches QRG and PCI
  BOOST_TEST(q.stage<3>().options.shape == 0.6);
  BOOST_TEST(q.stage<6>().options.shape == 0.6);
  Fingerprint c, d;
  const Pipeline_state u = q.run(m), v = make_bimonotone_pipeline(bo).run(m);
  c.add(u.layout), d.add(v.layout);
  BOOST_TEST(c.value() == d.value());
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
