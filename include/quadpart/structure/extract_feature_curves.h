//! \file structure/extract_feature_curves.h
//! Feature curves (FC, thesis 4.2.2.3): extraction from the dihedral angles and chaining
//! of user feature edges into straight curves of the mesh. In the structure layer, so that
//! the path-flipping pipeline (optimisation/integrate_feature_curves.h: the curves as
//! tracer input, 4.2.2.3) and the enumeration (enumeration/feature_curve_particles.h:
//! feature-curve particles, 4.3.3) both use them.
//!
//! Extraction: H = the edges with θ > ρ, edges at an extraordinary vertex first, then by
//! θ descending (ties by edge id). From the first edge of H, walk straight on in both
//! directions (`Quad_topology::straight`) through edges of H only; the two walks make
//! one curve. Curves shorter than τ edges are discarded. The curve's edges, and for a
//! kept curve the edges of H parallel to it in the quads it bounds ("tagged": of the
//! thesis' "edges sharing a quad" we tag the opposite ones only, so that crossing curves
//! stay whole), leave H; repeat until H is empty. A walk that comes back to its start closes the curve.
#ifndef QUADPART_STRUCTURE_EXTRACT_FEATURE_CURVES_H
#define QUADPART_STRUCTURE_EXTRACT_FEATURE_CURVES_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! The types of thesis 4.2.2.3, by the curve's ends.
enum class Feature_curve_type : std::uint8_t {
  type1,  //!< both ends extraordinary
  type2,  //!< one end extraordinary, the other regular
  type3,  //!< both ends regular (or on the mesh boundary)
  closed  //!< a closed loop (a type 3 the thesis treats apart)
};

//! A feature curve ⟨v_1, e_1, …, e_{m−1}, v_m⟩: `halfedges[i]` runs from `vertices[i]`
//! to `vertices[i+1]`; for a closed curve `vertices.back() == vertices.front()`.
struct Feature_curve {
  std::vector<index_t> vertices;
  std::vector<index_t> halfedges;
  Feature_curve_type type = Feature_curve_type::type3;
  bool from_user = false; //!< chained from user feature edges
  std::size_t length() const { return halfedges.size(); }
};

//! Parameters of the extraction (doc/decisions.md: feature_curve_angle, min_feature_length).
struct Feature_curve_parameters {
  double angle = 23.0;          //!< ρ in degrees: edges with θ > ρ are feature edges
  std::size_t min_length = 8;   //!< τ in edges: shorter curves are discarded
  bool tag_neighbours = true;   //!< erase the edges of H parallel to a kept curve in its quads
};

namespace internal {

inline Feature_curve_type classify(const Quad_topology& t, const Feature_curve& c, bool closed) {
  if (closed) return Feature_curve_type::closed;
  const int ev = int(t.is_extraordinary(c.vertices.front())) + int(t.is_extraordinary(c.vertices.back()));
  return ev == 2 ? Feature_curve_type::type1 : ev == 1 ? Feature_curve_type::type2 : Feature_curve_type::type3;
}

//! Curves through the edges flagged `in_h`, grown in the order of `order`.
inline std::vector<Feature_curve> grow_curves(const Quad_topology& t, std::vector<char> in_h,
                                              const std::vector<index_t>& order, std::size_t min_length,
                                              bool tag_neighbours, bool from_user) {
  std::vector<Feature_curve> curves;
  std::vector<char> on_curve(t.num_edges(), 0);
  for (index_t e0 : order) {
    if (!in_h[e0]) continue;
    // Walk forward from h0 and backward from its twin, restricted to H.
    const index_t h0 = t.edge_halfedge(e0);
    std::vector<index_t> fwd{h0}, bwd;
    on_curve[e0] = 1;
    bool closed = false;
    auto walk = [&](index_t h, std::vector<index_t>& out) {
      for (;;) {
        const index_t n = t.straight(h);
        if (n == null_index || !in_h[t.edge(n)]) return;
        if (on_curve[t.edge(n)]) {
          if (t.edge(n) == e0 && n == h0) closed = true;
          return;
        }
        on_curve[t.edge(n)] = 1;
        out.push_back(n);
        h = n;
      }
    };
    walk(h0, fwd);
    if (!closed) walk(t.twin(h0), bwd);
    Feature_curve c;
    c.from_user = from_user;
    for (auto it = bwd.rbegin(); it != bwd.rend(); ++it) c.halfedges.push_back(t.twin(*it));
    c.halfedges.insert(c.halfedges.end(), fwd.begin(), fwd.end());
    c.vertices.push_back(t.origin(c.halfedges.front()));
    for (index_t h : c.halfedges) c.vertices.push_back(t.target(h));
    for (index_t h : c.halfedges) {
      in_h[t.edge(h)] = 0;
      on_curve[t.edge(h)] = 0;
    }
    if (c.length() < min_length) continue;
    c.type = classify(t, c, closed);
    // Tagging (our reading): the edge opposite the curve edge in each of its quads, i.e.
    // the parallel neighbours. Tagging all four edges would also cut the curves that
    // cross or meet this one (e.g. the other cube edges at a corner) one edge short.
    if (tag_neighbours)
      for (index_t h : c.halfedges)
        for (index_t s : {h, t.twin(h)})
          if (!t.is_boundary_halfedge(s)) in_h[t.edge(t.next(t.next(s)))] = 0;
    curves.push_back(std::move(c));
  }
  return curves;
}

} // namespace internal

//! Extracts the feature curves of thesis 4.2.2.3.
//! \param theta θ(e) in degrees per edge (geometry/dihedral_angles.h)
//! \param excluded optional per-edge flags of edges not to use (e.g. user curves)
inline std::vector<Feature_curve> extract_feature_curves(const Quad_topology& t, const std::vector<double>& theta,
                                                         const Feature_curve_parameters& p = {},
                                                         const std::vector<std::uint8_t>& excluded = {}) {
  if (static_cast<index_t>(theta.size()) != t.num_edges())
    throw Invalid_parameter("theta has " + std::to_string(theta.size()) + " entries for " +
                            std::to_string(t.num_edges()) + " edges");
  if (p.min_length < 1) throw Invalid_parameter("min_feature_length must be at least 1");
  std::vector<char> in_h(t.num_edges(), 0);
  std::vector<index_t> order;
  for (index_t e = 0; e < t.num_edges(); ++e)
    if (theta[e] > p.angle && !t.is_boundary_edge(e) && (excluded.empty() || !excluded[e])) {
      in_h[e] = 1;
      order.push_back(e);
    }
  auto at_ev = [&](index_t e) { return t.is_extraordinary(t.edge_vertex(e, 0)) || t.is_extraordinary(t.edge_vertex(e, 1)); };
  std::sort(order.begin(), order.end(), [&](index_t a, index_t b) {
    const bool ea = at_ev(a), eb = at_ev(b);
    if (ea != eb) return ea;
    if (theta[a] != theta[b]) return theta[a] > theta[b];
    return a < b;
  });
  return internal::grow_curves(t, std::move(in_h), order, p.min_length, p.tag_neighbours, false);
}

//! Chains user feature edges (pairs of vertex indices, as QuadWild's `.sharp` lines) into
//! straight curves through those edges, in the input order, without a length threshold
//! or tagging. Pairs that are not mesh edges are an error.
inline std::vector<Feature_curve> feature_curves_from_edges(const Quad_topology& t,
                                                            const std::vector<std::pair<index_t, index_t>>& edges) {
  std::vector<char> in_h(t.num_edges(), 0);
  std::vector<index_t> order;
  for (const auto& uv : edges) {
    const index_t u = uv.first, w = uv.second;
    if (u < 0 || w < 0 || u >= t.num_vertices() || w >= t.num_vertices() || t.is_isolated(u))
      throw Invalid_parameter("feature edge " + std::to_string(u) + " " + std::to_string(w) + ": no such vertex");
    index_t found = null_index, o = t.vertex_halfedge(u);
    for (int k = 0; k < t.valence(u); ++k, o = t.rotate_ccw(o))
      if (t.target(o) == w) found = t.edge(o);
    if (found == null_index)
      throw Invalid_parameter("feature edge " + std::to_string(u) + " " + std::to_string(w) + " is not a mesh edge");
    if (t.is_boundary_edge(found)) continue; // already a patch boundary
    in_h[found] = 1;
    order.push_back(found);
  }
  return internal::grow_curves(t, std::move(in_h), order, 1, false, true);
}

} // namespace quadpart

#endif
