//! \file fitting/bspline_curve.h
//! `Bspline_curve`: a cubic B-spline curve with a general clamped knot vector, the
//! boundary curves that neighbouring patches share (thesis 4.2.3 fits uniform cubic
//! B-splines; a curve fitted along a whole boundary line and split at the patch corners
//! on it gets non-uniform knots wherever a corner falls between two knots).
//!
//! Knots: c + 4 non-decreasing values, the first four equal (t_0 = … = t_3 = a) and the
//! last four equal (t_c = … = t_{c+3} = b); interior knots of multiplicity at most 3.
//! The domain is [a, b]; the curve starts at the first control point and ends at the
//! last. `insert_knot` (Boehm) and `piece` (a sub-range, by knot insertion to full
//! multiplicity at its ends) leave the curve unchanged up to rounding.
#ifndef QUADPART_FITTING_BSPLINE_CURVE_H
#define QUADPART_FITTING_BSPLINE_CURVE_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/internal/cubic_basis.h>
#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

namespace internal {

//! Index s of the knot span [t_s, t_{s+1}) of a clamped cubic knot vector (c + 4 knots)
//! that holds u, 3 ≤ s ≤ c − 1, with t_s < t_{s+1}; the last non-empty span for u ≥ b and
//! the first for u < a (polynomial continuation of the end pieces, as `Bspline_surface`).
inline int clamped_span(const std::vector<double>& t, double u) {
  const int c = static_cast<int>(t.size()) - 4;
  if (!(u > t[3])) {  // also NaN
    int s = 3;
    while (s + 1 < c && !(t[s + 1] > t[s])) ++s;
    return s;
  }
  if (u >= t[c]) {
    int s = c - 1;
    while (s > 3 && !(t[s + 1] > t[s])) --s;
    return s;
  }
  return static_cast<int>(std::upper_bound(t.begin() + 3, t.begin() + c + 1, u) - t.begin()) - 1;
}

//! The basis on the span of u of a general clamped knot vector (first = span − 3).
inline Cubic_basis clamped_cubic_basis(const std::vector<double>& t, double u) {
  const int s = clamped_span(t, u);
  // general_cubic_basis reads t[s − 2 … s + 3] relative to span k + 3 = s.
  return general_cubic_basis_at(t.data(), u, s);
}

//! Checks a clamped cubic knot vector for `c` control points; throws naming `who`.
inline void require_clamped_knots(const std::vector<double>& t, int c, const std::string& who) {
  if (c < 4 || t.size() != static_cast<std::size_t>(c) + 4)
    throw Invalid_parameter(who + ": " + std::to_string(t.size()) + " knots for " + std::to_string(c) +
                            " control points (a cubic needs c >= 4 and c + 4 knots)");
  for (std::size_t k = 0; k < t.size(); ++k)
    if (!std::isfinite(t[k]) || (k && t[k] < t[k - 1]))
      throw Invalid_parameter(who + ": knot " + std::to_string(k) + " is not finite or decreases");
  if (t[0] != t[3] || t[c] != t[c + 3] || !(t[c] > t[3]))
    throw Invalid_parameter(who + ": the knot vector is not clamped (four equal knots at each end of a non-empty domain)");
  for (int k = 4; k < c;) {
    int j = k;
    while (j < c && t[j] == t[k]) ++j;
    if (j - k > 3) throw Invalid_parameter(who + ": interior knot " + std::to_string(k) + " has multiplicity above 3");
    k = j;
  }
}

} // namespace internal

//! Cubic B-spline curve C(u) = Σ_k N_k(u) P_k with a clamped knot vector (see the file comment).
class Bspline_curve {
public:
  Bspline_curve() = default;
  //! \throws Invalid_parameter when the knots are no clamped cubic knot vector for the points
  Bspline_curve(std::vector<double> knots, std::vector<Vec3> control_points)
      : knots_(std::move(knots)), ctrl_(std::move(control_points)) {
    internal::require_clamped_knots(knots_, static_cast<int>(ctrl_.size()), "Bspline_curve");
  }
  //! The clamped curve with uniform knots (0, 0, 0, 0, 1, …, c − 4, c − 3 × 4) on [0, c − 3].
  static Bspline_curve clamped_uniform(std::vector<Vec3> control_points) {
    const int c = static_cast<int>(control_points.size());
    std::vector<double> t(static_cast<std::size_t>(c) + 4);
    for (int k = 0; k < c + 4; ++k) t[k] = internal::cubic_knot(Knot_form::clamped, c, k);
    return Bspline_curve(std::move(t), std::move(control_points));
  }

  int num_control_points() const { return static_cast<int>(ctrl_.size()); }
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<Vec3>& control_points() const { return ctrl_; }
  std::vector<Vec3>& control_points() { return ctrl_; }
  double domain_min() const { return knots_[3]; }
  double domain_max() const { return knots_[ctrl_.size()]; }

  Vec3 evaluate(double u) const {
    const internal::Cubic_basis b = internal::clamped_cubic_basis(knots_, u);
    return b.N[0][0] * ctrl_[b.first] + b.N[0][1] * ctrl_[b.first + 1] + b.N[0][2] * ctrl_[b.first + 2] +
           b.N[0][3] * ctrl_[b.first + 3];
  }

  //! Inserts the knot x (inside the domain) once; the curve is unchanged.
  void insert_knot(double x) {
    if (!(x > domain_min() && x < domain_max()))
      throw Invalid_parameter("Bspline_curve::insert_knot: " + std::to_string(x) + " is not inside the domain");
    internal::insert_knot(knots_, ctrl_, x);
  }
  //! Multiplicity of the value x among the knots.
  int multiplicity(double x) const {
    return static_cast<int>(std::upper_bound(knots_.begin(), knots_.end(), x) -
                            std::lower_bound(knots_.begin(), knots_.end(), x));
  }
  //! Inserts every knot of `target` that is missing here (with its multiplicity):
  //! afterwards knots() == target when target refines this knot vector on the same domain.
  //! \throws Invalid_parameter when target does not contain every knot of this curve
  void refine_to(const std::vector<double>& target) {
    if (target.size() < knots_.size() || target[3] != domain_min() || target[target.size() - 4] != domain_max())
      throw Invalid_parameter("Bspline_curve::refine_to: the target knots have another domain");
    for (std::size_t k = 4; k + 4 < target.size();) {
      std::size_t j = k;
      while (j + 4 < target.size() && target[j] == target[k]) ++j;
      const int want = static_cast<int>(j - k);
      for (int have = multiplicity(target[k]); have < want; ++have) insert_knot(target[k]);
      k = j;
    }
    if (knots_ != target) throw Invalid_parameter("Bspline_curve::refine_to: the target knots do not refine the curve's");
  }

  //! The curve on [a, b] ⊆ domain as a clamped curve of its own (same parameter): a and b
  //! inserted to multiplicity 3, then the control points between them.
  Bspline_curve piece(double a, double b) const {
    if (!(a >= domain_min() && b <= domain_max() && a < b))
      throw Invalid_parameter("Bspline_curve::piece: [" + std::to_string(a) + ", " + std::to_string(b) +
                              "] is not a sub-range of the domain");
    std::vector<double> t = knots_;
    std::vector<Vec3> p = ctrl_;
    auto raise = [&](double x) {
      if (x <= t[3] || x >= t[t.size() - 4]) return;
      int have = static_cast<int>(std::upper_bound(t.begin(), t.end(), x) - std::lower_bound(t.begin(), t.end(), x));
      for (; have < 3; ++have) internal::insert_knot(t, p, x);
    };
    raise(a);
    raise(b);
    // At a knot of multiplicity 3 (4 at a domain end) the curve is its control point:
    // C(a) = P_first with first = (last knot equal to a) − 3, C(b) = P_last with
    // last = (first knot equal to b) − 1.
    const auto ua = std::upper_bound(t.begin(), t.end(), a), lb = std::lower_bound(t.begin(), t.end(), b);
    const int first = static_cast<int>(ua - t.begin()) - 4, last = static_cast<int>(lb - t.begin()) - 1;
    std::vector<Vec3> ctrl(p.begin() + first, p.begin() + last + 1);
    std::vector<double> clamped(4, a);
    clamped.insert(clamped.end(), ua, lb);
    for (int r = 0; r < 4; ++r) clamped.push_back(b);
    return Bspline_curve(std::move(clamped), std::move(ctrl));
  }

  //! The same curve run backwards on [0, L] → [0, L] when the domain is [0, L]
  //! (generally u ↦ a + b − u): reversed control points and mirrored knots.
  Bspline_curve reversed() const {
    const double a = domain_min(), b = domain_max();
    std::vector<double> t(knots_.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = (a + b) - knots_[knots_.size() - 1 - k];
    t.front() = t[1] = t[2] = t[3] = a;
    t.back() = t[t.size() - 2] = t[t.size() - 3] = t[t.size() - 4] = b;
    return Bspline_curve(std::move(t), std::vector<Vec3>(ctrl_.rbegin(), ctrl_.rend()));
  }

  //! The same curve on the domain [a, b] (the affine change of parameter): same control
  //! points, knots mapped; the end knots are exactly a and b.
  Bspline_curve reparametrized(double a, double b) const {
    const double a0 = domain_min(), b0 = domain_max(), s = (b - a) / (b0 - a0);
    std::vector<double> t(knots_.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = std::min(b, std::max(a, a + (knots_[k] - a0) * s));
    for (int r = 0; r < 4; ++r) t[r] = a, t[t.size() - 1 - r] = b;
    return Bspline_curve(std::move(t), ctrl_);
  }

private:
  std::vector<double> knots_;
  std::vector<Vec3> ctrl_;
};

//! A knot of `knots` within a relative 1e-12 of `x`, else `x`: a sub-range end that a
//! rounding slip puts next to a knot would otherwise give two knots one ulp apart, which
//! CAD readers refuse.
inline double snap_to_knot(const std::vector<double>& knots, double x) {
  for (double k : knots)
    if (std::abs(k - x) <= 1e-12 * std::max(1.0, std::abs(x))) return k;
  return x;
}

//! `c.piece(a, b)` with a and b first moved onto a knot of c within a relative 1e-12
//! (`snap_to_knot`): the edges of a CAD B-rep cut out of patch sides (io/patch_brep.h).
inline Bspline_curve snapped_piece(const Bspline_curve& c, double a, double b) {
  return c.piece(snap_to_knot(c.knots(), a), snap_to_knot(c.knots(), b));
}

//! The curves c_1 … c_r, c_i on [x_{i−1}, x_i], joined into one curve on [x_0, x_r] with a
//! knot of multiplicity 3 at every x_i inside (C0 there). The joints are the first curve's
//! end control points (\pre each c_{i+1} starts where c_i ends).
//! \throws Invalid_parameter when the domains do not follow each other
inline Bspline_curve concatenate(const std::vector<Bspline_curve>& curves) {
  if (curves.empty()) throw Invalid_parameter("concatenate: no curve");
  if (curves.size() == 1) return curves.front();
  std::vector<double> t(4, curves.front().domain_min());
  std::vector<Vec3> p;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Bspline_curve& c = curves[i];
    if (i && c.domain_min() != curves[i - 1].domain_max())
      throw Invalid_parameter("concatenate: curve " + std::to_string(i) + " does not start where the previous one ends");
    const std::vector<double>& k = c.knots();
    t.insert(t.end(), k.begin() + 4, k.end() - 4);
    for (int r = 0; r < (i + 1 < curves.size() ? 3 : 4); ++r) t.push_back(c.domain_max());
    p.insert(p.end(), c.control_points().begin() + (i ? 1 : 0), c.control_points().end());
  }
  return Bspline_curve(std::move(t), std::move(p));
}

//! Gives two curves on the same domain one knot vector, the union of theirs: each gets
//! the other's knots inserted (Boehm, exact). Knots of the two closer than `tolerance` are
//! taken as one, the first curve's value (the second curve's knot is moved there, which
//! changes it by the order of `tolerance`), so that no span shorter than `tolerance` arises.
//! \throws Invalid_parameter when the domains differ
inline void make_compatible(Bspline_curve& a, Bspline_curve& b, double tolerance) {
  if (a.domain_min() != b.domain_min() || a.domain_max() != b.domain_max())
    throw Invalid_parameter("make_compatible: the curves have different domains");
  if (a.knots() == b.knots()) return;
  auto interior = [](const Bspline_curve& c) {
    const std::vector<double>& t = c.knots();
    return std::vector<double>(t.begin() + 4, t.end() - 4);
  };
  const std::vector<double> ia = interior(a);
  std::vector<double> ib = interior(b);
  // Move b's knots that are near one of a's onto it.
  for (double& x : ib) {
    auto it = std::lower_bound(ia.begin(), ia.end(), x);
    double best = x, dist = tolerance;
    if (it != ia.end() && std::abs(*it - x) <= dist) best = *it, dist = std::abs(*it - x);
    if (it != ia.begin() && std::abs(*(it - 1) - x) <= dist) best = *(it - 1);
    x = best;
  }
  std::sort(ib.begin(), ib.end());
  // The union as a multiset: the larger multiplicity of every value.
  std::vector<double> merged;
  std::size_t i = 0, j = 0;
  while (i < ia.size() || j < ib.size()) {
    if (j == ib.size() || (i < ia.size() && ia[i] < ib[j])) merged.push_back(ia[i++]);
    else if (i == ia.size() || ib[j] < ia[i]) merged.push_back(ib[j++]);
    else merged.push_back(ia[i++]), ++j;
  }
  std::vector<double> target(4, a.domain_min());
  target.insert(target.end(), merged.begin(), merged.end());
  for (int r = 0; r < 4; ++r) target.push_back(a.domain_max());
  std::vector<double> tb(4, b.domain_min());
  tb.insert(tb.end(), ib.begin(), ib.end());
  for (int r = 0; r < 4; ++r) tb.push_back(b.domain_max());
  b = Bspline_curve(std::move(tb), b.control_points());
  a.refine_to(target);
  b.refine_to(target);
}

} // namespace quadpart

#endif
