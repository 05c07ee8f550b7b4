//! \file enumeration/feature_curve_particles.h
//! Feature curves in the enumeration (thesis 4.3.3, "Integration of Feature Curves",
//! Fig. 4.27): highly curved regions that the particles of the extraordinary vertices
//! cannot reach get particles of their own.
//!
//! A feature curve (structure/extract_feature_curves.h) is a straight chain of edges
//! in one parametric direction with θ(e) > ρ (`feature_curve_angle`, degrees), at least
//! τ edges long (`min_feature_length`). It is kept here when it is *not close to an
//! extraordinary vertex*: walking on from each of its two ends along its own direction
//! ("in the same parametric direction"), more than ζ edges (`ev_clearance`) are passed
//! before an extraordinary vertex is met. A curve with an extraordinary end (types 1 and
//! 2 of 4.2.2.3) is at distance 0 and left out, since that vertex's particle traces it.
//! Closed curves have no ends; they are left out too (our reading: a loop without
//! extraordinary vertex is the ring of a tube, which a particle pair would close into an
//! annulus).
//!
//! Each kept curve gets "two particles moving in opposite directions ... next to the
//! middle of the feature curve": at its middle vertex v_{⌊m/2⌋} (a regular interior
//! vertex, the walk stops at extraordinary vertices), one seed along the curve forward
//! and one backward. They are enumerated like the other particles
//! (cut/sub_mesh_base_complex.h: their seed vertex is a stop vertex, traced from the
//! start, as a seed vertex of the tracer).
#ifndef QUADPART_ENUMERATION_FEATURE_CURVE_PARTICLES_H
#define QUADPART_ENUMERATION_FEATURE_CURVE_PARTICLES_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/structure/extract_feature_curves.h>

#include <algorithm>
#include <vector>

namespace quadpart {

//! ρ, τ, ζ of thesis 4.3.3 (doc/decisions.md: feature_curve_angle 45 for enum, min_feature_length 8,
//! ev_clearance 10).
struct Feature_particle_parameters {
  double angle = 45.0;         //!< ρ, degrees
  std::size_t min_length = 8;  //!< τ, edges
  index_t ev_clearance = 10;   //!< ζ, edges
};

//! The kept curves and their particles.
struct Feature_curve_particles {
  std::vector<Feature_curve> curves;  //!< kept curves, in extraction order
  std::vector<index_t> seeds;         //!< two seed halfedges per kept curve (forward, backward)
  std::size_t extracted = 0;          //!< curves found with θ > ρ and length ≥ τ
  std::size_t left_out = 0;           //!< of those, left out: within ζ of an extraordinary vertex, closed, or sharing a middle vertex
};

//! Edges walked straight on from target(h) along h's direction before an extraordinary
//! vertex is met, counting from target(h) (0 when it is extraordinary); `limit + 1` when
//! none is met within `limit` edges, or the walk ends at the boundary first.
inline index_t edges_to_extraordinary_vertex(const Quad_topology& t, index_t h, index_t limit) {
  for (index_t d = 0; d <= limit; ++d) {
    if (t.is_extraordinary(t.target(h))) return d;
    h = t.straight(h);
    if (h == null_index) break;
  }
  return limit + 1;
}

//! Places the feature-curve particles of thesis 4.3.3.
//! \param theta θ(e) in degrees per edge
//! \throws Invalid_parameter for a negative ζ or τ < 1
inline Feature_curve_particles place_feature_curve_particles(const Quad_topology& t, const std::vector<double>& theta,
                                                             const Feature_particle_parameters& p = {}) {
  if (p.ev_clearance < 0) throw Invalid_parameter("ev_clearance must not be negative");
  Feature_curve_parameters fp;
  fp.angle = p.angle;
  fp.min_length = p.min_length;
  Feature_curve_particles out;
  std::vector<char> used_vertex(t.num_vertices(), 0);
  for (Feature_curve& c : extract_feature_curves(t, theta, fp)) {
    ++out.extracted;
    const bool far = c.type != Feature_curve_type::closed && c.length() >= 2 &&
                     edges_to_extraordinary_vertex(t, c.halfedges.back(), p.ev_clearance) > p.ev_clearance &&
                     edges_to_extraordinary_vertex(t, t.twin(c.halfedges.front()), p.ev_clearance) > p.ev_clearance;
    const std::size_t mid = c.length() / 2;
    if (!far || used_vertex[c.vertices[mid]]) {
      ++out.left_out;
      continue;
    }
    used_vertex[c.vertices[mid]] = 1;
    out.seeds.push_back(c.halfedges[mid]);
    out.seeds.push_back(t.twin(c.halfedges[mid - 1]));
    out.curves.push_back(std::move(c));
  }
  return out;
}

} // namespace quadpart

#endif
