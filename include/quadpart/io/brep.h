//! \file io/brep.h
//! `Brep`: the boundary representation that the CAD writers put into STEP and IGES
//! (io/write_step.h, io/write_iges.h), made from fitted quad patches (io/patch_brep.h) or
//! from the trimmed surfaces of bi-monotone partitions (io/partition_brep.h): one vertex
//! per node of the layout graph (layout/layout_graph.h), one edge per chain between two
//! nodes with its 3D curve and a parameter-space curve (pcurve) on each face it bounds,
//! one face per patch or partition bounded by a loop of oriented edges, one shell per
//! mesh component (closed: a solid; open: its free edges are the mesh boundary).
//!
//! Pcurves are degree-1 B-splines in the face surface's (u, v), their knots at the
//! chain's vertices: a patch or partition boundary runs along grid lines, which are
//! isoparametric lines of its surface, so each straight run of a pcurve is exact. The 3D
//! curve C is the image of the pcurve on the surface of the edge's owner (the face on the
//! left of the chain, on the mesh boundary the only one): S_owner(pcurve(t)) = C(t); on
//! the other face the two surfaces may differ by their fits' difference, `Brep_edge::gap`.
#ifndef QUADPART_IO_BREP_H
#define QUADPART_IO_BREP_H

#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/trim_curve.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/safe_scale.h>
#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace quadpart {

//! Edge k is chain k of the layout graph; it runs from vertex `start` to vertex `end`.
struct Brep_edge {
  index_t start = null_index, end = null_index;
  Bspline_curve curve;  //!< the 3D curve over [parameters.front(), parameters.back()]
  //! The faces on the left and on the right of the chain (null_index on the mesh boundary).
  std::array<index_t, 2> faces{null_index, null_index};
  index_t owner = null_index;  //!< the face whose surface gives `curve`
  //! Quad-patch B-reps: the side of the owner's surface that the edge lies on.
  Side side = Side::u_min;
  //! The curve parameters t_0 < t_1 < … of the chain's vertices (knots of the pcurves).
  std::vector<double> parameters;
  //! The pcurve on faces[s]: the (u, v) of the chain's vertices, from start to end.
  std::array<std::vector<Parameter_point>, 2> pcurves;
  std::vector<index_t> mesh_vertices;  //!< the chain's vertices, from start to end
  double gap = 0;  //!< max sampled |S_f(pcurve_f(t)) − C(t)| over both faces
};

//! An edge as a face's loop uses it: `forward` when the loop runs from its start to its
//! end; `pcurve`: the index s of the edge's pcurve (and of faces[s]) on this face.
struct Brep_oriented_edge {
  index_t edge = null_index;
  bool forward = true;
  int pcurve = 0;
};

//! Face p is patch (or partition) p on `surfaces[p]`; `loop` runs counter-clockwise in
//! the surface's (u, v). `same_sense`: the surface normal S_u × S_v is the face's outward
//! (closed shells) or front (open shells) normal.
struct Brep_face {
  index_t patch = null_index;
  bool same_sense = true;
  std::vector<Brep_oriented_edge> loop;
};

//! The faces of one mesh component.
struct Brep_shell {
  index_t component = null_index;
  bool closed = false;  //!< the component has no mesh boundary: a solid
  std::vector<index_t> faces;
};

struct Brep {
  //! Faces of bi-monotone partitions (trimmed surfaces, named 'partition k' in STEP)
  //! rather than of quad patches (whole surfaces, 'patch k').
  bool trimmed = false;
  std::vector<Vec3> vertices;               //!< vertex k is node k of the layout graph
  std::vector<index_t> vertex_mesh_vertex;  //!< its mesh vertex
  //! Largest distance from a vertex to the ends of its edges' curves and pcurve images.
  std::vector<double> vertex_gap;
  std::vector<Brep_edge> edges;
  std::vector<Brep_face> faces;
  std::vector<Bspline_surface> surfaces;  //!< the faces' surfaces, clamped (exact conversion)
  std::vector<Brep_shell> shells;         //!< by component
  double diagonal = 0;                    //!< bounding-box diagonal of the mesh
  double max_edge_gap() const {
    double g = 0;
    for (const Brep_edge& e : edges) g = std::max(g, e.gap);
    return g;
  }
  double max_vertex_gap() const {
    double g = 0;
    for (double x : vertex_gap) g = std::max(g, x);
    return g;
  }
  std::size_t num_closed_shells() const {
    return static_cast<std::size_t>(std::count_if(shells.begin(), shells.end(), [](const Brep_shell& s) { return s.closed; }));
  }
  //! Edges used by one face only: the chains on the mesh boundary, a shell's free edges.
  std::size_t num_boundary_edges() const {
    return static_cast<std::size_t>(std::count_if(edges.begin(), edges.end(), [](const Brep_edge& e) {
      return e.faces[0] == null_index || e.faces[1] == null_index;
    }));
  }
};

namespace internal {

//! Evaluates the degree-1 pcurve (`knots` t_k, points `p`) at t.
inline Parameter_point pcurve_point(const std::vector<double>& knots, const std::vector<Parameter_point>& p, double t) {
  std::size_t k = static_cast<std::size_t>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin());
  k = std::min(std::max<std::size_t>(k, 1), knots.size() - 1);
  const double w = (t - knots[k - 1]) / (knots[k] - knots[k - 1]);
  return {(1 - w) * p[k - 1].u + w * p[k].u, (1 - w) * p[k - 1].v + w * p[k].v};
}

//! The edge gap on the face that is not the owner, sampled (`samples` points per pcurve
//! segment), and the vertex gaps; the vertices are placed before.
inline void measure_brep_gaps(Brep& brep, int samples) {
  for (Brep_edge& e : brep.edges) {
    const int os = e.faces[0] == e.owner ? 0 : 1, other = 1 - os;
    if (e.faces[other] == null_index) continue;
    const Bspline_surface& so = brep.surfaces[e.owner];
    const Bspline_surface& sb = brep.surfaces[e.faces[other]];
    for (std::size_t k = 0; k + 1 < e.parameters.size(); ++k)
      for (int q = 0; q <= samples; ++q) {
        const double x = e.parameters[k] + (e.parameters[k + 1] - e.parameters[k]) * q / samples;
        const Parameter_point a = pcurve_point(e.parameters, e.pcurves[os], x), b = pcurve_point(e.parameters, e.pcurves[other], x);
        e.gap = std::max(e.gap, norm(sb.evaluate(b.u, b.v) - so.evaluate(a.u, a.v)));
      }
  }
  brep.vertex_gap.assign(brep.vertices.size(), 0.0);
  for (const Brep_edge& e : brep.edges)
    for (int end = 0; end < 2; ++end) {
      const index_t n = end ? e.end : e.start;
      double& gap = brep.vertex_gap[n];
      gap = std::max(gap, norm((end ? e.curve.control_points().back() : e.curve.control_points().front()) - brep.vertices[n]));
      for (int s = 0; s < 2; ++s)
        if (e.faces[s] != null_index) {
          const Parameter_point q = end ? e.pcurves[s].back() : e.pcurves[s].front();
          gap = std::max(gap, norm(brep.surfaces[e.faces[s]].evaluate(q.u, q.v) - brep.vertices[n]));
        }
    }
}

//! Each vertex: the end point of the first edge curve (in chain order) that ends there.
inline void place_brep_vertices(Brep& brep, std::size_t num_nodes) {
  brep.vertices.assign(num_nodes, Vec3{});
  std::vector<char> placed(num_nodes, 0);
  for (const Brep_edge& e : brep.edges) {
    if (!placed[e.start]) brep.vertices[e.start] = e.curve.control_points().front(), placed[e.start] = 1;
    if (!placed[e.end]) brep.vertices[e.end] = e.curve.control_points().back(), placed[e.end] = 1;
  }
}

//! Bounding-box diagonal, its squares taken on points scaled by a power of two
//! (mesh/safe_scale.h); infinite only beyond the largest double.
inline double brep_diagonal(const std::vector<Vec3>& points) {
  if (points.empty()) return 0;
  Vec3 lo = points.front(), hi = lo;
  for (const Vec3& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double s = safe_scale(points);
  return norm(hi * s - lo * s) / s;
}

//! `fraction` of the diagonal `diagonal` as a finite length (the largest double at most;
//! `fraction` itself for an empty or flat-to-a-point mesh).
inline double brep_length(double diagonal, double fraction) {
  if (!(diagonal > 0)) return fraction;
  return std::min(fraction * diagonal, std::numeric_limits<double>::max());
}

//! Enclosed volume of the faces of each component (divergence theorem, quads split along
//! diagonal 0–2, about the component's first vertex to keep the sums small), in the units
//! of the points scaled by `safe_scale`: its sign tells the orientation.
inline std::vector<double> component_volumes(const Quad_mesh& m) {
  const Quad_topology& t = m.topology;
  const double s = safe_scale(m.points);  // cubes of coordinates: only the signs are used
  std::vector<double> volume(static_cast<std::size_t>(t.num_components()), 0.0);
  std::vector<index_t> origin(volume.size(), null_index);
  for (index_t f = 0; f < t.num_faces(); ++f) {
    const index_t c = t.face_component(f);
    if (origin[c] == null_index) origin[c] = t.face_vertex(f, 0);
    const Vec3 o = m.points[origin[c]] * s;
    const Vec3 a = m.points[t.face_vertex(f, 0)] * s - o, b = m.points[t.face_vertex(f, 1)] * s - o,
               c2 = m.points[t.face_vertex(f, 2)] * s - o, d = m.points[t.face_vertex(f, 3)] * s - o;
    volume[c] += (dot(a, cross(b, c2)) + dot(a, cross(c2, d))) / 6;
  }
  return volume;
}


//! The length uncertainty a B-rep file states (STEP UNCERTAINTY_MEASURE_WITH_UNIT, IGES
//! Global parameter 19): the largest measured gap of its edges and vertices, at least
//! 1e-12 of the diagonal (the rounding of evaluating curves and surfaces) and at most
//! `fraction` of it (a larger gap a reader widens the edge's tolerance to).
inline double brep_uncertainty(const Brep& brep, double fraction) {
  const double gap = std::max(brep.max_edge_gap(), brep.max_vertex_gap());
  return std::min(brep_length(brep.diagonal, fraction), std::max(gap, brep_length(brep.diagonal, std::min(1e-12, fraction))));
}

//! Shells by component (`component[p]`: face p's), closed unless an edge of the component
//! has one face only; each face on a closed component whose faces point inwards (negative
//! enclosed volume) flagged reversed (`same_sense` false), so that solids have outward
//! normals; open components keep the mesh's orientation. Components without faces get
//! no shell.
inline void make_brep_shells(Brep& brep, const Quad_mesh& m, const std::vector<index_t>& component) {
  const std::vector<double> volume = component_volumes(m);
  std::vector<char> open(volume.size(), 0);
  for (const Brep_edge& e : brep.edges)
    if (e.faces[0] == null_index || e.faces[1] == null_index) open[component[e.owner]] = 1;
  brep.shells.resize(volume.size());
  for (std::size_t k = 0; k < volume.size(); ++k) {
    brep.shells[k].component = static_cast<index_t>(k);
    brep.shells[k].closed = !open[k];
  }
  for (std::size_t p = 0; p < brep.faces.size(); ++p) {
    const index_t comp = component[p];
    brep.faces[p].patch = static_cast<index_t>(p);
    brep.faces[p].same_sense = open[comp] || volume[comp] >= 0;
    brep.shells[comp].faces.push_back(static_cast<index_t>(p));
  }
  brep.shells.erase(std::remove_if(brep.shells.begin(), brep.shells.end(), [](const Brep_shell& s) { return s.faces.empty(); }),
                    brep.shells.end());
}

} // namespace internal
} // namespace quadpart

#endif
