// Boundary curves first (issue "Watertight CAD", item 1): general clamped knot vectors
// (evaluation against a direct de Boor evaluation, knot insertion and pieces exact),
// boundary lines through T- and X-junctions, G0 <= 1e-9 of the diagonal on every
// shared boundary with fit_boundaries=shared, and fit_boundaries=independent giving
// today's surfaces bit for bit.
#include "common/mesh_types.h"
#include "fitting/fitting_fixtures.h"

#include <quadpart/fitting/boundary_lines.h>
#include <quadpart/fitting/bspline_curve.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <random>
#include <string>
#include <vector>

using namespace quadpart;

namespace {

// A seeded clamped knot vector on [0, length] with `c` control points: random
// interior knots, one of them of multiplicity 2.
std::vector<double> bc_random_knots(int c, double length, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, length);
  std::vector<double> inner(c - 4);
  for (double& x : inner) x = u(rng);
  std::sort(inner.begin(), inner.end());
  if (inner.size() >= 3) inner[2] = inner[1];
  std::vector<double> t(4, 0.0);
  t.insert(t.end(), inner.begin(), inner.end());
  for (int r = 0; r < 4; ++r) t.push_back(length);
  return t;
}

std::vector<Vec3> bc_random_points(int c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> p(c);
  for (int k = 0; k < c; ++k) p[k] = {k + u(rng), u(rng), u(rng)};
  return p;
}

// de Boor's algorithm on the flat knot vector, written out independently of the basis
// code of the library.
Vec3 bc_de_boor(const std::vector<double>& t, const std::vector<Vec3>& P, double x) {
  const int c = static_cast<int>(P.size());
  int s = 3;
  while (s + 1 < c && !(x < t[s + 1])) ++s;  // t_s <= x < t_{s+1}, the last span at the end
  Vec3 d[4];
  for (int j = 0; j < 4; ++j) d[j] = P[s - 3 + j];
  for (int r = 1; r <= 3; ++r)
    for (int j = 3; j >= r; --j) {
      const int i = s - 3 + j;
      const double a = (x - t[i]) / (t[i + 4 - r] - t[i]);
      d[j] = (1 - a) * d[j - 1] + a * d[j];
    }
  return d[3];
}

struct Bc_named_mesh {
  std::string name;
  Quad_mesh mesh;
};

// Generated meshes whose MCG layouts have T-junctions (l_shape, stair) or X-junctions.
std::vector<Bc_named_mesh> bc_generated_meshes() {
  std::vector<Bc_named_mesh> out;
  out.push_back({"catmull_clark(box 3, 2)", make_quad_mesh(catmull_clark(make_subdivided_box(3), 2))});
  out.push_back({"l_shape(2)", make_quad_mesh(make_l_shape(2))});
  out.push_back({"stair(2)", make_quad_mesh(make_stair(2))});
  out.push_back({"voxel_cross(2)", make_quad_mesh(make_voxel_cross(2))});
  return out;
}

Fit_options bc_options(Fit_method method, Fit_boundaries boundaries) {
  Fit_options o;
  o.method = method;
  o.boundaries = boundaries;
  return o;
}

double bc_diagonal(const Quad_mesh& m) { return quadpart_test::diagonal(m.points); }

} // namespace

BOOST_AUTO_TEST_SUITE(fitting)
BOOST_AUTO_TEST_SUITE(boundary_curves)

BOOST_AUTO_TEST_CASE(general_knot_curve_and_surface_match_de_boor) {
  const int cu = 9, cv = 7;
  const std::vector<double> ku = bc_random_knots(cu, 3.5, 11), kv = bc_random_knots(cv, 2.0, 12);
  const std::vector<Vec3> row = bc_random_points(cu, 13);
  const Bspline_curve curve(ku, row);
  std::vector<Vec3> grid = quadpart_test::random_control_grid(cu, cv, 14);
  const Bspline_surface s(ku, kv, grid);
  BOOST_TEST(s.has_general_knots());
  BOOST_TEST(s.u_max() == 3.5);
  BOOST_TEST(s.v_max() == 2.0);
  double curve_err = 0, surface_err = 0;
  for (int a = 0; a <= 40; ++a) {
    const double u = 3.5 * a / 40;
    curve_err = std::max(curve_err, norm(curve.evaluate(u) - bc_de_boor(ku, row, u)));
    for (int b = 0; b <= 30; ++b) {
      const double v = 2.0 * b / 30;
      std::vector<Vec3> column(cv);
      for (int l = 0; l < cv; ++l) {
        std::vector<Vec3> r(grid.begin() + l * cu, grid.begin() + (l + 1) * cu);
        column[l] = bc_de_boor(ku, r, u);
      }
      surface_err = std::max(surface_err, norm(s.evaluate(u, v) - bc_de_boor(kv, column, v)));
      surface_err = std::max(surface_err, norm(s.derivatives(u, v).S - s.evaluate(u, v)));
    }
  }
  BOOST_TEST(curve_err < 1e-12);
  BOOST_TEST(surface_err < 1e-12);
  // Malformed knot vectors are refused, naming the problem.
  std::vector<double> bad = ku;
  bad[1] = -1;
  BOOST_CHECK_THROW(Bspline_curve(bad, row), Invalid_parameter);
  BOOST_CHECK_THROW(Bspline_surface(ku, std::vector<double>(kv.begin(), kv.end() - 1), grid), Invalid_parameter);
}

BOOST_AUTO_TEST_CASE(knot_insertion_and_pieces_are_exact) {
  const int c = 10;
  const std::vector<double> t = bc_random_knots(c, 5.0, 21);
  const Bspline_curve curve(t, bc_random_points(c, 22));
  Bspline_curve refined = curve;
  for (double x : {0.3, 1.7, 1.7, 1.7, 4.99}) refined.insert_knot(x);
  BOOST_TEST(refined.num_control_points() == c + 5);
  BOOST_TEST(refined.multiplicity(1.7) >= 3);
  const Bspline_curve piece = curve.piece(1.7, 4.2), back = curve.reversed();
  BOOST_TEST(piece.domain_min() == 1.7);
  BOOST_TEST(piece.domain_max() == 4.2);
  double err = 0;
  for (int a = 0; a <= 200; ++a) {
    const double u = 5.0 * a / 200;
    err = std::max(err, norm(refined.evaluate(u) - curve.evaluate(u)));
    err = std::max(err, norm(back.evaluate(5.0 - u) - curve.evaluate(u)));
    const double w = 1.7 + 2.5 * a / 200;
    err = std::max(err, norm(piece.evaluate(w) - curve.evaluate(w)));
  }
  BOOST_TEST(err < 1e-12);
  // The piece's ends are its first and last control points.
  BOOST_TEST(norm(piece.control_points().front() - curve.evaluate(1.7)) < 1e-12);
  BOOST_TEST(norm(piece.control_points().back() - curve.evaluate(4.2)) < 1e-12);

  // Surfaces: a knot inserted in u and one in v leave the surface where it was.
  const Bspline_surface s = Bspline_surface(7, 6, quadpart_test::random_control_grid(7, 6, 23), Knot_form::clamped);
  const Bspline_surface r = s.with_knot_inserted(true, 1.25).with_knot_inserted(false, 2.5);
  BOOST_TEST(r.num_control_points_u() == 8);
  BOOST_TEST(r.num_control_points_v() == 7);
  double serr = 0;
  for (int a = 0; a <= 20; ++a)
    for (int b = 0; b <= 20; ++b) {
      const double u = s.u_max() * a / 20, v = s.v_max() * b / 20;
      serr = std::max(serr, norm(r.evaluate(u, v) - s.evaluate(u, v)));
    }
  BOOST_TEST(serr < 1e-12);
  // Two curves made compatible keep their shapes and share one knot vector.
  Bspline_curve x(bc_random_knots(8, 5.0, 24), bc_random_points(8, 25)), y(t, bc_random_points(c, 26));
  const Bspline_curve x0 = x, y0 = y;
  make_compatible(x, y, 0);
  BOOST_TEST(x.knots() == y.knots());
  double cerr = 0;
  for (int a = 0; a <= 100; ++a) {
    const double u = 5.0 * a / 100;
    cerr = std::max({cerr, norm(x.evaluate(u) - x0.evaluate(u)), norm(y.evaluate(u) - y0.evaluate(u))});
  }
  BOOST_TEST(cerr < 1e-12);
}

BOOST_AUTO_TEST_CASE(every_patch_side_lies_on_one_line) {
  for (const Bc_named_mesh& nm : bc_generated_meshes()) {
    BOOST_TEST_CONTEXT(nm.name) {
      const Quad_mesh& m = nm.mesh;
      const Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
      std::vector<Patch_grid> grids;
      for (const Patch& p : L.patches) grids.push_back({p.a, p.b, p.vertices});
      const Boundary_lines lines = compute_boundary_lines(m, L, grids);
      const Layout_graph g = compute_layout_graph(m.topology, L);
      BOOST_TEST(lines.lines.size() <= g.num_chains());
      if (L.t_junctions > 0) BOOST_TEST(lines.lines.size() < g.num_chains());  // T-junctions join chains
      for (std::size_t p = 0; p < grids.size(); ++p)
        for (int s = 0; s < 4; ++s) {
          const Side_pieces& sp = lines.sides[p][s];
          const std::vector<index_t> v = side_vertices(grids[p], static_cast<Side>(s));
          // No extraordinary vertex inside a side here: every side is a range of one line.
          BOOST_TEST_REQUIRE(sp.pieces.size() == 1u);
          const Side_on_line& so = sp.pieces.front();
          BOOST_TEST(so.from == 0);
          BOOST_TEST(so.to == static_cast<int>(v.size()) - 1);
          const Boundary_line& line = lines.lines[so.line];
          std::vector<index_t> on_line(line.vertices.begin() + so.first, line.vertices.begin() + so.last + 1);
          if (so.reversed) std::reverse(on_line.begin(), on_line.end());
          BOOST_TEST(on_line == v);
          BOOST_TEST(std::binary_search(line.splits.begin(), line.splits.end(), so.first));
          BOOST_TEST(std::binary_search(line.splits.begin(), line.splits.end(), so.last));
        }
    }
  }
}

// On real meshes a side may pass through an extraordinary vertex that another side
// passes through too (pf layouts), and lines may be closed: the pieces still cover
// every side, in order, each a range of its line.
BOOST_AUTO_TEST_CASE(side_pieces_cover_every_side_on_real_meshes) {
  for (const char* name : {"fandisk_pmp.off", "olympic.obj"}) {
    BOOST_TEST_CONTEXT(name) {
      const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(name));
      const Path_flipping_partition pf = partition_path_flipping(m);
      std::vector<Patch_grid> grids;
      for (const Patch& p : pf.layout.patches) grids.push_back({p.a, p.b, p.vertices});
      const Boundary_lines lines = compute_boundary_lines(m, pf.layout, grids);
      std::size_t several = 0;
      for (std::size_t p = 0; p < grids.size(); ++p)
        for (int s = 0; s < 4; ++s) {
          const Side_pieces& sp = lines.sides[p][s];
          const std::vector<index_t> v = side_vertices(grids[p], static_cast<Side>(s));
          BOOST_TEST_REQUIRE(sp.assigned());
          several += sp.pieces.size() > 1;
          int at = 0;
          for (const Side_on_line& so : sp.pieces) {
            BOOST_TEST(so.from == at);
            BOOST_TEST(so.to - so.from == so.last - so.first);
            at = so.to;
            const Boundary_line& line = lines.lines[so.line];
            std::vector<index_t> on_line(line.vertices.begin() + so.first, line.vertices.begin() + so.last + 1);
            if (so.reversed) std::reverse(on_line.begin(), on_line.end());
            BOOST_TEST((on_line == std::vector<index_t>(v.begin() + so.from, v.begin() + so.to + 1)));
          }
          BOOST_TEST(at == static_cast<int>(v.size()) - 1);
        }
      BOOST_TEST(several > 0u);  // both meshes have sides through a shared extraordinary vertex
    }
  }
}

BOOST_AUTO_TEST_CASE(shared_boundaries_close_t_junction_gaps_on_generated_meshes) {
  for (const Bc_named_mesh& nm : bc_generated_meshes())
    for (Fit_method method : {Fit_method::interpolate, Fit_method::approximate}) {
      BOOST_TEST_CONTEXT(nm.name << (method == Fit_method::interpolate ? ", interpolate" : ", approximate")) {
        const Quad_mesh& m = nm.mesh;
        const Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
        const double diag = bc_diagonal(m);
        const Patch_surfaces shared = fit_bspline_patches(m, L, bc_options(method, Fit_boundaries::shared));
        const Patch_surfaces own = fit_bspline_patches(m, L, bc_options(method, Fit_boundaries::independent));
        const Patch_continuity cs = measure_patch_continuity(m, L, shared.grids, shared.surfaces);
        const Patch_continuity ci = measure_patch_continuity(m, L, own.grids, own.surfaces);
        BOOST_TEST(cs.shared_edges == ci.shared_edges);
        BOOST_TEST(cs.g0.max <= 1e-9 * diag);
        if (L.t_junctions > 0) BOOST_TEST(ci.g0.max > 1e-6 * diag);  // what the shared curves close
        // Interpolation still passes through every mesh vertex.
        if (method == Fit_method::interpolate)
          for (std::size_t p = 0; p < shared.surfaces.size(); ++p) {
            const Patch_grid& gr = shared.grids[p];
            for (int j = 0; j <= gr.b; ++j)
              for (int i = 0; i <= gr.a; ++i)
                BOOST_TEST(norm(shared.surfaces[p].evaluate(i, j) - m.points[gr.vertex(i, j)]) <= 1e-12 * diag);
          }
        // The deviation stays that of the independent fit, within 25 % on these coarse meshes.
        const double rs = compute_deviation(m, shared.grids, shared.surfaces).both.rms;
        const double ri = compute_deviation(m, own.grids, own.surfaces).both.rms;
        BOOST_TEST(rs <= 1.25 * ri + 1e-12 * diag);
      }
    }
}

BOOST_AUTO_TEST_CASE(shared_boundaries_are_g0_on_shared_meshes) {
  // pf layouts (T-junctions) of real meshes, both fitting methods.
  for (const char* name : {"fandisk_pmp.off", "halftunnel.off", "olympic.obj"}) {
    const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh(name));
    const Path_flipping_partition pf = partition_path_flipping(m);
    BOOST_REQUIRE(pf.layout.checks.all());
    BOOST_REQUIRE(pf.layout.t_junctions > 0u);
    const double diag = bc_diagonal(m);
    for (Fit_method method : {Fit_method::interpolate, Fit_method::approximate}) {
      BOOST_TEST_CONTEXT(name << (method == Fit_method::interpolate ? ", interpolate" : ", approximate")) {
        const Patch_surfaces s = fit_bspline_patches(m, pf.layout, bc_options(method, Fit_boundaries::shared));
        const Patch_continuity c = measure_patch_continuity(m, pf.layout, s.grids, s.surfaces);
        BOOST_TEST(c.shared_edges > 0u);
        BOOST_TEST(c.g0.max <= 1e-9 * diag);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(independent_boundaries_are_todays_fit_bit_for_bit) {
  for (const Bc_named_mesh& nm : bc_generated_meshes()) {
    BOOST_TEST_CONTEXT(nm.name) {
      const Quad_mesh& m = nm.mesh;
      const Patch_layout L = compute_patch_layout(m, trace_motorcycle_graph(m));
      Fit_options io = bc_options(Fit_method::interpolate, Fit_boundaries::independent);
      Fit_options ao = bc_options(Fit_method::approximate, Fit_boundaries::independent);
      ao.share_boundaries = false;
      const Patch_surfaces si = fit_bspline_patches(m, L, io), sa = fit_bspline_patches(m, L, ao);
      BOOST_TEST(si.lines.lines.empty());
      for (std::size_t p = 0; p < L.patches.size(); ++p) {
        const Patch_grid g{L.patches[p].a, L.patches[p].b, L.patches[p].vertices};
        // Today's code path: one patch on its own.
        const Bspline_surface ti = interpolate_patch(gather_points(m, g));
        const Bspline_surface ta = approximate_patch(gather_points(m, g));
        BOOST_TEST(!si.surfaces[p].has_general_knots());
        BOOST_TEST((si.surfaces[p].knot_form() == Knot_form::uniform));
        BOOST_TEST((si.surfaces[p].control_points() == ti.control_points()));
        BOOST_TEST((si.surfaces[p].knots_u() == ti.knots_u()));
        BOOST_TEST((sa.surfaces[p].control_points() == ta.control_points()));
        BOOST_TEST((sa.surfaces[p].knots_v() == ta.knots_v()));
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
