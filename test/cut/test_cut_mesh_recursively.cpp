// Recursive mesh cut until U = Σ log2 c_i < χ (thesis 4.3.2, "Number of Cuts"):
// coverage, connectivity, U < χ, and the n_j table on the real meshes.
#include <quadpart/cut/cut_mesh_recursively.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include "common/mesh_types.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

using namespace quadpart;

namespace {

// U recomputed from the base complex alone: c_i = 1 (its end) + the internal vertices
// of S_i through which another separatrix runs along the other mesh line.
double independent_u(const Quad_mesh& m) {
  const Quad_topology& t = m.topology;
  const Base_complex bc = compute_base_complex(m);
  auto line = [&](index_t out) {  // 1 or 2: which of the two lines through origin(out)
    const index_t o0 = t.vertex_halfedge(t.origin(out));
    return (out == o0 || out == t.rotate_ccw(t.rotate_ccw(o0))) ? 1 : 2;
  };
  std::vector<int> through(t.num_vertices(), 0);
  for (const Separatrix& s : bc.separatrices)
    for (index_t q = 1; q < s.length(); ++q) through[t.origin(s.halfedges[q])] |= line(s.halfedges[q]);
  double u = 0;
  for (const Separatrix& s : bc.separatrices) {
    int c = 1;
    for (index_t q = 1; q < s.length(); ++q) c += (through[t.origin(s.halfedges[q])] & (3 - line(s.halfedges[q]))) != 0;
    u += std::log2(double(c));
  }
  return u;
}

std::size_t junctions(const Quad_mesh& m) { return compute_base_complex(m).junctions.size(); }

// Every face in exactly one sub-mesh, every sub-mesh connected and a faithful copy.
void check_partition(const Quad_mesh& m, const Recursive_cut_result& r, double chi) {
  std::vector<int> seen(m.topology.num_faces(), 0);
  for (const Cut_sub_mesh& s : r.sub_meshes) {
    const Quad_topology& t = s.mesh.topology;
    BOOST_TEST(t.num_components() == 1);
    BOOST_TEST_REQUIRE(s.face_to_parent.size() == std::size_t(t.num_faces()));
    BOOST_TEST_REQUIRE(s.vertex_to_parent.size() == std::size_t(t.num_vertices()));
    for (index_t f = 0; f < t.num_faces(); ++f) {
      ++seen[s.face_to_parent[f]];
      // the sub-mesh face has the parent face's vertices
      std::vector<index_t> a, b;
      for (int k = 0; k < 4; ++k) {
        a.push_back(s.vertex_to_parent[t.face_vertex(f, k)]);
        b.push_back(m.topology.face_vertex(s.face_to_parent[f], k));
      }
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      BOOST_TEST(a == b);
    }
    if (s.stop == Cut_stop::simple_enough) {
      BOOST_TEST(s.quasi_complexity < chi);
    } else {
      BOOST_TEST(!s.note.empty());
      BOOST_TEST(s.quasi_complexity >= chi);
    }
  }
  for (index_t f = 0; f < m.topology.num_faces(); ++f) BOOST_TEST(seen[f] == 1, "face " << f);
}

} // namespace

BOOST_AUTO_TEST_SUITE(cut)
BOOST_AUTO_TEST_SUITE(recursion)

BOOST_AUTO_TEST_CASE(quasi_complexity_counts_junctions) {
  // A box: every separatrix runs corner to corner without a junction inside: U = 0
  // (c_i = 1), or 24 bits when the start counts too (c_i = 2).
  const Quad_mesh box = make_quad_mesh(make_subdivided_box(3));
  BOOST_TEST(quasi_complexity(box) == 0.0);
  BOOST_TEST(quasi_complexity(box, true) == 24.0, boost::test_tools::tolerance(1e-12));
  for (int cc : {1, 2}) {
    for (const Polygon_soup& soup : {make_l_shape(cc), make_voxel_cross(cc), make_stair(cc)}) {
      const Quad_mesh m = make_quad_mesh(soup);
      BOOST_TEST(quasi_complexity(m) == independent_u(m), boost::test_tools::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(generated_meshes_end_below_chi) {
  for (int cc : {1, 2}) {
    for (const Polygon_soup& soup : {make_l_shape(cc), make_voxel_cross(cc), make_stair(cc), make_two_boxes(2 * cc)}) {
      const Quad_mesh m = make_quad_mesh(soup);
      for (double chi : {5.0, 20.0}) {
        Recursive_cut_options o;
        o.chi = chi;
        const Recursive_cut_result r = cut_mesh_recursively(m, o);
        check_partition(m, r, chi);
        for (const Cut_sub_mesh& s : r.sub_meshes)
          BOOST_TEST(s.quasi_complexity == independent_u(s.mesh), boost::test_tools::tolerance(1e-12));
        for (const Cut_record& c : r.cuts) BOOST_TEST(c.parts >= 2);
        // Deterministic.
        const Recursive_cut_result again = cut_mesh_recursively(m, o);
        BOOST_TEST_REQUIRE(again.sub_meshes.size() == r.sub_meshes.size());
        for (std::size_t i = 0; i < r.sub_meshes.size(); ++i)
          BOOST_TEST(again.sub_meshes[i].face_to_parent == r.sub_meshes[i].face_to_parent);
      }
    }
  }
  // Two boxes of U = 0: two components, nothing cut.
  const Recursive_cut_result r = cut_mesh_recursively(make_quad_mesh(make_two_boxes(2)));
  BOOST_TEST(r.sub_meshes.size() == 2u);
  BOOST_TEST(r.cuts.empty());
  BOOST_CHECK_THROW(cut_mesh_recursively(make_quad_mesh(make_two_boxes(1)), Recursive_cut_options{0}), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(real_meshes_partition_and_junction_table) {
  // Run time is reported, not asserted (benchmark/bench_cut_and_merge measures it as
  // ratios). Thesis 4.3.2 table: drill hole n_j 1344 -> 45 at chi = 20 (8 sub-meshes) on the
  // thesis' finer mesh; here n_j of base complexes computed on each sub-mesh alone,
  // cut-boundary vertices of valence >= 4 being extraordinary (they start separatrices).
  for (const quadpart_test::Real_mesh& rm : quadpart_test::real_meshes()) {
    const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(rm.file));
    const std::size_t nj0 = junctions(m);
    for (double chi : {20.0, 40.0}) {
      Recursive_cut_options o;
      o.chi = chi;
      const auto start = std::chrono::steady_clock::now();
      const Recursive_cut_result r = cut_mesh_recursively(m, o);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      check_partition(m, r, chi);
      std::size_t nj = 0, notes = 0;
      for (const Cut_sub_mesh& s : r.sub_meshes) {
        nj += junctions(s.mesh);
        notes += s.stop != Cut_stop::simple_enough;
      }
      double t_cut = 0;
      for (const Cut_record& c : r.cuts) t_cut += c.t_cut_ms;
      BOOST_TEST_MESSAGE(rm.file << " chi=" << chi << ": n_j " << nj0 << " -> " << nj << ", sub-meshes "
                                 << r.sub_meshes.size() << " (" << notes << " not cut further), cuts "
                                 << r.cuts.size() << ", U(whole) " << quasi_complexity(m) << ", " << seconds
                                 << " s (t_cut " << t_cut / 1000 << " s)");
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
