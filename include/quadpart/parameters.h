//! \file parameters.h
//! quadpart's named function parameters.
//!
//! CGAL 5.5's list of parameter names is closed to outside libraries, so quadpart
//! defines its own tags on top of `CGAL::Named_function_parameters`. A
//! quadpart parameter pack *is* a CGAL parameter pack: `CGAL::parameters::get_parameter`
//! and `choose_parameter` work on it, and every quadpart function also accepts a plain
//! CGAL pack such as `CGAL::parameters::vertex_point_map(vpm)`.
//!
//! \code
//!   namespace qp = quadpart::parameters;
//!   quadpart::check_quad_mesh(mesh, qp::vertex_point_map(vpm));
//! \endcode
#ifndef QUADPART_PARAMETERS_H
#define QUADPART_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace quadpart {

namespace internal_np {
// One tag per parameter name; values in degrees for angles (doc/decisions.md).
#define QUADPART_NAMED_PARAMETER_LIST(X)                                             \
  X(face_normal_mode_t, face_normal_mode)                                            \
  X(feature_angle_t, feature_angle)

#define QUADPART_DECLARE_TAG(TAG, NAME) enum TAG { NAME };
QUADPART_NAMED_PARAMETER_LIST(QUADPART_DECLARE_TAG)
#undef QUADPART_DECLARE_TAG
} // namespace internal_np

//! A CGAL named-parameter pack that also offers quadpart's parameter names.
template <typename T = bool, typename Tag = CGAL::internal_np::all_default_t,
          typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base> {
  using Cgal_base = CGAL::Named_function_parameters<T, Tag, Base>;
  using self = Named_function_parameters<T, Tag, Base>;
  Named_function_parameters() : Cgal_base() {}
  explicit Named_function_parameters(const T& v) : Cgal_base(v) {}
  Named_function_parameters(const T& v, const Base& b) : Cgal_base(v, b) {}

#define QUADPART_MEMBER(TAG, NAME)                                                   \
  template <typename K>                                                              \
  Named_function_parameters<K, internal_np::TAG, self> NAME(const K& k) const {      \
    return Named_function_parameters<K, internal_np::TAG, self>(k, *this);           \
  }
  QUADPART_NAMED_PARAMETER_LIST(QUADPART_MEMBER)
#undef QUADPART_MEMBER

  // Re-exported CGAL names, so that chaining keeps quadpart's members.
  template <typename K>
  Named_function_parameters<K, CGAL::internal_np::vertex_point_t, self>
  vertex_point_map(const K& k) const {
    return Named_function_parameters<K, CGAL::internal_np::vertex_point_t, self>(k, *this);
  }
  template <typename K>
  Named_function_parameters<K, CGAL::internal_np::geom_traits_t, self>
  geom_traits(const K& k) const {
    return Named_function_parameters<K, CGAL::internal_np::geom_traits_t, self>(k, *this);
  }
};

namespace parameters {

using Default_named_parameters = quadpart::Named_function_parameters<>;
inline Default_named_parameters default_values() { return Default_named_parameters(); }

#define QUADPART_FREE(TAG, NAME)                                                     \
  template <typename K>                                                              \
  quadpart::Named_function_parameters<K, internal_np::TAG> NAME(const K& k) {       \
    return quadpart::Named_function_parameters<K, internal_np::TAG>(k);             \
  }
QUADPART_NAMED_PARAMETER_LIST(QUADPART_FREE)
#undef QUADPART_FREE

template <typename K>
quadpart::Named_function_parameters<K, CGAL::internal_np::vertex_point_t>
vertex_point_map(const K& k) {
  return quadpart::Named_function_parameters<K, CGAL::internal_np::vertex_point_t>(k);
}
template <typename K>
quadpart::Named_function_parameters<K, CGAL::internal_np::geom_traits_t>
geom_traits(const K& k) {
  return quadpart::Named_function_parameters<K, CGAL::internal_np::geom_traits_t>(k);
}

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;

} // namespace parameters
} // namespace quadpart

#endif
