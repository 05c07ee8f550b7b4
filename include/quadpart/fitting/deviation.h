//! \file fitting/deviation.h
//! `compute_deviation`: how far fitted patch surfaces are from the input mesh, both
//! ways (thesis 4.2.3, Figs. 4.13 and 4.14 show the same measure as colour maps):
//! (a) surface → mesh: every surface is sampled at its grid's data points, edge
//!     midpoints and face centres (finer with `Deviation_options::subdivision`), and
//!     each sample's distance to the input mesh is taken with CGAL's AABB tree on a
//!     triangulated copy (an interpolating surface passes through the vertices, so
//!     only samples between them say anything about it);
//! (b) mesh → surface: every vertex of a patch grid to that patch's surface, closest
//!     point by Newton iteration from its grid parameters (`closest_point`).
//! Statistics per patch and overall, max and RMS of (a), (b) and their union.
#ifndef QUADPART_FITTING_DEVIATION_H
#define QUADPART_FITTING_DEVIATION_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/closest_point.h>
#include <quadpart/fitting/internal/scaled_geometry.h>
#include <quadpart/fitting/point_grid.h>
#include <quadpart/mesh/quad_topology.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace quadpart {

//! How each quad of the input becomes triangles for the surface → mesh distance.
enum class Quad_split {
  //! All four triangles of both diagonals (default): a non-planar quad is taken as the
  //! union of its two triangulations, so the distance does not depend on an arbitrary
  //! choice of diagonal (it is the smaller of the two distances).
  both_diagonals,
  diagonal_02,  //!< triangles (0, 1, 2) and (0, 2, 3)
  diagonal_13   //!< triangles (1, 2, 3) and (1, 3, 0)
};

struct Deviation_options {
  //! Surface samples per grid edge: samples at (s / k, t / k) in grid units. 2 (the
  //! default and the minimum) gives data points, edge midpoints and face centres.
  int subdivision = 2;
  Quad_split split = Quad_split::both_diagonals;
  Closest_point_options newton;
};

//! Max and RMS of a set of distances.
struct Deviation_statistics {
  double max = 0, rms = 0, sum_of_squares = 0;
  std::size_t count = 0;
  void add(double d) {
    max = std::max(max, d);
    sum_of_squares += d * d;
    ++count;
    rms = std::sqrt(sum_of_squares / static_cast<double>(count));
  }
  void add(const Deviation_statistics& o) {
    max = std::max(max, o.max);
    sum_of_squares += o.sum_of_squares;
    count += o.count;
    rms = count ? std::sqrt(sum_of_squares / static_cast<double>(count)) : 0.0;
  }
};

struct Patch_deviation {
  Deviation_statistics surface_to_mesh, mesh_to_surface, both;
  int newton_not_converged = 0;  //!< grid vertices whose Newton iteration hit max_iterations
};

struct Deviation_report {
  double bbox_diagonal = 0;  //!< of the input mesh's points
  //! Overall: (a) over all samples of all patches; (b) over mesh vertices, each once,
  //! with the largest distance to the surfaces of the patches whose grids hold it
  //! (a vertex on a shared side must be near every surface that meets there);
  //! `both` over the union of the two sets.
  Deviation_statistics surface_to_mesh, mesh_to_surface, both;
  std::vector<Patch_deviation> patches;
  //! Per mesh vertex: (b), and the largest (a) of the samples nearest to its grid
  //! points; −1 for a vertex in no patch grid.
  std::vector<double> vertex_mesh_to_surface, vertex_surface_to_mesh;
  //! `d` relative to the bounding-box diagonal.
  double relative(double d) const { return bbox_diagonal > 0 ? d / bbox_diagonal : 0.0; }
  //! The larger of the two per-vertex distances (−1 outside every patch).
  double vertex_distance(index_t v) const { return std::max(vertex_mesh_to_surface[v], vertex_surface_to_mesh[v]); }
};

namespace internal {

//! Distance queries to a quad mesh through a CGAL AABB tree of its triangles.
class Mesh_distance {
public:
  Mesh_distance(const Quad_mesh& mesh, Quad_split split) : points_(mesh.points) {
    const Quad_topology& t = mesh.topology;
    auto P = [&](index_t v) { const Vec3& p = mesh.points[v]; return K::Point_3(p.x, p.y, p.z); };
    // Triangles of (nearly) zero area are left out: CGAL's closest point on a triangle
    // whose squared area underflows is NaN, and its exact predicates then raise SIGFPE
    // (found by fuzzing, issue 15). Left out: area below 1e-12 of the squared longest
    // edge, or a squared double area below 2^-900 (the points are scaled so that the
    // largest coordinate is at least 2^-64, see compute_deviation); the other split of
    // the quad and the neighbours cover what such a sliver holds.
    auto add = [&](index_t a, index_t b, index_t c) {
      const Vec3 &pa = mesh.points[a], &pb = mesh.points[b], &pc = mesh.points[c];
      const Vec3 n = cross(pb - pa, pc - pa);
      const double longest = std::max({dot(pb - pa, pb - pa), dot(pc - pb, pc - pb), dot(pa - pc, pa - pc)});
      const double nn = dot(n, n);
      if (!(nn > 0x1p-900) || nn <= 1e-24 * longest * longest) return;
      K::Triangle_3 tri(P(a), P(b), P(c));
      if (!tri.is_degenerate()) triangles_.push_back(tri);
    };
    triangles_.reserve(static_cast<std::size_t>(t.num_faces()) * (split == Quad_split::both_diagonals ? 4 : 2));
    for (index_t f = 0; f < t.num_faces(); ++f) {
      index_t v[4] = {t.face_vertex(f, 0), t.face_vertex(f, 1), t.face_vertex(f, 2), t.face_vertex(f, 3)};
      if (split != Quad_split::diagonal_13) { add(v[0], v[1], v[2]); add(v[0], v[2], v[3]); }
      if (split != Quad_split::diagonal_02) { add(v[1], v[2], v[3]); add(v[1], v[3], v[0]); }
    }
    if (!triangles_.empty()) {
      tree_.insert(triangles_.begin(), triangles_.end());
      tree_.build();
      tree_.accelerate_distance_queries();
    }
  }
  double operator()(const Vec3& q) const {
    if (!triangles_.empty()) return std::sqrt(tree_.squared_distance(K::Point_3(q.x, q.y, q.z)));
    double best = std::numeric_limits<double>::infinity();  // only zero-area faces: nearest vertex
    for (const Vec3& p : points_) best = std::min(best, norm(p - q));
    return best;
  }

private:
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Iterator = std::vector<K::Triangle_3>::const_iterator;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Iterator>>>;
  const std::vector<Vec3>& points_;
  std::vector<K::Triangle_3> triangles_;
  Tree tree_;
};

inline void unscale(Deviation_statistics& d, double s) {
  d.max = unscale(d.max, s);
  d.rms = unscale(d.rms, s);
  d.sum_of_squares = unscale(unscale(d.sum_of_squares, s), s);
}

inline void unscale(Deviation_report& r, double s) {
  r.bbox_diagonal = unscale(r.bbox_diagonal, s);
  for (Deviation_statistics* d : {&r.surface_to_mesh, &r.mesh_to_surface, &r.both}) unscale(*d, s);
  for (Patch_deviation& p : r.patches)
    for (Deviation_statistics* d : {&p.surface_to_mesh, &p.mesh_to_surface, &p.both}) unscale(*d, s);
  for (std::vector<double>* v : {&r.vertex_mesh_to_surface, &r.vertex_surface_to_mesh})
    for (double& x : *v)
      if (x >= 0) x = unscale(x, s);  // -1: in no patch
}

inline double bbox_diagonal(const std::vector<Vec3>& points) {
  if (points.empty()) return 0;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}

//! The two-way deviation of one surface, the one path of quad patches (`compute_deviation`)
//! and trimmed bi-monotone partitions (`fit_bimonotone_partitions`): a w × h grid of
//! cells in parameter space, grid point (i, j) at (i su, j sv), of which a patch uses every
//! cell and a partition its own ("the cell mask").
class Two_way_deviation {
public:
  Two_way_deviation(const Mesh_distance& to_mesh, const Bspline_surface& s, const Closest_point_options& newton,
                    Patch_deviation& pd, Deviation_report& rep)
      : to_mesh_(to_mesh), s_(s), newton_(newton), pd_(pd), rep_(rep) {}

  //! (a) surface → mesh: samples at (r / sub, t / sub) in grid units, parameters clamped to
  //! [0, U] × [0, V], wherever a cell around the sample is `occupied(i, j)`. Each distance
  //! also colours the nearest grid vertex `vertex_at(i, j)` (null_index: none).
  template <class Occupied, class VertexAt>
  void sample_surface(long w, long h, double su, double sv, double U, double V, int sub, Occupied occupied,
                      VertexAt vertex_at) {
    for_each_sample(w, h, sub, occupied, [&](long r, long t) {
      const double gi = static_cast<double>(r) / sub, gj = static_cast<double>(t) / sub;
      const double d = to_mesh_(s_.evaluate(std::min(gi * su, U), std::min(gj * sv, V)));
      pd_.surface_to_mesh.add(d);
      const index_t near = vertex_at((r + sub / 2) / sub, (t + sub / 2) / sub);
      if (near != null_index) rep_.vertex_surface_to_mesh[near] = std::max(rep_.vertex_surface_to_mesh[near], d);
    });
  }
  //! The samples of (a): `f(r, t)` for every (r / sub, t / sub) in grid units, row by row,
  //! where a cell around it is `occupied(i, j)` (also what the tolerance-driven fit of
  //! fit_bimonotone_partitions.h checks).
  template <class Occupied, class F>
  static void for_each_sample(long w, long h, int sub, Occupied occupied, F f) {
    for (long t = 0; t <= sub * h; ++t)
      for (long r = 0; r <= sub * w; ++r) {
        bool inside = false;
        for (long ci = (r % sub ? r / sub : r / sub - 1); ci <= r / sub && !inside; ++ci)
          for (long cj = (t % sub ? t / sub : t / sub - 1); cj <= t / sub && !inside; ++cj) inside = occupied(ci, cj);
        if (inside) f(r, t);
      }
  }
  //! (b) mesh → surface: vertex v at `p`, closest point by Newton iteration from (u0, v0).
  void add_vertex(index_t v, const Vec3& p, double u0, double v0) {
    const Closest_point c = closest_point(s_, p, u0, v0, newton_);
    pd_.mesh_to_surface.add(c.distance);
    pd_.newton_not_converged += !c.converged;
    rep_.vertex_mesh_to_surface[v] = std::max(rep_.vertex_mesh_to_surface[v], c.distance);
  }
  //! The surface's union of both directions, and its share of the overall (a).
  void finish() {
    pd_.both.add(pd_.surface_to_mesh);
    pd_.both.add(pd_.mesh_to_surface);
    rep_.surface_to_mesh.add(pd_.surface_to_mesh);
  }

private:
  const Mesh_distance& to_mesh_;
  const Bspline_surface& s_;
  const Closest_point_options& newton_;
  Patch_deviation& pd_;
  Deviation_report& rep_;
};

//! The overall (b) and union once every surface is in.
inline void finish_deviation(Deviation_report& rep) {
  for (double d : rep.vertex_mesh_to_surface)
    if (d >= 0) rep.mesh_to_surface.add(d);
  rep.both.add(rep.surface_to_mesh);
  rep.both.add(rep.mesh_to_surface);
}

} // namespace internal

//! Deviation of `surfaces[p]` (fitted to `grids[p]`) from `mesh`, both ways. Grid point
//! (i, j) of an a × b patch has the surface parameters (i u_max / a, j v_max / b), as
//! `interpolate_patch` and `approximate_patch` place the data points.
//! \throws Invalid_parameter when the sizes disagree or subdivision < 2
inline Deviation_report compute_deviation(const Quad_mesh& mesh, const std::vector<Patch_grid>& grids,
                                          const std::vector<Bspline_surface>& surfaces,
                                          const Deviation_options& options = {}) {
  if (grids.size() != surfaces.size())
    throw Invalid_parameter("compute_deviation: " + std::to_string(grids.size()) + " grids but " +
                            std::to_string(surfaces.size()) + " surfaces");
  if (options.subdivision < 2) throw Invalid_parameter("compute_deviation: subdivision must be >= 2");
  for (std::size_t p = 0; p < surfaces.size(); ++p)
    for (const Vec3& c : surfaces[p].control_points())
      if (!is_finite(c))
        throw Invalid_parameter("compute_deviation: surface " + std::to_string(p) + " has a non-finite control point");
  // Huge or tiny coordinates: distances on the mesh scaled by a power of two, scaled back.
  // Distances to triangles raise coordinates to the fourth power: the limit is 2^64.
  const double scale = safe_scale(mesh.points, 64);
  if (scale != 1) {
    Deviation_report r = compute_deviation(internal::scaled_mesh(mesh, scale), grids,
                                           internal::scaled_surfaces(surfaces, scale), options);
    internal::unscale(r, scale);
    return r;
  }
  Deviation_report rep;
  rep.bbox_diagonal = internal::bbox_diagonal(mesh.points);
  rep.patches.resize(grids.size());
  rep.vertex_mesh_to_surface.assign(mesh.points.size(), -1.0);
  rep.vertex_surface_to_mesh.assign(mesh.points.size(), -1.0);
  const internal::Mesh_distance to_mesh(mesh, options.split);
  const int k = options.subdivision;
  for (std::size_t p = 0; p < grids.size(); ++p) {
    const Patch_grid& g = grids[p];
    internal::require_grid(g.a, g.b, g.vertices.size(), "compute_deviation");
    for (index_t v : g.vertices)
      if (v < 0 || static_cast<std::size_t>(v) >= mesh.points.size())
        throw Invalid_parameter("compute_deviation: vertex " + std::to_string(v) + " is not a mesh vertex");
    const Bspline_surface& s = surfaces[p];
    const double su = s.u_max() / g.a, sv = s.v_max() / g.b;
    internal::Two_way_deviation dev(to_mesh, s, options.newton, rep.patches[p], rep);
    dev.sample_surface(g.a, g.b, su, sv, s.u_max(), s.v_max(), k, [&g](long i, long j) {
      return i >= 0 && j >= 0 && i < g.a && j < g.b;  // every cell of the patch
    }, [&g](long i, long j) { return g.vertex(static_cast<int>(i), static_cast<int>(j)); });
    for (int j = 0; j <= g.b; ++j)
      for (int i = 0; i <= g.a; ++i) dev.add_vertex(g.vertex(i, j), mesh.points[g.vertex(i, j)], i * su, j * sv);
    dev.finish();
  }
  internal::finish_deviation(rep);
  return rep;
}

} // namespace quadpart

#endif
