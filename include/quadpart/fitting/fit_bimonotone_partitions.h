//! \file fitting/fit_bimonotone_partitions.h
//! `fit_bimonotone_partitions`: one trimmed bicubic B-spline surface per bi-monotone
//! partition (thesis 3.7, "Fitting of B-splines": "the global approximating surfaces
//! [51]. First, a four-sided surface that contains all partition points is chosen. The
//! distances between the surface points and the partition points are then minimized
//! using least-squares method. By iterating these two processes, a good fit for the
//! surface can be obtained. Finally, trimming curves are constructed …").
//!
//! - The four-sided surface: a uniform bicubic B-spline over the partition's bounding
//!   grid rectangle [0, a] × [0, b] (`Bimonotone_partition`), mapped to the
//!   surface domain [0, nu − 3] × [0, nv − 3]; the control grid follows `control_ratio`
//!   (doc/decisions.md) like `approximate_patch`. Vertex v at grid point (i, j) (the face frame
//!   convention of layout/region_layout.h) starts at (u, v) = (i (nu − 3) /
//!   a, j (nv − 3) / b).
//! - Least squares with a smoothing term: the control grid D minimises
//!   Σ_p |S(u_p, v_p) − P_p|² + λ ∫∫ (|S_uu|² + 2 |S_uv|² + |S_vv|²) du dv
//!   (the thin-plate bending energy of the surface over the whole rectangle). A bi-monotone
//!   partition need not fill its rectangle; the energy determines the control points
//!   that no data point reaches. It vanishes for affine surfaces, so points of a plane
//!   are reproduced exactly whatever λ. λ = `smoothing` · (data points) / (domain area),
//!   so `smoothing` does not depend on the partition's size or density.
//! - Parameter correction ("iterating these two processes"): every data point moves to
//!   the parameters of its closest point on the current surface (`closest_point`,
//!   Newton from its current parameters), then the surface is refitted; a fixed number
//!   of times (`parameter_corrections`).
//! - Trimming curves: the thesis intersects each surface with its neighbours. Here the
//!   trimming curve is the partition's boundary loop in parameter space (deviation, as
//!   the issue asks): the closed polyline through the grid points of its boundary
//!   vertices, a degree-1 B-spline curve in (u, v). The thesis' intersection curves are
//!   `Trim_construction::surface_intersection`, which throws `Not_available`.
//! - Fit to a tolerance (key `fit_tolerance`, default 1e-3 of the diagonal; 0: the fit
//!   above only): knots are inserted, non-uniformly, where the partition's samples deviate
//!   more than it, until it meets it or has reached its data (`internal::refine_partition`).
//! - Deviation both ways (as deviation.h): (a) surface samples inside the trimmed region
//!   only (grid points, edge midpoints and face centres of the partition's cells, finer
//!   with `subdivision`) to the mesh; (b) every partition vertex to its partition's
//!   surface, Newton from its final parameters.
#ifndef QUADPART_FITTING_FIT_BIMONOTONE_PARTITIONS_H
#define QUADPART_FITTING_FIT_BIMONOTONE_PARTITIONS_H

#include <quadpart/layout/region_layout.h>
#include <quadpart/exceptions.h>
#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/closest_point.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/internal/knot_refinement.h>
#include <quadpart/fitting/internal/partition_least_squares.h>
#include <quadpart/fitting/trim_curve.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! How the trimming curves of a partition's surface are made.
enum class Trim_construction {
  //! The partition's boundary loop in parameter space (default; see the file comment).
  partition_boundary,
  //! Thesis 3.7: intersect the surface with its neighbours. Not built: throws `Not_available`.
  surface_intersection
};

//! What the CAD files (surfaces.step, surfaces.igs) hold for the fitted partitions.
enum class Partition_cad {
  //! One B-rep per component: shared vertices and edges with a pcurve on each face (io/partition_brep.h).
  brep,
  //! Each partition's trimmed surface on its own (one face or trimmed surface per partition).
  surfaces
};

struct Bimonotone_fit_options {
  //! Least squares only (thesis 3.7): `Fit_method::interpolate` is an `Invalid_parameter`.
  Fit_method method = Fit_method::approximate;
  //! Control points per grid point along each side of the bounding rectangle (doc/decisions.md
  //! `control_ratio`), at least `min_control_points`; explicit counts override it.
  double control_ratio = 0.25;
  int min_control_points = 4;
  int control_points_u = 0, control_points_v = 0;
  //! Weight of the thin-plate energy (must be > 0: it fixes the control points outside
  //! the partition's footprint). Small, so that it hardly biases the fit inside; not a
  //! thesis parameter. 1e-5: on the tests' known surface the bias at 1e-4 is ten times
  //! the fitting error, below 1e-6 the outer control points are less well conditioned.
  double smoothing = 1e-5;
  //! Parameter-correction iterations after the first fit (thesis 3.7, "by iterating").
  int parameter_corrections = 3;
  Knot_form knot_form = Knot_form::clamped;
  Trim_construction trim = Trim_construction::partition_boundary;
  Closest_point_options newton;
  //! Deviation samples per grid edge (≥ 2: grid points, edge midpoints, face centres).
  int subdivision = 2;
  Quad_split split = Quad_split::both_diagonals;
  //! Key `fit_tolerance`, relative to the bounding-box diagonal; 0 turns it off (the fixed
  //! `control_ratio` fit, as before). Otherwise the `control_ratio` fit is the start and
  //! knots are inserted where the partition deviates more than it
  //! (`internal::refine_partition`) until the partition meets it or has reached its data.
  double tolerance = 1e-3;
  //! The tolerance fit splits no knot span of at most this many data spacings (the
  //! partition has then "reached its data" there). One: the thin-plate term holds the
  //! spans without data, so spans may come down to half a spacing.
  double min_span = 1;
  //! The thin-plate weight of the tolerance fit's refinement rounds (as `smoothing`; their
  //! data, vertices with the edge midpoints and face centres, hold the surface between
  //! the vertices, so it only fills the rectangle outside the partition). 1e-7: fandisk_pmp
  //! fit.max 4.3e-3 of the diagonal against 9.1e-3 with `smoothing`'s 1e-5, drillhole
  //! RMS 2.4e-4 against 3.4e-4, and fewer control points.
  double refinement_smoothing = 1e-7;
  //! What the CAD export writes (read by the command line, not by the fit itself).
  //! `surfaces` by default: the least-squares surfaces of neighbouring partitions miss
  //! each other by about their fitting error (percent of the diagonal on curved meshes),
  //! and on such meshes CAD readers widen, split or drop the shared edges of the B-rep
  //! (OpenCASCADE: invalid shapes on 5 of the 14 shared meshes). `brep` is there for
  //! layouts whose partitions meet closely (planar ones, fine control grids).
  Partition_cad cad = Partition_cad::surfaces;
};

//! The fit of one partition.
struct Partition_fit {
  std::vector<index_t> vertices;              //!< the partition's vertices (first appearance in face order)
  std::vector<Parameter_point> parameters;    //!< their final parameters (after the corrections)
  std::vector<int> grid_i, grid_j;            //!< their grid points
  //! RMS of |S(u_p, v_p) − P_p| after each fit: [0] the first, [k] after k corrections.
  std::vector<double> residual_rms;
  //! With a tolerance: refinement rounds (refits after the `control_ratio` fit) and the
  //! partition's largest deviation as the criterion measures it, relative to the diagonal
  //! (`internal::refine_partition`; 0 without a tolerance).
  int rounds = 0;
  double deviation = 0;
};

//! What the tolerance-driven fit (`Bimonotone_fit_options::tolerance`) reached.
struct Partition_tolerance {
  bool used = false;   //!< false: tolerance 0 (the fixed `control_ratio` fit)
  double asked = 0;    //!< the tolerance, relative to the bounding-box diagonal
  //! max over partitions of `Partition_fit::deviation`: an upper bound on the partitions'
  //! `fit.max` (the same surface samples, and each vertex at its parameters)
  double reached = 0;
  int rounds = 0;      //!< the largest number of rounds of a partition
  int partitions_at_data = 0;  //!< partitions above the tolerance that reached their data
};

//! Surfaces (partition k ↔ surfaces[k]), their trimming curves, the per-partition fits
//! and the deviation from the mesh (`deviation.patches[k]` is partition k).
struct Partition_surfaces {
  std::vector<Bspline_surface> surfaces;
  std::vector<Trim_curve> trims;
  std::vector<Partition_fit> partitions;
  Deviation_report deviation;
  Partition_tolerance tolerance;
};

namespace internal {

//! The grid development of one partition: every vertex's grid point, checked.
struct Developed_partition {
  std::vector<index_t> vertices;
  std::vector<int> gi, gj;
};

inline Developed_partition develop_partition(const Quad_mesh& m, const Bimonotone_layout& layout, std::size_t p,
                                             std::vector<index_t>& slot) {
  const Quad_topology& t = m.topology;
  const Bimonotone_partition& P = layout.patches[p];
  const std::string name = "fit_bimonotone_partitions: partition " + std::to_string(p);
  const std::size_t nf = static_cast<std::size_t>(t.num_faces());
  if (layout.face_i.size() != nf || layout.face_j.size() != nf || layout.face_frame.size() != nf)
    throw Invalid_input(name + ": the layout's face_i, face_j and face_frame must have one entry per face");
  if (P.faces.empty() || P.a < 1 || P.b < 1) throw Invalid_input(name + " is empty");
  static const int dx[4] = {0, 1, 1, 0}, dy[4] = {0, 0, 1, 1};
  Developed_partition d;
  for (std::size_t k = 0; k < P.faces.size(); ++k) {
    const index_t f = P.faces[k];
    if (f < 0 || f >= t.num_faces()) throw Invalid_input(name + ": face " + std::to_string(f) + " is not a mesh face");
    if (layout.face_patch.size() != static_cast<std::size_t>(t.num_faces()) || layout.face_patch[f] != static_cast<index_t>(p))
      throw Invalid_input(name + ": face " + std::to_string(f) + " is not marked as this partition's in face_patch");
    const index_t fi = layout.face_i[f], fj = layout.face_j[f];
    if (fi < 0 || fi >= P.a || fj < 0 || fj >= P.b || layout.face_frame[f] > 3)
      throw Invalid_input(name + ": face " + std::to_string(f) + " has a cell or frame outside its grid");
    for (int c = 0; c < 4; ++c) {
      const index_t v = t.face_vertex(f, (layout.face_frame[f] + c) % 4);
      const int i = static_cast<int>(fi) + dx[c], j = static_cast<int>(fj) + dy[c];
      if (slot[v] == null_index) {
        slot[v] = static_cast<index_t>(d.vertices.size());
        d.vertices.push_back(v);
        d.gi.push_back(i);
        d.gj.push_back(j);
      } else if (d.gi[slot[v]] != i || d.gj[slot[v]] != j) {
        const index_t s = slot[v];
        for (index_t w : d.vertices) slot[w] = null_index;
        throw Invalid_input(name + ": vertex " + std::to_string(v) + " develops to grid points (" +
                            std::to_string(d.gi[s]) + ", " + std::to_string(d.gj[s]) + ") and (" + std::to_string(i) +
                            ", " + std::to_string(j) + ")");
      }
    }
  }
  return d;
}

//! The partition's boundary loop: its boundary halfedges chained around each vertex
//! through the partition's faces (correct at vertices the boundary touches twice).
//! \throws Invalid_input unless they form one loop (the partition is a disk)
inline std::vector<index_t> partition_boundary_loop(const Quad_mesh& m, const Bimonotone_layout& layout, std::size_t p) {
  const Quad_topology& t = m.topology;
  const index_t pid = static_cast<index_t>(p);
  auto on_boundary = [&](index_t h) {
    const index_t o = t.face(t.twin(h));
    return o == null_index || layout.face_patch[o] != pid;
  };
  std::vector<index_t> boundary;
  for (index_t f : layout.patches[p].faces)
    for (int k = 0; k < 4; ++k)
      if (on_boundary(t.face_halfedge(f, k))) boundary.push_back(t.face_halfedge(f, k));
  if (boundary.empty()) throw Invalid_input("fit_bimonotone_partitions: partition " + std::to_string(p) + " has no boundary");
  std::sort(boundary.begin(), boundary.end());
  std::vector<index_t> loop;
  index_t h = boundary.front();
  do {
    loop.push_back(h);
    if (loop.size() > boundary.size()) break;
    index_t g = t.next(h);
    while (!on_boundary(g)) g = t.next(t.twin(g));
    h = g;
  } while (h != boundary.front());
  if (loop.size() != boundary.size())
    throw Invalid_input("fit_bimonotone_partitions: the boundary of partition " + std::to_string(p) +
                        " is not one loop (the partition is not a disk)");
  return loop;
}

//! The tolerance-driven fit of one partition (`Bimonotone_fit_options::tolerance`, T
//! absolute), from its `control_ratio` fit `surface`. The criterion is what `fit.max`
//! samples on the partition: (a) the surface samples of its cells (grid points, edge
//! midpoints and face centres at their grid parameters, `Two_way_deviation::for_each_sample`)
//! to the mesh and (b) every vertex to its surface point at its parameters (an upper
//! bound on its closest-point distance). Every u and v knot span that holds a sample or
//! vertex farther than T gets a knot at its midpoint unless it is at most `min_span` data
//! spacings long, and the partition is refitted with the new knots (`refit`), until no
//! sample is farther than T, no span can be split (the partition has reached its data)
//! or 64 rounds. Where the deviation sat before (fandisk_pmp, drillhole): at surface
//! samples on the trim boundary, edge midpoints of thin partitions (one or two cells
//! across) above all. Between two rows of data the thin-plate term alone fixes the
//! surface, and its S_uu part straightens the middle of a strip that curves along u, so
//! the surface cuts the corner between the data rows (fandisk: 0.1 units off an edge
//! midpoint whose end vertices it meets to 3e-3). Knots do not help there (the data are
//! met); `refit` therefore fits the vertices together with the mesh points at the cells'
//! edge midpoints and face centres, all at their grid parameters, where the deviation is
//! sampled (the data extended to the samples; no parameter correction, which would move
//! the vertices off them). The thin-plate term still holds the rest of the rectangle.
template <class Occupied, class Refit>
Bspline_surface refine_partition(Bspline_surface surface, Partition_fit& fit, const std::vector<Vec3>& pts,
                                 const Mesh_distance& to_mesh, const Bimonotone_fit_options& o, double T,
                                 double diagonal, long a, long b, double su, double sv, Occupied occupied, Refit refit,
                                 double lambda) {
  const double U = surface.u_max(), V = surface.v_max();
  const int sub = o.subdivision;
  std::vector<double> ku = surface.knots_u(), kv = surface.knots_v();
  std::vector<char> mu, mv;
  auto assess = [&](const Bspline_surface& s) {
    mu.assign(ku.size(), 0);
    mv.assign(kv.size(), 0);
    double worst = 0;
    auto flag = [&](double e, double u, double v) {
      worst = std::max(worst, e);
      if (e > T) {
        mark_spans(ku, u, mu);
        mark_spans(kv, v, mv);
      }
    };
    Two_way_deviation::for_each_sample(a, b, sub, occupied, [&](long r, long t) {
      const double gi = static_cast<double>(r) / sub, gj = static_cast<double>(t) / sub;
      const double u = std::min(gi * su, U), v = std::min(gj * sv, V);
      flag(to_mesh(s.evaluate(u, v)), u, v);
    });
    for (std::size_t k = 0; k < pts.size(); ++k)
      flag(norm(s.evaluate(fit.parameters[k].u, fit.parameters[k].v) - pts[k]), fit.parameters[k].u,
           fit.parameters[k].v);
    return worst;
  };
  double worst = assess(surface);
  fit.rounds = 0;
  while (worst > T && fit.rounds < 64) {
    const std::vector<double> add_u = split_marked_spans(ku, mu, o.min_span * su),
                              add_v = split_marked_spans(kv, mv, o.min_span * sv);
    if (add_u.empty() && add_v.empty()) break;
    for (double x : add_u) ku.insert(std::upper_bound(ku.begin(), ku.end(), x), x);
    for (double x : add_v) kv.insert(std::upper_bound(kv.begin(), kv.end(), x), x);
    ++fit.rounds;
    surface = refit(Partition_least_squares(ku, kv, lambda));
    worst = assess(surface);
  }
  fit.deviation = diagonal > 0 ? worst / diagonal : 0.0;
  return surface;
}

} // namespace internal

//! Fits every partition of `layout` (see the file comment).
//! \throws Invalid_parameter on bad options (smoothing ≤ 0, negative corrections,
//!         subdivision < 2, fewer than 4 control points)
//! \throws Not_available for `Trim_construction::surface_intersection`
//! \throws Invalid_input naming the partition, face or vertex when the layout does not
//!         fit the mesh, a vertex develops to two grid points, or a partition is not a disk
inline Partition_surfaces fit_bimonotone_partitions(const Quad_mesh& mesh, const Bimonotone_layout& layout,
                                                    const Bimonotone_fit_options& options = {}) {
  if (options.method != Fit_method::approximate)
    throw Invalid_parameter("fit_bimonotone_partitions: bi-monotone partitions are fitted by least squares over their "
                            "bounding grid and trimmed (thesis 3.7); interpolation applies to quad layouts only");
  if (options.trim == Trim_construction::surface_intersection)
    throw Not_available("fit_bimonotone_partitions: trimming by surface intersection (thesis 3.7) is not built; "
                        "use Trim_construction::partition_boundary");
  if (!(options.smoothing > 0) || !std::isfinite(options.smoothing))
    throw Invalid_parameter("fit_bimonotone_partitions: smoothing must be > 0 (it determines the control points "
                            "outside the partition), got " + std::to_string(options.smoothing));
  if (options.parameter_corrections < 0)
    throw Invalid_parameter("fit_bimonotone_partitions: parameter_corrections must be >= 0");
  if (options.subdivision < 2) throw Invalid_parameter("fit_bimonotone_partitions: subdivision must be >= 2");
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance))
    throw Invalid_parameter("fit_bimonotone_partitions: the tolerance must be a number >= 0");
  if (options.tolerance > 0 && options.knot_form != Knot_form::clamped)
    throw Invalid_parameter("fit_bimonotone_partitions: a fit tolerance inserts knots and needs Knot_form::clamped "
                            "(or tolerance 0)");
  if (options.tolerance > 0 && !(options.min_span > 0))
    throw Invalid_parameter("fit_bimonotone_partitions: min_span must be > 0");
  if (options.tolerance > 0 && (!(options.refinement_smoothing > 0) || !std::isfinite(options.refinement_smoothing)))
    throw Invalid_parameter("fit_bimonotone_partitions: refinement_smoothing must be > 0");
  const Quad_topology& t = mesh.topology;
  if (layout.face_patch.size() != static_cast<std::size_t>(t.num_faces()))
    throw Invalid_input("fit_bimonotone_partitions: face_patch has " + std::to_string(layout.face_patch.size()) +
                        " entries for " + std::to_string(t.num_faces()) + " faces");

  // Huge or tiny coordinates: fitted to the mesh scaled by a power of two, scaled back.
  const double scale = safe_scale(mesh.points, 64);  // 64: distances to triangles (deviation.h)
  if (scale != 1) {
    Partition_surfaces r = fit_bimonotone_partitions(internal::scaled_mesh(mesh, scale), layout, options);
    internal::unscale_surfaces(r.surfaces, scale, "fit_bimonotone_partitions");
    for (Partition_fit& f : r.partitions)
      for (double& x : f.residual_rms) x = internal::unscale(x, scale);
    internal::unscale(r.deviation, scale);
    return r;
  }
  Partition_surfaces out;
  Deviation_report& rep = out.deviation;
  rep.bbox_diagonal = internal::bbox_diagonal(mesh.points);
  rep.patches.resize(layout.patches.size());
  rep.vertex_mesh_to_surface.assign(mesh.points.size(), -1.0);
  rep.vertex_surface_to_mesh.assign(mesh.points.size(), -1.0);
  const internal::Mesh_distance to_mesh(mesh, options.split);
  std::vector<index_t> slot(mesh.points.size(), null_index);
  const double T = options.tolerance * rep.bbox_diagonal;
  Partition_tolerance& tol = out.tolerance;
  tol.used = options.tolerance > 0;
  tol.asked = options.tolerance;

  for (std::size_t p = 0; p < layout.patches.size(); ++p) {
    const Bimonotone_partition& P = layout.patches[p];
    internal::Developed_partition dev = internal::develop_partition(mesh, layout, p, slot);
    const std::vector<index_t> loop = internal::partition_boundary_loop(mesh, layout, p);

    Approximation_options grid_options;
    grid_options.control_ratio = options.control_ratio;
    grid_options.min_control_points = options.min_control_points;
    grid_options.control_points_u = options.control_points_u;
    grid_options.control_points_v = options.control_points_v;
    const auto [nu, nv] = internal::control_grid_size(static_cast<int>(P.a), static_cast<int>(P.b), grid_options);
    if (nu < 4 || nv < 4) throw Invalid_parameter("fit_bimonotone_partitions: needs at least 4 control points per side");
    const double U = nu - 3.0, V = nv - 3.0, su = U / P.a, sv = V / P.b;

    Partition_fit fit;
    fit.vertices = dev.vertices;
    fit.grid_i = dev.gi;
    fit.grid_j = dev.gj;
    std::vector<Vec3> pts(dev.vertices.size());
    fit.parameters.resize(dev.vertices.size());
    for (std::size_t k = 0; k < dev.vertices.size(); ++k) {
      pts[k] = mesh.points[dev.vertices[k]];
      fit.parameters[k] = {std::min(dev.gi[k] * su, U), std::min(dev.gj[k] * sv, V)};
    }
    const double lambda = options.smoothing * static_cast<double>(pts.size()) / (U * V);
    auto residual_rms = [&](const Bspline_surface& s) {
      double sum = 0;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const Vec3 r = s.evaluate(fit.parameters[k].u, fit.parameters[k].v) - pts[k];
        sum += dot(r, r);
      }
      return std::sqrt(sum / static_cast<double>(pts.size()));
    };
    // One fit: data at their grid parameters, then the parameter corrections.
    auto fit_from_grid = [&](const internal::Partition_least_squares& ls) {
      for (std::size_t k = 0; k < dev.vertices.size(); ++k)
        fit.parameters[k] = {std::min(dev.gi[k] * su, U), std::min(dev.gj[k] * sv, V)};
      fit.residual_rms.clear();
      Bspline_surface s = ls.fit(pts, fit.parameters);
      fit.residual_rms.push_back(residual_rms(s));
      for (int it = 0; it < options.parameter_corrections; ++it) {
        for (std::size_t k = 0; k < pts.size(); ++k) {
          const Closest_point c = closest_point(s, pts[k], fit.parameters[k].u, fit.parameters[k].v, options.newton);
          fit.parameters[k] = {c.u, c.v};
        }
        s = ls.fit(pts, fit.parameters);
        fit.residual_rms.push_back(residual_rms(s));
      }
      return s;
    };
    Bspline_surface surface = fit_from_grid(internal::Partition_least_squares(nu, nv, options.knot_form, lambda));

    const int sub = options.subdivision;
    std::vector<char> cell(static_cast<std::size_t>(P.a) * P.b, 0);
    for (index_t f : P.faces) cell[static_cast<std::size_t>(layout.face_j[f]) * P.a + layout.face_i[f]] = 1;
    auto occupied = [&](long i, long j) {
      return i >= 0 && j >= 0 && i < P.a && j < P.b && cell[static_cast<std::size_t>(j) * P.a + i];
    };
    if (options.tolerance > 0) {
      // The data of the refinement rounds: the vertices and the mesh points at the cells'
      // edge midpoints and face centres, all at their grid parameters, where fit.max
      // samples the surface (see `internal::refine_partition`).
      std::vector<Vec3> dense = pts;
      std::vector<Parameter_point> dense_par(pts.size());
      std::vector<index_t> at(static_cast<std::size_t>(P.a + 1) * (P.b + 1), null_index);
      for (std::size_t k = 0; k < pts.size(); ++k) {
        dense_par[k] = {std::min(dev.gi[k] * su, U), std::min(dev.gj[k] * sv, V)};
        at[static_cast<std::size_t>(dev.gj[k]) * (P.a + 1) + dev.gi[k]] = static_cast<index_t>(k);
      }
      auto point = [&](long i, long j) { return pts[at[static_cast<std::size_t>(j) * (P.a + 1) + i]]; };
      auto add = [&](const Vec3& x, double gi, double gj) {
        dense.push_back(x);
        dense_par.push_back({std::min(gi * su, U), std::min(gj * sv, V)});
      };
      for (long j = 0; j <= P.b; ++j)
        for (long i = 0; i <= P.a; ++i) {
          const bool here = occupied(i, j);
          if (here) add(0.25 * (point(i, j) + point(i + 1, j) + point(i, j + 1) + point(i + 1, j + 1)), i + 0.5, j + 0.5);
          if (here || occupied(i, j - 1)) add(0.5 * (point(i, j) + point(i + 1, j)), i + 0.5, j);  // edge along u
          if (here || occupied(i - 1, j)) add(0.5 * (point(i, j) + point(i, j + 1)), i, j + 0.5);  // edge along v
        }
      surface = internal::refine_partition(surface, fit, pts, to_mesh, options, T, rep.bbox_diagonal, P.a, P.b, su, sv,
                                           occupied, [&](const internal::Partition_least_squares& ls) {
                                             for (std::size_t k = 0; k < pts.size(); ++k) fit.parameters[k] = dense_par[k];
                                             Bspline_surface s = ls.fit(dense, dense_par);
                                             fit.residual_rms.assign(1, residual_rms(s));
                                             return s;
                                           },
                                           options.refinement_smoothing * static_cast<double>(pts.size()) / (U * V));
    }

    // Trimming curve: the boundary loop through the grid points of its vertices.
    Trim_curve trim;
    for (index_t h : loop) {
      const index_t v = t.origin(h), k = slot[v];
      trim.points.push_back({std::min(dev.gi[k] * su, U), std::min(dev.gj[k] * sv, V)});
      trim.vertices.push_back(v);
    }
    trim.points.push_back(trim.points.front());
    trim.vertices.push_back(trim.vertices.front());

    // The deviation (fitting/deviation.h): samples of the partition's closed cells only,
    // then every partition vertex from its final parameters.
    // Nearest grid point of a sample, for the per-vertex colouring.
    std::vector<index_t> at_grid(static_cast<std::size_t>(P.a + 1) * (P.b + 1), null_index);
    for (std::size_t k = 0; k < dev.vertices.size(); ++k)
      at_grid[static_cast<std::size_t>(dev.gj[k]) * (P.a + 1) + dev.gi[k]] = dev.vertices[k];
    internal::Two_way_deviation two_way(to_mesh, surface, options.newton, rep.patches[p], rep);
    two_way.sample_surface(P.a, P.b, su, sv, U, V, sub, occupied,
                           [&](long i, long j) { return at_grid[static_cast<std::size_t>(j) * (P.a + 1) + i]; });
    for (std::size_t k = 0; k < pts.size(); ++k)
      two_way.add_vertex(dev.vertices[k], pts[k], fit.parameters[k].u, fit.parameters[k].v);
    two_way.finish();

    for (index_t v : dev.vertices) slot[v] = null_index;
    if (tol.used) {
      tol.reached = std::max(tol.reached, fit.deviation);
      tol.rounds = std::max(tol.rounds, fit.rounds);
      tol.partitions_at_data += fit.deviation > options.tolerance;
    }
    out.surfaces.push_back(std::move(surface));
    out.trims.push_back(std::move(trim));
    out.partitions.push_back(std::move(fit));
  }
  internal::finish_deviation(rep);
  return out;
}

} // namespace quadpart

#endif
