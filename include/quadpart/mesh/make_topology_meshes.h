//! \file mesh/make_topology_meshes.h
//! Procedural quad meshes of the topologies that layout completion
//! (layout/complete_layout.h) must cut into disks: tubes, rings, plates and spheres
//! with holes, handles, and random voxel unions with holes and tunnels. Deterministic
//! (the random one from its seed), consistently oriented, shared vertices merged, as in
//! mesh/make_quad_meshes.h.
//!
//! | generator                   | surface                          | extraordinary vertices |
//! |-----------------------------|----------------------------------|------------------------|
//! | `make_open_tube`            | open cylinder, two boundary loops | none                  |
//! | `make_flat_ring`            | planar annulus                   | none                   |
//! | `make_plate_with_round_hole`| square plate, one circular hole  | none                   |
//! | `make_plate_with_square_holes` | planar grid with rectangular holes | hole corners (boundary valence 4) |
//! | `make_box_with_holes`       | box surface with square holes    | box corners, hole corners |
//! | `make_voxel_plate_with_tunnels` | one voxel layer with through-holes (genus = holes) | valence 3 and 5 |
//! | `make_random_voxel_topology`| random voxels, tunnels, removed faces | any                |
#ifndef QUADPART_MESH_MAKE_TOPOLOGY_MESHES_H
#define QUADPART_MESH_MAKE_TOPOLOGY_MESHES_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/make_quad_meshes.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

namespace internal {
//! The soup with the polygons flagged in `drop` removed and unused points dropped
//! (remaining points keep their order).
inline Polygon_soup remove_polygons(const Polygon_soup& s, const std::vector<char>& drop) {
  Polygon_soup out;
  std::vector<index_t> id(s.points.size(), null_index);
  for (std::size_t f = 0; f < s.polygons.size(); ++f)
    if (!drop[f])
      for (index_t v : s.polygons[f]) id[static_cast<std::size_t>(v)] = 0;
  for (std::size_t v = 0; v < s.points.size(); ++v)
    if (id[v] == 0) {
      id[v] = static_cast<index_t>(out.points.size());
      out.points.push_back(s.points[v]);
    }
  for (std::size_t f = 0; f < s.polygons.size(); ++f) {
    if (drop[f]) continue;
    std::vector<index_t> p;
    for (index_t v : s.polygons[f]) p.push_back(id[static_cast<std::size_t>(v)]);
    out.polygons.push_back(std::move(p));
  }
  return out;
}
} // namespace internal

//! An open tube around the z axis: nu quads around (radius r), nv along (height h);
//! vertex (i, j) has index i + j nu. Two boundary loops, every vertex regular.
//! \throws Invalid_parameter when nu < 3, nv < 1 or r, h not positive
inline Polygon_soup make_open_tube(int nu, int nv, double r = 1, double h = 2) {
  internal::require_at_least(nu, 3, "make_open_tube: nu");
  internal::require_at_least(nv, 1, "make_open_tube: nv");
  internal::require_positive(r, "make_open_tube: r");
  internal::require_positive(h, "make_open_tube: h");
  Polygon_soup s;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu;
      s.points.emplace_back(r * std::cos(a), r * std::sin(a), h * j / nv);
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const index_t i1 = (i + 1) % nu;
      s.polygons.push_back({i + j * nu, i1 + j * nu, i1 + (j + 1) * nu, i + (j + 1) * nu});
    }
  return s;
}

//! A flat ring in z = 0: nu quads around, nr across, between radii r0 < r1; vertex
//! (i, j) has index i + j nu (j = 0 on the inner circle). Normals +z; no extraordinary
//! vertex (boundary vertices have valence 3).
//! \throws Invalid_parameter when nu < 3, nr < 1 or not 0 < r0 < r1
inline Polygon_soup make_flat_ring(int nu, int nr, double r0 = 1, double r1 = 2) {
  internal::require_at_least(nu, 3, "make_flat_ring: nu");
  internal::require_at_least(nr, 1, "make_flat_ring: nr");
  internal::require_positive(r0, "make_flat_ring: r0");
  if (!(r1 > r0)) throw Invalid_parameter("make_flat_ring: r1 must exceed r0");
  Polygon_soup s;
  for (int j = 0; j <= nr; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu, r = r0 + (r1 - r0) * j / nr;
      s.points.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    }
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < nu; ++i) {
      const index_t i1 = (i + 1) % nu;
      s.polygons.push_back({i + j * nu, i1 + j * nu, i1 + (j + 1) * nu, i + (j + 1) * nu});
    }
  return s;
}

//! A square plate [-1, 1]² in z = 0 with a round hole of radius r at its centre: the
//! flat ring's grid (4k quads around, nr across) with its outer circle moved onto the
//! square, so the plate's corners are boundary vertices of valence 3.
inline Polygon_soup make_plate_with_round_hole(int k, int nr, double r = 0.4) {
  internal::require_at_least(k, 1, "make_plate_with_round_hole: k");
  if (!(r > 0 && r < 1)) throw Invalid_parameter("make_plate_with_round_hole: r must lie in (0, 1)");
  Polygon_soup s = make_flat_ring(4 * k, nr, r, 1.0);
  const int nu = 4 * k;
  for (int j = 0; j <= nr; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu, c = std::cos(a), sn = std::sin(a);
      const double square = 1.0 / std::max(std::fabs(c), std::fabs(sn));  // ray to the square's side
      const double t = double(j) / nr, rad = r + (square - r) * t;
      s.points[static_cast<std::size_t>(i + j * nu)] = Vec3(rad * c, rad * sn, 0);
    }
  return s;
}

//! A planar nu × nv grid (`make_open_grid`) with the faces of the given cell
//! rectangles removed: each hole {i0, j0, i1, j1} removes the cells i0 ≤ i < i1,
//! j0 ≤ j < j1. Holes must lie inside the grid, at least one cell from its border and
//! from each other (so the result is a manifold).
//! \throws Invalid_parameter for a hole outside those bounds
inline Polygon_soup make_plate_with_square_holes(int nu, int nv, const std::vector<std::array<int, 4>>& holes) {
  Polygon_soup g = make_open_grid(nu, nv);
  std::vector<char> drop(g.polygons.size(), 0);
  for (const auto& h : holes) {
    if (h[0] < 1 || h[1] < 1 || h[2] > nu - 1 || h[3] > nv - 1 || h[0] >= h[2] || h[1] >= h[3])
      throw Invalid_parameter("make_plate_with_square_holes: hole (" + std::to_string(h[0]) + ", " +
                              std::to_string(h[1]) + ", " + std::to_string(h[2]) + ", " + std::to_string(h[3]) +
                              ") is not inside the grid away from its border");
    for (int j = h[1]; j < h[3]; ++j)
      for (int i = h[0]; i < h[2]; ++i) {
        char& d = drop[static_cast<std::size_t>(i + j * nu)];
        if (d) throw Invalid_parameter("make_plate_with_square_holes: holes overlap at cell " + std::to_string(i) +
                                       ", " + std::to_string(j));
        d = 1;
      }
  }
  return internal::remove_polygons(g, drop);
}

//! The box surface `make_subdivided_box(k)` with a centred m × m square of faces removed
//! from each of the first `holes` box sides (0..6; 1 ≤ m ≤ k − 2): a sphere with holes.
inline Polygon_soup make_box_with_holes(int k, int holes, int m = 1) {
  internal::require_at_least(holes, 0, "make_box_with_holes: holes");
  if (holes > 6) throw Invalid_parameter("make_box_with_holes: a box has 6 sides");
  internal::require_at_least(m, 1, "make_box_with_holes: m");
  internal::require_at_least(k, m + 2, "make_box_with_holes: k");
  Polygon_soup b = make_subdivided_box(k);
  // The box's faces come side by side, k² each; within a side, row by row.
  std::vector<char> drop(b.polygons.size(), 0);
  const int lo = (k - m) / 2;
  for (int side = 0; side < holes; ++side)
    for (int j = lo; j < lo + m; ++j)
      for (int i = lo; i < lo + m; ++i) drop[static_cast<std::size_t>(side * k * k + j * k + i)] = 1;
  return internal::remove_polygons(b, drop);
}

//! One layer of voxels, `2 holes + 1` long and 3 wide, with a voxel removed at
//! x = 1, 3, ..., 2 holes − 1 in the middle row: a closed surface of genus `holes`.
inline Polygon_soup make_voxel_plate_with_tunnels(int holes, int cc_steps = 0) {
  internal::require_at_least(holes, 1, "make_voxel_plate_with_tunnels: holes");
  std::vector<Voxel> v;
  for (int x = 0; x <= 2 * holes; ++x)
    for (int y = 0; y < 3; ++y)
      if (!(y == 1 && x % 2 == 1)) v.push_back({x, y, 0});
  return make_voxel_surface(v, cc_steps);
}

//! A random small manifold quad mesh of random topology (property tests): voxels of a
//! random box of side 2..`max_side` (height 1 or 2) kept with probability 0.8, up to
//! two columns drilled through (tunnels), unions whose surface is no manifold drawn
//! again; then up to `max_removed_faces` random faces removed (holes), each removal
//! kept only when the mesh stays a valid input; one time in two a torus, tube or ring
//! (maybe with a face removed) is added as a second component. Several components are possible. Refined by
//! `cc_steps` Catmull-Clark steps. Deterministic in `seed`.
inline Polygon_soup make_random_voxel_topology(std::uint32_t seed, int max_side = 4, int cc_steps = 0,
                                               int max_removed_faces = 3) {
  internal::require_at_least(max_side, 2, "make_random_voxel_topology: max_side");
  std::mt19937 rng(seed);
  auto uniform = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int attempt = 0;; ++attempt) {
    const int sx = uniform(2, max_side), sy = uniform(2, max_side), sz = uniform(1, 2);
    std::set<Voxel> solid;
    for (int x = 0; x < sx; ++x)
      for (int y = 0; y < sy; ++y)
        for (int z = 0; z < sz; ++z)
          if (uniform(0, 99) < 80) solid.insert({x, y, z});
    // Tunnels: columns through the whole height, away from the border when possible.
    const int tunnels = uniform(0, 2);
    for (int k = 0; k < tunnels && sx > 2 && sy > 2; ++k) {
      const int x = uniform(1, sx - 2), y = uniform(1, sy - 2);
      for (int z = 0; z < sz; ++z) solid.erase({x, y, z});
    }
    if (solid.empty()) continue;
    Polygon_soup s;
    try {
      s = make_voxel_surface(std::vector<Voxel>(solid.begin(), solid.end()), 0);
    } catch (const Invalid_input&) {
      continue;  // not a manifold union: draw again
    }
    // Holes: remove random faces while the result stays a valid (manifold) input.
    const int removals = uniform(0, max_removed_faces);
    for (int r = 0; r < removals; ++r) {
      std::vector<char> drop(s.polygons.size(), 0);
      drop[static_cast<std::size_t>(uniform(0, static_cast<int>(s.polygons.size()) - 1))] = 1;
      Polygon_soup t = internal::remove_polygons(s, drop);
      if (!t.polygons.empty() && check_quad_mesh(t).valid) s = std::move(t);
    }
    if (!check_quad_mesh(s).valid) continue;
    // Beside it, one time in two, a component without extraordinary vertex (a torus, a
    // tube or a ring, of random size, maybe with a face removed), which no track reaches.
    const int extra = uniform(0, 5);
    if (extra < 3) {
      const int a = uniform(3, 7), b = uniform(extra == 0 ? 3 : 1, 5);
      Polygon_soup x = extra == 0 ? make_structured_torus(a, b) : extra == 1 ? make_open_tube(a, b) : make_flat_ring(a, b);
      if (uniform(0, 1) == 1) {
        std::vector<char> drop(x.polygons.size(), 0);
        drop[static_cast<std::size_t>(uniform(0, static_cast<int>(x.polygons.size()) - 1))] = 1;
        Polygon_soup y = internal::remove_polygons(x, drop);
        if (check_quad_mesh(y).valid) x = std::move(y);
      }
      internal::append_soup(s, x, Vec3(max_side + 4.0, 0, 0));
    }
    (void)attempt;
    return catmull_clark(s, cc_steps);
  }
}

} // namespace quadpart

#endif
