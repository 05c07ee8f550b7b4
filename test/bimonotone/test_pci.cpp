// Partition configuration improvement, PCI (thesis 3.6.1 planar merge, 3.6.3 partition
// growing), on generated meshes with hand-made labellings, on EMG and QRG layouts of
// voxel shapes, and on every real mesh after the bi-monotone pipeline's QRG + screening.
#include <quadpart/bimonotone/improve_partition_configuration.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/quadrivial_region_growing.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include "common/mesh_types.h"

#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

Vec3 centroid(const Quad_mesh& m, index_t f) {
  Vec3 c;
  for (int k = 0; k < 4; ++k) c += m.point(m.topology.face_vertex(f, k));
  return c * 0.25;
}

// A mesh with its normals and non-flatness (default traits) and feature flags.
struct Pci_fixture {
  Quad_mesh m;
  std::vector<Vec3> n;
  std::vector<double> F;
  std::vector<std::uint8_t> feature;
  explicit Pci_fixture(const Polygon_soup& soup) : m(make_quad_mesh(soup)) {
    Bimonotone_region_traits tr;
    n = tr.face_normals(m);
    F = tr.face_nonflatness(m, n);
    feature.assign(m.topology.num_edges(), 0);
  }
  // Feature edges between faces whose labels by `side` differ.
  void feature_between(const std::function<int(index_t)>& side) {
    const Quad_topology& t = m.topology;
    for (index_t e = 0; e < t.num_edges(); ++e) {
      if (t.is_boundary_edge(e)) continue;
      const index_t h = t.edge_halfedge(e);
      if (side(t.face(h)) != side(t.face(t.twin(h)))) feature[e] = 1;
    }
  }
  Bimonotone_layout layout(const std::function<index_t(index_t)>& label) const {
    std::vector<index_t> l(m.topology.num_faces());
    for (index_t f = 0; f < m.topology.num_faces(); ++f) l[f] = label(f);
    return make_bimonotone_layout(m, l, feature);
  }
  // Each EMG patch (T_ψ = 40°) one partition.
  Bimonotone_layout emg_layout() const {
    Patch_layout P = compute_patch_layout(m, trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40)));
    return make_bimonotone_layout(m, P.face_patch, feature);
  }
  // QRG (thesis 3.5) inside the EMG patches.
  Bimonotone_layout qrg_layout(double shape = 0.2) const {
    Patch_layout P = compute_patch_layout(m, trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40)));
    Qrg_options qo;
    qo.shape = shape;
    return grow_quadrivial_regions(m, P, feature, qo);
  }
  Bimonotone_layout pci(const Bimonotone_layout& in, const Partition_configuration_options& o = {}) const {
    return improve_partition_configuration(m, in, F, n, o);
  }
};

// The result's own checks, the independent region check of every partition, labels and
// feature edges consistent, and the features unchanged.
void check_pci_result(const Pci_fixture& x, const Bimonotone_layout& in, const Bimonotone_layout& out) {
  const Quad_topology& t = x.m.topology;
  BOOST_TEST(out.checks.bimonotone);
  BOOST_TEST(out.checks.no_interior_extraordinary_vertex);
  BOOST_TEST(out.checks.no_feature_edge_inside);
  BOOST_TEST((out.edge_is_feature == in.edge_is_feature));
  std::size_t covered = 0;
  for (std::size_t p = 0; p < out.patches.size(); ++p) {
    const Bimonotone_partition& part = out.patches[p];
    BOOST_TEST_CONTEXT("partition " << p << " (face " << part.faces.front() << ")") {
      BOOST_TEST(is_bimonotone_region(x.m, part.faces));
      for (index_t f : part.faces) BOOST_TEST(out.face_patch[f] == index_t(p));
      covered += part.faces.size();
    }
  }
  BOOST_TEST(covered == std::size_t(t.num_faces()));
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (!out.edge_is_feature[e] || t.is_boundary_edge(e)) continue;
    const index_t h = t.edge_halfedge(e);
    BOOST_TEST(out.face_patch[t.face(h)] != out.face_patch[t.face(t.twin(h))], "feature edge " << e);
  }
}

bool is_rectangle(const Bimonotone_partition& p) { return std::size_t(p.a) * p.b == p.faces.size(); }

// Grid faces by their cell: make_open_grid puts face (i, j) at centroid (i + .5, j + .5).
int cell_i(const Pci_fixture& x, index_t f) { return int(std::floor(centroid(x.m, f).x)); }
int cell_j(const Pci_fixture& x, index_t f) { return int(std::floor(centroid(x.m, f).y)); }

Partition_configuration_options growth_only() {
  Partition_configuration_options o;
  o.merge_planar = false;
  return o;
}

} // namespace

BOOST_AUTO_TEST_SUITE(bimonotone)
BOOST_AUTO_TEST_SUITE(pci)

// Four rectangles of a flat grid, no feature: both the planar merge (3.6.1) and the
// growing alone (3.6.3) give one partition, the whole grid; it is planar.
BOOST_AUTO_TEST_CASE(four_rectangles_become_one) {
  Pci_fixture x(make_open_grid(8, 6));
  const Bimonotone_layout in = x.layout([&](index_t f) { return (cell_i(x, f) >= 5) + 2 * (cell_j(x, f) >= 2); });
  BOOST_REQUIRE(in.checks.all());
  BOOST_REQUIRE_EQUAL(in.num_patches(), 4u);
  for (const Partition_configuration_options& o : {Partition_configuration_options{}, growth_only()}) {
    const Bimonotone_layout out = x.pci(in, o);
    check_pci_result(x, in, out);
    BOOST_TEST(out.num_patches() == 1u);
    BOOST_TEST(out.patches[0].a * out.patches[0].b == 48);
    BOOST_TEST(out.patches[0].planar);
  }
  // Without either step nothing changes.
  Partition_configuration_options none;
  none.merge_planar = false;
  none.grow = false;
  BOOST_TEST(x.pci(in, none).num_patches() == 4u);
}

// Every face its own partition, on a bent grid (nothing planar): the first partition grown
// takes every face, the others disappear.
BOOST_AUTO_TEST_CASE(one_face_partitions_disappear) {
  Polygon_soup soup = make_open_grid(7, 5);
  for (Vec3& p : soup.points) p.z = 0.2 * p.x * p.x + 0.1 * p.y * p.y;
  Pci_fixture x(soup);
  const Bimonotone_layout in = x.layout([](index_t f) { return f; });
  BOOST_REQUIRE_EQUAL(in.num_patches(), 35u);
  const Bimonotone_layout out = x.pci(in);
  check_pci_result(x, in, out);
  BOOST_TEST(out.num_patches() == 1u);
  BOOST_TEST(!out.patches[0].planar);
}

// A feature line along a whole grid line keeps two partitions, one per side.
BOOST_AUTO_TEST_CASE(feature_line_keeps_two) {
  Pci_fixture x(make_open_grid(8, 8));
  x.feature_between([&](index_t f) { return cell_i(x, f) >= 3; });
  const Bimonotone_layout in = x.layout([&](index_t f) { return (cell_i(x, f) >= 3) + 2 * (cell_j(x, f) >= 4); });
  BOOST_REQUIRE(in.checks.all());
  BOOST_REQUIRE_EQUAL(in.num_patches(), 4u);
  for (const Partition_configuration_options& o : {Partition_configuration_options{}, growth_only()}) {
    const Bimonotone_layout out = x.pci(in, o);
    check_pci_result(x, in, out);
    BOOST_TEST(out.num_patches() == 2u);
    for (index_t f = 0; f < x.m.topology.num_faces(); ++f)
      BOOST_TEST(out.face_patch[f] == out.face_patch[cell_i(x, f) >= 3 ? 3 : 0]);
  }
}

// A feature segment ending inside the grid (an L of feature edges): growth goes round its
// end but never across it.
BOOST_AUTO_TEST_CASE(growth_never_crosses_a_feature_edge) {
  Pci_fixture x(make_open_grid(10, 10));
  const Quad_topology& t = x.m.topology;
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (t.is_boundary_edge(e)) continue;
    const index_t h = t.edge_halfedge(e);
    const index_t f = t.face(h), g = t.face(t.twin(h));
    const int fi = cell_i(x, f), fj = cell_j(x, f), gi = cell_i(x, g), gj = cell_j(x, g);
    // x = 5 for j < 7, and y = 7 for 2 <= i < 5.
    if (std::min(fi, gi) == 4 && std::max(fi, gi) == 5 && fj < 7) x.feature[e] = 1;
    if (std::min(fj, gj) == 6 && std::max(fj, gj) == 7 && fi >= 2 && fi < 5) x.feature[e] = 1;
  }
  const Bimonotone_layout in =
      x.layout([&](index_t f) { return (cell_i(x, f) >= 5) + 2 * (cell_j(x, f) >= 7) + 4 * (cell_i(x, f) >= 2); });
  BOOST_REQUIRE(in.checks.all());
  for (double shape : {0.0, 0.2, 1.0}) {
    for (bool merge : {false, true}) {
      Partition_configuration_options o;
      o.shape = shape;
      o.merge_planar = merge;
      const Bimonotone_layout out = x.pci(in, o);
      BOOST_TEST_CONTEXT("P_beta " << shape << " merge " << merge) {
        check_pci_result(x, in, out);
        BOOST_TEST(out.num_patches() >= 2u);
        BOOST_TEST(out.num_patches() <= in.num_patches());
      }
    }
  }
}

// Closed voxel shapes and a box, each EMG patch a partition, no feature edge: growing runs
// round corners and across EMG boundaries, yet no extraordinary vertex ends up inside a
// partition, every partition stays bi-monotone, and the count never rises.
BOOST_AUTO_TEST_CASE(no_extraordinary_vertex_inside_and_count_never_rises) {
  const std::vector<std::pair<std::string, Polygon_soup>> shapes = {
      {"box", make_subdivided_box(6)},       {"l_shape", make_l_shape(2)}, {"stair", make_stair(2)},
      {"cross", make_voxel_cross(2)},        {"ring", make_voxel_ring(2)}, {"two_boxes", make_two_boxes(4)}};
  for (const auto& s : shapes) {
    Pci_fixture x(s.second);
    for (int input = 0; input < 2; ++input) {
      const Bimonotone_layout in = input == 0 ? x.emg_layout() : x.qrg_layout();
      BOOST_REQUIRE(in.checks.all());
      for (double shape : {0.0, 0.2, 1.0}) {
        Partition_configuration_options o;
        o.shape = shape;
        const Bimonotone_layout out = x.pci(in, o);
        // The thesis' policy: neighbours may be split, the count may rise; the checks hold.
        o.neighbour_policy = Pci_neighbour_policy::split;
        const Bimonotone_layout split = x.pci(in, o);
        BOOST_TEST_CONTEXT(s.first << (input == 0 ? " EMG" : " QRG") << " P_beta " << shape) {
          check_pci_result(x, in, out);
          check_pci_result(x, in, split);
          BOOST_TEST(out.num_patches() <= in.num_patches());
          BOOST_TEST_MESSAGE(s.first << (input == 0 ? " EMG " : " QRG ") << "P_beta " << shape << ": "
                                     << in.num_patches() << " -> " << out.num_patches()
                                     << " partitions (split policy: " << split.num_patches() << ")");
        }
      }
    }
  }
}

// Seeded random feature edges on voxel shapes, QRG inside the EMG patches as input: for
// both neighbour policies and several P_β the result passes every check, and with the
// default policy the count never rises.
BOOST_AUTO_TEST_CASE(random_feature_edges) {
  std::mt19937 rng(7);
  for (const Polygon_soup& soup : {make_voxel_cross(2), make_stair(2), make_voxel_ring(1), make_subdivided_box(7)}) {
    Pci_fixture x(soup);
    for (int round = 0; round < 3; ++round) {
      std::fill(x.feature.begin(), x.feature.end(), 0);
      for (auto& e : x.feature) e = rng() % 100 < 6;
      const Bimonotone_layout in = x.qrg_layout();
      BOOST_REQUIRE(in.checks.all());
      for (double shape : {0.0, 0.3, 2.0})
        for (Pci_neighbour_policy policy : {Pci_neighbour_policy::keep_whole, Pci_neighbour_policy::split}) {
          Partition_configuration_options o;
          o.shape = shape;
          o.neighbour_policy = policy;
          const Bimonotone_layout out = x.pci(in, o);
          BOOST_TEST_CONTEXT("round " << round << " P_beta " << shape << " policy " << int(policy)) {
            check_pci_result(x, in, out);
            if (policy == Pci_neighbour_policy::keep_whole) BOOST_TEST(out.num_patches() <= in.num_patches());
          }
        }
    }
  }
}

// P_β = 0 (ζ ≤ 0): every poly-chord R grows by has the length of R's side and every
// neighbour is cut into equal-row pieces, so rectangles stay rectangles. The grid is bent
// (z = sin) so that no partition is planar and only growing acts.
BOOST_AUTO_TEST_CASE(zero_shape_keeps_rectangles) {
  Polygon_soup soup = make_open_grid(12, 9);
  for (Vec3& p : soup.points) p.z = 2.0 * std::sin(0.35 * p.x) + 0.3 * std::cos(0.5 * p.y);
  Pci_fixture x(soup);
  const Bimonotone_layout in = x.layout([&](index_t f) {
    const int i = cell_i(x, f), j = cell_j(x, f);
    return (i >= 3) + (i >= 7) + 3 * ((j >= 4) + (j >= 6));
  });
  BOOST_REQUIRE(in.checks.all());
  for (const Bimonotone_partition& p : in.patches) BOOST_REQUIRE(is_rectangle(p));
  Partition_configuration_options o;
  o.shape = 0.0;
  const Bimonotone_layout out = x.pci(in, o);
  check_pci_result(x, in, out);
  BOOST_TEST(out.num_patches() < in.num_patches());
  for (const Bimonotone_partition& p : out.patches) BOOST_TEST(is_rectangle(p), "partition of face " << p.faces.front());
  for (const Bimonotone_partition& p : out.patches)
    if (p.faces.size() > 1) BOOST_TEST(!p.planar);
  // The same on the voxel shapes' EMG patches (rectangles), without the planar merge.
  for (const Polygon_soup& s : {make_l_shape(2), make_voxel_cross(1), make_subdivided_box(5)}) {
    Pci_fixture y(s);
    const Bimonotone_layout e = y.emg_layout();
    for (const Bimonotone_partition& p : e.patches) BOOST_REQUIRE(is_rectangle(p));
    const Bimonotone_layout r = y.pci(e, [] { Partition_configuration_options q = growth_only(); q.shape = 0; return q; }());
    check_pci_result(y, e, r);
    for (const Bimonotone_partition& p : r.patches) BOOST_TEST(is_rectangle(p), "partition of face " << p.faces.front());
  }
}

// 3.6.1 on a box whose faces are cut into four quadrants each, the box edges feature
// edges: the planar quadrants of each box face merge, giving one planar partition per face.
BOOST_AUTO_TEST_CASE(planar_merge_on_a_box) {
  Pci_fixture x(make_subdivided_box(4));
  auto box_face = [&](index_t f) {
    const Vec3& n = x.n[f];
    for (int a = 0; a < 3; ++a)
      if (std::abs(n[a]) > 0.9) return 2 * a + (n[a] > 0);
    return -1;
  };
  x.feature_between(box_face);
  const Bimonotone_layout in = x.layout([&](index_t f) {
    const int b = box_face(f);
    const int a = b / 2;
    const Vec3 c = centroid(x.m, f);
    return index_t(4 * b + (c[(a + 1) % 3] > 0) + 2 * (c[(a + 2) % 3] > 0));
  });
  BOOST_REQUIRE(in.checks.all());
  BOOST_REQUIRE_EQUAL(in.num_patches(), 24u);
  Partition_configuration_options merge_only;
  merge_only.grow = false;
  for (const Partition_configuration_options& o : {merge_only, Partition_configuration_options{}}) {
    const Bimonotone_layout out = x.pci(in, o);
    check_pci_result(x, in, out);
    BOOST_TEST(out.num_patches() == 6u);
    for (const Bimonotone_partition& p : out.patches) {
      BOOST_TEST(p.planar);
      BOOST_TEST(p.faces.size() == 16u);
      for (index_t f : p.faces) BOOST_TEST(box_face(f) == box_face(p.faces.front()));
    }
  }
  // With T_Γ0 = 0 nothing is planar ("smaller than"), so nothing merges.
  merge_only.planarity = 0;
  const Bimonotone_layout none = x.pci(in, merge_only);
  BOOST_TEST(none.num_patches() == 24u);
  for (const Bimonotone_partition& p : none.patches) BOOST_TEST(!p.planar);
}

// Same input, same parameters: identical labels, grids and flags.
BOOST_AUTO_TEST_CASE(deterministic) {
  Pci_fixture x(make_voxel_cross(2));
  const Bimonotone_layout in = x.qrg_layout();
  const Bimonotone_layout a = x.pci(in), b = x.pci(in);
  BOOST_TEST((a.face_patch == b.face_patch));
  BOOST_REQUIRE_EQUAL(a.num_patches(), b.num_patches());
  BOOST_TEST((a.face_i == b.face_i));
  BOOST_TEST((a.face_j == b.face_j));
  for (std::size_t p = 0; p < a.patches.size(); ++p) {
    BOOST_TEST((a.patches[p].faces == b.patches[p].faces));
    BOOST_TEST(a.patches[p].planar == b.patches[p].planar);
  }
}

BOOST_AUTO_TEST_CASE(bad_arguments) {
  Pci_fixture x(make_open_grid(4, 4));
  const Bimonotone_layout in = x.layout([](index_t) { return 0; });
  Partition_configuration_options o;
  o.shape = -1;
  BOOST_CHECK_THROW(x.pci(in, o), Invalid_parameter);
  o.shape = 0.2;
  o.planarity = std::nan("");
  BOOST_CHECK_THROW(x.pci(in, o), Invalid_parameter);
  BOOST_CHECK_THROW(improve_partition_configuration(x.m, in, std::vector<double>(3), x.n), Invalid_parameter);
  Bimonotone_layout broken = in;
  broken.face_i[broken.patches[0].faces[0]] = null_index;
  BOOST_CHECK_THROW(x.pci(broken), Invalid_input);
}

// Every real mesh through the pipeline up to screening (EMG, feature detection, QRG,
// screening), then PCI: its checks hold and it never has more partitions than QRG.
BOOST_AUTO_TEST_CASE(real_meshes) {
  for (const quadpart_test::Real_mesh& rm : quadpart_test::real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
      Bimonotone_partition_options po;
      po.pci = false;  // the pipeline up to screening; PCI runs here
      const Bimonotone_partitioning r = partition_bimonotone(m, po);
      BOOST_REQUIRE(r.layout.checks.all());
      const auto t0 = std::chrono::steady_clock::now();
      const Bimonotone_layout out = improve_partition_configuration(m, r.layout, r.face_nonflatness, r.face_normals);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      BOOST_TEST(out.checks.all());
      BOOST_TEST(out.num_patches() <= r.layout.num_patches());
      BOOST_TEST((out.edge_is_feature == r.layout.edge_is_feature));
      std::size_t planar = 0;
      for (const Bimonotone_partition& p : out.patches) planar += p.planar;
      BOOST_TEST_MESSAGE(rm.file << ": " << m.topology.num_faces() << " faces, EMG " << r.emg_layout.num_patches()
                                 << ", QRG+screening " << r.layout.num_patches() << ", PCI "
                                 << out.num_patches() << " partitions (" << planar << " planar), PCI " << ms
                                 << " ms");
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
