// Trimmed B-spline surfaces of bi-monotone partitions (thesis 3.7, "Fitting of
// B-splines"), on hand-made layouts of an open grid: an L-shaped, a staircase and an
// inverted-staircase partition.
#include "fitting/bimonotone_fixtures.h"
#include "fitting/fitting_fixtures.h"

#include <quadpart/fitting/fit_bimonotone_partitions.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <set>

using namespace quadpart;
using namespace quadpart_test;

namespace {

// Signed area (shoelace) of a closed parameter-space polyline.
double area(const Trim_curve& c) {
  double a = 0;
  for (std::size_t k = 0; k + 1 < c.points.size(); ++k)
    a += c.points[k].u * c.points[k + 1].v - c.points[k + 1].u * c.points[k].v;
  return 0.5 * a;
}

const Vec3 plane_o(0.3, -1.2, 2.0), plane_a(0.8, 0.1, 0.35), plane_b(-0.15, 0.9, 0.4);

Bimonotone_grid_case plane_case(int k) {
  return make_bimonotone_grid_case(k, [](int i, int j) { return plane_o + double(i) * plane_a + double(j) * plane_b; });
}

Bimonotone_grid_case known_surface_case(int k, double wobble) {
  const Bspline_surface s = known_surface();
  const int nx = 12 * k, ny = 9 * k;
  return make_bimonotone_grid_case(k, [=](int i, int j) {
    // `wobble` moves the data off the uniform parameters (what parameter correction fixes)
    double u = 3.0 * i / nx, v = 2.0 * j / ny;
    u += wobble * std::sin(2.1 * i + 0.7 * j) * (i > 0 && i < nx);
    v += wobble * std::cos(1.3 * j + 0.4 * i) * (j > 0 && j < ny);
    return s.evaluate(u, v);
  });
}

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(bimonotone_partitions)

BOOST_AUTO_TEST_CASE(fixture_partitions_are_bimonotone) {
  Bimonotone_grid_case c = plane_case(1);
  BOOST_TEST_REQUIRE(c.layout.patches.size() == 3u);
  BOOST_TEST(c.layout.patches[0].faces.size() == 4u * 9 + 8 * 3);
  BOOST_TEST(c.layout.patches[1].faces.size() == 2u * 8 + 2 * 6 + 2 * 4);
  BOOST_TEST(c.layout.patches[2].faces.size() == 2u * 2 + 2 * 4);
  for (const Bimonotone_partition& P : c.layout.patches) {  // every row and column one segment
    std::vector<int> lo_r(P.b, 1 << 20), hi_r(P.b, -1), n_r(P.b, 0);
    std::vector<int> lo_c(P.a, 1 << 20), hi_c(P.a, -1), n_c(P.a, 0);
    for (std::size_t q = 0; q < P.faces.size(); ++q) {
      const int i = c.layout.face_i[P.faces[q]], j = c.layout.face_j[P.faces[q]];
      lo_r[j] = std::min(lo_r[j], i), hi_r[j] = std::max(hi_r[j], i), ++n_r[j];
      lo_c[i] = std::min(lo_c[i], j), hi_c[i] = std::max(hi_c[i], j), ++n_c[i];
    }
    for (int j = 0; j < P.b; ++j) BOOST_TEST(n_r[j] == hi_r[j] - lo_r[j] + 1);
    for (int i = 0; i < P.a; ++i) BOOST_TEST(n_c[i] == hi_c[i] - lo_c[i] + 1);
  }
}

BOOST_AUTO_TEST_CASE(a_plane_is_reproduced) {
  Bimonotone_grid_case c = plane_case(2);
  const Vec3 n = cross(plane_a, plane_b) * (1 / norm(cross(plane_a, plane_b)));
  Partition_surfaces r = fit_bimonotone_partitions(c.mesh, c.layout);
  const double diag = r.deviation.bbox_diagonal;
  BOOST_TEST_REQUIRE(r.surfaces.size() == 3u);
  for (std::size_t p = 0; p < 3; ++p) {
    double off_plane = 0;  // every control point, also those outside the footprint
    for (const Vec3& x : r.surfaces[p].control_points()) off_plane = std::max(off_plane, std::abs(dot(x - plane_o, n)));
    BOOST_TEST(off_plane <= 1e-12 * diag);
    BOOST_TEST(r.deviation.patches[p].mesh_to_surface.max <= 1e-12 * diag);
    BOOST_TEST(r.deviation.patches[p].surface_to_mesh.max <= 1e-12 * diag);
    BOOST_TEST(r.deviation.patches[p].surface_to_mesh.count > r.partitions[p].vertices.size());
    // the thin-plate energy vanishes on a plane: the parameterisation is reproduced too
    const Partition_fit& f = r.partitions[p];
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      const Bimonotone_partition& P = c.layout.patches[p];
      const Bspline_surface& s = r.surfaces[p];
      const Vec3 at = s.evaluate(f.grid_i[k] * s.u_max() / P.a, f.grid_j[k] * s.v_max() / P.b);
      BOOST_TEST(norm(at - c.mesh.points[f.vertices[k]]) <= 1e-12 * diag);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_known_bicubic_surface_is_recovered_closely) {
  // Surface samples are compared with the mesh, whose flat quads deviate from the
  // known surface by up to ~8e-4 of the diagonal at 24 x 18 (the floor of (a)); the
  // mesh vertices lie on it exactly, so (b) measures the fit itself.
  Bimonotone_fit_options o;
  o.control_ratio = 0.5;
  Bimonotone_grid_case c = known_surface_case(2, 0.0);
  Partition_surfaces r = fit_bimonotone_partitions(c.mesh, c.layout, o);
  const double diag = r.deviation.bbox_diagonal;
  BOOST_TEST_MESSAGE("known surface, 24 x 18 grid, control_ratio 0.5: surface-to-mesh max / diag "
                     << r.deviation.relative(r.deviation.surface_to_mesh.max) << ", mesh-to-surface max / diag "
                     << r.deviation.relative(r.deviation.mesh_to_surface.max) << ", both rms / diag "
                     << r.deviation.relative(r.deviation.both.rms));
  BOOST_TEST(r.deviation.mesh_to_surface.max <= 1e-3 * diag);
  BOOST_TEST(r.deviation.both.max <= 2e-3 * diag);
  BOOST_TEST(r.deviation.both.rms <= 1e-3 * diag);
  // denser data, the same surface: closer
  Bimonotone_grid_case c4 = known_surface_case(4, 0.0);
  Partition_surfaces r4 = fit_bimonotone_partitions(c4.mesh, c4.layout, o);
  BOOST_TEST_MESSAGE("known surface, 48 x 36 grid: both max / diag " << r4.deviation.relative(r4.deviation.both.max)
                     << ", mesh-to-surface max / diag " << r4.deviation.relative(r4.deviation.mesh_to_surface.max));
  BOOST_TEST(r4.deviation.both.max < r.deviation.both.max);
  // the default grid (control_ratio 0.25) is coarser but still close
  Partition_surfaces rd = fit_bimonotone_partitions(c.mesh, c.layout);
  BOOST_TEST_MESSAGE("known surface, 24 x 18 grid, control_ratio 0.25: both max / diag " << rd.deviation.relative(rd.deviation.both.max));
  BOOST_TEST(rd.deviation.both.max <= 1e-2 * diag);
}

BOOST_AUTO_TEST_CASE(trims_pass_through_the_boundary_grid_points) {
  Bimonotone_grid_case c = known_surface_case(1, 0.0);
  Partition_surfaces r = fit_bimonotone_partitions(c.mesh, c.layout);
  const Quad_topology& t = c.mesh.topology;
  for (std::size_t p = 0; p < 3; ++p) {
    const Bimonotone_partition& P = c.layout.patches[p];
    const Trim_curve& trim = r.trims[p];
    const Bspline_surface& s = r.surfaces[p];
    const double su = s.u_max() / P.a, sv = s.v_max() / P.b;
    BOOST_TEST_REQUIRE(trim.points.size() == trim.vertices.size());
    BOOST_TEST(trim.points.front().u == trim.points.back().u);
    BOOST_TEST(trim.points.front().v == trim.points.back().v);
    // the partition's boundary vertices, each at its grid point
    std::set<index_t> boundary;
    for (index_t f : P.faces)
      for (int k = 0; k < 4; ++k) {
        const index_t h = t.face_halfedge(f, k), o = t.face(t.twin(h));
        if (o == null_index || c.layout.face_patch[o] != static_cast<index_t>(p)) {
          boundary.insert(t.origin(h));
          boundary.insert(t.target(h));
        }
      }
    std::set<index_t> on_trim(trim.vertices.begin(), trim.vertices.end());
    BOOST_TEST((on_trim == boundary));
    for (std::size_t k = 0; k < trim.points.size(); ++k) {
      const index_t v = trim.vertices[k];
      const int gi = v % (c.nx + 1) - c.i0[p], gj = v / (c.nx + 1) - c.j0[p];
      BOOST_TEST(std::abs(trim.points[k].u - gi * su) <= 1e-15 * s.u_max());
      BOOST_TEST(std::abs(trim.points[k].v - gj * sv) <= 1e-15 * s.v_max());
    }
    // counter-clockwise, enclosing exactly the partition's cells
    BOOST_TEST(std::abs(area(trim) / (su * sv) - static_cast<double>(P.faces.size())) < 1e-9);
    std::vector<char> cell(static_cast<std::size_t>(P.a) * P.b, 0);
    for (index_t f : P.faces) cell[c.layout.face_j[f] * P.a + c.layout.face_i[f]] = 1;
    for (int j = 0; j < P.b; ++j)
      for (int i = 0; i < P.a; ++i)
        BOOST_TEST(inside_trim(trim, (i + 0.5) * su, (j + 0.5) * sv) == (cell[j * P.a + i] != 0));
  }
}

BOOST_AUTO_TEST_CASE(parameter_correction_does_not_increase_the_rms) {
  Bimonotone_grid_case c = known_surface_case(2, 0.04);
  // The fixed control_ratio fit (fit_tolerance 0: refinement rounds fit at the grid
  // parameters, without corrections; test_bimonotone_tolerance.cpp).
  Bimonotone_fit_options none, three;
  none.parameter_corrections = 0;
  none.tolerance = three.tolerance = 0;
  Partition_surfaces r0 = fit_bimonotone_partitions(c.mesh, c.layout, none);
  Partition_surfaces r3 = fit_bimonotone_partitions(c.mesh, c.layout, three);  // 3 corrections (default)
  for (std::size_t p = 0; p < 3; ++p) {
    const std::vector<double>& h = r3.partitions[p].residual_rms;
    BOOST_TEST_REQUIRE(h.size() == 4u);
    BOOST_TEST(r0.partitions[p].residual_rms.size() == 1u);
    BOOST_TEST(h[0] == r0.partitions[p].residual_rms[0]);
    for (std::size_t k = 1; k < h.size(); ++k) BOOST_TEST(h[k] <= h[k - 1] * (1 + 1e-9));
    BOOST_TEST(h.back() < 0.9 * h.front());  // the corrections do something
    BOOST_TEST(r3.deviation.patches[p].mesh_to_surface.rms <= r0.deviation.patches[p].mesh_to_surface.rms * (1 + 1e-9));
    BOOST_TEST_MESSAGE("partition " << p << ": data residual rms per fit " << h[0] << " " << h[1] << " " << h[2] << " "
                                    << h[3] << "; mesh-to-surface rms " << r0.deviation.patches[p].mesh_to_surface.rms
                                    << " -> " << r3.deviation.patches[p].mesh_to_surface.rms);
  }
  BOOST_TEST(r3.deviation.mesh_to_surface.rms <= r0.deviation.mesh_to_surface.rms * (1 + 1e-9));
}

BOOST_AUTO_TEST_CASE(deterministic_and_checked) {
  Bimonotone_grid_case c = known_surface_case(1, 0.02);
  Partition_surfaces a = fit_bimonotone_partitions(c.mesh, c.layout), b = fit_bimonotone_partitions(c.mesh, c.layout);
  for (std::size_t p = 0; p < 3; ++p) BOOST_TEST(max_difference(a.surfaces[p].control_points(), b.surfaces[p].control_points()) == 0.0);
  Bimonotone_fit_options o;
  o.trim = Trim_construction::surface_intersection;
  BOOST_CHECK_THROW(fit_bimonotone_partitions(c.mesh, c.layout, o), Not_available);
  o = {};
  o.smoothing = 0;
  BOOST_CHECK_THROW(fit_bimonotone_partitions(c.mesh, c.layout, o), Invalid_parameter);
  o = {};
  o.parameter_corrections = -1;
  BOOST_CHECK_THROW(fit_bimonotone_partitions(c.mesh, c.layout, o), Invalid_parameter);
  Bimonotone_layout bad = c.layout;
  bad.face_i[bad.patches[1].faces[0]] += 1;  // a face moved to another cell: its vertices disagree
  BOOST_CHECK_THROW(fit_bimonotone_partitions(c.mesh, bad, {}), Invalid_input);
  bad = c.layout;
  bad.face_patch[c.layout.patches[2].faces[0]] = 0;
  BOOST_CHECK_THROW(fit_bimonotone_partitions(c.mesh, bad, {}), Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
