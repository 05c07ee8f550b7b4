// The bi-monotone check and the layout builder (thesis 3.1 "bi-monotone", 3.6.3 "Mesh
// regularity"): hand-made face sets on open grids and on generated voxel/box meshes.
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/layout/layout_graph.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <boost/test/unit_test.hpp>

#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace quadpart;

namespace {

// Face (i, j) of make_open_grid(nu, nv) is face i + j nu; its grid frame is the mesh's.
struct Grid {
  int nu, nv;
  Quad_mesh m;
  Grid(int nu_, int nv_) : nu(nu_), nv(nv_), m(make_quad_mesh(make_open_grid(nu_, nv_))) {}
  index_t face(int i, int j) const { return static_cast<index_t>(i + j * nu); }
  std::vector<index_t> cells(const std::vector<std::pair<int, int>>& ij) const {
    std::vector<index_t> f;
    for (auto c : ij) f.push_back(face(c.first, c.second));
    return f;
  }
  // The edge between two grid-adjacent faces.
  index_t edge_between(index_t f, index_t g) const {
    for (int k = 0; k < 4; ++k)
      if (m.topology.face(m.topology.twin(4 * f + k)) == g) return m.topology.edge(4 * f + k);
    return null_index;
  }
};

std::vector<std::pair<int, int>> rect(int i0, int i1, int j0, int j1) {
  std::vector<std::pair<int, int>> c;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) c.emplace_back(i, j);
  return c;
}

std::vector<std::pair<int, int>> join(std::vector<std::pair<int, int>> a, const std::vector<std::pair<int, int>>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The faces around v, counter-clockwise.
std::vector<index_t> faces_around(const Quad_topology& t, index_t v) {
  std::vector<index_t> f;
  const index_t start = t.vertex_halfedge(v);
  index_t o = start;
  do {
    if (t.face(o) != null_index) f.push_back(t.face(o));
    o = t.rotate_ccw(o);
  } while (o != start);
  return f;
}

// Independent check of a layout's grid: cells in range, distinct, neighbours across
// non-boundary edges one step apart, faces sorted by (j, i), rows and columns one segment.
void check_partition_grids(const Quad_mesh& m, const Bimonotone_layout& L) {
  const Quad_topology& t = m.topology;
  std::size_t total = 0;
  for (std::size_t p = 0; p < L.patches.size(); ++p) {
    const Bimonotone_partition& part = L.patches[p];
    BOOST_TEST_CONTEXT("partition " << p) {
      total += part.faces.size();
      std::set<std::pair<index_t, index_t>> cells;
      std::vector<index_t> rmin(part.b, 1 << 30), rmax(part.b, -1), rn(part.b, 0);
      std::vector<index_t> cmin(part.a, 1 << 30), cmax(part.a, -1), cn(part.a, 0);
      for (std::size_t k = 0; k < part.faces.size(); ++k) {
        const index_t f = part.faces[k], i = L.face_i[f], j = L.face_j[f];
        BOOST_TEST(L.face_patch[f] == static_cast<index_t>(p));
        BOOST_REQUIRE(i >= 0);
        BOOST_REQUIRE(i < part.a);
        BOOST_REQUIRE(j >= 0);
        BOOST_REQUIRE(j < part.b);
        BOOST_TEST(cells.emplace(j, i).second);
        if (k > 0) BOOST_TEST((std::make_pair(L.face_j[part.faces[k - 1]], L.face_i[part.faces[k - 1]]) < std::make_pair(j, i)));
        rmin[j] = std::min(rmin[j], i); rmax[j] = std::max(rmax[j], i); ++rn[j];
        cmin[i] = std::min(cmin[i], j); cmax[i] = std::max(cmax[i], j); ++cn[i];
      }
      for (index_t j = 0; j < part.b; ++j) BOOST_TEST(rn[j] == rmax[j] - rmin[j] + 1);
      for (index_t i = 0; i < part.a; ++i) BOOST_TEST(cn[i] == cmax[i] - cmin[i] + 1);
    }
  }
  BOOST_TEST(total == std::size_t(t.num_faces()));
  // One layout type (layout/region_layout.h): the kind, the corners as turning points of
  // the boundary, each a node of the layout's node/chain graph; a bi-monotone partition is
  // a disk bounded by grid lines, so its convex corners outnumber its concave ones by 4.
  BOOST_TEST((L.kind == Layout_kind::bimonotone_partitions));
  const Layout_graph lg = compute_layout_graph(t, L);
  if (L.checks.all())
    for (std::size_t p = 0; p < L.patches.size(); ++p) {
      int turning = 0;
      for (index_t v : L.patches[p].corners) {
        BOOST_TEST(lg.vertex_node[v] != null_index, "corner " << v << " of partition " << p << " is no node");
        int inside = 0;
        for (index_t f : faces_around(t, v)) inside += L.face_patch[f] == static_cast<index_t>(p) ? 1 : 0;
        turning += inside == 1 ? 1 : inside == 3 ? -1 : 0;
      }
      BOOST_TEST(turning == 4, "partition " << p << ": convex minus concave corners " << turning);
    }
  std::size_t t_junctions = 0;
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    int boundary = 0;
    const index_t start = t.vertex_halfedge(v);
    index_t o = start;
    do {
      boundary += L.edge_is_patch_boundary[t.edge(o)];
      o = t.rotate_ccw(o);
    } while (o != start);
    if (!t.is_boundary_vertex(v) && !t.is_extraordinary(v) && boundary == 3) ++t_junctions;
  }
  BOOST_TEST(L.t_junctions == t_junctions);
  for (index_t e = 0; e < t.num_edges(); ++e) {
    if (t.is_boundary_edge(e)) {
      BOOST_TEST(L.edge_is_patch_boundary[e] == 1);
      continue;
    }
    const index_t h = t.edge_halfedge(e);
    BOOST_TEST(L.edge_is_patch_boundary[e] ==
               (L.face_patch[t.face(h)] != L.face_patch[t.face(t.twin(h))] ? 1 : 0));
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(bimonotone)
BOOST_AUTO_TEST_SUITE(bimonotone_layout)

BOOST_AUTO_TEST_CASE(bimonotone_shapes_pass) {
  Grid g(8, 8);
  Bimonotone_region_checker c(g.m.topology);
  // Rectangle 4 x 3.
  BOOST_TEST((c.check(g.cells(rect(1, 4, 2, 4))) == Bimonotone_region_defect::none));
  BOOST_TEST(c.width() == 4);
  BOOST_TEST(c.height() == 3);
  // L: a row of 4 and a column of 4 sharing the corner cell.
  BOOST_TEST((c.check(g.cells(join(rect(1, 4, 1, 1), rect(1, 1, 2, 4)))) == Bimonotone_region_defect::none));
  BOOST_TEST(c.width() == 4);
  BOOST_TEST(c.height() == 4);
  // Plus: arms of length 2 around (3, 3).
  BOOST_TEST((c.check(g.cells(join(rect(1, 5, 3, 3), join(rect(3, 3, 1, 2), rect(3, 3, 4, 5))))) ==
              Bimonotone_region_defect::none));
  BOOST_TEST(c.width() == 5);
  BOOST_TEST(c.height() == 5);
  // Staircase: (k, k) and (k+1, k) for k = 0..5.
  std::vector<std::pair<int, int>> stair;
  for (int k = 0; k < 6; ++k) {
    stair.emplace_back(k, k);
    stair.emplace_back(k + 1, k);
  }
  BOOST_TEST((c.check(g.cells(stair)) == Bimonotone_region_defect::none));
  BOOST_TEST(c.width() == 7);
  BOOST_TEST(c.height() == 6);
  // The development starts at the smallest face with frame 0: on an open grid it is the
  // mesh's own (i, j), shifted to start at 0.
  BOOST_TEST(c.face_i(g.face(3, 2)) == 3);
  BOOST_TEST(c.face_j(g.face(3, 2)) == 2);
  BOOST_TEST(c.face_frame(g.face(3, 2)) == 0);
  // The whole grid, and the free function.
  BOOST_TEST(is_bimonotone_region(g.m, g.cells(rect(0, 7, 0, 7))));
  // A single face; repeated ids count once.
  BOOST_TEST(is_bimonotone_region(g.m, {g.face(2, 2)}));
  BOOST_TEST(is_bimonotone_region(g.m, {g.face(2, 2), g.face(3, 2), g.face(2, 2)}));
}

BOOST_AUTO_TEST_CASE(non_monotone_shapes_fail) {
  Grid g(8, 8);
  Bimonotone_region_checker c(g.m.topology);
  // U open upwards: row 2 has the cells 1 and 3.
  auto u = join(rect(1, 3, 1, 1), join(rect(1, 1, 2, 3), rect(3, 3, 2, 3)));
  BOOST_TEST((c.check(g.cells(u)) == Bimonotone_region_defect::row_not_one_segment));
  // Ring around (2, 2): row 2 has two segments.
  std::vector<std::pair<int, int>> ring;
  for (auto ij : rect(1, 3, 1, 3))
    if (ij != std::make_pair(2, 2)) ring.push_back(ij);
  BOOST_TEST((c.check(g.cells(ring)) == Bimonotone_region_defect::row_not_one_segment));
  // C open to the right: every row one segment, columns 2 and 3 two.
  auto cshape = join(rect(1, 3, 1, 1), join(rect(1, 1, 2, 2), rect(1, 3, 3, 3)));
  BOOST_TEST((c.check(g.cells(cshape)) == Bimonotone_region_defect::column_not_one_segment));
  // Not edge-connected (two faces touching at a corner), and empty.
  BOOST_TEST((c.check(g.cells({{1, 1}, {2, 2}})) == Bimonotone_region_defect::disconnected));
  BOOST_TEST((c.check(std::vector<index_t>{}) == Bimonotone_region_defect::empty));
  BOOST_TEST(!is_bimonotone_region(g.m, {}));
  BOOST_CHECK_THROW(is_bimonotone_region(g.m, {64}), Invalid_parameter);
  BOOST_CHECK_THROW(is_bimonotone_region(g.m, {-1}), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(extraordinary_vertex_inside_is_rejected) {
  // Box corners have valence 3: the three faces around one do not develop into Z².
  Quad_mesh box = make_quad_mesh(make_subdivided_box(3));
  const Quad_topology& t = box.topology;
  int corners = 0;
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (!t.is_extraordinary(v)) continue;
    ++corners;
    std::vector<index_t> around = faces_around(t, v);
    BOOST_REQUIRE(around.size() == 3u);
    BOOST_TEST((check_bimonotone_region(box, around) == Bimonotone_region_defect::inconsistent_development));
    // Two of the three are fine: the corner is then a corner of the region.
    BOOST_TEST(is_bimonotone_region(box, {around[0], around[1]}));
  }
  BOOST_TEST(corners == 8);
  // A box side (a 3 x 3 square whose corners are the valence-3 vertices) is bi-monotone.
  std::vector<index_t> side;
  for (index_t f = 0; f < 9; ++f) side.push_back(f);
  BOOST_TEST(is_bimonotone_region(box, side));

  // A planar L-shaped grid: the reflex boundary vertex (valence 4 on the boundary) is
  // extraordinary; its three faces develop into a bi-monotone L but hold it inside.
  Polygon_soup soup = make_open_grid(4, 4);
  std::vector<std::vector<index_t>> kept;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (i < 2 || j < 2) kept.push_back(soup.polygons[std::size_t(i + 4 * j)]);
  soup.polygons = kept;
  Quad_mesh lm = make_quad_mesh(soup);
  const index_t reflex = 2 + 2 * 5;  // vertex (2, 2)
  BOOST_REQUIRE(lm.topology.is_extraordinary(reflex));
  std::vector<index_t> around = faces_around(lm.topology, reflex);
  BOOST_REQUIRE(around.size() == 3u);
  BOOST_TEST((check_bimonotone_region(lm, around) == Bimonotone_region_defect::interior_extraordinary_vertex));
  std::vector<index_t> all(lm.topology.num_faces());
  for (index_t f = 0; f < lm.topology.num_faces(); ++f) all[f] = f;
  BOOST_TEST((check_bimonotone_region(lm, all) == Bimonotone_region_defect::interior_extraordinary_vertex));
  Bimonotone_layout L = make_bimonotone_layout(lm, std::vector<index_t>(all.size(), 0),
                                               std::vector<std::uint8_t>(lm.topology.num_edges(), 0));
  BOOST_TEST(L.checks.bimonotone);
  BOOST_TEST(!L.checks.no_interior_extraordinary_vertex);
  BOOST_TEST(L.checks.no_feature_edge_inside);
}

BOOST_AUTO_TEST_CASE(slit_around_valence_5_vertex_is_rejected) {
  Quad_mesh m = make_quad_mesh(make_l_shape(1));
  const Quad_topology& t = m.topology;
  int found = 0;
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (t.is_boundary_vertex(v) || t.valence(v) != 5) continue;
    ++found;
    std::vector<index_t> around = faces_around(t, v);
    BOOST_REQUIRE(around.size() == 5u);
    for (int s = 0; s < 5; ++s) {
      std::vector<index_t> four, three;
      for (int k = 0; k < 4; ++k) four.push_back(around[(s + k) % 5]);
      for (int k = 0; k < 3; ++k) three.push_back(around[(s + k) % 5]);
      BOOST_TEST((check_bimonotone_region(m, four) == Bimonotone_region_defect::slit));
      BOOST_TEST(is_bimonotone_region(m, three));
    }
    BOOST_TEST(!is_bimonotone_region(m, around));
  }
  BOOST_TEST(found == 2);
}

BOOST_AUTO_TEST_CASE(layout_of_rectangle_l_and_square) {
  // 6 x 4 grid: A = columns 0-1 (label 7), B = an L (label 3), C = a 3 x 3 square (label 5).
  Grid g(6, 4);
  const Quad_topology& t = g.m.topology;
  std::vector<index_t> label(24);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 6; ++i) label[g.face(i, j)] = i < 2 ? 7 : (j == 0 || i == 2) ? 3 : 5;
  std::vector<std::uint8_t> feature(t.num_edges(), 0);
  feature[g.edge_between(g.face(1, 0), g.face(2, 0))] = 1;  // on a partition boundary
  Bimonotone_layout L = make_bimonotone_layout(g.m, label, feature);
  BOOST_TEST(L.checks.all());
  BOOST_REQUIRE(L.num_patches() == 3u);
  // Numbered by smallest face: A (face 0), B (face 2), C (face 9).
  BOOST_TEST(L.face_patch[g.face(0, 0)] == 0);
  BOOST_TEST(L.face_patch[g.face(2, 0)] == 1);
  BOOST_TEST(L.face_patch[g.face(3, 1)] == 2);
  BOOST_TEST(L.patches[0].a == 2);
  BOOST_TEST(L.patches[0].b == 4);
  BOOST_TEST(L.patches[1].a == 4);
  BOOST_TEST(L.patches[1].b == 4);
  BOOST_TEST(L.patches[1].faces.size() == 7u);
  BOOST_TEST(L.patches[2].a == 3);
  BOOST_TEST(L.patches[2].b == 3);
  BOOST_TEST(L.patches[2].faces.front() == g.face(3, 1));
  for (const auto& p : L.patches) {
    BOOST_TEST(p.component == 0);
    BOOST_TEST(!p.planar);
  }
  std::size_t boundary = 0;
  for (auto b : L.edge_is_patch_boundary) boundary += b;
  BOOST_TEST(boundary == 20u + 4u + 3u + 3u);  // mesh boundary + A|B + B|C
  BOOST_TEST((L.edge_is_feature == feature));
  check_partition_grids(g.m, L);

  // The same labelling with other label values gives the same layout.
  for (auto& l : label) l = 100 - l;
  Bimonotone_layout L2 = make_bimonotone_layout(g.m, label, feature);
  BOOST_TEST((L2.face_patch == L.face_patch));
  for (std::size_t p = 0; p < 3; ++p) BOOST_TEST((L2.patches[p].faces == L.patches[p].faces));

  // A feature edge inside C.
  feature[g.edge_between(g.face(4, 2), g.face(5, 2))] = 1;
  Bimonotone_layout L3 = make_bimonotone_layout(g.m, label, feature);
  BOOST_TEST(L3.checks.bimonotone);
  BOOST_TEST(!L3.checks.no_feature_edge_inside);
}

BOOST_AUTO_TEST_CASE(layout_checks_report_failures_without_throwing) {
  Grid g(5, 5);
  const std::vector<std::uint8_t> none(g.m.topology.num_edges(), 0);
  // A U (label 1) and its complement.
  std::vector<index_t> label(25, 0);
  for (auto ij : join(rect(1, 3, 1, 1), join(rect(1, 1, 2, 4), rect(3, 3, 2, 4)))) label[g.face(ij.first, ij.second)] = 1;
  Bimonotone_layout L = make_bimonotone_layout(g.m, label, none);
  BOOST_TEST(!L.checks.bimonotone);
  BOOST_TEST(L.checks.no_interior_extraordinary_vertex);
  BOOST_TEST(L.num_patches() == 2u);
  // One label on two separate pieces: one partition, not bi-monotone; its unreached faces
  // come last with null grid indices.
  std::vector<index_t> split(25, 0);
  for (int j = 0; j < 5; ++j) split[g.face(2, j)] = 1;
  Bimonotone_layout S = make_bimonotone_layout(g.m, split, none);
  BOOST_TEST(S.num_patches() == 2u);
  BOOST_TEST(!S.checks.bimonotone);
  BOOST_TEST(S.patches[0].faces.size() == 20u);
  BOOST_TEST(S.face_i[S.patches[0].faces.back()] == null_index);
  BOOST_TEST(S.patches[1].a == 1);
  BOOST_TEST(S.patches[1].b == 5);
  // Wrong sizes, negative labels.
  BOOST_CHECK_THROW(make_bimonotone_layout(g.m, std::vector<index_t>(24, 0), none), Invalid_parameter);
  BOOST_CHECK_THROW(make_bimonotone_layout(g.m, label, std::vector<std::uint8_t>(3, 0)), Invalid_parameter);
  label[7] = -1;
  BOOST_CHECK_THROW(make_bimonotone_layout(g.m, label, none), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(box_sides_and_whole_box) {
  Quad_mesh box = make_quad_mesh(make_subdivided_box(3));
  const Quad_topology& t = box.topology;
  // make_subdivided_box emits the six sides one after the other, k² faces each.
  std::vector<index_t> side(t.num_faces());
  for (index_t f = 0; f < t.num_faces(); ++f) side[f] = f / 9;
  Bimonotone_layout L = make_bimonotone_layout(box, side, std::vector<std::uint8_t>(t.num_edges(), 0));
  BOOST_TEST(L.checks.all());
  BOOST_REQUIRE(L.num_patches() == 6u);
  for (const auto& p : L.patches) {
    BOOST_TEST(p.a == 3);
    BOOST_TEST(p.b == 3);
  }
  check_partition_grids(box, L);
  // Everything in one partition: no disk, and every corner inside.
  Bimonotone_layout W = make_bimonotone_layout(box, std::vector<index_t>(t.num_faces(), 4),
                                               std::vector<std::uint8_t>(t.num_edges(), 0));
  BOOST_TEST(W.num_patches() == 1u);
  BOOST_TEST(!W.checks.bimonotone);
  BOOST_TEST(!W.checks.no_interior_extraordinary_vertex);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
