// The bi-monotone pipeline (thesis ch. 3): a displaced diagonal ridge end to end, every
// real mesh, the three mesh types.
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>

#include "common/mesh_types.h"

#include <CGAL/boost/graph/properties.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <set>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

// The properties every final layout must have.
void check_result(const Quad_mesh& m, const Bimonotone_partitioning& r) {
  const Quad_topology& t = m.topology;
  BOOST_TEST(r.emg_layout.checks.all());
  BOOST_TEST(r.qrg_layout.checks.all());
  BOOST_TEST(r.layout.checks.all());
  // Every face in exactly one partition, listed there.
  std::vector<int> seen(t.num_faces(), 0);
  for (std::size_t p = 0; p < r.layout.patches.size(); ++p)
    for (index_t f : r.layout.patches[p].faces) {
      ++seen[f];
      BOOST_TEST(r.layout.face_patch[f] == static_cast<index_t>(p));
    }
  bool once = true;
  for (int s : seen) once = once && s == 1;
  BOOST_TEST(once);
  // No feature edge inside a partition; the detected curves are features of the result.
  bool inside = false, kept = true;
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (r.features.edge_is_feature[e] && !r.layout.edge_is_feature[e]) kept = false;
    if (!r.layout.edge_is_feature[e] || t.is_boundary_edge(e)) continue;
    const index_t h = t.edge_halfedge(e);
    if (r.layout.face_patch[t.face(h)] == r.layout.face_patch[t.face(t.twin(h))]) inside = true;
  }
  BOOST_TEST(!inside);
  BOOST_TEST(kept);
  // Each partition passes the check on its own; QRG partitions lie inside one EMG patch.
  Bimonotone_region_checker check(t);
  bool all = true;
  for (const auto& p : r.layout.patches) all = all && check(p.faces);
  BOOST_TEST(all);
  bool in_patch = true;
  for (const auto& p : r.qrg_layout.patches)
    for (index_t f : p.faces) in_patch = in_patch && r.emg_layout.face_patch[f] == r.emg_layout.face_patch[p.faces[0]];
  BOOST_TEST(in_patch);
  // Stages in order.
  std::vector<std::string> names;
  for (const auto& s : r.stages) names.push_back(s.name);
  BOOST_TEST((names == std::vector<std::string>{"emg", "feature_detection", "qrg", "screening", "pci"}));
}

bool same(const Bimonotone_partitioning& a, const Bimonotone_partitioning& b) {
  if (a.layout.face_patch != b.layout.face_patch || a.layout.edge_is_feature != b.layout.edge_is_feature ||
      a.qrg_layout.face_patch != b.qrg_layout.face_patch || a.layout.num_patches() != b.layout.num_patches() ||
      a.layout.face_i != b.layout.face_i || a.layout.face_j != b.layout.face_j || a.layout.face_frame != b.layout.face_frame)
    return false;
  for (std::size_t p = 0; p < a.layout.num_patches(); ++p) {
    const auto &x = a.layout.patches[p], &y = b.layout.patches[p];
    if (x.faces != y.faces || x.corners != y.corners || x.planar != y.planar)
      return false;
  }
  return true;
}

std::string stage_summary(const Bimonotone_partitioning& r) {
  std::string s;
  for (const auto& st : r.stages)
    s += " " + st.name + " " + std::to_string(st.partitions) + " (" + std::to_string(int(std::round(st.milliseconds))) +
         " ms)";
  return s;
}

// An n x n open grid folded along its diagonal x = y: a sharp ridge running diagonally
// across the only EMG patch.
Polygon_soup diagonal_ridge(int n, double slope) {
  Polygon_soup soup = make_open_grid(n, n);
  for (Vec3& p : soup.points) p.z = -slope * std::abs(p.x - p.y);
  return soup;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(bimonotone)
BOOST_AUTO_TEST_SUITE(partition_bimonotone_pipeline)

BOOST_AUTO_TEST_CASE(diagonal_ridge_splits_the_patch_in_two) {
  // Done-when of issue 7: a ridge running diagonally across one EMG patch gives a feature
  // curve that splits it into two bi-monotone partitions. P_β = 1 lets QRG grow the two
  // triangles from one-face poly-chords (ζ = 1 from one face to two).
  for (int n : {12, 17}) {
    BOOST_TEST_CONTEXT("n = " << n) {
      Quad_mesh m = make_quad_mesh(diagonal_ridge(n, 0.8));
      Bimonotone_partition_options o;
      o.qrg.shape = 1.0, o.improvement.shape = 1.0;
      Bimonotone_partitioning r = partition_bimonotone(m, o);
      check_result(m, r);
      BOOST_TEST(r.emg_layout.num_patches() == 1u);
      BOOST_TEST(r.features.curves.size() == 1u);
      BOOST_TEST(r.layout.num_patches() == 2u);
      for (const auto& p : r.layout.patches) BOOST_TEST(p.faces.size() * 3 > std::size_t(n * n));
      BOOST_TEST_MESSAGE("diagonal ridge " << n << "x" << n << ":" << stage_summary(r));
    }
  }
}

BOOST_AUTO_TEST_CASE(every_real_mesh) {
  for (const auto& rm : quadpart_test::real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
      Bimonotone_partitioning r = partition_bimonotone(m, {});
      check_result(m, r);
      Bimonotone_partitioning again = partition_bimonotone(m, {});
      BOOST_TEST(same(r, again));
      std::size_t planar = 0;
      for (const auto& p : r.layout.patches) planar += p.planar ? 1 : 0;
      BOOST_TEST_MESSAGE(rm.file << " (" << rm.faces << " faces): curves " << r.features.curves.size() << ","
                                 << stage_summary(r) << ", planar " << planar);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(same_partitions_on_every_mesh_type, Mesh, quadpart_test::Mesh_types) {
  for (const char* file : {"fandisk_pmp.off", "halftunnel.off"}) {
    BOOST_TEST_CONTEXT(file) {
      Polygon_soup soup = quadpart_test::read_real_mesh(file);
      Quad_mesh m = make_quad_mesh(soup);
      Bimonotone_partitioning reference = partition_bimonotone(m, {});
      Mesh mesh;
      quadpart_test::build(soup, mesh);
      auto part = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
      auto boundary = get(CGAL::dynamic_edge_property_t<int>(), mesh);
      std::size_t n = partition_bimonotone(mesh, part, boundary);
      BOOST_TEST(n == reference.layout.num_patches());
      std::vector<index_t> ids;
      for (auto f : faces(mesh)) ids.push_back(static_cast<index_t>(get(part, f)));
      BOOST_TEST(ids == reference.layout.face_patch);
      auto im = make_quad_mesh(mesh);
      bool agree = true;
      for (index_t e = 0; e < im.mesh.topology.num_edges(); ++e)
        agree = agree && (get(boundary, im.edge(e, mesh)) != 0) == (reference.layout.edge_is_patch_boundary[e] != 0);
      BOOST_TEST(agree);
    }
  }
}

BOOST_AUTO_TEST_CASE(stage_switches_and_traits) {
  Quad_mesh m = make_quad_mesh(diagonal_ridge(12, 0.8));
  Bimonotone_partition_options o;
  o.qrg.shape = 1.0, o.improvement.shape = 1.0;
  o.feature_detection = false;
  o.screening = false;
  o.pci = false;
  Bimonotone_partitioning r = partition_bimonotone(m, o);
  BOOST_TEST(r.stages.size() == 2u);  // emg, qrg
  BOOST_TEST(r.layout.num_patches() == 1u);  // no curve: the whole patch
  BOOST_TEST(r.layout.checks.all());
  BOOST_TEST(!r.layout.patches[0].planar);
  // The literal ζ of the thesis formula (a traits swap) cannot grow the two triangles.
  Bimonotone_partition_options d;
  d.qrg.shape = 1.0, d.improvement.shape = 1.0;
  Bimonotone_partitioning lit =
      partition_bimonotone(m, d, Bimonotone_region_traits(Face_normal_mode::diagonals, Shape_value_denominator::thesis_formula));
  BOOST_TEST(lit.layout.checks.all());
  BOOST_TEST(lit.qrg_layout.num_patches() > 2u);
  // PCI then grows them back to the two sides of the ridge (the curve is a barrier).
  BOOST_TEST(lit.layout.num_patches() <= lit.qrg_layout.num_patches());
  BOOST_TEST(lit.layout.num_patches() >= 2u);
}

BOOST_AUTO_TEST_CASE(planar_flags_and_bad_options) {
  Quad_mesh box = make_quad_mesh(make_subdivided_box(4));
  Bimonotone_partitioning r = partition_bimonotone(box, {});
  check_result(box, r);
  BOOST_TEST(r.layout.num_patches() == 6u);  // the box sides: screened edges, flat sides
  for (const auto& p : r.layout.patches) BOOST_TEST(p.planar);
  Bimonotone_partition_options o;
  o.qrg.shape = -1;
  BOOST_CHECK_THROW(partition_bimonotone(box, o), Invalid_parameter);
  o = {};
  o.emg.crease_angle = 200;
  BOOST_CHECK_THROW(partition_bimonotone(box, o), Invalid_parameter);
  o = {};
  o.detection.nonflatness = std::nan("");
  BOOST_CHECK_THROW(partition_bimonotone(box, o), Invalid_parameter);
  o = {};
  o.planar.planarity = -0.5;
  BOOST_CHECK_THROW(partition_bimonotone(box, o), Invalid_parameter);
  // A structured torus is a valid input: its EMG is completed into disks.
  const Bimonotone_partitioning torus = partition_bimonotone(make_quad_mesh(make_structured_torus(8, 6)), {});
  BOOST_TEST(torus.layout.checks.all());
  BOOST_TEST(torus.emg_layout.completion.closed == 1u);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
