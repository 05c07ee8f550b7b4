// Archetype tests (doc/concepts/): each concept's documented requirements are enough.
// Every archetype below provides exactly what its concept page lists, no default
// constructor where the page does not ask for one, and nothing else; instantiating the
// library with it is the compile test, and the run checks that the library really uses
// what the archetype returns (an archetype equivalent to a shipped model must give the
// same result, one that differs must change it).
#include <quadpart/bimonotone/bimonotone_region_traits.h>
#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <boost/test/unit_test.hpp>

#include <array>
#include <type_traits>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace {

using namespace quadpart;

// SpeedPolicy (doc/concepts/SpeedPolicy.md): copy-constructible, `duration(e) const`.
class Speed_policy_archetype {
public:
  Speed_policy_archetype(std::int64_t unit, std::vector<std::int64_t>* calls) : unit_(unit), calls_(calls) {}
  Speed_policy_archetype(const Speed_policy_archetype&) = default;
  Speed_policy_archetype& operator=(const Speed_policy_archetype&) = delete;
  std::int64_t duration(index_t e) const {
    ++(*calls_)[0];
    (void)e;
    return unit_;
  }

private:
  std::int64_t unit_;
  std::vector<std::int64_t>* calls_;
};

// BranchPolicy (doc/concepts/BranchPolicy.md): copy-constructible, `branches(m, h_in, h_out) const`.
class Branch_policy_archetype {
public:
  explicit Branch_policy_archetype(bool always) : always_(always) {}
  Branch_policy_archetype(const Branch_policy_archetype&) = default;
  Branch_policy_archetype& operator=(const Branch_policy_archetype&) = delete;
  bool branches(const Quad_mesh&, index_t, index_t) const { return always_; }

private:
  bool always_;
};

// MotorcycleTracksVisitor (doc/concepts/MotorcycleTracksVisitor.md): copy-constructible,
// `bool tracks(const std::vector<index_t>&, double)`.
class Tracks_visitor_archetype {
public:
  Tracks_visitor_archetype(std::uint64_t stop_after, std::uint64_t* seen) : stop_after_(stop_after), seen_(seen) {}
  Tracks_visitor_archetype(const Tracks_visitor_archetype&) = default;
  Tracks_visitor_archetype& operator=(const Tracks_visitor_archetype&) = delete;
  bool tracks(const std::vector<index_t>&, double) { return ++*seen_ < stop_after_; }

private:
  std::uint64_t stop_after_;
  std::uint64_t* seen_;
};

// BimonotoneRegionTraits (doc/bimonotone_region_traits.md): copy-constructible and the
// eight const member functions of the page, nothing else (no default constructor, no
// assignment). It forwards to a `Bimonotone_region_traits` and counts its calls.
class Region_traits_archetype {
public:
  enum Call { normals, nonflatness, difference, edge_differences, energy, shape, planar, normal, num_calls };
  Region_traits_archetype(const Bimonotone_region_traits& model, std::array<std::size_t, num_calls>* calls)
      : model_(model), calls_(calls) {}
  Region_traits_archetype(const Region_traits_archetype&) = default;
  Region_traits_archetype& operator=(const Region_traits_archetype&) = delete;

  std::vector<Vec3> face_normals(const Quad_mesh& m) const {
    ++(*calls_)[normals];
    return model_.face_normals(m);
  }
  std::vector<double> face_nonflatness(const Quad_mesh& m, const std::vector<Vec3>& n) const {
    ++(*calls_)[nonflatness];
    return model_.face_nonflatness(m, n);
  }
  double normal_difference(const Vec3& a, const Vec3& b) const {
    ++(*calls_)[difference];
    return model_.normal_difference(a, b);
  }
  std::vector<double> edge_normal_differences(const Quad_mesh& m, const std::vector<Vec3>& n) const {
    ++(*calls_)[edge_differences];
    return model_.edge_normal_differences(m, n);
  }
  double partition_energy(double F, std::size_t L, std::size_t W, std::size_t N) const {
    ++(*calls_)[energy];
    return model_.partition_energy(F, L, W, N);
  }
  double shape_value(index_t a, index_t b, index_t c, index_t d) const {
    ++(*calls_)[shape];
    return model_.shape_value(a, b, c, d);
  }
  bool is_planar(const std::vector<Vec3>& n, const std::vector<index_t>& faces, double planarity) const {
    ++(*calls_)[planar];
    return model_.is_planar(n, faces, planarity);
  }
  Vec3 partition_normal(const std::vector<Vec3>& n, const std::vector<index_t>& faces) const {
    ++(*calls_)[normal];
    return model_.partition_normal(n, faces);
  }

private:
  Bimonotone_region_traits model_;
  std::array<std::size_t, num_calls>* calls_;
};

Quad_mesh l_shape() { return make_quad_mesh(make_l_shape(1)); }

} // namespace

BOOST_AUTO_TEST_SUITE(concepts)

BOOST_AUTO_TEST_CASE(speed_policy_archetype_traces_like_constant_speed) {
  const Quad_mesh m = l_shape();
  std::vector<std::int64_t> calls(1, 0);
  // Any constant duration is Eppstein's rule with another time unit.
  Motorcycle_graph a = trace_motorcycle_graph(m, {}, Speed_policy_archetype(7, &calls));
  Motorcycle_graph b = trace_motorcycle_graph(m);
  BOOST_TEST(calls[0] > 0);
  BOOST_TEST(a.edge_on_graph == b.edge_on_graph);
  BOOST_TEST(a.num_paths() == b.num_paths());
}

BOOST_AUTO_TEST_CASE(branch_policy_archetype_is_used) {
  const Quad_mesh m = l_shape();
  std::vector<std::int64_t> calls(1, 0);
  Motorcycle_graph never =
      trace_motorcycle_graph(m, {}, Speed_policy_archetype(1, &calls), Branch_policy_archetype(false));
  Motorcycle_graph plain = trace_motorcycle_graph(m);
  BOOST_TEST(never.edge_on_graph == plain.edge_on_graph);
  // Branching at every vertex a particle wins: more paths than the plain graph.
  Motorcycle_graph always =
      trace_motorcycle_graph(m, {}, Speed_policy_archetype(1, &calls), Branch_policy_archetype(true));
  BOOST_TEST(always.num_paths() > plain.num_paths());
}

BOOST_AUTO_TEST_CASE(tracks_visitor_archetype_sees_and_stops) {
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(2));
  Motorcycle_graph_enumerator e(m);
  std::uint64_t all = 0, some = 0;
  Enumeration_result full = e.enumerate(Tracks_visitor_archetype(~std::uint64_t(0), &all));
  BOOST_TEST(full.converged);
  BOOST_TEST(all == full.graphs);
  BOOST_TEST(all > 2u);
  Enumeration_result stopped = e.enumerate(Tracks_visitor_archetype(2, &some));
  BOOST_TEST(!stopped.converged);
  BOOST_TEST(some == 2u);
  std::uint64_t naive = 0;
  Enumeration_result n = e.enumerate_naive(Tracks_visitor_archetype(~std::uint64_t(0), &naive));
  BOOST_TEST(naive == all);
  BOOST_TEST(n.graphs == full.graphs);
}

BOOST_AUTO_TEST_CASE(region_traits_archetype_partitions_like_the_model) {
  static_assert(check_bimonotone_region_traits<Region_traits_archetype>(), "the archetype models the concept");
  static_assert(!std::is_default_constructible<Region_traits_archetype>::value, "strict archetype");
  // A curved mesh (L-shaped block, one Catmull-Clark step) and the block itself, whose
  // flat L-shaped sides consist of several planar EMG patches that PCI compares with
  // `normal_difference` (3.6.1).
  std::array<std::size_t, Region_traits_archetype::num_calls> calls{};
  for (const Quad_mesh& m : {l_shape(), make_quad_mesh(make_l_shape(0))}) {
    const Bimonotone_partition_options o;
    const Bimonotone_partitioning a =
        partition_bimonotone<Region_traits_archetype>(m, o, Region_traits_archetype(Bimonotone_region_traits(), &calls));
    const Bimonotone_partitioning b = partition_bimonotone(m, o);
    BOOST_TEST(a.layout.num_patches() > 1u);
    BOOST_TEST(a.layout.face_patch == b.layout.face_patch);
    BOOST_TEST(a.layout.edge_is_patch_boundary == b.layout.edge_is_patch_boundary);
    BOOST_TEST(a.qrg_layout.face_patch == b.qrg_layout.face_patch);
    BOOST_TEST(a.face_nonflatness == b.face_nonflatness);
  }
  // Every requirement of the page is really called by the pipeline.
  for (std::size_t k = 0; k < calls.size(); ++k) BOOST_TEST(calls[k] > 0u, "requirement " << k << " called");
}

BOOST_AUTO_TEST_SUITE_END()
