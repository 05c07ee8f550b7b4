//! \file bimonotone/internal/patch_grid.h
//! The integer grid of one structured EMG patch (layout/patch_layout.h convention) with
//! its edges by grid position, for the feature detection of thesis 3.4 and 3.6.2.
#ifndef QUADPART_BIMONOTONE_INTERNAL_PATCH_GRID_H
#define QUADPART_BIMONOTONE_INTERNAL_PATCH_GRID_H

#include <quadpart/exceptions.h>
#include <quadpart/layout/patch_layout.h>

#include <string>
#include <vector>

namespace quadpart {
namespace internal {

//! Grid points (i, j), 0 ≤ i ≤ a, 0 ≤ j ≤ b; cells (i, j), 0 ≤ i < a, 0 ≤ j < b.
//! The i-edge (i, j) joins grid points (i, j) and (i+1, j) (it runs along i), the
//! j-edge (i, j) joins (i, j) and (i, j+1).
struct Patch_grid {
  index_t patch = null_index;
  index_t a = 0, b = 0;
  const Patch* p = nullptr;
  std::vector<index_t> i_edge;  //!< (b+1) rows of a
  std::vector<index_t> j_edge;  //!< b rows of a+1

  index_t face(index_t i, index_t j) const { return p->faces[std::size_t(j) * a + i]; }
  index_t vertex(index_t i, index_t j) const { return p->vertices[std::size_t(j) * (a + 1) + i]; }
  index_t edge_along_i(index_t i, index_t j) const { return i_edge[std::size_t(j) * a + i]; }
  index_t edge_along_j(index_t i, index_t j) const { return j_edge[std::size_t(j) * (a + 1) + i]; }
  //! The edge from grid point (i, j) one step in direction d (0: +i, 1: −i, 2: +j, 3: −j);
  //! the step must stay inside the grid.
  index_t step_edge(index_t i, index_t j, int d) const {
    switch (d) {
      case 0: return edge_along_i(i, j);
      case 1: return edge_along_i(i - 1, j);
      case 2: return edge_along_j(i, j);
      default: return edge_along_j(i, j - 1);
    }
  }
  bool on_rim(index_t i, index_t j) const { return i == 0 || j == 0 || i == a || j == b; }
};

constexpr int grid_di[4] = {1, -1, 0, 0};
constexpr int grid_dj[4] = {0, 0, 1, -1};

//! The grid of patch `p` of `L`.
//! \throws Error when the patch is not a structured disk (it has no grid): the EMG
//!         layouts of the pipeline are completed (layout/complete_layout.h), so this is a
//!         bug of the caller, never a fault of the mesh.
inline Patch_grid make_patch_grid(const Quad_topology& t, const Patch_layout& L, index_t p) {
  const Patch& patch = L.patches[p];
  if (!patch.structured)
    throw Error("feature detection: EMG patch " + std::to_string(p) + " (face " +
                        std::to_string(patch.faces.empty() ? null_index : patch.faces.front()) +
                        ") is not a structured disk, so it has no grid (thesis 3.3)");
  Patch_grid g;
  g.patch = p;
  g.a = patch.a;
  g.b = patch.b;
  g.p = &patch;
  g.i_edge.assign(std::size_t(g.a) * (g.b + 1), null_index);
  g.j_edge.assign(std::size_t(g.a + 1) * g.b, null_index);
  for (index_t j = 0; j < g.b; ++j)
    for (index_t i = 0; i < g.a; ++i) {
      const index_t f = g.face(i, j);
      const int k0 = L.face_frame[f];
      g.i_edge[std::size_t(j) * g.a + i] = t.edge(4 * f + k0);
      g.j_edge[std::size_t(j) * (g.a + 1) + i + 1] = t.edge(4 * f + ((k0 + 1) & 3));
      g.i_edge[std::size_t(j + 1) * g.a + i] = t.edge(4 * f + ((k0 + 2) & 3));
      g.j_edge[std::size_t(j) * (g.a + 1) + i] = t.edge(4 * f + ((k0 + 3) & 3));
    }
  return g;
}

}  // namespace internal
}  // namespace quadpart

#endif
