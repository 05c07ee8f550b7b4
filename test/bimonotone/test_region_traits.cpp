// The BimonotoneRegionTraits concept and its default model (thesis 3.4.1, 3.5, 3.6.1,
// 3.6.3), and a second model swapped in at compile time.
#include <quadpart/bimonotone/bimonotone_region_traits.h>
#include <quadpart/bimonotone/detect_feature_regions.h>
#include <quadpart/bimonotone/quadrivial_region_growing.h>
#include <quadpart/geometry/face_nonflatness.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace quadpart;

namespace {

// A second model: no shape control at all (every ζ is 0) and the partition energy of a
// "largest first" strategy. Everything else is the default model's.
struct Free_shape_traits : Bimonotone_region_traits {
  double shape_value(index_t, index_t, index_t, index_t) const { return 0.0; }
  double partition_energy(double, std::size_t, std::size_t, std::size_t faces) const { return -double(faces); }
};

// A model written from scratch (not derived), with the thesis' literal ζ denominator and
// face normals from the one-diagonal split.
struct Literal_traits {
  Bimonotone_region_traits base{Face_normal_mode::one_diagonal_split, Shape_value_denominator::thesis_formula};
  std::vector<Vec3> face_normals(const Quad_mesh& m) const { return base.face_normals(m); }
  std::vector<double> face_nonflatness(const Quad_mesh& m, const std::vector<Vec3>& n) const {
    return base.face_nonflatness(m, n);
  }
  double normal_difference(const Vec3& a, const Vec3& b) const { return base.normal_difference(a, b); }
  std::vector<double> edge_normal_differences(const Quad_mesh& m, const std::vector<Vec3>& n) const {
    return base.edge_normal_differences(m, n);
  }
  double partition_energy(double F, std::size_t L, std::size_t W, std::size_t N) const {
    return base.partition_energy(F, L, W, N);
  }
  double shape_value(index_t a, index_t b, index_t c, index_t d) const { return base.shape_value(a, b, c, d); }
  bool is_planar(const std::vector<Vec3>& n, const std::vector<index_t>& f, double p) const {
    return base.is_planar(n, f, p);
  }
  Vec3 partition_normal(const std::vector<Vec3>& n, const std::vector<index_t>& f) const {
    return base.partition_normal(n, f);
  }
};

static_assert(check_bimonotone_region_traits<Bimonotone_region_traits>(), "default model");
static_assert(check_bimonotone_region_traits<Free_shape_traits>(), "derived model");
static_assert(check_bimonotone_region_traits<Literal_traits>(), "model from scratch");

// The 8 x 8 open grid with the staircase feature between the cells i > j and i <= j.
struct Staircase {
  Quad_mesh m = make_quad_mesh(make_open_grid(8, 8));
  Patch_layout emg = compute_patch_layout(m, std::vector<std::uint8_t>(m.topology.num_edges(), 0));
  std::vector<std::uint8_t> feature;
  Staircase() : feature(m.topology.num_edges(), 0) {
    const Quad_topology& t = m.topology;
    for (index_t e = 0; e < t.num_edges(); ++e) {
      if (t.is_boundary_edge(e)) continue;
      const index_t h = t.edge_halfedge(e), f = t.face(h), g = t.face(t.twin(h));
      if ((f % 8 > f / 8) != (g % 8 > g / 8)) feature[e] = 1;
    }
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(bimonotone)
BOOST_AUTO_TEST_SUITE(region_traits)

BOOST_AUTO_TEST_CASE(shape_value_zeta) {
  const Bimonotone_region_traits faces;  // default: lengths in faces
  const Bimonotone_region_traits literal(Face_normal_mode::diagonals, Shape_value_denominator::thesis_formula);
  BOOST_TEST(faces.shape_value(0, 4, 0, 4) == 0.0);
  BOOST_TEST(faces.shape_value(0, 4, 1, 5) == 0.0);      // shifted, same length
  BOOST_TEST(faces.shape_value(0, 4, 0, 5) == 1.0 / 5);  // 5 faces -> 6
  BOOST_TEST(faces.shape_value(0, 4, 2, 4) == 2.0 / 5);  // 5 faces -> 3
  BOOST_TEST(faces.shape_value(3, 3, 3, 4) == 1.0);      // 1 face -> 2
  BOOST_TEST(literal.shape_value(0, 4, 0, 5) == 1.0 / 4);
  BOOST_TEST(literal.shape_value(0, 4, 2, 4) == 2.0 / 4);
  BOOST_TEST(literal.shape_value(3, 3, 7, 7) == 0.0);
  BOOST_TEST(std::isinf(literal.shape_value(3, 3, 3, 4)));
}

BOOST_AUTO_TEST_CASE(partition_energy_is_F_A_over_N) {
  const Bimonotone_region_traits t;
  BOOST_TEST(t.partition_energy(0.5, 4, 2, 8) == 0.125);
  BOOST_TEST(t.partition_energy(0.5, 2, 4, 8) == 0.125);  // A = L / W with L >= W
  BOOST_TEST(t.partition_energy(0.3, 3, 3, 9) == 0.3 / 9);
  BOOST_TEST(t.partition_energy(0.0, 10, 1, 10) == 0.0);   // flat partitions first
  // Larger and more compact partitions of the same flatness come first.
  BOOST_TEST(t.partition_energy(0.2, 4, 4, 16) < t.partition_energy(0.2, 8, 2, 16));
  BOOST_TEST(t.partition_energy(0.2, 4, 4, 16) < t.partition_energy(0.2, 3, 3, 9));
}

BOOST_AUTO_TEST_CASE(normals_nonflatness_planarity_on_a_box) {
  Quad_mesh box = make_quad_mesh(make_subdivided_box(3));
  const Quad_topology& t = box.topology;
  const Bimonotone_region_traits tr;
  std::vector<Vec3> n = tr.face_normals(box);
  BOOST_TEST((n == face_normals(box)));
  std::vector<double> F = tr.face_nonflatness(box, n);
  BOOST_TEST((F == face_nonflatness(box)));
  // The centre face of each 3 x 3 side is flat; a face touching another side is not
  // (‖n_i − n_j‖ = √2 for perpendicular sides).
  for (index_t s = 0; s < 6; ++s) {
    BOOST_TEST(F[9 * s + 4] == 0.0);
    BOOST_TEST(std::abs(F[9 * s] - std::sqrt(2.0)) < 1e-12);
  }
  std::vector<double> D = tr.edge_normal_differences(box, n);
  BOOST_TEST((D == edge_normal_differences(box, n)));  // H1's helper agrees
  std::size_t creased = 0;
  for (double d : D) creased += d > 0.2 ? 1 : 0;
  BOOST_TEST(creased == 12u * 3u);  // the box edges
  // Planarity (3.6.1): one side is planar, two sides are not; the normal of a side.
  std::vector<index_t> side, two;
  for (index_t f = 0; f < 9; ++f) side.push_back(f);
  for (index_t f = 0; f < 9; ++f) two.push_back(f);       // side x = -1/2
  for (index_t f = 18; f < 27; ++f) two.push_back(f);      // side y = -1/2
  BOOST_TEST(tr.is_planar(n, side, 0.001));
  BOOST_TEST(!tr.is_planar(n, two, 0.001));
  BOOST_TEST(tr.is_planar(n, two, 1.5));  // perpendicular sides differ by √2
  const Vec3 ns = tr.partition_normal(n, side);
  BOOST_TEST(norm(ns - n[0]) < 1e-12);
  BOOST_TEST(!tr.is_planar(n, {}, 0.001));
  (void)t;
}

BOOST_AUTO_TEST_CASE(undefined_normals_are_ignored) {
  // A zero-area face (all four corners at one point) has no normal: it neither breaks
  // planarity nor counts in the edge differences.
  Polygon_soup soup = make_open_grid(3, 1);
  for (int k : {2, 3, 6, 7}) soup.points[std::size_t(k)] = soup.points[2];  // collapse face 2
  Quad_mesh m = make_quad_mesh(soup);
  const Bimonotone_region_traits tr;
  std::vector<Vec3> n = tr.face_normals(m);
  BOOST_REQUIRE(n[2] == Vec3());
  BOOST_TEST(tr.is_planar(n, {0, 1, 2}, 0.001));
  BOOST_TEST(!tr.is_planar(n, {2}, 0.001));
  for (double d : tr.edge_normal_differences(m, n)) BOOST_TEST(d == 0.0);
}

BOOST_AUTO_TEST_CASE(second_model_changes_qrg) {
  // The free-shape model lifts shape control: the staircase patch splits into its two
  // triangles at P_β = 0.2, where the default model gives many quad-like partitions.
  Staircase s;
  Qrg_options o;
  o.shape = 0.2;
  Bimonotone_layout def = grow_quadrivial_regions(s.m, s.emg, s.feature, o);
  Bimonotone_layout free = grow_quadrivial_regions(s.m, s.emg, s.feature, o, Free_shape_traits());
  BOOST_TEST(def.checks.all());
  BOOST_TEST(free.checks.all());
  BOOST_TEST(free.num_patches() == 2u);
  BOOST_TEST(def.num_patches() > 4u);
  // The literal ζ cannot grow a one-face poly-chord: at P_β = 1 the default model gives
  // the two triangles, the literal one more partitions.
  o.shape = 1.0;
  Bimonotone_layout one = grow_quadrivial_regions(s.m, s.emg, s.feature, o);
  Bimonotone_layout lit = grow_quadrivial_regions(s.m, s.emg, s.feature, o, Literal_traits());
  BOOST_TEST(one.num_patches() == 2u);
  BOOST_TEST(lit.num_patches() > 2u);
  BOOST_TEST(lit.checks.all());
  BOOST_TEST_MESSAGE("staircase 8x8 at P_beta 0.2: default " << def.num_patches() << ", free shape "
                                                             << free.num_patches() << "; at P_beta 1: default "
                                                             << one.num_patches() << ", literal zeta "
                                                             << lit.num_patches());
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
