//! \file fitting/bspline_surface.h
//! `Bspline_surface`: a bicubic B-spline surface with uniform knot spacing, the surface
//! type the thesis fits to every quad patch (4.2.3, "B-spline Surface Fitting"; 3.7).
//!
//! Knots (documented exactly so that CAD export matches evaluation): with nu × nv
//! control points the parameter domain is [0, nu − 3] × [0, nv − 3]; the u knot vector
//! has nu + 4 entries,
//! - `Knot_form::uniform` (the thesis' form): t_k = k − 3, k = 0 … nu + 3, so
//!   (−3, −2, −1, 0, 1, …, nu − 3, …, nu). Interpolating m + 1 data points gives
//!   nu = m + 3 control points and data point P_i at u = i (doc/thesis_readings.md, 4.2.3 l. 824).
//! - `Knot_form::clamped`: (0, 0, 0, 0, 1, 2, …, nu − 4, nu − 3, nu − 3, nu − 3, nu − 3).
//! v likewise. Both forms span the same spline space on the domain; `to_clamped()`
//! converts exactly (knot insertion). Outside the domain, evaluation continues the
//! polynomial of the nearest end span.
//! - General clamped knots (`Knot_form::clamped`, given explicitly): any clamped cubic
//!   knot vector per direction on [0, u_max] × [0, v_max] (fitting/bspline_curve.h),
//!   what patches get when their boundary curves are pieces of curves fitted along whole
//!   boundary lines (fitting/fit_boundary_curves.h). Surfaces built from a grid size keep
//!   the integer knots above and evaluate exactly as before.
#ifndef QUADPART_FITTING_BSPLINE_SURFACE_H
#define QUADPART_FITTING_BSPLINE_SURFACE_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/fitting/internal/cubic_basis.h>
#include <quadpart/fitting/knot_form.h>
#include <quadpart/mesh/vec3.h>

#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! A point of a surface with its first and second partial derivatives.
struct Surface_derivatives {
  Vec3 S, Su, Sv, Suu, Suv, Svv;
};

//! The four sides of a parameter domain [0, u_max] × [0, v_max].
enum class Side { u_min = 0, u_max = 1, v_min = 2, v_max = 3 };

//! Bicubic B-spline surface S(u, v) = Σ_k Σ_l N_k(u) N_l(v) V_{k,l}, degree 3 both
//! ways; `control_points()[l * nu + k]` is V_{k,l} (k along u fastest).
class Bspline_surface {
public:
  static constexpr int degree = 3;

  Bspline_surface() = default;
  //! \pre nu, nv ≥ 4 and control_points.size() == nu · nv
  //! \throws Invalid_parameter otherwise
  Bspline_surface(int nu, int nv, std::vector<Vec3> control_points, Knot_form form = Knot_form::uniform)
      : nu_(nu), nv_(nv), form_(form), ctrl_(std::move(control_points)) {
    if (nu < 4 || nv < 4)
      throw Invalid_parameter("Bspline_surface: needs at least 4 x 4 control points, got " + std::to_string(nu) +
                              " x " + std::to_string(nv));
    if (ctrl_.size() != static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv))
      throw Invalid_parameter("Bspline_surface: " + std::to_string(ctrl_.size()) + " control points for a " +
                              std::to_string(nu) + " x " + std::to_string(nv) + " grid");
    fill_knots();
  }
  //! A clamped surface with general knot vectors (`knots_u.size() == nu + 4`, nu ≥ 4,
  //! likewise v), both starting at 0; `control_points[l * nu + k]` is V_{k,l}.
  //! \throws Invalid_parameter when a knot vector is not clamped, does not start at 0 or
  //!         does not match the number of control points
  Bspline_surface(std::vector<double> knots_u, std::vector<double> knots_v, std::vector<Vec3> control_points)
      : nu_(static_cast<int>(knots_u.size()) - 4), nv_(static_cast<int>(knots_v.size()) - 4), form_(Knot_form::clamped),
        general_(true), ctrl_(std::move(control_points)), knots_u_(std::move(knots_u)), knots_v_(std::move(knots_v)) {
    internal::require_clamped_knots(knots_u_, nu_, "Bspline_surface (u knots)");
    internal::require_clamped_knots(knots_v_, nv_, "Bspline_surface (v knots)");
    if (knots_u_[3] != 0 || knots_v_[3] != 0)
      throw Invalid_parameter("Bspline_surface: the parameter domain must start at (0, 0)");
    if (ctrl_.size() != static_cast<std::size_t>(nu_) * static_cast<std::size_t>(nv_))
      throw Invalid_parameter("Bspline_surface: " + std::to_string(ctrl_.size()) + " control points for a " +
                              std::to_string(nu_) + " x " + std::to_string(nv_) + " grid");
  }

  int num_control_points_u() const { return nu_; }
  int num_control_points_v() const { return nv_; }
  Knot_form knot_form() const { return form_; }
  //! Upper ends of the parameter domain [0, u_max] × [0, v_max].
  double u_max() const { return general_ ? knots_u_[nu_] : nu_ - 3.0; }
  double v_max() const { return general_ ? knots_v_[nv_] : nv_ - 3.0; }
  //! True for explicitly given knot vectors (the constructor from knots), false for the
  //! integer knots of `Knot_form` (which may still be written as general knots).
  bool has_general_knots() const { return general_; }

  const std::vector<Vec3>& control_points() const { return ctrl_; }
  const Vec3& control_point(int k, int l) const { return ctrl_[static_cast<std::size_t>(l) * nu_ + k]; }
  Vec3& control_point(int k, int l) { return ctrl_[static_cast<std::size_t>(l) * nu_ + k]; }

  //! The flat knot vectors (nu + 4 and nv + 4 entries), exactly as written to CAD files.
  const std::vector<double>& knots_u() const { return knots_u_; }
  const std::vector<double>& knots_v() const { return knots_v_; }

  Vec3 evaluate(double u, double v) const {
    internal::Cubic_basis bu = basis(u, nu_, knots_u_), bv = basis(v, nv_, knots_v_);
    Vec3 s;
    for (int b = 0; b < 4; ++b) {
      const Vec3* row = &ctrl_[static_cast<std::size_t>(bv.first + b) * nu_ + bu.first];
      Vec3 r = bu.N[0][0] * row[0] + bu.N[0][1] * row[1] + bu.N[0][2] * row[2] + bu.N[0][3] * row[3];
      s += bv.N[0][b] * r;
    }
    return s;
  }

  Surface_derivatives derivatives(double u, double v) const {
    internal::Cubic_basis bu = basis(u, nu_, knots_u_), bv = basis(v, nv_, knots_v_);
    Surface_derivatives d;
    for (int b = 0; b < 4; ++b) {
      const Vec3* row = &ctrl_[static_cast<std::size_t>(bv.first + b) * nu_ + bu.first];
      Vec3 r0, r1, r2;
      for (int a = 0; a < 4; ++a) {
        r0 += bu.N[0][a] * row[a];
        r1 += bu.N[1][a] * row[a];
        r2 += bu.N[2][a] * row[a];
      }
      d.S += bv.N[0][b] * r0;
      d.Sv += bv.N[1][b] * r0;
      d.Svv += bv.N[2][b] * r0;
      d.Su += bv.N[0][b] * r1;
      d.Suv += bv.N[1][b] * r1;
      d.Suu += bv.N[0][b] * r2;
    }
    return d;
  }

  //! The same surface on the same domain with clamped knots (identity when clamped).
  Bspline_surface to_clamped() const {
    if (form_ == Knot_form::clamped) return *this;
    std::vector<Vec3> rows(ctrl_.size()), line;
    for (int l = 0; l < nv_; ++l) {
      line.assign(ctrl_.begin() + static_cast<std::ptrdiff_t>(l) * nu_, ctrl_.begin() + static_cast<std::ptrdiff_t>(l + 1) * nu_);
      line = internal::uniform_to_clamped(line);
      std::copy(line.begin(), line.end(), rows.begin() + static_cast<std::ptrdiff_t>(l) * nu_);
    }
    std::vector<Vec3> out(ctrl_.size());
    line.resize(nv_);
    for (int k = 0; k < nu_; ++k) {
      for (int l = 0; l < nv_; ++l) line[l] = rows[static_cast<std::size_t>(l) * nu_ + k];
      std::vector<Vec3> col = internal::uniform_to_clamped(line);
      for (int l = 0; l < nv_; ++l) out[static_cast<std::size_t>(l) * nu_ + k] = col[l];
    }
    return Bspline_surface(nu_, nv_, std::move(out), Knot_form::clamped);
  }

  //! Control points of the boundary curve on `side` (a cubic B-spline in the other
  //! parameter with this surface's knots along it), in increasing parameter. For the
  //! clamped form these are the boundary row of the control grid; for the uniform form
  //! the combination (V_0 + 4 V_1 + V_2) / 6 of the three outer rows.
  std::vector<Vec3> boundary_control_points(Side side) const {
    const bool along_v = side == Side::u_min || side == Side::u_max;
    const int count = along_v ? nv_ : nu_, across = along_v ? nu_ : nv_;
    auto at = [&](int across_index, int along_index) {
      return along_v ? control_point(across_index, along_index) : control_point(along_index, across_index);
    };
    const bool high = side == Side::u_max || side == Side::v_max;
    std::vector<Vec3> out(count);
    for (int t = 0; t < count; ++t) {
      if (form_ == Knot_form::clamped) {
        out[t] = at(high ? across - 1 : 0, t);
      } else {
        int o = high ? across - 1 : 0, s = high ? -1 : 1;
        out[t] = (at(o, t) + 4.0 * at(o + s, t) + at(o + 2 * s, t)) * (1.0 / 6);
      }
    }
    return out;
  }

  //! The boundary curve on `side` as a curve of its own (clamped surfaces only: the
  //! boundary row of control points with the knots along it).
  //! \throws Invalid_parameter for the uniform form (call `to_clamped()` first)
  Bspline_curve boundary_curve(Side side) const {
    if (form_ != Knot_form::clamped) throw Invalid_parameter("Bspline_surface::boundary_curve: needs a clamped surface");
    const bool along_v = side == Side::u_min || side == Side::u_max;
    return Bspline_curve(along_v ? knots_v_ : knots_u_, boundary_control_points(side));
  }

  //! The same surface with the knot x inserted once in u (`in_u`) or in v (Boehm, row by
  //! row; clamped surfaces only; the result has general knots).
  //! \throws Invalid_parameter for the uniform form or x outside the open domain
  Bspline_surface with_knot_inserted(bool in_u, double x) const {
    if (form_ != Knot_form::clamped) throw Invalid_parameter("Bspline_surface::with_knot_inserted: needs a clamped surface");
    if (!(x > 0 && x < (in_u ? u_max() : v_max())))
      throw Invalid_parameter("Bspline_surface::with_knot_inserted: " + std::to_string(x) + " is not inside the domain");
    const int rows = in_u ? nv_ : nu_, count = in_u ? nu_ : nv_;
    std::vector<double> knots;
    std::vector<Vec3> out(static_cast<std::size_t>(rows) * (count + 1)), line(count);
    for (int r = 0; r < rows; ++r) {
      for (int k = 0; k < count; ++k) line[k] = in_u ? control_point(k, r) : control_point(r, k);
      std::vector<Vec3> p = line;
      knots = in_u ? knots_u_ : knots_v_;
      internal::insert_knot(knots, p, x);
      for (int k = 0; k <= count; ++k)
        out[in_u ? static_cast<std::size_t>(r) * (count + 1) + k : static_cast<std::size_t>(k) * nu_ + r] = p[k];
    }
    return in_u ? Bspline_surface(std::move(knots), knots_v_, std::move(out))
                : Bspline_surface(knots_u_, std::move(knots), std::move(out));
  }

private:
  internal::Cubic_basis basis(double u, int c, const std::vector<double>& knots) const {
    if (general_) return internal::clamped_cubic_basis(knots, u);
    return form_ == Knot_form::uniform ? internal::uniform_cubic_basis(u, c - 3)
                                       : internal::general_cubic_basis(knots.data(), u, c - 3);
  }
  void fill_knots() {
    knots_u_.resize(nu_ + 4);
    knots_v_.resize(nv_ + 4);
    for (int k = 0; k < nu_ + 4; ++k) knots_u_[k] = internal::cubic_knot(form_, nu_, k);
    for (int k = 0; k < nv_ + 4; ++k) knots_v_[k] = internal::cubic_knot(form_, nv_, k);
  }

  int nu_ = 0, nv_ = 0;
  Knot_form form_ = Knot_form::uniform;
  bool general_ = false;
  std::vector<Vec3> ctrl_;
  std::vector<double> knots_u_, knots_v_;
};

} // namespace quadpart

#endif
