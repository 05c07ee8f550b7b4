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
#include <quadpart/fitting/trim_curve.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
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
};

//! Surfaces (partition k ↔ surfaces[k]), their trimming curves, the per-partition fits
//! and the deviation from the mesh (`deviation.patches[k]` is partition k).
struct Partition_surfaces {
  std::vector<Bspline_surface> surfaces;
  std::vector<Trim_curve> trims;
  std::vector<Partition_fit> partitions;
  Deviation_report deviation;
};

namespace internal {

//! Gram matrices G_d[k][k'] = ∫_0^L N_k^(d) N_k'^(d) du (d = 0, 1, 2) of a cubic with c
//! control points, exact by 4-point Gauss–Legendre quadrature on every knot span.
inline std::array<std::vector<double>, 3> cubic_gram(int c, Knot_form form) {
  std::array<std::vector<double>, 3> g;
  for (auto& x : g) x.assign(static_cast<std::size_t>(c) * c, 0.0);
  std::vector<double> knots(c + 4);
  for (int k = 0; k < c + 4; ++k) knots[k] = cubic_knot(form, c, k);
  const double a = std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(6.0 / 5)), b = std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(6.0 / 5));
  const double wa = (18 + std::sqrt(30.0)) / 36, wb = (18 - std::sqrt(30.0)) / 36;
  const double x[4] = {-b, -a, a, b}, w[4] = {wb, wa, wa, wb};
  const int L = c - 3;
  for (int s = 0; s < L; ++s)
    for (int q = 0; q < 4; ++q) {
      const double u = s + 0.5 + 0.5 * x[q];
      const Cubic_basis B = form == Knot_form::uniform ? uniform_cubic_basis(u, L) : general_cubic_basis(knots.data(), u, L);
      for (int d = 0; d < 3; ++d)
        for (int r = 0; r < 4; ++r)
          for (int t = 0; t < 4; ++t)
            g[d][static_cast<std::size_t>(B.first + r) * c + B.first + t] += 0.5 * w[q] * B.N[d][r] * B.N[d][t];
    }
  return g;
}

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

//! Least squares with the thin-plate term for data `points` at parameters `par`.
class Partition_least_squares {
public:
  Partition_least_squares(int nu, int nv, Knot_form form, double lambda) : nu_(nu), nv_(nv), form_(form) {
    const auto gu = cubic_gram(nu, form), gv = cubic_gram(nv, form);
    // E = G2u ⊗ G0v + 2 G1u ⊗ G1v + G0u ⊗ G2v, unknown (k, l) at l nu + k.
    for (int l = 0; l < nv; ++l)
      for (int k = 0; k < nu; ++k)
        for (int l2 = std::max(0, l - 3); l2 <= std::min(nv - 1, l + 3); ++l2)
          for (int k2 = std::max(0, k - 3); k2 <= std::min(nu - 1, k + 3); ++k2) {
            const std::size_t iu = static_cast<std::size_t>(k) * nu + k2, iv = static_cast<std::size_t>(l) * nv + l2;
            const double e = gu[2][iu] * gv[0][iv] + 2 * gu[1][iu] * gv[1][iv] + gu[0][iu] * gv[2][iv];
            if (e != 0) energy_.emplace_back(l * nu + k, l2 * nu + k2, lambda * e);
          }
    knots_u_.resize(nu + 4);
    knots_v_.resize(nv + 4);
    for (int k = 0; k < nu + 4; ++k) knots_u_[k] = cubic_knot(form, nu, k);
    for (int k = 0; k < nv + 4; ++k) knots_v_[k] = cubic_knot(form, nv, k);
  }

  Bspline_surface fit(const std::vector<Vec3>& points, const std::vector<Parameter_point>& par) const {
    const int n = nu_ * nv_;
    // AᵀA accumulated per unknown over its 7 × 7 neighbourhood (|Δk|, |Δl| ≤ 3), then
    // handed to Eigen once: O(data) work without a triplet per data-point product.
    std::vector<double> band(static_cast<std::size_t>(n) * 49, 0.0);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const Cubic_basis bu = basis(par[p].u, nu_, knots_u_), bv = basis(par[p].v, nv_, knots_v_);
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) {
          const int row = (bv.first + b) * nu_ + bu.first + a;
          const double wr = bu.N[0][a] * bv.N[0][b];
          rhs(row, 0) += wr * points[p].x;
          rhs(row, 1) += wr * points[p].y;
          rhs(row, 2) += wr * points[p].z;
          double* br = &band[static_cast<std::size_t>(row) * 49];
          for (int d = 0; d < 4; ++d)
            for (int c = 0; c < 4; ++c) br[(d - b + 3) * 7 + (c - a + 3)] += wr * bu.N[0][c] * bv.N[0][d];
        }
    }
    std::vector<Eigen::Triplet<double>> trip(energy_);
    trip.reserve(energy_.size() + band.size());
    for (int row = 0; row < n; ++row) {
      const int k = row % nu_, l = row / nu_;
      for (int dl = -3; dl <= 3; ++dl)
        for (int dk = -3; dk <= 3; ++dk) {
          const double x = band[static_cast<std::size_t>(row) * 49 + (dl + 3) * 7 + dk + 3];
          if (x != 0) trip.emplace_back(row, (l + dl) * nu_ + k + dk, x);
        }
    }
    Eigen::SparseMatrix<double> M(n, n);
    M.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(M);
    if (solver.info() != Eigen::Success)
      throw Error("fit_bimonotone_partitions: the normal equations could not be factored");
    const Eigen::MatrixXd x = solver.solve(rhs);
    std::vector<Vec3> ctrl(n);
    for (int i = 0; i < n; ++i) ctrl[i] = {x(i, 0), x(i, 1), x(i, 2)};
    return Bspline_surface(nu_, nv_, std::move(ctrl), form_);
  }

private:
  Cubic_basis basis(double u, int c, const std::vector<double>& knots) const {
    return form_ == Knot_form::uniform ? uniform_cubic_basis(u, c - 3) : general_cubic_basis(knots.data(), u, c - 3);
  }
  int nu_, nv_;
  Knot_form form_;
  std::vector<Eigen::Triplet<double>> energy_;
  std::vector<double> knots_u_, knots_v_;
};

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
    const internal::Partition_least_squares ls(nu, nv, options.knot_form, lambda);
    auto residual_rms = [&](const Bspline_surface& s) {
      double sum = 0;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const Vec3 r = s.evaluate(fit.parameters[k].u, fit.parameters[k].v) - pts[k];
        sum += dot(r, r);
      }
      return std::sqrt(sum / static_cast<double>(pts.size()));
    };
    Bspline_surface surface = ls.fit(pts, fit.parameters);
    fit.residual_rms.push_back(residual_rms(surface));
    for (int it = 0; it < options.parameter_corrections; ++it) {
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const Closest_point c = closest_point(surface, pts[k], fit.parameters[k].u, fit.parameters[k].v, options.newton);
        fit.parameters[k] = {c.u, c.v};
      }
      surface = ls.fit(pts, fit.parameters);
      fit.residual_rms.push_back(residual_rms(surface));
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
    const int sub = options.subdivision;
    std::vector<char> cell(static_cast<std::size_t>(P.a) * P.b, 0);
    for (index_t f : P.faces) cell[static_cast<std::size_t>(layout.face_j[f]) * P.a + layout.face_i[f]] = 1;
    // Nearest grid point of a sample, for the per-vertex colouring.
    std::vector<index_t> at_grid(static_cast<std::size_t>(P.a + 1) * (P.b + 1), null_index);
    for (std::size_t k = 0; k < dev.vertices.size(); ++k)
      at_grid[static_cast<std::size_t>(dev.gj[k]) * (P.a + 1) + dev.gi[k]] = dev.vertices[k];
    internal::Two_way_deviation two_way(to_mesh, surface, options.newton, rep.patches[p], rep);
    two_way.sample_surface(P.a, P.b, su, sv, U, V, sub, [&](long i, long j) {
      return i >= 0 && j >= 0 && i < P.a && j < P.b && cell[static_cast<std::size_t>(j) * P.a + i];
    }, [&](long i, long j) { return at_grid[static_cast<std::size_t>(j) * (P.a + 1) + i]; });
    for (std::size_t k = 0; k < pts.size(); ++k)
      two_way.add_vertex(dev.vertices[k], pts[k], fit.parameters[k].u, fit.parameters[k].v);
    two_way.finish();

    for (index_t v : dev.vertices) slot[v] = null_index;
    out.surfaces.push_back(std::move(surface));
    out.trims.push_back(std::move(trim));
    out.partitions.push_back(std::move(fit));
  }
  internal::finish_deviation(rep);
  return out;
}

} // namespace quadpart

#endif
