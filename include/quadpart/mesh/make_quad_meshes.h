//! \file mesh/make_quad_meshes.h
//! Procedural quad meshes: the project's own small generated test data, for the unit
//! tests and the demo (the tests' data folder, QUADPART_DATA_DIR). Every generator is deterministic and
//! returns a `Polygon_soup` of quads, consistently oriented with outward normals
//! (counter-clockwise seen from outside), shared vertices merged.
//!
//! | generator                | surface                      | extraordinary vertices      |
//! |--------------------------|------------------------------|-----------------------------|
//! | `make_subdivided_box`    | closed, genus 0              | 8 of valence 3 (corners)    |
//! | `make_open_grid`         | planar disk, one boundary    | none                        |
//! | `make_structured_torus`  | closed, genus 1              | none (a structured torus)   |
//! | `make_voxel_surface`     | boundary of a union of cubes | valence 3, 5, 6 (see shapes)|
//! | `make_two_boxes`         | two disjoint boxes           | 16 of valence 3             |
//!
//! \code
//!   quadpart::Polygon_soup box = quadpart::make_subdivided_box(4);  // V 98, F 96
//!   quadpart::Polygon_soup l = quadpart::make_l_shape(2);           // 2 Catmull-Clark steps
//! \endcode
#ifndef QUADPART_MESH_MAKE_QUAD_MESHES_H
#define QUADPART_MESH_MAKE_QUAD_MESHES_H

#include <quadpart/exceptions.h>
#include <quadpart/internal/vec3.h>
#include <quadpart/mesh/face_graph_soup.h>
#include <quadpart/mesh/polygon_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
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

} // namespace quadpart

#endif
