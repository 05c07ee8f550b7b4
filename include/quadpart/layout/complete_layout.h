//! \file layout/complete_layout.h
//! Layout completion: after the annulus split of thesis 3.3 (last paragraph of the
//! proof, unchanged in `compute_patch_layout`), every region that is still no
//! structured a×b disk is cut by extra paths along mesh lines until all are.
//!
//! The thesis' theorem (3.3) gives disks only when every component has an
//! extraordinary vertex or a boundary and every region between the tracks is a disk or
//! an annulus. Real meshes break both: the band around a handle or tunnel closed off by
//! two track loops, a sheet with several boundary loops and no extraordinary vertex
//! near them, crease branching (EMG) closing extra loops, and components no track
//! reaches at all (a structured torus, tube or ring). Deviation from the thesis: such
//! regions are completed here instead of being refused.
//!
//! Each round floods the patch boundary and, for each region that fails the grid
//! development of `compute_patch_layout`, adds one cut (regions are disjoint, so their
//! cuts are independent):
//! - a region without boundary gets the cheapest closed straight line (a loop around a
//!   torus, tube or ring);
//! - otherwise the candidates are the straight lines from each boundary vertex of the
//!   region into it along each interior edge, continued straight through regular
//!   interior vertices and stopped, with the motorcycle rules, on reaching a traced
//!   vertex (the region's boundary, where the line makes a T-junction, or the line's own
//!   track); they are taken in order of path cost F(W) (thesis 4.1, so a line along a
//!   crease comes first), then fewest edges (faces crossed), then start, and the first
//!   that lowers the region's topological defect Σ(1 − χ) is cut (a line joining two
//!   boundary loops always does: an annulus or cylinder becomes a disk glued to itself,
//!   a region with several holes loses one), else the first that lowers its grid
//!   defects (seam edges with one region on both sides, concave corners, pinched
//!   vertices: the second cut of an annulus or cylinder, the cuts of a torus).
//! The pair (topological, grid defect) falls at every round and every region, so the
//! rounds end; a region for which no line makes progress (an extraordinary vertex
//! inside it) is left and counted in `Layout_completion::failed`.
//!
//! The cuts become fixed paths of the motorcycle graph (`Seed_kind::fixed`), so G_W
//! counts them and path flipping and flat-path removal keep them. Nothing runs (and
//! nothing is allocated) when the layout is already made of structured disks, so the
//! output there is unchanged. Each round is linear in the faces of the mesh, the
//! candidate search linear in the size of the region per candidate tried.
//!
//! \code
//!   quadpart::Motorcycle_graph g = quadpart::trace_motorcycle_graph(m);
//!   quadpart::Patch_layout L = quadpart::compute_patch_layout(m, g);
//!   quadpart::complete_layout(m, g, L, theta);   // L.checks.structured_disks, L.completion
//! \endcode
#ifndef QUADPART_LAYOUT_COMPLETE_LAYOUT_H
#define QUADPART_LAYOUT_COMPLETE_LAYOUT_H

#include <quadpart/exceptions.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/layout/internal/develop_patch.h>
#include <quadpart/layout/internal/region_cuts.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/layout/path_cost.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <string>
#include <vector>

namespace quadpart {

//! Completes `layout` (the layout of `graph`, from `compute_patch_layout`) in place: cuts
//! every region that is no structured disk, appends the cuts to `graph` as fixed paths
//! and recomputes the layout (patch numbering as in `compute_patch_layout`; patches of
//! split annuli keep `from_annulus`, `annuli_split` is kept). Returns what it did, also
//! added to `layout.completion`.
//! \param theta_deg θ(e) in degrees per edge for the path cost; empty: computed from `m`
//!        when a region needs a cut
//! \throws Invalid_parameter when `layout` or `theta_deg` does not fit the mesh
inline Layout_completion complete_layout(const Quad_mesh& m, Motorcycle_graph& graph, Patch_layout& layout,
                                         const std::vector<double>& theta_deg = {},
                                         const Path_cost_parameters& cost = {}) {
  Layout_completion done;
  if (layout.checks.structured_disks) return done;
  const Quad_topology& t = m.topology;
  const index_t nf = t.num_faces(), ne = t.num_edges();
  if (static_cast<index_t>(layout.edge_is_patch_boundary.size()) != ne ||
      static_cast<index_t>(layout.face_patch.size()) != nf || static_cast<index_t>(graph.edge_on_graph.size()) != ne)
    throw Invalid_parameter("complete_layout: the layout or the graph does not belong to this mesh");
  if (!theta_deg.empty() && static_cast<index_t>(theta_deg.size()) != ne)
    throw Invalid_parameter("complete_layout: " + std::to_string(theta_deg.size()) + " dihedral angles for " +
                            std::to_string(ne) + " edges");
  const std::vector<double> own_theta = theta_deg.empty() ? dihedral_angles(m) : std::vector<double>();
  const std::vector<double>& theta = theta_deg.empty() ? own_theta : theta_deg;

  std::vector<char> from_annulus(nf, 0);
  for (index_t f = 0; f < nf; ++f) from_annulus[f] = layout.patches[layout.face_patch[f]].from_annulus ? 1 : 0;

  Patch_layout L;
  L.edge_is_patch_boundary = layout.edge_is_patch_boundary;
  L.annuli_split = layout.annuli_split;
  std::vector<std::uint8_t>& pb = L.edge_is_patch_boundary;
  internal::Patch_developer dev(m, pb);
  internal::Region_cutter cutter(t, pb, theta, cost);
  std::vector<internal::Region_cut> cuts;
  // Each round lowers (Σ topological defect, Σ grid defect) of the regions it cuts; the
  // bound only guards against a bug.
  const std::size_t max_rounds = 4 * static_cast<std::size_t>(nf) + 16;
  for (std::size_t round = 0;; ++round) {
    dev.flood_fill();
    cutter.begin_round();
    cuts.clear();
    std::size_t bad = 0;
    for (std::size_t g = 0; g < dev.num_groups(); ++g) {
      if (dev.develop(g)) continue;
      ++bad;
      const std::vector<index_t> faces = dev.faces(g);
      const internal::Region_kind kind = cutter.analyse(faces);
      if (round == 0) {
        switch (kind) {
          case internal::Region_kind::annulus: ++done.annuli; break;
          case internal::Region_kind::cylinder: ++done.cylinders; break;
          case internal::Region_kind::multiply_connected: ++done.multiply_connected; break;
          case internal::Region_kind::handle: ++done.handles; break;
          case internal::Region_kind::closed: ++done.closed; break;
          case internal::Region_kind::other: ++done.other; break;
        }
      }
      internal::Region_cut c;
      if (cutter.choose_cut(c)) cuts.push_back(std::move(c));
      else ++done.failed;
    }
    if (round == max_rounds) done.failed = bad;
    if (bad == 0 || cuts.empty() || round == max_rounds) break;
    done.failed = 0;  // counted again at the next round
    for (const internal::Region_cut& c : cuts) {
      Motorcycle_path w;
      w.kind = Seed_kind::fixed;
      w.end = Path_end::fixed;
      w.seed_halfedge = c.halfedges.front();
      w.seed_vertex = t.origin(c.halfedges.front());
      w.vertices.push_back(w.seed_vertex);
      const index_t id = static_cast<index_t>(graph.paths.size());
      for (index_t h : c.halfedges) {
        const index_t e = t.edge(h);
        pb[e] = 1;
        graph.edge_on_graph[e] = 1;
        if (graph.edge_path.size() == static_cast<std::size_t>(ne)) graph.edge_path[e] = id;
        w.halfedges.push_back(h);
        w.vertices.push_back(t.target(h));
      }
      ++done.paths_added;
      done.edges_added += c.halfedges.size();
      graph.paths.push_back(std::move(w));
    }
  }

  dev.flood_fill();
  internal::fill_layout(t, dev, L, from_annulus, false);
  internal::count_layout_vertices(t, L);
  L.completion = layout.completion;
  L.completion += done;
  layout = std::move(L);
  return done;
}

//! The layout of `graph`, completed (`compute_patch_layout`, then `complete_layout`).
inline Patch_layout compute_completed_layout(const Quad_mesh& m, Motorcycle_graph& graph,
                                             const std::vector<double>& theta_deg = {},
                                             const Path_cost_parameters& cost = {}) {
  Patch_layout L = compute_patch_layout(m, graph);
  complete_layout(m, graph, L, theta_deg, cost);
  return L;
}

} // namespace quadpart

#endif
