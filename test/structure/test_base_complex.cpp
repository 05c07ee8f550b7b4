// Base complex (thesis 4.3.1): separatrices, opposites, ordinary junctions, patches.
#include "common/mesh_types.h"

#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/structure/base_complex.h>

#include <boost/test/unit_test.hpp>

#include <map>
#include <set>

using namespace quadpart;
using namespace quadpart_test;

namespace {

// Independent of base_complex.h: the continuation at a regular vertex is the
// outgoing halfedge two rotations away from the way back.
index_t straight_by_rotation(const Quad_topology& t, index_t h) {
  return t.rotate_ccw(t.rotate_ccw(t.twin(h)));
}

// Properties every base complex has, checked without the tracing code.
void check_base_complex(const Quad_mesh& m, const Base_complex& bc) {
  const Quad_topology& t = m.topology;
  std::size_t expected = 0;
  for (index_t v = 0; v < t.num_vertices(); ++v) {
    if (!t.is_extraordinary(v)) continue;
    if (!t.is_boundary_vertex(v)) expected += t.valence(v);
    else expected += t.valence(v) - 2;  // interior edges only
  }
  BOOST_TEST(bc.separatrices.size() == expected);
  int bad = 0;
  for (const Separatrix& s : bc.separatrices) {
    if (!t.is_extraordinary(s.start_vertex(t))) ++bad;
    std::set<index_t> seen{s.start_vertex(t)};
    for (std::size_t k = 0; k + 1 < s.halfedges.size(); ++k) {
      index_t v = t.target(s.halfedges[k]);
      if (t.is_extraordinary(v) || t.is_boundary_vertex(v) || t.valence(v) != 4) ++bad;
      if (s.halfedges[k + 1] != straight_by_rotation(t, s.halfedges[k])) ++bad;
      if (!seen.insert(v).second) ++bad;  // internal vertices distinct
    }
    index_t end = s.end_vertex(t);
    switch (s.end) {
      case Separatrix_end::extraordinary_vertex: if (!t.is_extraordinary(end)) ++bad; break;
      case Separatrix_end::boundary: if (!t.is_boundary_vertex(end) || t.is_extraordinary(end)) ++bad; break;
      case Separatrix_end::self_crossing: if (!seen.count(end) || end == s.start_vertex(t)) ++bad; break;
    }
    if (s.opposite != null_index) {
      const Separatrix& o = bc.separatrices[s.opposite];
      if (o.opposite == null_index || &bc.separatrices[o.opposite] != &s) ++bad;
      if (o.length() != s.length()) ++bad;
      for (index_t j = 0; j <= s.length(); ++j)
        if (o.vertex(t, s.length() - j) != s.vertex(t, j)) ++bad;
    }
    for (index_t h : s.halfedges) if (!bc.edge_on_complex[t.edge(h)]) ++bad;
  }
  BOOST_TEST(bad == 0);
  // Patches: neighbours across an edge off the complex share the patch, and the
  // complex's edges are exactly separatrix and boundary edges.
  int inconsistent = 0;
  for (index_t h = 0; h < 4 * t.num_faces(); ++h) {
    index_t g = t.face(t.twin(h));
    if (g == null_index) continue;
    if (!bc.edge_on_complex[t.edge(h)] && bc.face_patch[t.face(h)] != bc.face_patch[g]) ++inconsistent;
  }
  BOOST_TEST(inconsistent == 0);
  // Junctions are regular vertices.
  for (index_t v : bc.junctions) BOOST_TEST((!t.is_extraordinary(v) && !t.is_boundary_vertex(v)));
}
} // namespace

BOOST_AUTO_TEST_SUITE(structure)

BOOST_AUTO_TEST_CASE(subdivided_cube_exact) {
  for (int k = 1; k <= 6; ++k) {
    BOOST_TEST_CONTEXT("k = " << k) {
      Quad_mesh m = make_quad_mesh(make_subdivided_box(k));
      Base_complex bc = compute_base_complex(m);
      check_base_complex(m, bc);
      BOOST_TEST(bc.separatrices.size() == 24u);  // 8 corners of valence 3
      for (const Separatrix& s : bc.separatrices) {
        BOOST_TEST(s.length() == k);
        BOOST_TEST((s.end == Separatrix_end::extraordinary_vertex));
        BOOST_TEST(s.opposite != null_index);  // closed mesh
      }
      BOOST_TEST(bc.junctions.size() == 0u);
      BOOST_TEST(bc.num_patches == 6);
    }
  }
}

BOOST_AUTO_TEST_CASE(box_with_different_sides) {
  Quad_mesh m = make_quad_mesh(make_subdivided_box(2, 3, 5, Vec3(2, 3, 5)));
  Base_complex bc = compute_base_complex(m);
  check_base_complex(m, bc);
  std::map<index_t, int> lengths;
  for (const Separatrix& s : bc.separatrices) ++lengths[s.length()];
  BOOST_TEST(lengths[2] == 8);
  BOOST_TEST(lengths[3] == 8);
  BOOST_TEST(lengths[5] == 8);
  BOOST_TEST(bc.num_patches == 6);
}

BOOST_AUTO_TEST_CASE(no_extraordinary_vertex_no_separatrix) {
  for (const Polygon_soup& s : {make_open_grid(5, 4), make_structured_torus(10, 6)}) {
    Quad_mesh m = make_quad_mesh(s);
    Base_complex bc = compute_base_complex(m);
    BOOST_TEST(bc.separatrices.empty());
    BOOST_TEST(bc.junctions.empty());
    BOOST_TEST(bc.num_patches == 1);
  }
}

BOOST_AUTO_TEST_CASE(voxel_shapes) {
  for (int cc = 0; cc <= 2; ++cc) {
    for (const Polygon_soup& s : {make_l_shape(cc), make_voxel_cross(cc)}) {
      Quad_mesh m = make_quad_mesh(s);
      Base_complex bc = compute_base_complex(m);
      check_base_complex(m, bc);
      for (const Separatrix& sep : bc.separatrices) BOOST_TEST(sep.opposite != null_index);
    }
  }
}

BOOST_AUTO_TEST_CASE(every_real_mesh) {
  for (const Real_mesh& rm : real_meshes()) {
    BOOST_TEST_CONTEXT(rm.file) {
      Quad_mesh m = make_quad_mesh(read_real_mesh(rm.file));
      Base_complex bc = compute_base_complex(m);
      check_base_complex(m, bc);
      BOOST_TEST(bc.num_patches >= 1);
      if (rm.boundary_loops == 0) {
        // Closed: every separatrix that is not truncated ends at an EV and has its opposite.
        for (const Separatrix& s : bc.separatrices) {
          BOOST_TEST((s.end != Separatrix_end::boundary));
          if (s.end == Separatrix_end::extraordinary_vertex) BOOST_TEST(s.opposite != null_index);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(same_on_every_mesh_type, Mesh, Mesh_types) {
  Polygon_soup soup = read_real_mesh("drillhole.off");
  Base_complex direct = compute_base_complex(make_quad_mesh(soup));
  Mesh m;
  Indexed_face_graph<Mesh> ig = soup_to_face_graph(soup, m);
  using Traits = boost::graph_traits<Mesh>;
  std::map<typename Traits::edge_descriptor, bool> on;
  std::map<typename Traits::face_descriptor, int> patch;
  std::size_t n = compute_base_complex(m, boost::make_assoc_property_map(on), boost::make_assoc_property_map(patch));
  BOOST_TEST(n == static_cast<std::size_t>(direct.num_patches));
  bool same = true;
  for (std::size_t f = 0; f < ig.faces.size(); ++f) same = same && patch.at(ig.faces[f]) == direct.face_patch[f];
  BOOST_TEST(same);
  std::size_t traced = 0, expected = 0;
  for (const auto& kv : on) traced += kv.second;
  for (char c : direct.edge_on_complex) expected += c;
  BOOST_TEST(traced == expected);
}

BOOST_AUTO_TEST_SUITE_END()
