// The shape control P_β in PCI (thesis 3.6.3 "Shape control: as with the QRG process";
// 3.7: smaller P_β gives more quad-like partitions "but their number increases"): the
// planar merge (3.6.1) and the absorption of whole neighbours after the growing merge
// only unions whose successive rows (or columns) satisfy ζ ≤ P_β, so a larger P_β gives
// fewer partitions; a remnant left beside a processed partition is absorbed; on the real
// CAD meshes the count does not rise with P_β.
#include <quadpart/bimonotone/improve_partition_configuration.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>

#include "common/mesh_types.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

// make_open_grid(nu, nv), optionally bent (nothing planar); face (i, j) is face i + j nu.
struct Shape_grid {
  int nu, nv;
  Quad_mesh m;
  std::vector<Vec3> n;
  std::vector<double> F;
  std::vector<std::uint8_t> feature;
  Shape_grid(int nu_, int nv_, bool bent) : nu(nu_), nv(nv_), m(make_quad_mesh(soup(nu_, nv_, bent))) {
    Bimonotone_region_traits tr;
    n = tr.face_normals(m);
    F = tr.face_nonflatness(m, n);
    feature.assign(m.topology.num_edges(), 0);
  }
  static Polygon_soup soup(int nu, int nv, bool bent) {
    Polygon_soup s = make_open_grid(nu, nv);
    if (bent)
      for (Vec3& p : s.points) p.z = 0.2 * p.x * p.x + 0.1 * p.y * p.y;
    return s;
  }
  index_t face(int i, int j) const { return static_cast<index_t>(i + j * nu); }
  // Feature edges between cells of different `side`.
  void feature_between(const std::function<int(int, int)>& side) {
    const Quad_topology& t = m.topology;
    for (index_t e = 0; e < t.num_edges(); ++e) {
      if (t.is_boundary_edge(e)) continue;
      const index_t h = t.edge_halfedge(e);
      const index_t f = t.face(h), g = t.face(t.twin(h));
      if (side(f % nu, f / nu) != side(g % nu, g / nu)) feature[e] = 1;
    }
  }
  Bimonotone_layout layout(const std::function<index_t(int, int)>& label) const {
    std::vector<index_t> l(m.topology.num_faces());
    for (index_t f = 0; f < m.topology.num_faces(); ++f) l[f] = label(f % nu, f / nu);
    return make_bimonotone_layout(m, l, feature);
  }
  Bimonotone_layout pci(const Bimonotone_layout& in, const Partition_configuration_options& o) const {
    return improve_partition_configuration(m, in, F, n, o);
  }
};

void check_valid(const Shape_grid& g, const Bimonotone_layout& out) {
  BOOST_TEST(out.checks.all());
  for (const Bimonotone_partition& p : out.patches) BOOST_TEST(is_bimonotone_region(g.m, p.faces));
}

// Whether partition `a` and `b` of `L` could be one partition under the shape control
// with P_β = `shape`: no feature edge between them, the union bi-monotone, its rows or its
// columns with successive lengths ζ ≤ P_β (default traits), recomputed from the layout.
bool admissible_union(const Shape_grid& g, const Bimonotone_layout& L, index_t a, index_t b, double shape) {
  const Quad_topology& t = g.m.topology;
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (t.is_boundary_edge(e) || !L.edge_is_feature[e]) continue;
    const index_t h = t.edge_halfedge(e);
    const index_t p = L.face_patch[t.face(h)], q = L.face_patch[t.face(t.twin(h))];
    if ((p == a && q == b) || (p == b && q == a)) return false;
  }
  std::vector<index_t> u = L.patches[a].faces;
  u.insert(u.end(), L.patches[b].faces.begin(), L.patches[b].faces.end());
  Bimonotone_region_checker ck(t);
  if (ck.check(u) != Bimonotone_region_defect::none) return false;
  std::vector<int> rows(std::size_t(ck.height()), 0), cols(std::size_t(ck.width()), 0);
  for (index_t f : u) {
    ++rows[std::size_t(ck.face_j(f))];
    ++cols[std::size_t(ck.face_i(f))];
  }
  const Bimonotone_region_traits tr;
  auto ok = [&](const std::vector<int>& len) {
    for (std::size_t k = 1; k < len.size(); ++k) {
      const int p = len[k - 1], q = len[k];
      if (!(tr.shape_value(0, p - 1, 0, q - 1) <= shape) && !(tr.shape_value(0, q - 1, 0, p - 1) <= shape)) return false;
    }
    return true;
  };
  return ok(rows) || ok(cols);
}

// A staircase of three partitions, 8×2, 6×2 and 4×2 faces (rows j = 0-1, 2-3, 4-5, all
// from i = 0), fenced off by feature edges from the rest D of an 8×6 grid. ζ between the
// row lengths 8 and 6 is 2/8 = 0.25, between 6 and 4 is 2/6 ≈ 0.33 (default traits: ζ =
// |(d−c)−(b−a)|/(b−a+1)); every other reading is larger.
struct Shape_staircase : Shape_grid {
  explicit Shape_staircase(bool bent) : Shape_grid(8, 6, bent) {
    feature_between([](int i, int j) { return label(i, j) == 3; });
  }
  static index_t label(int i, int j) {
    const int width = j < 2 ? 8 : j < 4 ? 6 : 4;
    return i < width ? j / 2 : 3;
  }
  Bimonotone_layout input() const { return layout(label); }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(bimonotone)
BOOST_AUTO_TEST_SUITE(pci_shape)

// The staircase: with P_β < 0.25 the three steps stay apart (4 partitions with D), from
// 0.25 the two lower steps join (3), from 1/3 all three (2). On a flat grid the planar
// merge (3.6.1) does it, on a bent one the growing and the absorption (3.6.3): the same
// counts. Without the shape control on the planar merge (the earlier reading), the flat
// staircase is 2 partitions whatever P_β: P_β then plays no part.
BOOST_AUTO_TEST_CASE(larger_shape_gives_fewer_partitions) {
  const std::vector<std::pair<double, std::size_t>> expected = {{0.0, 4}, {0.2, 4}, {0.25, 3}, {0.3, 3}, {0.34, 2}, {1.0, 2}};
  for (bool bent : {false, true}) {
    const Shape_staircase g(bent);
    const Bimonotone_layout in = g.input();
    BOOST_REQUIRE(in.checks.all());
    BOOST_REQUIRE_EQUAL(in.num_patches(), 4u);
    for (const auto& e : expected) {
      Partition_configuration_options o;
      o.shape = e.first;
      const Bimonotone_layout out = g.pci(in, o);
      BOOST_TEST_CONTEXT((bent ? "bent" : "flat") << " P_beta " << e.first) {
        check_valid(g, out);
        BOOST_TEST(out.num_patches() == e.second);
        // D never changes: it is fenced by feature edges.
        const index_t d = out.face_patch[g.face(7, 5)];
        BOOST_TEST(out.patches[d].faces.size() == 12u);
        // The lower steps are together exactly from ζ = 0.25 on.
        BOOST_TEST((out.face_patch[g.face(0, 0)] == out.face_patch[g.face(0, 2)]) == (e.first >= 0.25));
        BOOST_TEST((out.face_patch[g.face(0, 2)] == out.face_patch[g.face(0, 4)]) == (e.first >= 0.34));
      }
      if (!bent) {
        o.planar_merge_shape = Pci_merge_shape::bimonotone_only;
        BOOST_TEST(g.pci(in, o).num_patches() == 2u, "flat, shape control off, P_beta " << e.first);
      }
    }
  }
}

// A remnant beside a processed partition: a bent 4×5 grid, the 4×4 block below, the top
// row split into face (0, 4) and faces (1-3, 4) by one feature edge. The block cannot
// grow into the top row at P_β = 0.2 (its pieces, 1 and 3 faces long, have ζ > 0.2 against
// its 4-face side), so growing (3.6.3 alone, `Pci_absorption::off`) leaves the 1×1
// remnant frozen beside it. Block and remnant make columns 5, 4, 4, 4 (ζ = 1/5): absorbed
// at P_β = 0.2, not at P_β = 0 (ζ > 0). The three faces (1-3, 4) stay apart (rows 4, 3:
// ζ = 1/4 > 0.2). At P_β = 0.25 the growing itself takes them.
BOOST_AUTO_TEST_CASE(frozen_remnant_is_absorbed) {
  Shape_grid g(4, 5, true);
  const Quad_topology& t = g.m.topology;
  for (int k = 0; k < 4; ++k) {  // the one feature edge (0, 4)|(1, 4)
    const index_t h = 4 * g.face(0, 4) + k;
    if (!t.is_boundary_halfedge(t.twin(h)) && t.face(t.twin(h)) == g.face(1, 4)) g.feature[t.edge(h)] = 1;
  }
  const Bimonotone_layout in = g.layout([](int i, int j) { return j < 4 ? 0 : i == 0 ? 1 : 2; });
  BOOST_REQUIRE(in.checks.all());
  BOOST_REQUIRE_EQUAL(in.num_patches(), 3u);
  const index_t remnant = g.face(0, 4), block = g.face(0, 0), top = g.face(1, 4);
  for (double shape : {0.0, 0.2}) {
    Partition_configuration_options o;
    o.shape = shape;
    o.absorption = Pci_absorption::off;
    const Bimonotone_layout off = g.pci(in, o);
    o.absorption = Pci_absorption::whole_neighbours;
    const Bimonotone_layout on = g.pci(in, o);
    BOOST_TEST_CONTEXT("P_beta " << shape) {
      check_valid(g, off);
      check_valid(g, on);
      BOOST_TEST(off.num_patches() == 3u);
      BOOST_TEST(off.patches[off.face_patch[remnant]].faces.size() == 1u);
      BOOST_TEST(admissible_union(g, off, off.face_patch[remnant], off.face_patch[block], shape) ==
                 (shape >= 0.2));
      BOOST_TEST(on.num_patches() == (shape >= 0.2 ? 2u : 3u));
      BOOST_TEST((on.face_patch[remnant] == on.face_patch[block]) == (shape >= 0.2));
      BOOST_TEST(on.face_patch[top] != on.face_patch[block]);
      BOOST_TEST(on.patches[on.face_patch[top]].faces.size() == 3u);
    }
  }
  Partition_configuration_options o;
  o.shape = 0.25;
  o.absorption = Pci_absorption::off;
  const Bimonotone_layout grown = g.pci(in, o);
  check_valid(g, grown);
  BOOST_TEST(grown.num_patches() == 2u);
  BOOST_TEST(grown.face_patch[top] == grown.face_patch[block]);
}

// After PCI with absorption no two neighbours remain that would make one admissible
// partition (recomputed from the layout), on a bent 9×7 grid with seeded random feature
// edges, every face its own partition as input; with absorption off some such pair
// remains on these inputs (so the check can fail).
BOOST_AUTO_TEST_CASE(no_admissible_pair_remains) {
  std::size_t left_without = 0;
  std::mt19937 rng(11);
  for (int round = 0; round < 4; ++round) {
    Shape_grid g(9, 7, true);
    for (auto& e : g.feature) e = rng() % 100 < 8;
    // QRG-like input: every face its own partition, then the growing of 3.6.3.
    const Bimonotone_layout in = g.layout([&](int i, int j) { return index_t(i + j * 9); });
    BOOST_REQUIRE(in.checks.all());
    for (double shape : {0.0, 0.2, 0.6}) {
      Partition_configuration_options o;
      o.shape = shape;
      const Bimonotone_layout on = g.pci(in, o);
      o.absorption = Pci_absorption::off;
      const Bimonotone_layout off = g.pci(in, o);
      BOOST_TEST_CONTEXT("round " << round << " P_beta " << shape) {
        check_valid(g, on);
        check_valid(g, off);
        BOOST_TEST(on.num_patches() <= off.num_patches());
        for (index_t a = 0; a < index_t(on.num_patches()); ++a)
          for (index_t b = a + 1; b < index_t(on.num_patches()); ++b)
            BOOST_TEST(!admissible_union(g, on, a, b, shape), "partitions " << a << " and " << b);
        for (index_t a = 0; a < index_t(off.num_patches()); ++a)
          for (index_t b = a + 1; b < index_t(off.num_patches()); ++b) left_without += admissible_union(g, off, a, b, shape);
      }
    }
  }
  BOOST_TEST(left_without > 0u);
}

// fandisk_pmp, fandisk_qex, drillhole through the whole pipeline: the number of partitions
// does not rise over P_β = 0, 0.2, 0.4, 0.6 and is lower at 0.6 than at 0 (thesis 3.7,
// Fig. 3.10, 3.12, 3.13); every result passes the checks. Skipped without the data folder.
BOOST_AUTO_TEST_CASE(real_meshes_fall_with_shape) {
  for (const char* file : {"fandisk_pmp.off", "fandisk_qex.obj", "drillhole.off"}) {
    if (!std::ifstream(quadpart_test::data_dir() + "/" + file)) {
      BOOST_TEST_MESSAGE("skipped: " << file << " not found in " << quadpart_test::data_dir());
      continue;
    }
    BOOST_TEST_CONTEXT(file) {
      const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(file));
      std::vector<std::size_t> count;
      for (double shape : {0.0, 0.2, 0.4, 0.6}) {
        Bimonotone_partition_options o;
        o.qrg.shape = shape, o.improvement.shape = shape;
        const Bimonotone_partitioning r = partition_bimonotone(m, o);
        BOOST_TEST(r.layout.checks.all(), "P_beta " << shape);
        count.push_back(r.layout.num_patches());
      }
      for (std::size_t k = 1; k < count.size(); ++k) BOOST_TEST(count[k] <= count[k - 1], "step " << k);
      BOOST_TEST(count.back() < count.front());
      BOOST_TEST_MESSAGE(file << ": " << count[0] << " / " << count[1] << " / " << count[2] << " / " << count[3]
                              << " partitions at P_beta 0 / 0.2 / 0.4 / 0.6");
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
