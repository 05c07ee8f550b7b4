// Feature detection of the bi-monotone pipeline: feature regions (thesis 3.4.1), feature
// curves (3.4.2) and the screening of the EMG partition boundaries (3.6.2).
#include "common/mesh_types.h"

#include <quadpart/bimonotone/detect_feature_curves.h>
#include <quadpart/bimonotone/detect_feature_regions.h>
#include <quadpart/bimonotone/screen_partition_boundaries.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/geometry/face_nonflatness.h>
#include <quadpart/geometry/face_normals.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <vector>

using namespace quadpart;
using namespace quadpart_test;

namespace {

// The mesh, its EMG layout (T_ψ = 40°, DESIGN.md) and the per-face/per-edge inputs.
struct Fixture {
  Quad_mesh m;
  Patch_layout emg;
  std::vector<Vec3> normals;
  std::vector<double> F, nd, theta;
  explicit Fixture(const Polygon_soup& soup) : m(make_quad_mesh(soup)) {
    emg = compute_patch_layout(m, trace_motorcycle_graph(m, {}, Constant_speed{}, Crease_branching(40)));
    normals = face_normals(m);
    F = face_nonflatness_in_patches(m, emg, normals);
    nd = edge_normal_differences(m, normals);
    theta = dihedral_angles(m.topology, normals);
  }
  Feature_detection detect(const Feature_detection_options& o = {}) const {
    return detect_features(m, emg, F, nd, theta, o);
  }
  index_t edge(index_t u, index_t v) const {
    const Quad_topology& t = m.topology;
    for (index_t h = 0; h < t.num_halfedges(); ++h)
      if (t.origin(h) == u && t.target(h) == v) return t.edge(h);
    return null_index;
  }
};

// An n x n open grid (vertex (i, j) at (i, j, z(i, j)), index i + j (n + 1)).
Polygon_soup displaced_grid(int n, const std::function<double(double, double)>& z) {
  Polygon_soup s = make_open_grid(n, n);
  for (Vec3& p : s.points) p.z = z(p.x, p.y);
  return s;
}
index_t gv(int n, int i, int j) { return static_cast<index_t>(i + j * (n + 1)); }

// Grid coordinates of the vertices of patch p.
std::map<index_t, std::pair<index_t, index_t>> grid_points(const Patch_layout& L, index_t p) {
  std::map<index_t, std::pair<index_t, index_t>> out;
  const Patch& patch = L.patches[p];
  for (index_t j = 0; j <= patch.b; ++j)
    for (index_t i = 0; i <= patch.a; ++i) out[patch.vertices[std::size_t(j) * (patch.a + 1) + i]] = {i, j};
  return out;
}

// Every curve: edges join its vertices in order, all in the closure of its patch, unit
// grid steps, bi-monotone (no reversal along i or j), both ends on the patch boundary or
// on an earlier curve; `edge_is_feature` is exactly the union of the curves' edges.
void check_curves(const Quad_mesh& m, const Patch_layout& L, const Feature_detection& d) {
  const Quad_topology& t = m.topology;
  std::vector<std::uint8_t> feature(t.num_edges(), 0);
  std::set<index_t> earlier;
  for (std::size_t c = 0; c < d.curves.size(); ++c) {
    const Bimonotone_feature_curve& C = d.curves[c];
    BOOST_TEST_CONTEXT("curve " << c) {
      BOOST_REQUIRE(C.patch >= 0 && C.patch < static_cast<index_t>(L.patches.size()));
      BOOST_REQUIRE_EQUAL(C.vertices.size(), C.edges.size() + 1);
      BOOST_TEST(!C.edges.empty());
      const auto gp = grid_points(L, C.patch);
      const Patch& P = L.patches[C.patch];
      int si = 0, sj = 0;
      for (std::size_t k = 0; k < C.edges.size(); ++k) {
        const index_t e = C.edges[k], u = C.vertices[k], v = C.vertices[k + 1];
        BOOST_TEST(((t.edge_vertex(e, 0) == u && t.edge_vertex(e, 1) == v) ||
                    (t.edge_vertex(e, 0) == v && t.edge_vertex(e, 1) == u)));
        BOOST_TEST(!L.edge_is_patch_boundary[e]);
        BOOST_TEST(!feature[e]);  // no edge on two curves, none twice on one
        feature[e] = 1;
        BOOST_REQUIRE(gp.count(u));
        BOOST_REQUIRE(gp.count(v));
        const index_t di = gp.at(v).first - gp.at(u).first, dj = gp.at(v).second - gp.at(u).second;
        BOOST_TEST(std::abs(di) + std::abs(dj) == 1);
        if (di) { BOOST_TEST(si != -di); si = di; }
        if (dj) { BOOST_TEST(sj != -dj); sj = dj; }
      }
      for (index_t end : {C.vertices.front(), C.vertices.back()}) {
        const auto ij = gp.at(end);
        const bool rim = ij.first == 0 || ij.second == 0 || ij.first == P.a || ij.second == P.b;
        BOOST_TEST((rim || earlier.count(end)), "end vertex " << end << " neither on the patch boundary nor on an earlier curve");
      }
      earlier.insert(C.vertices.begin(), C.vertices.end());
    }
  }
  BOOST_TEST(feature == d.edge_is_feature);
  for (index_t e = 0; e < t.num_edges(); ++e)
    if (d.edge_is_feature_neighbour[e]) BOOST_TEST(!d.edge_is_feature[e]);
}

// Regions: in their patch, sorted, one segment per row and per column (quasi-hull).
void check_regions(const Patch_layout& L, const Feature_detection& d, const Feature_detection_options& o) {
  for (std::size_t r = 0; r < d.regions.size(); ++r) {
    const Feature_region& R = d.regions[r];
    BOOST_TEST_CONTEXT("region " << r) {
      BOOST_TEST(std::is_sorted(R.faces.begin(), R.faces.end()));
      BOOST_TEST(R.length > o.feature_length);
      BOOST_TEST(R.length >= R.width);
      std::map<index_t, std::vector<index_t>> rows, cols;
      for (index_t f : R.faces) {
        BOOST_TEST(L.face_patch[f] == R.patch);
        rows[L.face_j[f]].push_back(L.face_i[f]);
        cols[L.face_i[f]].push_back(L.face_j[f]);
      }
      for (auto* lines : {&rows, &cols})
        for (auto& line : *lines) {
          std::sort(line.second.begin(), line.second.end());
          BOOST_TEST(line.second.back() - line.second.front() + 1 == static_cast<index_t>(line.second.size()));
        }
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(bimonotone)
BOOST_AUTO_TEST_SUITE(feature_detection)

BOOST_AUTO_TEST_CASE(edge_normal_differences_and_in_patch_nonflatness) {
  // A 45° crease along y = 5: ‖n_a − n_b‖ = 2 sin(22.5°) across it, 0 elsewhere.
  const int n = 12;
  Fixture fx(displaced_grid(n, [](double, double y) { return std::max(0.0, y - 5); }));
  for (int i = 0; i < n; ++i) {
    BOOST_TEST(std::abs(fx.nd[fx.edge(gv(n, i, 5), gv(n, i + 1, 5))] - 2 * std::sin(M_PI / 8)) < 1e-12);
    BOOST_TEST(fx.nd[fx.edge(gv(n, i, 4), gv(n, i + 1, 4))] == 0.0);
  }
  // One patch (no extraordinary vertex): in-patch F_i equals the mesh-wide one.
  BOOST_REQUIRE_EQUAL(fx.emg.num_patches(), 1u);
  BOOST_TEST(fx.F == face_nonflatness(fx.m.topology, fx.normals));
  BOOST_CHECK_THROW(edge_normal_differences(fx.m, std::vector<Vec3>(3)), Invalid_parameter);
  // On a box, N(q) ∩ Q stops at the cube edges (EMG sides): every face is flat inside its
  // patch, while the mesh-wide F_i sees the neighbouring side.
  Fixture box(make_subdivided_box(4));
  BOOST_REQUIRE_EQUAL(box.emg.num_patches(), 6u);
  const std::vector<double> wide = face_nonflatness(box.m.topology, box.normals);
  BOOST_TEST(*std::max_element(box.F.begin(), box.F.end()) == 0.0);
  BOOST_TEST(*std::max_element(wide.begin(), wide.end()) > 1.0);
}

BOOST_AUTO_TEST_CASE(straight_crease_gives_one_region_and_one_curve) {
  const int n = 12;
  Fixture fx(displaced_grid(n, [](double, double y) { return std::max(0.0, y - 5); }));
  const Feature_detection d = fx.detect();
  BOOST_REQUIRE_EQUAL(d.regions.size(), 1u);
  const Feature_region& R = d.regions[0];
  BOOST_TEST(R.patch == 0);
  // Rows 4 and 5 (the faces on both sides of the crease): F_i > T_Γ exactly there.
  std::vector<index_t> expected;
  for (index_t f = 4 * n; f < 6 * n; ++f) expected.push_back(f);
  BOOST_TEST(R.faces == expected, boost::test_tools::per_element());
  BOOST_TEST(R.length == 12u);
  BOOST_TEST(R.width == 2u);
  // The layout's grid of the single patch starts at face 0 with frame 0: i is x.
  BOOST_TEST(R.elongated_along_i);
  BOOST_REQUIRE_EQUAL(d.curves.size(), 1u);
  const Bimonotone_feature_curve& C = d.curves[0];
  std::vector<index_t> edges, vertices;
  for (int i = 0; i <= n; ++i) vertices.push_back(gv(n, i, 5));
  for (int i = 0; i < n; ++i) edges.push_back(fx.edge(gv(n, i, 5), gv(n, i + 1, 5)));
  BOOST_TEST(C.edges == edges, boost::test_tools::per_element());
  BOOST_TEST(C.vertices == vertices, boost::test_tools::per_element());
  BOOST_TEST(C.patch == 0);
  BOOST_TEST(C.run == 0u);
  // T_ρ = 2: the parallel edges on lines j = 3, 4, 6, 7 are feature neighbours.
  std::size_t tagged = 0;
  for (std::uint8_t x : d.edge_is_feature_neighbour) tagged += x;
  BOOST_TEST(tagged == 4u * n);
  for (int j : {3, 4, 6, 7})
    for (int i = 0; i < n; ++i) BOOST_TEST(d.edge_is_feature_neighbour[fx.edge(gv(n, i, j), gv(n, i + 1, j))]);
  BOOST_TEST(d.runs == 2u);  // the second run finds nothing
  check_curves(fx.m, fx.emg, d);
}

BOOST_AUTO_TEST_CASE(crease_along_j_is_elongated_along_j) {
  const int n = 12;
  Fixture fx(displaced_grid(n, [](double x, double) { return std::max(0.0, 7 - x); }));
  const Feature_detection d = fx.detect();
  BOOST_REQUIRE_EQUAL(d.regions.size(), 1u);
  BOOST_TEST(!d.regions[0].elongated_along_i);
  BOOST_TEST(d.regions[0].length == 12u);
  BOOST_TEST(d.regions[0].width == 2u);
  BOOST_REQUIRE_EQUAL(d.curves.size(), 1u);
  std::vector<index_t> edges;
  for (int j = 0; j < n; ++j) edges.push_back(fx.edge(gv(n, 7, j), gv(n, 7, j + 1)));
  BOOST_TEST(d.curves[0].edges == edges, boost::test_tools::per_element());
  check_curves(fx.m, fx.emg, d);
}

BOOST_AUTO_TEST_CASE(faces_without_a_non_flat_edge_along_the_elongation_are_discarded) {
  // Creases along y = 5 and x = 6: one cross-shaped non-flat region (rows 4-5 and columns
  // 5-6), 12 by 12, so elongated along i (tie). The faces of columns 5-6 outside rows 4-5
  // have non-flat edges only across i (j-edges): they are discarded (Fig. 3.5 (b), (c)),
  // and the feature region is the two rows along the crease y = 5.
  const int n = 12;
  Fixture fx(displaced_grid(n, [](double x, double y) { return std::max(0.0, y - 5) + std::max(0.0, x - 6); }));
  std::size_t nonflat = 0;
  for (double f : fx.F) nonflat += f > 0.2;
  BOOST_TEST(nonflat == 2u * 12 + 2 * 12 - 4);
  const Feature_detection d = fx.detect();
  BOOST_REQUIRE_EQUAL(d.regions.size(), 1u);
  std::vector<index_t> expected;
  for (index_t f = 4 * n; f < 6 * n; ++f) expected.push_back(f);
  BOOST_TEST(d.regions[0].faces == expected, boost::test_tools::per_element());
  BOOST_TEST(d.regions[0].elongated_along_i);
  BOOST_REQUIRE_EQUAL(d.curves.size(), 1u);
  for (index_t v : d.curves[0].vertices) BOOST_TEST(fx.m.point(v).y == 5.0);
  check_curves(fx.m, fx.emg, d);
}

BOOST_AUTO_TEST_CASE(diagonal_ridge_gives_one_bimonotone_curve_on_the_ridge) {
  // A ridge along x = y from corner to corner: the faces on the diagonal fold along their
  // own diagonal, so the ridge edges are the sides of the diagonal faces (a staircase).
  const int n = 12;
  Fixture fx(displaced_grid(n, [](double x, double y) { return -0.8 * std::abs(x - y); }));
  const Feature_detection d = fx.detect();
  BOOST_REQUIRE_EQUAL(d.regions.size(), 1u);
  // The band i − j ∈ {−1, 0, 1}: 12 + 11 + 11 faces, 12 columns and 12 rows (tie: along i).
  BOOST_TEST(d.regions[0].faces.size() == 34u);
  BOOST_TEST(d.regions[0].length == 12u);
  BOOST_TEST(d.regions[0].width == 12u);
  BOOST_REQUIRE_EQUAL(d.curves.size(), 1u);
  const Bimonotone_feature_curve& C = d.curves[0];
  check_curves(fx.m, fx.emg, d);
  const double flat = *std::min_element(fx.theta.begin(), fx.theta.end());
  BOOST_TEST(flat == 0.0);
  for (index_t e : C.edges) BOOST_TEST(fx.theta[e] > 45.0);  // the ridge: 48.5°
  // From the boundary at x = 0 to the boundary at x = 12 (the targets: 3.4.2), hugging
  // the diagonal: it leaves (0, 1) and reaches (12, 11), one ridge edge per unit of x and y.
  BOOST_TEST(C.edges.size() == 22u);
  BOOST_TEST(fx.m.point(C.vertices.front()).x == 0.0);
  BOOST_TEST(fx.m.point(C.vertices.back()).x == 12.0);
  for (index_t v : C.vertices) BOOST_TEST(std::abs(fx.m.point(v).x - fx.m.point(v).y) <= 1.0);
}

BOOST_AUTO_TEST_CASE(parallel_creases_and_feature_neighbours) {
  // Two 45° creases at y = 5 and y = 6, one edge apart.
  const int n = 12;
  Fixture fx(displaced_grid(n, [](double, double y) { return std::min(1.0, std::max(0.0, y - 5)); }));
  Feature_detection_options o;
  o.feature_neighbours = 2;
  const Feature_detection two = fx.detect(o);
  BOOST_REQUIRE_EQUAL(two.regions.size(), 1u);
  BOOST_TEST(two.regions[0].width == 3u);
  BOOST_REQUIRE_EQUAL(two.curves.size(), 1u);  // the other crease is within T_ρ
  check_curves(fx.m, fx.emg, two);
  o.feature_neighbours = 0;
  const Feature_detection zero = fx.detect(o);
  BOOST_REQUIRE_EQUAL(zero.curves.size(), 2u);
  check_curves(fx.m, fx.emg, zero);
  // Repeated runs (Fig. 3.6 (b)): the second curve comes from the same region, run 2.
  BOOST_TEST(zero.curves[0].region == 0);
  BOOST_TEST(zero.curves[1].region == 0);
  BOOST_TEST(zero.curves[0].run == 0u);
  BOOST_TEST(zero.curves[1].run == 1u);
  BOOST_TEST(zero.runs == 3u);
  std::set<double> ys;
  for (const Bimonotone_feature_curve& c : zero.curves) {
    BOOST_TEST(c.edges.size() == 12u);
    for (index_t v : c.vertices) ys.insert(fx.m.point(v).y);
  }
  BOOST_TEST((ys == std::set<double>{5.0, 6.0}));
}

BOOST_AUTO_TEST_CASE(short_or_absent_features_give_nothing) {
  const int n = 12;
  // The 12-face crease is a feature region only when its length exceeds T_φ.
  Fixture crease(displaced_grid(n, [](double, double y) { return std::max(0.0, y - 5); }));
  Feature_detection_options o;
  o.feature_length = 11;
  BOOST_TEST(crease.detect(o).regions.size() == 1u);
  o.feature_length = 12;
  const Feature_detection none = crease.detect(o);
  BOOST_TEST(none.regions.empty());
  BOOST_TEST(none.curves.empty());
  // A short ridge (two raised vertices): non-flat faces, but no feature region.
  Fixture bump(displaced_grid(n, [](double x, double y) { return (y == 6 && (x == 5 || x == 6)) ? 0.7 : 0.0; }));
  BOOST_TEST(*std::max_element(bump.F.begin(), bump.F.end()) > 0.2);
  const Feature_detection b = bump.detect();
  BOOST_TEST(b.regions.empty());
  BOOST_TEST(b.curves.empty());
  // A flat mesh: nothing at all.
  Fixture flat(displaced_grid(n, [](double, double) { return 0.0; }));
  const Feature_detection f = flat.detect();
  BOOST_TEST(f.regions.empty());
  BOOST_TEST(f.curves.empty());
  BOOST_TEST(std::count(f.edge_is_feature.begin(), f.edge_is_feature.end(), 1) == 0);
  BOOST_TEST(std::count(f.edge_is_feature_neighbour.begin(), f.edge_is_feature_neighbour.end(), 1) == 0);
  const std::vector<std::uint8_t> s = screen_partition_boundaries(flat.m, flat.emg, flat.nd, 0.2);
  BOOST_TEST(std::count(s.begin(), s.end(), 1) == 0);
}

BOOST_AUTO_TEST_CASE(bimonotone_quasi_hull_fills_holes) {
  // A 5 x 5 ring around a 3 x 3 hole becomes the full square.
  const index_t a = 7, b = 6;
  std::vector<std::uint8_t> ring(a * b, 0);
  for (index_t j = 0; j < 5; ++j)
    for (index_t i = 1; i < 6; ++i) ring[j * a + i] = (i == 1 || i == 5 || j == 0 || j == 4);
  internal::bimonotone_quasi_hull(ring, a, b);
  for (index_t j = 0; j < b; ++j)
    for (index_t i = 0; i < a; ++i) BOOST_TEST(ring[j * a + i] == (j < 5 && i >= 1 && i <= 5 ? 1 : 0));
  // A U (open at the top) is filled between its arms, not above them.
  std::vector<std::uint8_t> u(a * b, 0);
  for (index_t j = 0; j < 4; ++j) u[j * a + 0] = u[j * a + 4] = 1;
  for (index_t i = 0; i <= 4; ++i) u[i] = 1;
  internal::bimonotone_quasi_hull(u, a, b);
  for (index_t j = 0; j < b; ++j)
    for (index_t i = 0; i < a; ++i) BOOST_TEST(u[j * a + i] == (j < 4 && i <= 4 ? 1 : 0));
  // A staircase (8-connected, already one segment per row and column) is left alone;
  // a Z needs both row and column passes until the fixpoint.
  std::vector<std::uint8_t> stair(a * b, 0), before;
  for (index_t k = 0; k < 5; ++k) stair[k * a + k] = 1;
  before = stair;
  internal::bimonotone_quasi_hull(stair, a, b);
  BOOST_TEST(stair == before);
  std::vector<std::uint8_t> z(a * b, 0);
  z[0 * a + 0] = z[0 * a + 1] = z[0 * a + 2] = 1;  // bottom bar
  z[1 * a + 1] = 1;
  z[2 * a + 0] = z[2 * a + 2] = 1;                  // two feet above: row 2 gap, then column 1 gap
  internal::bimonotone_quasi_hull(z, a, b);
  BOOST_TEST(z[2 * a + 1] == 1);
  BOOST_TEST(z[1 * a + 0] == 1);  // column 0: rows 0 and 2
  BOOST_TEST(z[1 * a + 2] == 1);
  BOOST_TEST(std::count(z.begin(), z.end(), 1) == 9);
}

BOOST_AUTO_TEST_CASE(v_shaped_crease_hull_and_monotonicity) {
  // A crease along the V y = 2 + |x - 6| (two 45° staircases): each row above the V's
  // tip meets the region twice, so the bi-monotone quasi-hull (Fig. 3.5 (e)) fills the
  // flat faces between the arms: 66 faces, 12 along i, 8 along j.
  const int n = 12;
  Fixture fx(displaced_grid(n, [](double x, double y) { return std::max(0.0, 2 + std::abs(x - 6) - y); }));
  const Feature_detection d = fx.detect();
  check_regions(fx.emg, d, Feature_detection_options{});
  check_curves(fx.m, fx.emg, d);
  BOOST_REQUIRE_EQUAL(d.regions.size(), 1u);
  BOOST_TEST(d.regions[0].faces.size() == 66u);
  BOOST_TEST(d.regions[0].length == 12u);
  BOOST_TEST(d.regions[0].width == 8u);
  const index_t inside = 6 * n + 6;  // cell (6, 6), between the arms
  BOOST_TEST(fx.F[inside] == 0.0);
  BOOST_TEST(std::binary_search(d.regions[0].faces.begin(), d.regions[0].faces.end(), inside));
  // The V is not monotone in j: by default no curve is kept (its partitions could not be
  // bi-monotone); `Curve_monotonicity::keep` (the thesis' cost alone) keeps one that
  // goes down one arm and up again.
  BOOST_TEST(d.curves.empty());
  Feature_detection_options keep;
  keep.non_bimonotone_curves = Curve_monotonicity::keep;
  const Feature_detection k = fx.detect(keep);
  BOOST_REQUIRE_EQUAL(k.curves.size(), 1u);
  std::set<int> j_steps;
  const Bimonotone_feature_curve& c = k.curves[0];
  for (std::size_t q = 1; q < c.vertices.size(); ++q) {
    const double dy = fx.m.point(c.vertices[q]).y - fx.m.point(c.vertices[q - 1]).y;
    if (dy != 0) j_steps.insert(dy > 0 ? 1 : -1);
  }
  BOOST_TEST(j_steps.size() == 2u);
}

BOOST_AUTO_TEST_CASE(longest_run_extent) {
  // Counted as the largest number of faces in one row or column, the diagonal band is 3
  // faces long in both directions (no feature region), the straight crease still 12 by 2.
  const int n = 12;
  Feature_detection_options o;
  o.extent = Feature_extent::longest_run;
  Fixture diagonal(displaced_grid(n, [](double x, double y) { return -0.8 * std::abs(x - y); }));
  BOOST_TEST(diagonal.detect(o).regions.empty());
  Fixture crease(displaced_grid(n, [](double, double y) { return std::max(0.0, y - 5); }));
  const Feature_detection d = crease.detect(o);
  BOOST_REQUIRE_EQUAL(d.regions.size(), 1u);
  BOOST_TEST(d.regions[0].length == 12u);
  BOOST_TEST(d.regions[0].width == 2u);
}

BOOST_AUTO_TEST_CASE(screening_marks_creased_sides_only) {
  // The EMG of a box: the 12 cube edges, each one side of 4 edges (the corners are
  // extraordinary, the meeting points of head-on particles pass straight through).
  Fixture box(make_subdivided_box(4));
  const std::vector<std::vector<index_t>> sides = partition_boundary_sides(box.m, box.emg);
  BOOST_REQUIRE_EQUAL(sides.size(), 12u);
  for (const auto& s : sides) BOOST_TEST(s.size() == 4u);
  std::vector<std::uint8_t> marked = screen_partition_boundaries(box.m, box.emg, box.nd, 0.2);
  for (index_t e = 0; e < box.m.topology.num_edges(); ++e) BOOST_TEST(marked[e] == box.emg.edge_is_patch_boundary[e]);
  // More than half: 3 of 4 non-flat edges mark the side, 2 of 4 do not.
  std::vector<double> nd(box.nd.size(), 0.0);
  for (int k = 0; k < 3; ++k) nd[sides[0][k]] = 1.0;
  for (int k = 0; k < 2; ++k) nd[sides[1][k]] = 1.0;
  marked = screen_partition_boundaries(box.m, box.emg, nd, 0.2);
  std::size_t count = 0;
  for (std::uint8_t x : marked) count += x;
  BOOST_TEST(count == 4u);
  for (index_t e : sides[0]) BOOST_TEST(marked[e] == 1);
  // An L-shaped voxel solid: its concave corners send EMG tracks across flat faces. Sides
  // whose edges are all creased are marked, sides whose edges are all flat are not.
  Fixture l(make_l_shape());
  marked = screen_partition_boundaries(l.m, l.emg, l.nd, 0.2);
  std::size_t creased = 0, flat = 0;
  for (const auto& s : partition_boundary_sides(l.m, l.emg)) {
    std::size_t nonflat = 0;
    for (index_t e : s) nonflat += l.nd[e] > 0.2;
    for (index_t e : s) BOOST_TEST(marked[e] == (2 * nonflat > s.size() ? 1 : 0));
    if (nonflat == s.size()) { ++creased; for (index_t e : s) BOOST_TEST(marked[e] == 1); }
    if (nonflat == 0) { ++flat; for (index_t e : s) BOOST_TEST(marked[e] == 0); }
  }
  BOOST_TEST(creased > 0u);
  BOOST_TEST(flat > 0u);
  BOOST_CHECK_THROW(screen_partition_boundaries(l.m, l.emg, std::vector<double>(2), 0.2), Invalid_parameter);
  BOOST_CHECK_THROW(screen_partition_boundaries(l.m, l.emg, l.nd, -1), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_refused) {
  Fixture fx(displaced_grid(6, [](double, double y) { return std::max(0.0, y - 3); }));
  BOOST_CHECK_THROW(detect_features(fx.m, fx.emg, std::vector<double>(3), fx.nd, fx.theta), Invalid_parameter);
  BOOST_CHECK_THROW(detect_features(fx.m, fx.emg, fx.F, fx.nd, std::vector<double>(3)), Invalid_parameter);
  Feature_detection_options o;
  o.nonflatness = std::nan("");
  BOOST_CHECK_THROW(detect_features(fx.m, fx.emg, fx.F, fx.nd, fx.theta, o), Invalid_parameter);
  Feature_region bad;
  bad.patch = 7;
  BOOST_CHECK_THROW(detect_feature_curves(fx.m, fx.emg, {bad}, fx.nd, fx.theta), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(every_real_mesh) {
  for (const Real_mesh& rm : real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Fixture fx(read_real_mesh(rm.file));
      BOOST_REQUIRE(fx.emg.checks.structured_disks);
      const Feature_detection d = fx.detect();
      check_regions(fx.emg, d, Feature_detection_options{});
      check_curves(fx.m, fx.emg, d);
      const Feature_detection again = fx.detect();
      BOOST_TEST(again.curves.size() == d.curves.size());
      for (std::size_t c = 0; c < std::min(d.curves.size(), again.curves.size()); ++c)
        BOOST_TEST(again.curves[c].edges == d.curves[c].edges);
      BOOST_TEST(again.edge_is_feature == d.edge_is_feature);
      BOOST_TEST(again.edge_is_feature_neighbour == d.edge_is_feature_neighbour);
      const std::vector<std::uint8_t> s = screen_partition_boundaries(fx.m, fx.emg, fx.nd, 0.2);
      std::size_t screened = 0;
      for (std::uint8_t x : s) screened += x;
      BOOST_TEST_MESSAGE(rm.file << ": " << fx.emg.num_patches() << " EMG patches, " << d.regions.size()
                                  << " feature regions, " << d.curves.size() << " feature curves in " << d.runs
                                  << " runs, " << screened << " screened EMG edges");
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
