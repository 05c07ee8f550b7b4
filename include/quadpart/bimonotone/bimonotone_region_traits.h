//! \file bimonotone/bimonotone_region_traits.h
//! The measures the bi-monotone pipeline (thesis ch. 3) takes decisions on, grouped into
//! one traits class so that a user swaps them at compile time (as CGAL traits classes are):
//! face normals and non-flatness F_i (3.4.1), the normal difference of two faces (non-flat
//! edges 3.4.1, screening 3.6.2, planarity 3.6.1), the partition energy E = F·A/N
//! (3.6.3), the bi-monotonic shape value ζ (3.5) and the planarity test (3.6.1).
//! The concept page is doc/bimonotone_region_traits.md.
//!
//! \section concept Concept `BimonotoneRegionTraits`
//! A copyable class `T` with the const member functions below (`m` a `Quad_mesh`,
//! `n` the per-face normals `face_normals(m)` returned, `faces` a face set):
//! | expression | returns | meaning |
//! |---|---|---|
//! | `t.face_normals(m)` | `std::vector<Vec3>` | unit normal per face; the zero vector where undefined |
//! | `t.face_nonflatness(m, n)` | `std::vector<double>` | F_i per face (3.4.1), ≥ 0 |
//! | `t.normal_difference(a, b)` | `double` | difference of two face normals, ≥ 0, 0 for a == b |
//! | `t.edge_normal_differences(m, n)` | `std::vector<double>` | `normal_difference` of the two faces of each edge; 0 on boundary edges and where a normal is undefined |
//! | `t.partition_energy(F, L, W, N)` | `double` | growing priority of a partition (3.6.3; lowest first): F its mean non-flatness, L ≥ W ≥ 1 its grid length and width, N ≥ 1 its face count |
//! | `t.shape_value(a, b, c, d)` | `double` | ζ of poly-chord ch[c, d] grown from ch[a, b] (3.5), ≥ 0; +∞ allowed; a ≤ b, c ≤ d, inclusive face indices |
//! | `t.is_planar(n, faces, T_Γ0)` | `bool` | the planarity test of 3.6.1 |
//! | `t.partition_normal(n, faces)` | `Vec3` | the normal two planar partitions are compared by (3.6.1); unit or zero |
//! `check_bimonotone_region_traits<T>()` asserts the signatures at compile time.
#ifndef QUADPART_BIMONOTONE_BIMONOTONE_REGION_TRAITS_H
#define QUADPART_BIMONOTONE_BIMONOTONE_REGION_TRAITS_H

#include <quadpart/exceptions.h>
#include <quadpart/geometry/edge_normal_differences.h>
#include <quadpart/geometry/face_nonflatness.h>
#include <quadpart/geometry/face_normals.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadpart {

//! How the default model computes ζ = |(d − c) − (b − a)| / D (thesis 3.5).
enum class Shape_value_denominator {
  //! D = b − a + 1, the length of ch[a, b] in faces: "the relative difference of the
  //! lengths of two successive poly-chords" (3.5, prose). The default: the thesis'
  //! formula divides by zero for a one-face poly-chord.
  faces,
  //! D = b − a, the formula as printed; for a one-face poly-chord (a = b) ζ is 0 when the
  //! new poly-chord has one face too, +∞ otherwise.
  thesis_formula
};

//! The default model of `BimonotoneRegionTraits`: the thesis' measures.
class Bimonotone_region_traits {
public:
  explicit Bimonotone_region_traits(Face_normal_mode normal_mode = Face_normal_mode::diagonals,
                                    Shape_value_denominator denominator = Shape_value_denominator::faces)
      : normal_mode_(normal_mode), denominator_(denominator) {}

  Face_normal_mode normal_mode() const { return normal_mode_; }
  Shape_value_denominator shape_value_denominator() const { return denominator_; }

  //! Unit face normals (geometry/face_normals.h; doc/decisions.md: the diagonals' cross product
  //! by default, the thesis' one-diagonal split as an option).
  std::vector<Vec3> face_normals(const Quad_mesh& m) const { return quadpart::face_normals(m, normal_mode_); }

  //! F_i = max over the 8-neighbourhood N(q_i) of ‖n_i − n_j‖ (3.4.1; geometry/face_nonflatness.h:
  //! N(q) is every face sharing a vertex with q, so partition boundaries are not cut off).
  std::vector<double> face_nonflatness(const Quad_mesh& m, const std::vector<Vec3>& n) const {
    return quadpart::face_nonflatness(m.topology, n);
  }

  //! ‖n_a − n_b‖: the "normal difference" of 3.4.1 (non-flat edges), 3.6.1, 3.6.2.
  double normal_difference(const Vec3& a, const Vec3& b) const { return norm(a - b); }

  //! `normal_difference` of the two faces of every edge; 0 on boundary edges and where a
  //! normal is undefined (doc/decisions.md: zero-area faces).
  std::vector<double> edge_normal_differences(const Quad_mesh& m, const std::vector<Vec3>& n) const {
    return edge_normal_measure(m.topology, n, [this](const Vec3& a, const Vec3& b) { return normal_difference(a, b); });
  }

  //! E = F·A/N (3.6.3): F the mean non-flatness of the partition's faces, A = L/W its
  //! aspect ratio in its grid (L ≥ W), N its number of faces. Flat, large and compact
  //! partitions have low energy and grow first.
  double partition_energy(double mean_nonflatness, std::size_t length, std::size_t width, std::size_t faces) const {
    if (width == 0 || faces == 0) return std::numeric_limits<double>::infinity();
    const double A = double(std::max(length, width)) / double(std::min(length, width));
    return mean_nonflatness * A / double(faces);
  }

  //! ζ = |(d − c) − (b − a)| / D of ch[c, d] grown from ch[a, b] (3.5); D per
  //! `Shape_value_denominator`.
  double shape_value(index_t a, index_t b, index_t c, index_t d) const {
    const double diff = std::abs(double(d - c) - double(b - a));
    if (denominator_ == Shape_value_denominator::faces) return diff / double(b - a + 1);
    if (b == a) return diff == 0 ? 0.0 : std::numeric_limits<double>::infinity();
    return diff / double(b - a);
  }

  //! 3.6.1: all normals of `faces` differ from the normal of a reference face by less than
  //! `planarity` (T_Γ0). The thesis picks the reference face at random; we take the
  //! smallest face with a defined normal (deterministic). Faces with undefined normals
  //! are ignored; a set without any defined normal is not planar.
  bool is_planar(const std::vector<Vec3>& n, const std::vector<index_t>& faces, double planarity) const {
    index_t ref = null_index;
    for (index_t f : faces)
      if (n[f] != Vec3() && (ref == null_index || f < ref)) ref = f;
    if (ref == null_index) return false;
    for (index_t f : faces)
      if (n[f] != Vec3() && !(normal_difference(n[ref], n[f]) < planarity)) return false;
    return true;
  }

  //! The normalised mean of the defined face normals (zero when there is none), by which
  //! two neighbouring planar partitions are compared (3.6.1).
  Vec3 partition_normal(const std::vector<Vec3>& n, const std::vector<index_t>& faces) const {
    Vec3 s;
    for (index_t f : faces) s += n[f];
    const double l = norm(s);
    return l > 0 ? s * (1.0 / l) : Vec3();
  }

private:
  Face_normal_mode normal_mode_;
  Shape_value_denominator denominator_;
};

//! Compile-time check of the `BimonotoneRegionTraits` requirements (C++17 has no
//! concepts: call it in a function template, e.g. `check_bimonotone_region_traits<Traits>();`).
template <class T>
constexpr bool check_bimonotone_region_traits() {
  const T* t = nullptr;
  const Quad_mesh* m = nullptr;
  const std::vector<Vec3>* n = nullptr;
  const std::vector<index_t>* faces = nullptr;
  static_assert(std::is_copy_constructible<T>::value, "BimonotoneRegionTraits: must be copyable");
  static_assert(std::is_convertible<decltype(t->face_normals(*m)), std::vector<Vec3>>::value,
                "BimonotoneRegionTraits: face_normals(const Quad_mesh&) -> std::vector<Vec3>");
  static_assert(std::is_convertible<decltype(t->face_nonflatness(*m, *n)), std::vector<double>>::value,
                "BimonotoneRegionTraits: face_nonflatness(const Quad_mesh&, normals) -> std::vector<double>");
  static_assert(std::is_convertible<decltype(t->normal_difference(Vec3(), Vec3())), double>::value,
                "BimonotoneRegionTraits: normal_difference(Vec3, Vec3) -> double");
  static_assert(std::is_convertible<decltype(t->edge_normal_differences(*m, *n)), std::vector<double>>::value,
                "BimonotoneRegionTraits: edge_normal_differences(const Quad_mesh&, normals) -> std::vector<double>");
  static_assert(std::is_convertible<decltype(t->partition_energy(0.0, std::size_t(), std::size_t(), std::size_t())),
                                    double>::value,
                "BimonotoneRegionTraits: partition_energy(double F, size_t L, size_t W, size_t N) -> double");
  static_assert(std::is_convertible<decltype(t->shape_value(index_t(), index_t(), index_t(), index_t())), double>::value,
                "BimonotoneRegionTraits: shape_value(a, b, c, d) -> double");
  static_assert(std::is_convertible<decltype(t->is_planar(*n, *faces, 0.0)), bool>::value,
                "BimonotoneRegionTraits: is_planar(normals, faces, double) -> bool");
  static_assert(std::is_convertible<decltype(t->partition_normal(*n, *faces)), Vec3>::value,
                "BimonotoneRegionTraits: partition_normal(normals, faces) -> Vec3");
  return true;
}

}  // namespace quadpart

#endif
