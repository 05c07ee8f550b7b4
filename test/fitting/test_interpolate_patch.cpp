// Bicubic B-spline surfaces and two-stage interpolation (thesis 4.2.3).
#include "fitting/fitting_fixtures.h"

#include <quadpart/fitting/bspline_surface.h>
#include <quadpart/fitting/interpolate_patch.h>

#include <Eigen/Dense>
#include <boost/test/unit_test.hpp>

#include <random>

using namespace quadpart;
using namespace quadpart_test;

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(bspline_surface)

BOOST_AUTO_TEST_CASE(knot_vectors_are_as_documented) {
  Bspline_surface s(6, 5, random_control_grid(6, 5, 1), Knot_form::uniform);
  std::vector<double> u = {-3, -2, -1, 0, 1, 2, 3, 4, 5, 6};
  BOOST_TEST(s.knots_u() == u, boost::test_tools::per_element());
  BOOST_TEST(s.u_max() == 3.0);
  BOOST_TEST(s.v_max() == 2.0);
  Bspline_surface c = s.to_clamped();
  std::vector<double> uc = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3}, vc = {0, 0, 0, 0, 1, 2, 2, 2, 2};
  BOOST_TEST(c.knots_u() == uc, boost::test_tools::per_element());
  BOOST_TEST(c.knots_v() == vc, boost::test_tools::per_element());
  BOOST_CHECK_THROW(Bspline_surface(3, 5, random_control_grid(3, 5, 1)), Invalid_parameter);
  BOOST_CHECK_THROW(Bspline_surface(4, 5, random_control_grid(4, 4, 1)), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(uniform_data_points_are_the_thesis_combination) {
  // At u = i the uniform cubic is (C_i + 4 C_{i+1} + C_{i+2}) / 6 (thesis 4.2.3).
  const int nu = 7, nv = 6;
  Bspline_surface s(nu, nv, random_control_grid(nu, nv, 2));
  double worst = 0;
  for (int j = 0; j <= nv - 3; ++j)
    for (int i = 0; i <= nu - 3; ++i) {
      Vec3 expect;
      const double w[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) expect += w[a] * w[b] * s.control_point(i + a, j + b);
      worst = std::max(worst, norm(s.evaluate(i, j) - expect));
    }
  BOOST_TEST(worst < 1e-14);
}

BOOST_AUTO_TEST_CASE(clamped_conversion_and_derivatives) {
  for (int nu : {4, 5, 9})
    for (int nv : {4, 6}) {
      Bspline_surface s(nu, nv, random_control_grid(nu, nv, 3 + nu * nv));
      Bspline_surface c = s.to_clamped();
      // the clamped form interpolates its corner control points
      BOOST_TEST(norm(c.evaluate(0, 0) - c.control_point(0, 0)) < 1e-13);
      BOOST_TEST(norm(c.evaluate(c.u_max(), c.v_max()) - c.control_point(nu - 1, nv - 1)) < 1e-13);
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> ru(0, s.u_max()), rv(0, s.v_max());
      double worst_value = 0, worst_derivative = 0, worst_fd = 0;
      for (int t = 0; t < 200; ++t) {
        double u = ru(rng), v = rv(rng);
        if (t == 0) u = 0, v = 0;
        if (t == 1) u = s.u_max(), v = s.v_max();
        Surface_derivatives a = s.derivatives(u, v), b = c.derivatives(u, v);
        worst_value = std::max({worst_value, norm(a.S - b.S), norm(s.evaluate(u, v) - a.S)});
        worst_derivative = std::max({worst_derivative, norm(a.Su - b.Su), norm(a.Sv - b.Sv), norm(a.Suu - b.Suu),
                                     norm(a.Suv - b.Suv), norm(a.Svv - b.Svv)});
        for (const Bspline_surface* x : {&s, &c}) {  // central differences, inside one span
          const double h = 1e-5;
          double uu = std::clamp(u, h, x->u_max() - h), vv = std::clamp(v, h, x->v_max() - h);
          if (std::abs(uu - std::round(uu)) < 2 * h || std::abs(vv - std::round(vv)) < 2 * h) continue;
          Surface_derivatives d = x->derivatives(uu, vv);
          Vec3 fu = (x->evaluate(uu + h, vv) - x->evaluate(uu - h, vv)) * (0.5 / h);
          Vec3 fv = (x->evaluate(uu, vv + h) - x->evaluate(uu, vv - h)) * (0.5 / h);
          Vec3 fuu = (x->derivatives(uu + h, vv).Su - x->derivatives(uu - h, vv).Su) * (0.5 / h);
          Vec3 fuv = (x->derivatives(uu, vv + h).Su - x->derivatives(uu, vv - h).Su) * (0.5 / h);
          Vec3 fvv = (x->derivatives(uu, vv + h).Sv - x->derivatives(uu, vv - h).Sv) * (0.5 / h);
          worst_fd = std::max({worst_fd, norm(fu - d.Su), norm(fv - d.Sv), norm(fuu - d.Suu), norm(fuv - d.Suv),
                               norm(fvv - d.Svv)});
        }
      }
      BOOST_TEST(worst_value < 1e-12);
      BOOST_TEST(worst_derivative < 1e-10);
      BOOST_TEST(worst_fd < 1e-6);
    }
}

BOOST_AUTO_TEST_CASE(boundary_control_points_give_the_boundary_curve) {
  Bspline_surface s(7, 5, random_control_grid(7, 5, 11));
  for (const Bspline_surface& x : {s, s.to_clamped()}) {
    std::vector<Vec3> umax = x.boundary_control_points(Side::u_max), vmin = x.boundary_control_points(Side::v_min);
    // the boundary curve is a cubic in the other parameter with the surface's knots
    double worst = 0;
    for (double t : {0.0, 0.3, 1.0, 1.7, x.v_max()}) {
      std::vector<Vec3> grid;  // curve as a surface constant in u: 4 equal columns
      for (const Vec3& p : umax) grid.insert(grid.end(), 4, p);
      Bspline_surface curve(4, static_cast<int>(umax.size()), grid, x.knot_form());
      worst = std::max(worst, norm(curve.evaluate(0.5, t) - x.evaluate(x.u_max(), t)));
    }
    for (double t : {0.0, 0.4, 2.5, x.u_max()}) {
      std::vector<Vec3> grid;
      for (int r = 0; r < 4; ++r) grid.insert(grid.end(), vmin.begin(), vmin.end());
      Bspline_surface curve(static_cast<int>(vmin.size()), 4, grid, x.knot_form());
      worst = std::max(worst, norm(curve.evaluate(t, 0.5) - x.evaluate(t, 0)));
    }
    BOOST_TEST(worst < 1e-13);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(interpolation)

BOOST_AUTO_TEST_CASE(recovers_a_bicubic_surface_with_either_end_condition) {
  for (End_condition e : {End_condition::free, End_condition::natural})
    for (auto mn : {std::pair<int, int>{1, 1}, {1, 4}, {2, 3}, {7, 5}, {20, 33}}) {
      const int m = mn.first, n = mn.second, nu = m + 3, nv = n + 3;
      std::vector<Vec3> c = random_control_grid(nu, nv, 100 + m * 7 + n);
      impose_end_condition(c, nu, nv, e);
      Bspline_surface truth(nu, nv, c);
      Point_grid data = sample(truth, m, n);
      Interpolation_options opt;
      opt.end_condition = e;
      Bspline_surface s = interpolate_patch(data, opt);
      BOOST_TEST_REQUIRE(s.num_control_points_u() == nu);
      BOOST_TEST_REQUIRE(s.num_control_points_v() == nv);
      BOOST_TEST((s.knot_form() == Knot_form::uniform));
      const double size = diagonal(data.points);
      BOOST_TEST(max_difference(s.control_points(), truth.control_points()) <= 1e-10 * size);
      double worst = 0, through = 0;
      for (int j = 0; j <= 4 * n; ++j)
        for (int i = 0; i <= 4 * m; ++i) worst = std::max(worst, norm(s.evaluate(i / 4.0, j / 4.0) - truth.evaluate(i / 4.0, j / 4.0)));
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= m; ++i) through = std::max(through, norm(s.evaluate(i, j) - data(i, j)));
      BOOST_TEST(worst <= 1e-10 * size);
      BOOST_TEST(through <= 1e-12 * size);
    }
}

BOOST_AUTO_TEST_CASE(solves_the_thesis_linear_systems) {
  // Build the two systems of 4.2.3 literally (dense, with the ERRATA's 6 P_m) and solve
  // them with Eigen: the control points must agree with the O(n) two-stage blending.
  const int m = 6, n = 4;
  Point_grid data = sample(Bspline_surface(9, 8, random_control_grid(9, 8, 5)), m, n);
  auto thesis_matrix = [](int k) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(k + 3, k + 3);
    M(0, 0) = 1, M(0, 1) = -1;
    for (int r = 1; r <= k + 1; ++r) M(r, r - 1) = 1, M(r, r) = 4, M(r, r + 1) = 1;
    M(k + 2, k + 1) = -1, M(k + 2, k + 2) = 1;
    return M;
  };
  Eigen::MatrixXd Mu = thesis_matrix(m), Mv = thesis_matrix(n);
  Bspline_surface s = interpolate_patch(data);
  for (int coord = 0; coord < 3; ++coord) {
    Eigen::MatrixXd P(m + 1, n + 1);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= m; ++i) P(i, j) = data(i, j)[coord];
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m + 3, n + 1);
    rhs.block(1, 0, m + 1, n + 1) = 6 * P;
    Eigen::MatrixXd C = Mu.partialPivLu().solve(rhs);  // rows: C_{i,j}, i = 0..m+2
    Eigen::MatrixXd rhs2 = Eigen::MatrixXd::Zero(n + 3, m + 3);
    rhs2.block(1, 0, n + 1, m + 3) = 6 * C.transpose();
    Eigen::MatrixXd V = Mv.partialPivLu().solve(rhs2);  // V(l, k) = V_{k,l}
    double worst = 0;
    for (int l = 0; l < n + 3; ++l)
      for (int k = 0; k < m + 3; ++k) worst = std::max(worst, std::abs(V(l, k) - s.control_point(k, l)[coord]));
    BOOST_TEST(worst < 1e-12);
  }
  // free ends: C_0 = C_1 and C_{m+2} = C_{m+1} in both directions
  BOOST_TEST(norm(s.control_point(0, 2) - s.control_point(1, 2)) < 1e-12);
  BOOST_TEST(norm(s.control_point(3, n + 2) - s.control_point(3, n + 1)) < 1e-12);
}

BOOST_AUTO_TEST_CASE(reproduces_a_sampled_plane) {
  const Vec3 o(0.3, -1.2, 2.0), a(0.9, 0.2, -0.4), b(-0.1, 0.7, 0.5);
  const Vec3 normal = cross(a, b) * (1 / norm(cross(a, b)));
  const int m = 9, n = 6;
  Point_grid data;
  data.m = m;
  data.n = n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= m; ++i) data.points.push_back(o + i * a + j * b);
  const double size = diagonal(data.points);
  for (End_condition e : {End_condition::free, End_condition::natural}) {
    Interpolation_options opt;
    opt.end_condition = e;
    Bspline_surface s = interpolate_patch(data, opt);
    double off_plane = 0, off_data = 0, off_linear = 0;
    for (const Vec3& c : s.control_points()) off_plane = std::max(off_plane, std::abs(dot(c - o, normal)));
    for (int j = 0; j <= 5 * n; ++j)
      for (int i = 0; i <= 5 * m; ++i) {
        const double u = i / 5.0, v = j / 5.0;
        off_plane = std::max(off_plane, std::abs(dot(s.evaluate(u, v) - o, normal)));
        off_linear = std::max(off_linear, norm(s.evaluate(u, v) - (o + u * a + v * b)));
      }
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= m; ++i) off_data = std::max(off_data, norm(s.evaluate(i, j) - data(i, j)));
    BOOST_TEST(off_plane <= 1e-12 * size);
    BOOST_TEST(off_data <= 1e-12 * size);
    // natural ends reproduce the affine parametrisation itself (free ends do not: C_0 = C_1)
    if (e == End_condition::natural) BOOST_TEST(off_linear <= 1e-12 * size);
  }
}

BOOST_AUTO_TEST_CASE(rejects_bad_grids) {
  Point_grid g;
  g.m = 0;
  g.n = 3;
  g.points.resize(4);
  BOOST_CHECK_THROW(interpolate_patch(g), Invalid_parameter);
  g.m = 2;
  BOOST_CHECK_THROW(interpolate_patch(g), Invalid_parameter);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
