//! \file cut/cut_mesh.h
//! One mesh cut with graph cut (thesis 4.3.2, "Mesh-Cut Algorithm with Graph-Cut",
//! "Energy Function"): the labelling L of the mesh vertices into S and T minimising
//!
//!   E(L) = Σ_p G_p(L_p) + λ Σ_{(p,q) ∈ E} f(L_p, L_q),  f = [L_p ≠ L_q],
//!
//! with the data penalty (W_h = 80, W_l = 1, m_1 = 0.4, m_2 = 0.5, ν = (W_h − W_l)/(m_2 − m_1))
//!
//!   G_p(L_p) = W_h                         if D ≤ m_1,
//!              W_l + ν (m_2 − D)           if m_1 < D ≤ m_2,
//!              W_l                         if D > m_2,
//!   D = D(L_p, p) = 1 − dst(L_p, p) / (dst(S, p) + dst(T, p)),
//!
//! dst the geodesic distance (cut/geodesic_distances.h) to the source (L_p = S) or
//! sink (L_p = T) terminal, and (p, q) ranging over the mesh edges (the 1-ring
//! neighbours). Extraordinary vertices of the source group get D(S, p) = 1 and keep
//! D(T, p); those of the sink group get D(T, p) = 1 (doc/thesis_readings.md, 4.3.2 energy, l. 1066).
//!
//! Network (Boost.Graph, `boykov_kolmogorov_max_flow`): one node per mesh vertex plus
//! two terminal nodes s*, t*. s* → p has capacity G_p(T) (cut when p ends on the sink
//! side), p → t* has G_p(S); each mesh edge gives the arcs p → q and q → p of
//! capacity λ, each the other's reverse; every terminal arc has a reverse of capacity
//! 0. The source and sink vertices are tied to s* and t* by arcs of infinite capacity:
//! the thesis' cut *separates these terminals*, so L_S = S and L_T = T always, and the
//! minimum is over those labellings. Capacities are doubles (G_p is not an integer
//! between m_1 and m_2): the returned `value` is then the max flow, equal to E(L) up to
//! rounding (relative 1e-12 in the tests). After the run, a vertex coloured black
//! (the source tree) is labelled S, every other vertex T.
//!
//! Faces (our rule; the thesis leaves cut-crossed faces unassigned, F_1 ∪ … ≠ F, which
//! the later merging step needs but a partition into sub-meshes does not): a face goes
//! to the side of the majority of its four vertices; on a 2–2 tie, to the source side.
//! A fixed side keeps a cut that runs straight across a poly-chord straight (the whole
//! strip goes to S); a per-face tie-break (e.g. the side of the smallest vertex) makes
//! it a staircase, whose concave corners are boundary vertices of valence 4, i.e.
//! extraordinary vertices of the sub-mesh that start separatrices (measured on
//! drillhole at χ = 20: 117 sub-meshes with n_j = 529 against 82 and 436).
#ifndef QUADPART_CUT_CUT_MESH_H
#define QUADPART_CUT_CUT_MESH_H

#include <quadpart/cut/geodesic_distances.h>
#include <quadpart/cut/select_terminals.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace quadpart {

//! Side of the cut.
enum class Cut_label : std::uint8_t { source, sink };

//! Coefficients of the energy (thesis 4.3.2, "In this study, the coefficients are set to").
struct Mesh_cut_options {
  double w_high = 80;  //!< W_h
  double w_low = 1;    //!< W_l
  double m1 = 0.4;     //!< m_1
  double m2 = 0.5;     //!< m_2
  double lambda = 1;   //!< λ, weight of the smoothness term
  //! ν = (W_h − W_l)/(m_2 − m_1), the slope between m_1 and m_2.
  double nu() const { return (w_high - w_low) / (m2 - m1); }
};

//! G_p for a given D = D(L_p, p) (thesis 4.3.2).
inline double cut_data_penalty(double D, const Mesh_cut_options& o = {}) {
  if (D <= o.m1) return o.w_high;
  if (D <= o.m2) return o.w_low + o.nu() * (o.m2 - D);
  return o.w_low;
}

//! Per vertex, G_p(S) and G_p(T) (the EV update of the doc/thesis_readings.md applied).
struct Cut_data_term {
  std::vector<double> source_cost;  //!< G_p(S): paid when p is labelled S
  std::vector<double> sink_cost;    //!< G_p(T): paid when p is labelled T
};

//! The data term for terminals `terms`.
//! \pre `m` connected (every vertex with a face reaches both terminals)
//! \throws Invalid_input when a vertex with a face does not reach a terminal
inline Cut_data_term compute_cut_data_term(const Quad_mesh& m, const Cut_terminals& terms,
                                           const Mesh_cut_options& o = {}) {
  const Quad_topology& t = m.topology;
  const index_t nv = t.num_vertices();
  // Only the ratio of ds and dt matters: lengths in a unit whose squares stay finite.
  const std::vector<double> length = internal::scaled_edge_lengths(m, safe_scale(m.points));
  const std::vector<double> ds = compute_geodesic_distances(m, length, {terms.source});
  const std::vector<double> dt = compute_geodesic_distances(m, length, {terms.sink});
  std::vector<signed char> group(nv, -1);
  for (index_t v : terms.source_group) group[v] = 0;
  for (index_t v : terms.sink_group) group[v] = 1;
  Cut_data_term g;
  g.source_cost.assign(nv, o.w_low);
  g.sink_cost.assign(nv, o.w_low);
  for (index_t p = 0; p < nv; ++p) {
    if (t.is_isolated(p)) continue;  // no edge, no path: never cut, costs W_l either way
    if (ds[p] == unreachable_distance || dt[p] == unreachable_distance)
      throw Invalid_input("cut_mesh: vertex " + std::to_string(p) + " is not connected to both terminals");
    const double sum = ds[p] + dt[p];  // > 0: the terminals differ
    double d_source = 1 - ds[p] / sum, d_sink = 1 - dt[p] / sum;
    if (group[p] == 0) d_source = 1;
    if (group[p] == 1) d_sink = 1;
    g.source_cost[p] = cut_data_penalty(d_source, o);
    g.sink_cost[p] = cut_data_penalty(d_sink, o);
  }
  return g;
}

//! E(L) of any labelling (thesis 4.3.2).
inline double cut_energy(const Quad_mesh& m, const Cut_data_term& g, const std::vector<Cut_label>& label,
                         const Mesh_cut_options& o = {}) {
  const Quad_topology& t = m.topology;
  double e = 0;
  for (index_t p = 0; p < t.num_vertices(); ++p)
    e += label[p] == Cut_label::source ? g.source_cost[p] : g.sink_cost[p];
  for (index_t k = 0; k < t.num_edges(); ++k)
    if (label[t.edge_vertex(k, 0)] != label[t.edge_vertex(k, 1)]) e += o.lambda;
  return e;
}

//! Face sides by majority of their vertices, 2–2 ties to the source side.
inline std::vector<Cut_label> assign_faces_to_sides(const Quad_topology& t, const std::vector<Cut_label>& label) {
  std::vector<Cut_label> side(t.num_faces());
  for (index_t f = 0; f < t.num_faces(); ++f) {
    int sources = 0;
    for (int k = 0; k < 4; ++k) sources += label[t.face_vertex(f, k)] == Cut_label::source;
    side[f] = sources >= 2 ? Cut_label::source : Cut_label::sink;
  }
  return side;
}

//! Result of one cut.
struct Mesh_cut {
  Cut_terminals terminals;
  std::vector<Cut_label> vertex_label;  //!< #V: L_p
  std::vector<Cut_label> face_label;    //!< #F: side of each face (rule in the file comment)
  double value = 0;                     //!< the max flow = min cut = E(L)
  index_t cut_edges = 0;                //!< mesh edges with L_p ≠ L_q
  //! True when both sides hold vertices and faces: the cut divides the mesh.
  bool divides() const {
    auto has = [](const std::vector<Cut_label>& l, Cut_label x) { return std::find(l.begin(), l.end(), x) != l.end(); };
    return has(face_label, Cut_label::source) && has(face_label, Cut_label::sink);
  }
};

namespace internal {

using Cut_network_traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
struct Cut_arc {
  double capacity = 0;
  double residual = 0;
  Cut_network_traits::edge_descriptor reverse;
};
using Cut_network = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property, Cut_arc>;

inline void add_arc_pair(Cut_network& g, index_t a, index_t b, double ab, double ba) {
  auto e = boost::add_edge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), g).first;
  auto r = boost::add_edge(static_cast<std::size_t>(b), static_cast<std::size_t>(a), g).first;
  g[e].capacity = ab;
  g[r].capacity = ba;
  g[e].reverse = r;
  g[r].reverse = e;
}

} // namespace internal

//! The minimum-energy cut for given terminals.
//! \pre terms.found(), source ≠ sink; `m` connected
//! \throws Invalid_parameter on bad terminals or coefficients
inline Mesh_cut cut_mesh(const Quad_mesh& m, const Cut_terminals& terms, const Mesh_cut_options& o = {}) {
  const Quad_topology& t = m.topology;
  const index_t nv = t.num_vertices();
  if (!terms.found() || terms.source == terms.sink || terms.source < 0 || terms.sink < 0 || terms.source >= nv ||
      terms.sink >= nv)
    throw Invalid_parameter("cut_mesh: source and sink must be two different vertices");
  if (!(o.m1 < o.m2) || !(o.w_low >= 0) || !(o.w_high >= o.w_low) || !(o.lambda >= 0))
    throw Invalid_parameter("cut_mesh: need m1 < m2, 0 <= W_l <= W_h, lambda >= 0");
  const Cut_data_term g = compute_cut_data_term(m, terms, o);

  const index_t s_node = nv, t_node = nv + 1;
  internal::Cut_network net(static_cast<std::size_t>(nv + 2));
  const double hard = std::numeric_limits<double>::infinity();
  for (index_t p = 0; p < nv; ++p) {
    internal::add_arc_pair(net, s_node, p, p == terms.source ? hard : g.sink_cost[p], 0);
    internal::add_arc_pair(net, p, t_node, p == terms.sink ? hard : g.source_cost[p], 0);
  }
  for (index_t k = 0; k < t.num_edges(); ++k)
    internal::add_arc_pair(net, t.edge_vertex(k, 0), t.edge_vertex(k, 1), o.lambda, o.lambda);

  std::vector<boost::default_color_type> colour(nv + 2);
  const auto index = get(boost::vertex_index, net);
  const double flow = boost::boykov_kolmogorov_max_flow(
      net, get(&internal::Cut_arc::capacity, net), get(&internal::Cut_arc::residual, net),
      get(&internal::Cut_arc::reverse, net), boost::make_iterator_property_map(colour.begin(), index), index,
      static_cast<std::size_t>(s_node), static_cast<std::size_t>(t_node));

  Mesh_cut cut;
  cut.terminals = terms;
  cut.value = flow;
  cut.vertex_label.resize(nv);
  for (index_t p = 0; p < nv; ++p)
    cut.vertex_label[p] = colour[p] == boost::black_color ? Cut_label::source : Cut_label::sink;
  // The hard arcs keep the terminals on their sides; a free vertex with a face
  // unreachable from both trees still gets T, as BK's colour says.
  for (index_t k = 0; k < t.num_edges(); ++k)
    cut.cut_edges += cut.vertex_label[t.edge_vertex(k, 0)] != cut.vertex_label[t.edge_vertex(k, 1)];
  cut.face_label = assign_faces_to_sides(t, cut.vertex_label);
  return cut;
}

//! Selects the terminals (cut/select_terminals.h) and cuts. When `m` has fewer than
//! two extraordinary vertices nothing is cut: every label is S and `terminals.found()`
//! is false.
inline Mesh_cut cut_mesh(const Quad_mesh& m, const Mesh_cut_options& o = {}) {
  Cut_terminals terms = select_terminals(m);
  if (!terms.found()) {
    Mesh_cut cut;
    cut.terminals = terms;
    cut.vertex_label.assign(m.topology.num_vertices(), Cut_label::source);
    cut.face_label.assign(m.topology.num_faces(), Cut_label::source);
    return cut;
  }
  return cut_mesh(m, terms, o);
}

} // namespace quadpart

#endif
