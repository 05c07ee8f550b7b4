// Least-squares approximation with data reduction, smoothing, fixed boundary curves;
// Newton closest points.
#include "fitting/fitting_fixtures.h"

#include <quadpart/fitting/approximate_patch.h>
#include <quadpart/fitting/closest_point.h>

#include <boost/test/unit_test.hpp>

#include <random>

using namespace quadpart;
using namespace quadpart_test;

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(approximation)

BOOST_AUTO_TEST_CASE(recovers_the_control_points_of_a_sampled_bspline) {
  for (Knot_form form : {Knot_form::clamped, Knot_form::uniform})
    for (auto c : {std::pair<int, int>{4, 4}, {7, 9}, {12, 5}}) {
      const int nu = c.first, nv = c.second;
      Bspline_surface truth(nu, nv, random_control_grid(nu, nv, 40 + nu + nv), form);
      for (int factor : {1, 3}) {  // as many data points as control points, and 3x as many
        const int m = factor * nu - 1, n = factor * nv + 1;
        Point_grid data = sample(truth, m, n);
        Approximation_options opt;
        opt.knot_form = form;
        opt.control_points_u = nu;
        opt.control_points_v = nv;
        Bspline_surface s = approximate_patch(data, opt);
        BOOST_TEST((s.knot_form() == form));
        BOOST_TEST(max_difference(s.control_points(), truth.control_points()) <= 1e-9);
      }
    }
}

BOOST_AUTO_TEST_CASE(control_ratio_sets_the_grid) {
  BOOST_TEST(control_points_for(41, 0.25) == 10);
  BOOST_TEST(control_points_for(9, 0.25) == 4);
  BOOST_TEST(control_points_for(9, 0.25, 6) == 6);
  BOOST_CHECK_THROW(control_points_for(9, 0.0), Invalid_parameter);
  BOOST_CHECK_THROW(control_points_for(9, std::nan("")), Invalid_parameter);
  Bspline_surface truth(9, 9, random_control_grid(9, 9, 3));
  Point_grid data = sample(truth, 40, 20);
  Bspline_surface s = approximate_patch(data);
  BOOST_TEST(s.num_control_points_u() == 10);
  BOOST_TEST(s.num_control_points_v() == 5);
  // fewer data points than control points in one direction: still a fit (smoothest)
  Point_grid thin = sample(truth, 1, 20);
  Bspline_surface t = approximate_patch(thin);
  BOOST_TEST(t.num_control_points_u() == 4);
  double worst = 0;
  for (int j = 0; j <= 20; ++j)
    for (int i = 0; i <= 1; ++i) worst = std::max(worst, norm(t.evaluate(i * t.u_max(), j * t.v_max() / 20) - thin(i, j)));
  BOOST_TEST(worst < 0.5);  // 5 control points in v for 21 points: approximate, but close
}

BOOST_AUTO_TEST_CASE(a_plane_stays_in_its_plane_with_smoothing) {
  const Vec3 o(1, 2, 3), a(0.5, 0.1, 0.2), b(-0.2, 0.6, 0.1);
  const Vec3 normal = cross(a, b) * (1 / norm(cross(a, b)));
  Point_grid data;
  data.m = 30;
  data.n = 18;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);  // irregular in the plane
  for (int j = 0; j <= data.n; ++j)
    for (int i = 0; i <= data.m; ++i) data.points.push_back(o + (i + jitter(rng)) * a + (j + jitter(rng)) * b);
  for (double smoothing : {0.0, 0.1, 10.0}) {
    Approximation_options opt;
    opt.smoothing = smoothing;
    Bspline_surface s = approximate_patch(data, opt);
    double off = 0;
    for (const Vec3& c : s.control_points()) off = std::max(off, std::abs(dot(c - o, normal)));
    BOOST_TEST(off <= 1e-12 * diagonal(data.points));
  }
}

BOOST_AUTO_TEST_CASE(smoothing_reduces_second_differences) {
  Point_grid data = sample(Bspline_surface(15, 15, random_control_grid(15, 15, 21, 0.5)), 40, 40);
  auto bending = [](const Bspline_surface& s) {
    double e = 0;
    for (int l = 0; l < s.num_control_points_v(); ++l)
      for (int k = 1; k + 1 < s.num_control_points_u(); ++k) {
        Vec3 d = s.control_point(k - 1, l) - 2.0 * s.control_point(k, l) + s.control_point(k + 1, l);
        e += dot(d, d);
      }
    return e;
  };
  Approximation_options opt;
  opt.control_points_u = opt.control_points_v = 12;
  double plain = bending(approximate_patch(data, opt));
  opt.smoothing = 1.0;
  double smooth = bending(approximate_patch(data, opt));
  BOOST_TEST(smooth < 0.5 * plain);
}

BOOST_AUTO_TEST_CASE(fixed_boundary_curves_are_shared_exactly) {
  // Patch A, then patch B beside it with A's u_max boundary curve as its u_min side:
  // the two surfaces meet without a gap (G0), whatever B's data are.
  Point_grid da = sample(Bspline_surface(8, 7, random_control_grid(8, 7, 31)), 20, 15);
  Approximation_options opt;
  opt.control_points_u = 6;
  opt.control_points_v = 5;
  Bspline_surface A = approximate_patch(da, opt);
  Point_grid db = sample(Bspline_surface(8, 7, random_control_grid(8, 7, 32)), 12, 15);
  for (int j = 0; j <= db.n; ++j)
    for (int i = 0; i <= db.m; ++i) db(i, j) += Vec3(7, 0, 0);
  Approximation_options ob = opt;
  ob.fixed_boundary[static_cast<int>(Side::u_min)] = A.boundary_control_points(Side::u_max);
  Bspline_surface B = approximate_patch(db, ob);
  double gap = 0;
  for (int t = 0; t <= 50; ++t) {
    double v = t * A.v_max() / 50;
    gap = std::max(gap, norm(A.evaluate(A.u_max(), v) - B.evaluate(0, v)));
  }
  BOOST_TEST(gap < 1e-13);

  // With data from a surface that has that boundary, the fit is still exact.
  Bspline_surface truth(6, 5, random_control_grid(6, 5, 33), Knot_form::clamped);
  Point_grid dt = sample(truth, 17, 13);
  Approximation_options ot = opt;
  ot.fixed_boundary[static_cast<int>(Side::u_min)] = truth.boundary_control_points(Side::u_min);
  ot.fixed_boundary[static_cast<int>(Side::v_max)] = truth.boundary_control_points(Side::v_max);
  ot.smoothing = 0;
  BOOST_TEST(max_difference(approximate_patch(dt, ot).control_points(), truth.control_points()) <= 1e-9);

  // Corners of two fixed sides must agree; fixed sides need the clamped form.
  ot.fixed_boundary[static_cast<int>(Side::v_max)]->front() += Vec3(1, 0, 0);
  BOOST_CHECK_THROW(approximate_patch(dt, ot), Invalid_parameter);
  Approximation_options ou = opt;
  ou.knot_form = Knot_form::uniform;
  ou.fixed_boundary[0] = truth.boundary_control_points(Side::u_min);
  BOOST_CHECK_THROW(approximate_patch(dt, ou), Invalid_parameter);
  ou.knot_form = Knot_form::clamped;
  ou.fixed_boundary[0]->pop_back();
  BOOST_CHECK_THROW(approximate_patch(dt, ou), Invalid_parameter);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(newton_closest_point)

BOOST_AUTO_TEST_CASE(newton_agrees_with_brute_force_sampling) {
  Bspline_surface s(9, 8, random_control_grid(9, 8, 51, 0.4));
  std::mt19937 rng(52);
  std::uniform_real_distribution<double> ru(-0.5, s.u_max() + 0.5), rv(-0.5, s.v_max() + 0.5), off(-0.6, 0.6);
  // brute force: dense samples, then the best sample refined on a finer local grid
  auto brute = [&](const Vec3& p) {
    const int N = 300;
    double best = 1e300, bu = 0, bv = 0;
    for (int j = 0; j <= N; ++j)
      for (int i = 0; i <= N; ++i) {
        double u = i * s.u_max() / N, v = j * s.v_max() / N, d = norm(s.evaluate(u, v) - p);
        if (d < best) best = d, bu = u, bv = v;
      }
    double h = s.u_max() / N;
    for (int round = 0; round < 6; ++round, h /= 10) {
      double cu = bu, cv = bv;
      for (int j = -10; j <= 10; ++j)
        for (int i = -10; i <= 10; ++i) {
          double u = std::clamp(cu + i * h, 0.0, s.u_max()), v = std::clamp(cv + j * h, 0.0, s.v_max());
          double d = norm(s.evaluate(u, v) - p);
          if (d < best) best = d, bu = u, bv = v;
        }
    }
    return best;
  };
  int converged = 0, agree = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    double u = ru(rng), v = rv(rng);
    Surface_derivatives d = s.derivatives(std::clamp(u, 0.0, s.u_max()), std::clamp(v, 0.0, s.v_max()));
    Vec3 n = cross(d.Su, d.Sv);
    Vec3 p = s.evaluate(u, v) + off(rng) * (1 / norm(n)) * n;  // off the surface, maybe beyond its sides
    // start from a perturbed parameter, as from a vertex's grid parameters
    Closest_point c = closest_point(s, p, u + 0.3, v - 0.2);
    converged += c.converged;
    BOOST_TEST(c.u >= 0.0);
    BOOST_TEST(c.u <= s.u_max());
    BOOST_TEST(std::abs(c.distance - norm(c.point - p)) < 1e-14);
    double b = brute(p);
    BOOST_TEST(c.distance <= b + 1e-9);
    agree += std::abs(c.distance - b) < 1e-8;
  }
  BOOST_TEST(converged == trials);
  BOOST_TEST(agree == trials);
}

BOOST_AUTO_TEST_CASE(points_on_the_surface_are_found_exactly) {
  Bspline_surface s(6, 6, random_control_grid(6, 6, 61)), c = s.to_clamped();
  for (const Bspline_surface* x : {&s, &c})
    for (double u : {0.0, 0.5, 1.25, 3.0})
      for (double v : {0.0, 2.0, 2.9}) {
        Closest_point r = closest_point(*x, x->evaluate(u, v), u + 0.2, v + 0.2);
        BOOST_TEST(r.distance < 1e-12);
      }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
