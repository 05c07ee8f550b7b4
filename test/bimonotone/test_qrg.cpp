// Quadrivial region growing (thesis 3.5, Algorithm 1) on open grids (one EMG patch) and
// on a box (six patches), with hand-given feature edges.
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/quadrivial_region_growing.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <random>
#include <set>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

// make_open_grid(nu, nv) as one EMG patch: face (i, j) is face i + j nu at cell (i, j).
struct Qrg_grid {
  int nu, nv;
  Quad_mesh m;
  Patch_layout emg;
  std::vector<std::uint8_t> feature;
  Qrg_grid(int nu_, int nv_)
      : nu(nu_), nv(nv_), m(make_quad_mesh(make_open_grid(nu_, nv_))),
        emg(compute_patch_layout(m, std::vector<std::uint8_t>(m.topology.num_edges(), 0))),
        feature(m.topology.num_edges(), 0) {}
  index_t face(int i, int j) const { return static_cast<index_t>(i + j * nu); }
  index_t edge_between(index_t f, index_t g) const {
    for (int k = 0; k < 4; ++k)
      if (m.topology.face(m.topology.twin(4 * f + k)) == g) return m.topology.edge(4 * f + k);
    BOOST_FAIL("faces " << f << " and " << g << " are not adjacent");
    return null_index;
  }
  // Feature edges between the cells of `inside` and the others.
  template <typename Inside>
  void feature_between(Inside inside) {
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        if (i + 1 < nu && inside(i, j) != inside(i + 1, j)) feature[edge_between(face(i, j), face(i + 1, j))] = 1;
        if (j + 1 < nv && inside(i, j) != inside(i, j + 1)) feature[edge_between(face(i, j), face(i, j + 1))] = 1;
      }
  }
  Bimonotone_layout qrg(const Qrg_options& o = {}) const { return grow_quadrivial_regions(m, emg, feature, o); }
};

// Every partition passes the independent check; the layout's checks hold; every face is in
// exactly one partition.
void require_bimonotone(const Quad_mesh& m, const Bimonotone_layout& L) {
  BOOST_TEST(L.checks.all());
  std::size_t total = 0;
  for (std::size_t p = 0; p < L.patches.size(); ++p) {
    BOOST_TEST_CONTEXT("partition " << p) { BOOST_TEST(is_bimonotone_region(m, L.patches[p].faces)); }
    total += L.patches[p].faces.size();
  }
  BOOST_TEST(total == std::size_t(m.topology.num_faces()));
}

std::set<index_t> face_set(const Bimonotone_partition& p) { return std::set<index_t>(p.faces.begin(), p.faces.end()); }

}  // namespace

BOOST_AUTO_TEST_SUITE(bimonotone)
BOOST_AUTO_TEST_SUITE(qrg)

BOOST_AUTO_TEST_CASE(patch_without_feature_is_one_partition) {
  for (auto size : {std::make_pair(7, 5), std::make_pair(3, 9), std::make_pair(1, 1)}) {
    Qrg_grid g(size.first, size.second);
    BOOST_REQUIRE(g.emg.num_patches() == 1u);
    for (double shape : {0.0, 0.2, 1.0})
      for (auto dir : {Qrg_chord_direction::across_features, Qrg_chord_direction::along_i, Qrg_chord_direction::along_j}) {
        Qrg_options o;
        o.shape = shape;
        o.chord_direction = dir;
        Bimonotone_layout L = g.qrg(o);
        require_bimonotone(g.m, L);
        BOOST_REQUIRE(L.num_patches() == 1u);
        BOOST_TEST(L.patches[0].a == size.first);
        BOOST_TEST(L.patches[0].b == size.second);
        BOOST_TEST(L.patches[0].faces.size() == std::size_t(size.first * size.second));
      }
  }
}

BOOST_AUTO_TEST_CASE(feature_along_a_grid_line_gives_two_rectangles) {
  for (auto dir : {Qrg_chord_direction::across_features, Qrg_chord_direction::along_i, Qrg_chord_direction::along_j}) {
    Qrg_grid g(8, 6);
    g.feature_between([](int, int j) { return j < 3; });  // the 8 edges of grid line j = 3
    Qrg_options o;
    o.chord_direction = dir;
    Bimonotone_layout L = g.qrg(o);
    require_bimonotone(g.m, L);
    BOOST_REQUIRE(L.num_patches() == 2u);
    for (const auto& p : L.patches) {
      BOOST_TEST(p.a == 8);
      BOOST_TEST(p.b == 3);
    }
    BOOST_TEST(L.face_patch[g.face(0, 0)] == 0);
    BOOST_TEST(L.face_patch[g.face(7, 2)] == 0);
    BOOST_TEST(L.face_patch[g.face(0, 3)] == 1);

    Qrg_grid h(8, 6);
    h.feature_between([](int i, int) { return i < 5; });  // grid line i = 5
    Bimonotone_layout M = h.qrg(o);
    require_bimonotone(h.m, M);
    BOOST_REQUIRE(M.num_patches() == 2u);
    BOOST_TEST(M.patches[0].a == 5);
    BOOST_TEST(M.patches[1].a == 3);
    BOOST_TEST(M.patches[0].b == 6);
  }
}

BOOST_AUTO_TEST_CASE(diagonal_staircase_gives_two_bimonotone_partitions) {
  // Feature curve: the staircase between the cells i > j and i <= j of an 8 x 8 patch.
  const int n = 8;
  Qrg_grid g(n, n);
  g.feature_between([](int i, int j) { return i > j; });
  std::set<index_t> lower, upper;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) (i > j ? lower : upper).insert(g.face(i, j));
  // With ζ ≤ 1, poly-chords may grow by one face per column from one face on: the two
  // triangles. (Face-count ζ: from 1 face to 2, ζ = 1.)
  Qrg_options o;
  o.shape = 1.0;
  Bimonotone_layout L = g.qrg(o);
  require_bimonotone(g.m, L);
  BOOST_REQUIRE(L.num_patches() == 2u);
  BOOST_TEST((face_set(L.patches[0]) == upper));  // holds face 0
  BOOST_TEST((face_set(L.patches[1]) == lower));
  // The default P_β = 0.2 keeps shapes quad-like: more partitions, all bi-monotone, none
  // crossing the curve.
  Bimonotone_layout D = g.qrg();
  require_bimonotone(g.m, D);
  BOOST_TEST(D.num_patches() > 2u);
  BOOST_TEST_MESSAGE("diagonal staircase 8x8: " << L.num_patches() << " partitions at P_beta = 1, "
                                                << D.num_patches() << " at P_beta = 0.2");
}

BOOST_AUTO_TEST_CASE(partition_count_non_increasing_in_shape) {
  // A curved feature: a quarter circle of radius 11 around the corner of a 16 x 16 patch.
  Qrg_grid g(16, 16);
  g.feature_between([](int i, int j) { return (i + 0.5) * (i + 0.5) + (j + 0.5) * (j + 0.5) < 121.0; });
  std::vector<std::size_t> counts;
  for (double shape : {0.0, 0.2, 0.4, 0.6}) {
    Qrg_options o;
    o.shape = shape;
    Bimonotone_layout L = g.qrg(o);
    require_bimonotone(g.m, L);
    counts.push_back(L.num_patches());
  }
  BOOST_TEST_MESSAGE("quarter circle in 16x16, P_beta 0, 0.2, 0.4, 0.6: " << counts[0] << ", " << counts[1] << ", "
                                                                         << counts[2] << ", " << counts[3]);
  for (std::size_t k = 1; k < counts.size(); ++k) BOOST_TEST(counts[k] <= counts[k - 1]);
  BOOST_TEST(counts.back() < counts.front());
  BOOST_TEST(counts.back() >= 2u);  // the curve always separates
}

BOOST_AUTO_TEST_CASE(widened_bounds_hold_narrowed_bounds_break) {
  // Chords along i. Row j = 0 is the first poly-chord [0, 5]; feature edges below cells
  // (0, 1) and (1, 1) cut row 1 to [2, 5]; Algorithm 1's narrowed LB = 2 lets row 2
  // extend back to [0, 5], so column i = 0 holds rows 0 and 2 but not 1.
  Qrg_grid g(6, 3);
  g.feature[g.edge_between(g.face(0, 0), g.face(0, 1))] = 1;
  g.feature[g.edge_between(g.face(1, 0), g.face(1, 1))] = 1;
  Qrg_options o;
  o.shape = 0.5;
  o.chord_direction = Qrg_chord_direction::along_i;
  Bimonotone_layout W = g.qrg(o);
  require_bimonotone(g.m, W);
  BOOST_REQUIRE(W.num_patches() == 2u);
  BOOST_TEST(W.patches[0].faces.size() == 14u);  // row 0 and [2, 5] x {1, 2}
  o.bounds = Qrg_bounds::narrow;
  Bimonotone_layout N = g.qrg(o);
  BOOST_TEST(!N.checks.bimonotone);
  BOOST_TEST((check_bimonotone_region(g.m, N.patches[0].faces) == Bimonotone_region_defect::column_not_one_segment));
}

BOOST_AUTO_TEST_CASE(random_features_always_bimonotone_with_widened_bounds) {
  // Seeded random feature edges: every region of the default reading passes the check;
  // the narrowed reading fails on some of them (reported).
  std::mt19937 rng(7);
  int narrow_failures = 0, cases = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Qrg_grid g(9 + trial % 5, 7 + trial % 3);
    for (auto& f : g.feature) f = (rng() % 100) < 15 ? 1 : 0;
    for (double shape : {0.0, 0.3, 1.0, 10.0})
      for (auto seed_choice : {Qrg_seed_choice::smallest_face, Qrg_seed_choice::random}) {
        Qrg_options o;
        o.shape = shape;
        o.seed_choice = seed_choice;
        o.seed = static_cast<std::uint32_t>(trial + 1);
        BOOST_TEST_CONTEXT("trial " << trial << " shape " << shape) { require_bimonotone(g.m, g.qrg(o)); }
        o.bounds = Qrg_bounds::narrow;
        ++cases;
        if (!g.qrg(o).checks.bimonotone) ++narrow_failures;
      }
  }
  BOOST_TEST_MESSAGE("random features: narrowed LB/UB non-bi-monotone in " << narrow_failures << " of " << cases
                                                                          << " runs, widened in 0");
  BOOST_TEST(narrow_failures > 0);
}

BOOST_AUTO_TEST_CASE(regions_stay_inside_their_emg_patch) {
  Quad_mesh box = make_quad_mesh(make_subdivided_box(4));
  Motorcycle_graph mg = trace_motorcycle_graph(box, {}, Constant_speed{}, Crease_branching(40));
  Patch_layout emg = compute_patch_layout(box, mg);
  BOOST_REQUIRE(emg.checks.all());
  // A feature line across every patch: the edges between faces of the same patch whose
  // centres straddle the plane x + y + z = 0.3.
  const Quad_topology& t = box.topology;
  std::vector<std::uint8_t> feature(t.num_edges(), 0);
  auto side = [&](index_t f) {
    Vec3 c;
    for (int k = 0; k < 4; ++k) c += box.point(t.face_vertex(f, k)) * 0.25;
    return c.x + c.y + c.z < 0.3;
  };
  for (index_t e = 0; e < t.num_edges(); ++e) {
    const index_t h = t.edge_halfedge(e);
    if (side(t.face(h)) != side(t.face(t.twin(h)))) feature[e] = 1;
  }
  Qrg_options o;
  o.shape = 1.0;
  Bimonotone_layout L = grow_quadrivial_regions(box, emg, feature, o);
  require_bimonotone(box, L);
  BOOST_TEST(L.num_patches() > emg.num_patches());
  for (const auto& p : L.patches)
    for (index_t f : p.faces) BOOST_TEST(emg.face_patch[f] == emg.face_patch[p.faces.front()]);
}

BOOST_AUTO_TEST_CASE(deterministic) {
  Qrg_grid g(16, 16);
  g.feature_between([](int i, int j) { return (i - 3) * (i - 3) + (j - 12) * (j - 12) < 40; });
  for (auto seed_choice : {Qrg_seed_choice::smallest_face, Qrg_seed_choice::random}) {
    Qrg_options o;
    o.seed_choice = seed_choice;
    o.seed = 5;
    Bimonotone_layout a = g.qrg(o), b = g.qrg(o);
    require_bimonotone(g.m, a);
    BOOST_TEST((a.face_patch == b.face_patch));
    BOOST_REQUIRE(a.num_patches() == b.num_patches());
    BOOST_TEST((a.face_i == b.face_i));
    BOOST_TEST((a.face_j == b.face_j));
    for (std::size_t p = 0; p < a.num_patches(); ++p) BOOST_TEST((a.patches[p].faces == b.patches[p].faces));
  }
}

BOOST_AUTO_TEST_CASE(bad_arguments) {
  Qrg_grid g(4, 4);
  Qrg_options o;
  o.shape = -0.1;
  BOOST_CHECK_THROW(g.qrg(o), Invalid_parameter);
  o.shape = std::nan("");
  BOOST_CHECK_THROW(g.qrg(o), Invalid_parameter);
  BOOST_CHECK_THROW(grow_quadrivial_regions(g.m, g.emg, std::vector<std::uint8_t>(2, 0)), Invalid_parameter);
  Patch_layout wrong = g.emg;
  wrong.face_patch.pop_back();
  BOOST_CHECK_THROW(grow_quadrivial_regions(g.m, wrong, g.feature), Invalid_parameter);
  Patch_layout unstructured = g.emg;
  unstructured.patches[0].structured = false;
  BOOST_CHECK_THROW(grow_quadrivial_regions(g.m, unstructured, g.feature), Error);  // a bug of the caller
  try {
    grow_quadrivial_regions(g.m, unstructured, g.feature);
  } catch (const Invalid_input&) {
    BOOST_ERROR("an unstructured EMG layout is no fault of the mesh (internal error, not invalid input)");
  } catch (const Error&) {
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
