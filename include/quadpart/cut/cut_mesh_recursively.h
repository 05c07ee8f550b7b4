//! \file cut/cut_mesh_recursively.h
//! Repeated mesh cuts until every sub-mesh is simple enough to enumerate (thesis
//! 4.3.2, "Number of Cuts"): the quasi-complexity
//!
//!   U = log2 c_1 + log2 c_2 + … + log2 c_m
//!
//! of a sub-mesh, c_i the number of candidate positions of particle i, must be below χ
//! (the thesis uses 20 and 40); a sub-mesh with U ≥ χ is cut in two
//! (cut/cut_mesh.h) and each side, split into its connected components
//! (cut/sub_mesh.h), is handled in turn.
//!
//! Candidate positions: the junctions a particle can stop at (doc/decisions.md, "Separatrix
//! coordinates"), computed on the sub-mesh alone (its base complex with the cut
//! boundary: structure/base_complex.h, enumeration/separatrix_coordinates.h). By
//! default c_i = length(S_i) in junctions, positions 1 … length(S_i): the particle's
//! start, its extraordinary vertex, is not a position it chooses, and a separatrix
//! with no junction inside then adds log2 1 = 0 (a subdivided box has U = 0). The
//! literal count of the coordinate range 0 … length(S_i) (c_i = length + 1, the naive
//! enumerator's space) is `count_start_position`.
//!
//! Stops (each leaf says why in `note`): U < χ; fewer than two extraordinary
//! vertices (no terminals); a cut that does not divide the faces (one side empty).
//! Each cut makes every part strictly smaller in faces, so the recursion ends.
//! Sub-meshes are processed depth first, source side before sink side, components in
//! order of their smallest face: the result is deterministic.
//!
//! Vertex sets (thesis 4.3.2, "Extended Enumeration Algorithm": V_1 ∪ … ∪ V_o = V, the
//! cut divides the *vertices*): every input vertex with a face belongs to exactly one
//! leaf, `Cut_sub_mesh::vertices`. When a part is cut, each of its vertices goes to a
//! child on the side of its label L_p that holds one of its faces, else (all its faces
//! went to the other side by the majority rule) to the first child holding one of its
//! faces; children in their order. A vertex set never changes once its part is a leaf.
//!
//! Which base complex U is measured on (`Sub_mesh_complexity`):
//! - `restricted` (thesis 4.3.2, l. 1092–1096; cut/sub_mesh_base_complex.h): the input
//!   mesh restricted to the part's vertex set, separatrices started only by the input's
//!   particles (its extraordinary vertices and the feature-curve particles
//!   `Recursive_cut_options::feature_particles`), stopped at neighbouring vertices. This
//!   is what cut-and-merge uses (partition_cut_and_merge.h).
//! - `own_mesh` (the default, kept for the earlier tests): the sub-mesh as a quad mesh of
//!   its own, whose cut-boundary vertices of valence ≥ 4 are extraordinary and start
//!   separatrices; n_j then rises after cutting (drillhole 192 → 436 at χ = 20).
#ifndef QUADPART_CUT_CUT_MESH_RECURSIVELY_H
#define QUADPART_CUT_CUT_MESH_RECURSIVELY_H

#include <quadpart/cut/cut_mesh.h>
#include <quadpart/cut/sub_mesh.h>
#include <quadpart/cut/sub_mesh_base_complex.h>
#include <quadpart/enumeration/separatrix_coordinates.h>
#include <quadpart/exceptions.h>
#include <quadpart/structure/base_complex.h>

#include <chrono>
#include <cstdint>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! Which base complex the quasi-complexity U of a sub-mesh is computed on (file comment).
enum class Sub_mesh_complexity : std::uint8_t { own_mesh, restricted };

//! Options of `cut_mesh_recursively`.
struct Recursive_cut_options {
  double chi = 20;                //!< χ, bits (doc/decisions.md key `chi`)
  bool count_start_position = false;  //!< c_i = length + 1 instead of length (see the file comment)
  Mesh_cut_options energy;        //!< W_h, W_l, m_1, m_2, λ
  Sub_mesh_complexity complexity = Sub_mesh_complexity::own_mesh;
  //! `restricted` only: seed halfedges of the feature-curve particles (thesis 4.3.3),
  //! which start separatrices besides the extraordinary vertices.
  std::vector<index_t> feature_particles;
};

//! U of a mesh (thesis 4.3.2), from its own base complex.
inline double quasi_complexity(const Quad_mesh& m, bool count_start_position = false) {
  const Base_complex bc = compute_base_complex(m);
  const Separatrix_coordinates c = compute_separatrix_coordinates(m, bc);
  double u = 0;
  for (index_t i = 0; i < c.size(); ++i) u += std::log2(double(c.length(i) + (count_start_position ? 1 : 0)));
  return u;
}

//! Why a sub-mesh is a leaf of the recursion.
enum class Cut_stop {
  simple_enough,            //!< U < χ
  no_terminals,             //!< fewer than two extraordinary vertices
  cut_does_not_divide       //!< the min cut leaves one side without faces
};

//! A leaf of the recursion: a sub-mesh whose maps lead to the input mesh.
struct Cut_sub_mesh : Sub_mesh {
  //! V_i: the input vertices of this sub-mesh (ascending), a partition of the input's
  //! vertices with faces (file comment).
  std::vector<index_t> vertices;
  double quasi_complexity = 0;  //!< U
  index_t depth = 0;            //!< number of cuts above it
  Cut_stop stop = Cut_stop::simple_enough;
  std::string note;             //!< human-readable reason when not simple_enough
};

//! One cut made during the recursion (for report.json's t_cut).
struct Cut_record {
  index_t depth = 0;
  index_t faces = 0;            //!< faces of the sub-mesh that was cut
  double quasi_complexity = 0;  //!< its U
  double value = 0;             //!< min-cut value (= E(L))
  index_t cut_edges = 0;
  index_t parts = 0;            //!< sub-meshes it produced (≥ 2)
  double t_cut_ms = 0;          //!< terminals + max flow + extraction
};

struct Recursive_cut_result {
  std::vector<Cut_sub_mesh> sub_meshes;  //!< the leaves
  std::vector<Cut_record> cuts;          //!< in the order made
  //! Per input vertex: the index in `sub_meshes` of the leaf holding it (null_index for
  //! an isolated vertex).
  std::vector<index_t> vertex_sub_mesh;
  //! True when every leaf has U < χ.
  bool all_simple() const {
    for (const auto& s : sub_meshes)
      if (s.stop != Cut_stop::simple_enough) return false;
    return true;
  }
};

//! Cuts `m` until every sub-mesh has U < χ or cannot be cut further. Each connected
//! component of `m` starts as its own sub-mesh; isolated vertices belong to none.
//! \post every face of `m` is in exactly one sub-mesh; every sub-mesh is connected
//! \throws Invalid_parameter when χ is not positive
inline Recursive_cut_result cut_mesh_recursively(const Quad_mesh& m, const Recursive_cut_options& o = {}) {
  if (!(o.chi > 0)) throw Invalid_parameter("cut_mesh_recursively: chi must be positive");
  using Clock = std::chrono::steady_clock;
  const Quad_topology& tm = m.topology;
  Recursive_cut_result result;
  struct Item {
    Sub_mesh sub;
    index_t depth;
    index_t id;
  };
  // owner[v]: id of the part (item) holding input vertex v.
  std::vector<index_t> owner(tm.num_vertices(), null_index);
  index_t next_id = 0;
  const Particle_set particles = o.complexity == Sub_mesh_complexity::restricted
                                     ? make_particle_set(m, o.feature_particles) : Particle_set{};
  std::vector<Item> stack;
  {
    std::vector<Sub_mesh> parts = extract_sub_meshes(m, std::vector<char>(tm.num_faces(), 1));
    std::vector<Item> items;
    for (Sub_mesh& p : parts) {
      const index_t id = next_id++;
      for (index_t v : p.vertex_to_parent) owner[v] = id;
      items.push_back({std::move(p), 0, id});
    }
    for (auto it = items.rbegin(); it != items.rend(); ++it) stack.push_back(std::move(*it));
  }
  std::vector<index_t> leaf_of_id;
  std::vector<signed char> label(tm.num_vertices(), -1);
  std::vector<index_t> best_rank(tm.num_vertices(), null_index);
  while (!stack.empty()) {
    Item item = std::move(stack.back());
    stack.pop_back();
    const Quad_mesh& sm = item.sub.mesh;
    const double u = o.complexity == Sub_mesh_complexity::own_mesh
                         ? quasi_complexity(sm, o.count_start_position)
                         : quasi_complexity(m,
                                            compute_sub_mesh_base_complex(m, owner, item.id,
                                                                          seeds_in_part(tm, particles, owner, item.id),
                                                                          particles.stop_vertex),
                                            o.count_start_position);
    auto leaf = [&](Cut_stop stop, std::string note) {
      Cut_sub_mesh s;
      static_cast<Sub_mesh&>(s) = std::move(item.sub);
      s.quasi_complexity = u;
      s.depth = item.depth;
      s.stop = stop;
      s.note = std::move(note);
      if (static_cast<index_t>(leaf_of_id.size()) <= item.id) leaf_of_id.resize(item.id + 1, null_index);
      leaf_of_id[item.id] = static_cast<index_t>(result.sub_meshes.size());
      result.sub_meshes.push_back(std::move(s));
    };
    if (u < o.chi) { leaf(Cut_stop::simple_enough, {}); continue; }
    const auto start = Clock::now();
    const Cut_terminals terms = select_terminals(sm);
    if (!terms.found()) {
      leaf(Cut_stop::no_terminals, "U = " + std::to_string(u) + " >= chi but fewer than two extraordinary vertices");
      continue;
    }
    const Mesh_cut cut = cut_mesh(sm, terms, o.energy);
    if (!cut.divides()) {
      leaf(Cut_stop::cut_does_not_divide, "U = " + std::to_string(u) + " >= chi but the min cut (value " +
                                              std::to_string(cut.value) + ") leaves one side without faces");
      continue;
    }
    std::vector<Sub_mesh> children;
    std::vector<Cut_label> child_side;
    for (Cut_label side : {Cut_label::source, Cut_label::sink}) {
      std::vector<char> selected(sm.topology.num_faces());
      for (index_t f = 0; f < sm.topology.num_faces(); ++f) selected[f] = cut.face_label[f] == side;
      for (Sub_mesh& c : extract_sub_meshes(sm, selected)) {
        compose_sub_mesh_maps(c, item.sub);
        children.push_back(std::move(c));
        child_side.push_back(side);
      }
    }
    // Vertex sets of the children (file comment): label of each input vertex from its
    // first copy in the part, then the best child holding one of its faces.
    for (index_t i = 0; i < sm.topology.num_vertices(); ++i) {
      const index_t v = item.sub.vertex_to_parent[i];
      if (owner[v] == item.id && label[v] < 0) label[v] = cut.vertex_label[i] == Cut_label::source ? 0 : 1;
    }
    const index_t nc = static_cast<index_t>(children.size());
    std::vector<index_t> child_id(nc);
    for (index_t c = 0; c < nc; ++c) child_id[c] = next_id++;
    std::vector<index_t> touched;
    for (index_t c = 0; c < nc; ++c)
      for (index_t f : children[c].face_to_parent)
        for (int k = 0; k < 4; ++k) {
          const index_t v = tm.face_vertex(f, k);
          if (owner[v] != item.id) continue;
          const index_t rank = ((child_side[c] == Cut_label::source) == (label[v] == 0) ? 0 : nc) + c;
          if (best_rank[v] == null_index) touched.push_back(v);
          if (best_rank[v] == null_index || rank < best_rank[v]) best_rank[v] = rank;
        }
    for (index_t v : touched) {
      owner[v] = child_id[best_rank[v] % nc];
      best_rank[v] = null_index;
      label[v] = -1;
    }
    Cut_record rec;
    rec.depth = item.depth;
    rec.faces = sm.topology.num_faces();
    rec.quasi_complexity = u;
    rec.value = cut.value;
    rec.cut_edges = cut.cut_edges;
    rec.parts = static_cast<index_t>(children.size());
    rec.t_cut_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    result.cuts.push_back(rec);
    for (index_t c = nc - 1; c >= 0; --c) stack.push_back({std::move(children[c]), item.depth + 1, child_id[c]});
  }
  result.vertex_sub_mesh.assign(tm.num_vertices(), null_index);
  for (index_t v = 0; v < tm.num_vertices(); ++v) {
    if (owner[v] == null_index) continue;
    const index_t leaf = leaf_of_id[owner[v]];
    result.vertex_sub_mesh[v] = leaf;
    result.sub_meshes[leaf].vertices.push_back(v);
  }
  return result;
}

} // namespace quadpart

#endif
