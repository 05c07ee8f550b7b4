//! \file optimisation/integrate_feature_curves.h
//! Feature curves (structure/extract_feature_curves.h) as input of the SC tracer (thesis
//! 4.2.2.3).
//!
//! Integration (thesis 4.2.2.3, types 1–3; reference/doc/thesis_readings.md, type 3): every curve
//! becomes a fixed path of the tracer, on the graph from the start. At each regular end
//! a seed continues straight on, outward, away from the curve (type 2: one seed, type 3:
//! two, type 1 and closed curves: none); where the outward edge does not exist (mesh
//! boundary) or is already on a curve, no seed is needed. Interior vertices of a curve
//! are regular (the walk stops at extraordinary vertices), so a type-3 curve is a
//! straight line through regular vertices only, continued by its two seeds like a
//! motorcycle track.
#ifndef QUADPART_OPTIMISATION_INTEGRATE_FEATURE_CURVES_H
#define QUADPART_OPTIMISATION_INTEGRATE_FEATURE_CURVES_H

#include <quadpart/mesh/quad_topology.h>
#include <quadpart/structure/extract_feature_curves.h>
#include <quadpart/tracing/motorcycle_rules.h>

#include <algorithm>
#include <vector>

namespace quadpart {

//! The tracer input of thesis 4.2.2.3: the curves as fixed paths, seeds continuing
//! outward from their regular ends. Appends to `o`.
inline void integrate_feature_curves(const Quad_topology& t, const std::vector<Feature_curve>& curves,
                                     Tracing_options& o) {
  std::vector<char> on_curve(t.num_edges(), 0);
  for (const Feature_curve& c : curves) {
    o.fixed_paths.push_back(c.halfedges);
    for (index_t h : c.halfedges) on_curve[t.edge(h)] = 1;
  }
  std::vector<index_t> seeds;
  for (const Feature_curve& c : curves) {
    if (c.type == Feature_curve_type::closed) continue;
    // Outward: straight on after the last halfedge, and after the first one reversed.
    for (index_t h : {c.halfedges.back(), t.twin(c.halfedges.front())}) {
      const index_t v = t.target(h);
      if (t.is_extraordinary(v) || t.is_boundary_vertex(v)) continue;
      const index_t s = t.straight(h);
      if (s == null_index || t.is_boundary_edge(t.edge(s)) || on_curve[t.edge(s)]) continue;
      seeds.push_back(s);
    }
  }
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  o.extra_seeds.insert(o.extra_seeds.end(), seeds.begin(), seeds.end());
}

} // namespace quadpart

#endif
