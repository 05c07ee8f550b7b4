//! \file mesh/generators.h
//! Procedural quad meshes: the project's own small generated test data, for the unit
//! tests, the benchmarks and the demo. Every generator is deterministic (the random one
//! from its seed) and returns a `Polygon_soup` of quads, consistently oriented with outward
//! normals (counter-clockwise seen from outside), shared vertices merged.
//!
//! Shapes:
//!
//! | generator                | surface                      | extraordinary vertices      |
//! |--------------------------|------------------------------|-----------------------------|
//! | `make_subdivided_box`    | closed, genus 0              | 8 of valence 3 (corners)    |
//! | `make_open_grid`         | planar disk, one boundary    | none                        |
//! | `make_structured_torus`  | closed, genus 1              | none (a structured torus)   |
//! | `make_voxel_surface`     | boundary of a union of cubes | valence 3, 5, 6 (see shapes)|
//! | `make_two_boxes`         | two disjoint boxes           | 16 of valence 3             |
//!
//! Topologies that layout completion (layout/complete_layout.h) must cut into disks: tubes, rings, plates and
//! spheres with holes, handles, and random voxel unions with holes and tunnels.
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
//!
//! \code
//!   quadpart::Polygon_soup box = quadpart::make_subdivided_box(4);  // V 98, F 96
//!   quadpart::Polygon_soup l = quadpart::make_l_shape(2);           // 2 Catmull-Clark steps
//! \endcode
#ifndef QUADPART_MESH_GENERATORS_H
#define QUADPART_MESH_GENERATORS_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/face_graph_soup.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/vec3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! A unit cube [x, x+1] x [y, y+1] x [z, z+1] given by its lowest corner.
using Voxel = std::array<int, 3>;

namespace internal {

using Lattice_point = std::array<int, 3>;

inline std::string lattice_name(const Lattice_point& p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
}

//! Collects unit squares of the integer lattice and merges their corners by lattice
//! coordinates; vertices are numbered by first appearance in face order.
class Lattice_quad_builder {
public:
  //! The unit square in the plane `axis = corner[axis]` spanned from `corner` by the
  //! two other axes, oriented counter-clockwise seen from the side its normal
  //! (+axis when `positive`, -axis otherwise) points to.
  void add_square(const Lattice_point& corner, int axis, bool positive) {
    const int b = (axis + 1) % 3, d = (axis + 2) % 3;  // (axis, b, d) is right-handed
    Lattice_point p1 = corner, p2 = corner, p3 = corner;
    p1[b] += 1;
    p2[b] += 1;
    p2[d] += 1;
    p3[d] += 1;
    if (positive)
      polygons_.push_back({vertex(corner), vertex(p1), vertex(p2), vertex(p3)});
    else
      polygons_.push_back({vertex(corner), vertex(p3), vertex(p2), vertex(p1)});
  }

  //! The soup, with the point of each vertex given by `to_point(lattice point)`.
  template <typename ToPoint>
  Polygon_soup finish(const ToPoint& to_point) const {
    Polygon_soup soup;
    soup.points.reserve(lattice_.size());
    for (const Lattice_point& p : lattice_) soup.points.push_back(to_point(p));
    soup.polygons = polygons_;
    return soup;
  }

private:
  index_t vertex(const Lattice_point& p) {
    auto it = index_.emplace(p, static_cast<index_t>(lattice_.size()));
    if (it.second) lattice_.push_back(p);
    return it.first->second;
  }

  std::map<Lattice_point, index_t> index_;
  std::vector<Lattice_point> lattice_;
  std::vector<std::vector<index_t>> polygons_;
};

//! True when the octants of `mask` (bit dx | dy << 1 | dz << 2 of a 2x2x2 block) are
//! connected through shared faces, i.e. through octants differing in one bit.
inline bool octants_face_connected(unsigned mask) {
  if (mask == 0) return true;
  unsigned seen = mask & (~mask + 1u);  // lowest octant
  for (bool grew = true; grew;) {
    grew = false;
    for (unsigned o = 0; o < 8; ++o) {
      if (!(seen >> o & 1u)) continue;
      for (unsigned flip = 1; flip < 8; flip <<= 1) {
        unsigned n = o ^ flip;
        if ((mask >> n & 1u) && !(seen >> n & 1u)) {
          seen |= 1u << n;
          grew = true;
        }
      }
    }
  }
  return seen == mask;
}

//! Throws `Invalid_input` unless the boundary of the union of `voxels` is a manifold.
//! An edge is non-manifold exactly when two of its four voxels are occupied and
//! diagonal; a vertex is manifold exactly when, in the 2x2x2 block around it, both
//! the occupied and the empty octants are face-connected (the surface's link at the
//! vertex, on the sphere of octants, is then one closed curve).
inline void require_manifold_voxel_union(const std::set<Voxel>& voxels) {
  auto occupied = [&voxels](const Voxel& v) { return voxels.count(v) != 0; };
  for (const Voxel& v : voxels)
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        for (int sa = -1; sa <= 1; sa += 2)
          for (int sb = -1; sb <= 1; sb += 2) {
            Voxel w = v, via_a = v, via_b = v;
            w[a] += sa;
            w[b] += sb;
            via_a[a] += sa;
            via_b[b] += sb;
            if (!occupied(w) || occupied(via_a) || occupied(via_b)) continue;
            const int c = 3 - a - b;
            Lattice_point p = v, q;
            p[a] += sa > 0 ? 1 : 0;
            p[b] += sb > 0 ? 1 : 0;
            q = p;
            q[c] += 1;
            throw Invalid_input("voxels " + lattice_name(v) + " and " + lattice_name(w) +
                                " share only the edge from " + lattice_name(p) + " to " + lattice_name(q) +
                                ": their union has a non-manifold edge");
          }
  for (const Voxel& v : voxels)
    for (unsigned corner = 0; corner < 8; ++corner) {
      Lattice_point p = {v[0] + int(corner & 1u), v[1] + int(corner >> 1 & 1u), v[2] + int(corner >> 2 & 1u)};
      unsigned mask = 0;
      for (unsigned o = 0; o < 8; ++o) {
        Voxel u = {p[0] - 1 + int(o & 1u), p[1] - 1 + int(o >> 1 & 1u), p[2] - 1 + int(o >> 2 & 1u)};
        if (occupied(u)) mask |= 1u << o;
      }
      if (!octants_face_connected(mask) || !octants_face_connected(~mask & 0xffu))
        throw Invalid_input("voxel " + lattice_name(v) + ": the voxels around its corner " + lattice_name(p) +
                            " meet there in more than one fan of faces: their union has a non-manifold vertex");
    }
}

//! Appends `from`, moved by `offset`, to `into` (vertex indices shifted).
inline void append_soup(Polygon_soup& into, const Polygon_soup& from, const Vec3& offset) {
  const index_t shift = static_cast<index_t>(into.points.size());
  for (const Vec3& p : from.points) into.points.push_back(p + offset);
  for (std::vector<index_t> poly : from.polygons) {
    for (index_t& i : poly) i += shift;
    into.polygons.push_back(std::move(poly));
  }
}

inline void require_positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value))
    throw Invalid_parameter(std::string(what) + " must be positive and finite, not " + std::to_string(value));
}

inline void require_at_least(int value, int minimum, const char* what) {
  if (value < minimum)
    throw Invalid_parameter(std::string(what) + " must be at least " + std::to_string(minimum) + ", not " +
                            std::to_string(value));
}

} // namespace internal

//! The surface of the axis-aligned box [-size/2, size/2], centred at the origin,
//! its faces split into kx x ky, ky x kz and kz x kx grids (the counts along x, y, z).
//! \post V = 2(kx ky + ky kz + kz kx) + 2, F = V - 2, genus 0; the 8 corners have
//!       valence 3, every other vertex valence 4.
//! \throws Invalid_parameter when a count is below 1 or a size not positive
inline Polygon_soup make_subdivided_box(int kx, int ky, int kz, Vec3 size) {
  internal::require_at_least(kx, 1, "make_subdivided_box: kx");
  internal::require_at_least(ky, 1, "make_subdivided_box: ky");
  internal::require_at_least(kz, 1, "make_subdivided_box: kz");
  for (int a = 0; a < 3; ++a) internal::require_positive(size[a], "make_subdivided_box: size");
  const std::array<int, 3> n = {kx, ky, kz};
  internal::Lattice_quad_builder builder;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, d = (a + 2) % 3;
    for (bool positive : {false, true})
      for (int j = 0; j < n[d]; ++j)
        for (int i = 0; i < n[b]; ++i) {
          internal::Lattice_point c{};
          c[a] = positive ? n[a] : 0;
          c[b] = i;
          c[d] = j;
          builder.add_square(c, a, positive);
        }
  }
  // size * (c / n - 1/2) puts the far side exactly at +size/2.
  return builder.finish([&](const internal::Lattice_point& c) {
    return Vec3(size.x * (double(c[0]) / kx - 0.5), size.y * (double(c[1]) / ky - 0.5),
                size.z * (double(c[2]) / kz - 0.5));
  });
}

//! The box surface with every face a k x k grid.
//! \post V = 6k² + 2, F = 6k², E = 12k², 8 valence-3 corners, genus 0.
inline Polygon_soup make_subdivided_box(int k, Vec3 size = {1, 1, 1}) {
  return make_subdivided_box(k, k, k, size);
}

//! A planar nu x nv grid of quads in z = 0, vertex (i, j) at (i du, j dv, 0) with
//! index i + j (nu + 1), normals +z.
//! \post V = (nu+1)(nv+1), F = nu nv, one boundary loop; corners of valence 2, other
//!       boundary vertices valence 3, interior vertices valence 4 (no extraordinary vertex).
inline Polygon_soup make_open_grid(int nu, int nv, double du = 1, double dv = 1) {
  internal::require_at_least(nu, 1, "make_open_grid: nu");
  internal::require_at_least(nv, 1, "make_open_grid: nv");
  internal::require_positive(du, "make_open_grid: du");
  internal::require_positive(dv, "make_open_grid: dv");
  Polygon_soup soup;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) soup.points.emplace_back(i * du, j * dv, 0.0);
  auto v = [nu](int i, int j) { return static_cast<index_t>(i + j * (nu + 1)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) soup.polygons.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)});
  return soup;
}

//! A torus around the z axis: nu quads along the major circle (radius R), nv along
//! the minor one (radius r); vertex (i, j) has index i + j nu.
//! \post V = F = nu nv, E = 2 nu nv, genus 1, every vertex valence 4: a structured
//!       torus, which layout completion (layout/complete_layout.h) cuts into disks.
//! \throws Invalid_parameter when nu or nv is below 3 (edges would repeat) or not 0 < r < R
inline Polygon_soup make_structured_torus(int nu, int nv, double R = 2, double r = 0.7) {
  internal::require_at_least(nu, 3, "make_structured_torus: nu");
  internal::require_at_least(nv, 3, "make_structured_torus: nv");
  internal::require_positive(r, "make_structured_torus: r");
  if (!(R > r) || !std::isfinite(R))
    throw Invalid_parameter("make_structured_torus: R must exceed r (" + std::to_string(r) + "), not " +
                            std::to_string(R));
  const double two_pi = 2 * std::acos(-1.0);
  Polygon_soup soup;
  for (int j = 0; j < nv; ++j) {
    const double v = two_pi * j / nv;
    for (int i = 0; i < nu; ++i) {
      const double u = two_pi * i / nu;
      const double rho = R + r * std::cos(v);
      soup.points.emplace_back(rho * std::cos(u), rho * std::sin(u), r * std::sin(v));
    }
  }
  // d/du x d/dv points outwards, so (i, j), (i+1, j), (i+1, j+1), (i, j+1) is ccw.
  auto id = [nu, nv](int i, int j) { return static_cast<index_t>(i % nu + (j % nv) * nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) soup.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return soup;
}

//! Refines a quad soup by `steps` Catmull-Clark steps (CGAL's Subdivision_method_3 on
//! a Surface_mesh). Vertex valences are kept: new vertices all have valence 4.
//! \pre `soup` is a valid closed or open quad mesh (`check_quad_mesh(soup).valid`);
//!      otherwise `soup_to_face_graph` throws `Invalid_input`
//! \post F' = 4F, E' = 2E + 4F, V' = V + E + F per step
inline Polygon_soup catmull_clark(const Polygon_soup& soup, int steps) {
  internal::require_at_least(steps, 0, "catmull_clark: steps");
  if (steps == 0) return soup;
  CGAL::Surface_mesh<CGAL::Epick::Point_3> mesh;
  soup_to_face_graph(soup, mesh);
  CGAL::Subdivision_method_3::CatmullClark_subdivision(
      mesh, CGAL::parameters::number_of_iterations(static_cast<unsigned int>(steps)));
  return face_graph_to_soup(mesh).soup;
}

//! The boundary surface of the union of unit cubes `voxels` (duplicates allowed),
//! one quad per exposed cube face, vertices at the integer lattice points, then
//! refined by `catmull_clark_steps` Catmull-Clark steps. The result does not depend
//! on the order of `voxels` (they are taken in lexicographic order). A union with a
//! cavity gives one more component, oriented towards the cavity (out of the solid).
//! A vertex's valence is the number of lattice edges at it that lie on the surface:
//! 3 at a convex corner, 5 at the inner corner of an L, 6 where three cubes meet a
//! fourth at its corner (see `make_l_shape`, `make_voxel_cross`); Catmull-Clark keeps
//! these valences and adds only valence-4 vertices.
//! \throws Invalid_input when `voxels` is empty, or naming the voxel and lattice edge
//!         or vertex where the surface is not a manifold (cubes touching only along
//!         an edge or at a corner)
//! \throws Invalid_parameter when `catmull_clark_steps` is negative
inline Polygon_soup make_voxel_surface(const std::vector<Voxel>& voxels, int catmull_clark_steps = 0) {
  internal::require_at_least(catmull_clark_steps, 0, "make_voxel_surface: catmull_clark_steps");
  if (voxels.empty()) throw Invalid_input("make_voxel_surface: no voxel given (empty mesh)");
  const std::set<Voxel> solid(voxels.begin(), voxels.end());
  internal::require_manifold_voxel_union(solid);
  internal::Lattice_quad_builder builder;
  for (const Voxel& v : solid)
    for (int a = 0; a < 3; ++a)
      for (bool positive : {false, true}) {
        Voxel neighbour = v;
        neighbour[a] += positive ? 1 : -1;
        if (solid.count(neighbour)) continue;
        internal::Lattice_point corner = v;
        if (positive) corner[a] += 1;
        builder.add_square(corner, a, positive);
      }
  Polygon_soup soup = builder.finish([](const internal::Lattice_point& p) { return Vec3(p[0], p[1], p[2]); });
  return catmull_clark(soup, catmull_clark_steps);
}

//! Three voxels in an L, one layer thick: (0,0,0), (1,0,0), (0,1,0).
//! Extraordinary vertices (every step): 10 of valence 3 (the convex corners), 2 of
//! valence 5 (the inner corner, top and bottom); genus 0.
//! Steps 0, 1, 2: V 16, 58, 226; F 14, 56, 224; E 28, 112, 448.
inline Polygon_soup make_l_shape(int cc_steps = 0) {
  return make_voxel_surface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, cc_steps);
}

//! A staircase of three steps, one layer thick: columns of 3, 2, 1 voxels along x.
//! Extraordinary vertices: 12 of valence 3, 4 of valence 5 (the two inner corners of
//! the profile, front and back); genus 0.
//! Steps 0, 1, 2: V 26, 98, 386; F 24, 96, 384; E 48, 192, 768.
inline Polygon_soup make_stair(int cc_steps = 0) {
  return make_voxel_surface({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}, {1, 0, 1}, {0, 0, 2}}, cc_steps);
}

//! A 3D plus sign: the voxel (0,0,0) and one voxel on each of its six faces.
//! Extraordinary vertices: 24 of valence 3 (the arms' outer corners), 8 of valence 6
//! (the hidden centre cube's corners, where three arms meet); genus 0.
//! Steps 0, 1, 2: V 32, 122, 482; F 30, 120, 480; E 60, 240, 960.
inline Polygon_soup make_voxel_cross(int cc_steps = 0) {
  return make_voxel_surface(
      {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, cc_steps);
}

//! A square frame of eight voxels (a 3 x 3 layer without its centre): a genus-1
//! surface that, unlike `make_structured_torus`, has extraordinary vertices.
//! Extraordinary vertices: 8 of valence 3 (outer corners), 8 of valence 5 (the hole's
//! corners); genus 1.
//! Steps 0, 1, 2: V 32, 128, 512; F 32, 128, 512; E 64, 256, 1024.
inline Polygon_soup make_voxel_ring(int cc_steps = 0) {
  std::vector<Voxel> frame;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      if (x != 1 || y != 1) frame.push_back({x, y, 0});
  return make_voxel_surface(frame, cc_steps);
}

//! Two disjoint unit boxes, each face a k x k grid: the first centred at the origin,
//! the second at (2, 0, 0). Two components; vertices and faces of the second box
//! follow those of the first.
inline Polygon_soup make_two_boxes(int k) {
  const Polygon_soup box = make_subdivided_box(k);
  Polygon_soup soup;
  internal::append_soup(soup, box, Vec3(0, 0, 0));
  internal::append_soup(soup, box, Vec3(2, 0, 0));
  return soup;
}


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
