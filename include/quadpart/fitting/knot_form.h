//! \file fitting/knot_form.h
//! The two knot forms of the cubic B-splines of `Bspline_surface` (thesis 4.2.3: uniform
//! cubic B-splines), chosen by the fitting and the CAD writers (io/write_iges.h,
//! io/write_step.h).
#ifndef QUADPART_FITTING_KNOT_FORM_H
#define QUADPART_FITTING_KNOT_FORM_H

namespace quadpart {

//! How the knot vector of a cubic B-spline with c control points is laid out. Both
//! forms have the parameter domain [0, c − 3] and the interior knots 1, 2, …, c − 4.
enum class Knot_form {
  //! The thesis' uniform B-spline: knots t_k = k − 3, k = 0 … c + 3, i.e.
  //! (−3, −2, −1, 0, 1, …, c − 3, c − 2, c − 1, c). With c = m + 3 control points the
  //! data point P_i sits at u = i, where the curve is (C_i + 4 C_{i+1} + C_{i+2}) / 6.
  uniform,
  //! Open uniform ("clamped"): knots (0, 0, 0, 0, 1, 2, …, c − 4, c − 3, c − 3, c − 3,
  //! c − 3); the curve starts at the first and ends at the last control point, and the
  //! boundary curves of a surface are its boundary rows of control points.
  clamped
};

}  // namespace quadpart

#endif
