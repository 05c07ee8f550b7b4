// Hand-made bi-monotone layouts over an open grid (tests of fit_bimonotone_partitions
// and of the trimmed CAD export): an L-shaped, a staircase and an inverted-staircase
// partition of a 12k × 9k grid of faces, whose vertices lie on a plane or on a known
// bicubic B-spline surface.
#ifndef QUADPART_TEST_BIMONOTONE_FIXTURES_H
#define QUADPART_TEST_BIMONOTONE_FIXTURES_H

#include <quadpart/layout/region_layout.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <vector>

namespace quadpart_test {

using quadpart::index_t;

//! Partition of cell (i, j) of the 12 × 9 pattern (scaled by k): 0 the L (the left
//! column block and the bottom strip), 1 the staircase above the strip, 2 the rest.
inline int pattern_partition(int i, int j, int k) {
  i /= k;
  j /= k;
  if (i < 4 || j < 3) return 0;
  if ((j < 5) || (j < 7 && i < 10) || i < 8) return 1;
  return 2;
}

//! The open grid of 12k × 9k faces, vertex (i, j) at `position(i, j)`, with the layout of
//! `pattern_partition`: cells in each partition's own grid (shifted to start at 0).
struct Bimonotone_grid_case {
  int k = 1, nx = 12, ny = 9;
  quadpart::Quad_mesh mesh;
  quadpart::Bimonotone_layout layout;
  std::vector<int> i0, j0;  //!< offset of each partition's grid in the global grid
  index_t vertex(int i, int j) const { return static_cast<index_t>(i + j * (nx + 1)); }
};

inline Bimonotone_grid_case make_bimonotone_grid_case(int k, const std::function<quadpart::Vec3(int, int)>& position) {
  Bimonotone_grid_case c;
  c.k = k;
  c.nx = 12 * k;
  c.ny = 9 * k;
  quadpart::Polygon_soup soup = quadpart::make_open_grid(c.nx, c.ny);
  for (int j = 0; j <= c.ny; ++j)
    for (int i = 0; i <= c.nx; ++i) soup.points[c.vertex(i, j)] = position(i, j);
  c.mesh = quadpart::make_quad_mesh(std::move(soup));
  const quadpart::Quad_topology& t = c.mesh.topology;
  quadpart::Bimonotone_layout& L = c.layout;
  L.kind = quadpart::Layout_kind::bimonotone_partitions;
  L.patches.resize(3);
  L.face_patch.assign(t.num_faces(), quadpart::null_index);
  L.face_i.assign(t.num_faces(), quadpart::null_index);
  L.face_j.assign(t.num_faces(), quadpart::null_index);
  L.face_frame.assign(t.num_faces(), 0);
  c.i0.assign(3, 1 << 30);
  c.j0.assign(3, 1 << 30);
  std::vector<int> i1(3, -1), j1(3, -1);
  for (int j = 0; j < c.ny; ++j)
    for (int i = 0; i < c.nx; ++i) {
      const int p = pattern_partition(i, j, k);
      c.i0[p] = std::min(c.i0[p], i);
      c.j0[p] = std::min(c.j0[p], j);
      i1[p] = std::max(i1[p], i);
      j1[p] = std::max(j1[p], j);
    }
  for (int p = 0; p < 3; ++p) {
    L.patches[p].component = 0;
    L.patches[p].a = i1[p] - c.i0[p] + 1;
    L.patches[p].b = j1[p] - c.j0[p] + 1;
  }
  // Find each face's cell from its corners: corner (i, j) followed by (i + 1, j).
  for (index_t f = 0; f < t.num_faces(); ++f) {
    int best_i = -1, best_j = -1, frame = -1;
    for (int r = 0; r < 4; ++r) {
      const index_t a = t.face_vertex(f, r), b = t.face_vertex(f, (r + 1) % 4);
      const int ai = a % (c.nx + 1), aj = a / (c.nx + 1), bi = b % (c.nx + 1), bj = b / (c.nx + 1);
      if (bi == ai + 1 && bj == aj) {
        // the face lies above the edge (counter-clockwise, normal +z) when it is its cell's bottom edge
        const index_t cc = t.face_vertex(f, (r + 2) % 4);
        if (cc == c.vertex(ai + 1, aj + 1)) best_i = ai, best_j = aj, frame = r;
      }
    }
    if (frame < 0) throw std::logic_error("bimonotone fixture: face without a bottom edge");
    const int p = pattern_partition(best_i, best_j, k);
    L.face_patch[f] = p;
    quadpart::Bimonotone_partition& P = L.patches[p];
    P.faces.push_back(f);
    L.face_i[f] = best_i - c.i0[p];
    L.face_j[f] = best_j - c.j0[p];
    L.face_frame[f] = static_cast<std::uint8_t>(frame);
  }
  // faces sorted by (j, i), as layout/region_layout.h says
  for (quadpart::Bimonotone_partition& P : L.patches)
    std::sort(P.faces.begin(), P.faces.end(), [&](index_t a, index_t b) {
      return std::make_pair(L.face_j[a], L.face_i[a]) < std::make_pair(L.face_j[b], L.face_i[b]);
    });
  L.edge_is_patch_boundary.assign(t.num_edges(), 0);
  L.edge_is_feature.assign(t.num_edges(), 0);
  for (index_t e = 0; e < t.num_edges(); ++e) {
    const index_t h = t.edge_halfedge(e);
    const index_t f0 = t.face(h), f1 = t.face(t.twin(h));
    L.edge_is_patch_boundary[e] = f0 == quadpart::null_index || f1 == quadpart::null_index ||
                                      L.face_patch[f0] != L.face_patch[f1];
  }
  return c;
}

//! A smooth known surface: clamped bicubic with 6 × 5 control points over the domain
//! [0, 3] × [0, 2]; the grid vertex (i, j) of a 12k × 9k grid sits at
//! S(3 i / (12k), 2 j / (9k)).
inline quadpart::Bspline_surface known_surface() {
  std::vector<quadpart::Vec3> ctrl;
  for (int l = 0; l < 5; ++l)
    for (int k = 0; k < 6; ++k)
      ctrl.push_back({2.0 * k, 2.0 * l, 1.5 * std::sin(0.9 * k) * std::cos(0.7 * l) + 0.2 * k});
  return quadpart::Bspline_surface(6, 5, ctrl, quadpart::Knot_form::clamped);
}

} // namespace quadpart_test

#endif
