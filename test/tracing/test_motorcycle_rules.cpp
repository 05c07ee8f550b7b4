// The motorcycle meeting rules shared by the tracer and the particle extension
// (tracing/motorcycle_rules.h; doc/decisions.md "Motorcycle rules"), tested on their own.
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/tracing/motorcycle_rules.h>

#include <boost/test/unit_test.hpp>

#include <utility>
#include <vector>

using namespace quadpart;

namespace {

// Vertex (i, j) of make_open_grid(n, n).
index_t mr_vertex(int n, int i, int j) { return static_cast<index_t>(i + j * (n + 1)); }

index_t mr_halfedge(const Quad_topology& t, index_t u, index_t w) {
  index_t o = t.vertex_halfedge(u);
  for (int k = 0; k < t.valence(u); ++k, o = t.rotate_ccw(o))
    if (t.target(o) == w) return o;
  BOOST_FAIL("no edge " << u << "-" << w);
  return null_index;
}

struct Mr_stop {
  index_t particle, blocking;
  Path_end why;
};

// Runs decide_meeting at w for particles 0..k-1 arriving along `arriving`.
std::pair<index_t, std::vector<Mr_stop>> mr_decide(const Quad_topology& t, index_t w, const std::vector<index_t>& arriving,
                                                   bool traced_before, index_t traced_by, Right_hand_rule rule) {
  std::vector<index_t> ps;
  for (std::size_t p = 0; p < arriving.size(); ++p) ps.push_back(static_cast<index_t>(p));
  std::vector<Mr_stop> stops;
  const index_t go = decide_meeting(
      t, w, ps.data(), ps.size(), traced_before, traced_by, rule, [&](index_t p) { return arriving[p]; },
      [&](index_t p, Path_end why, index_t blocking) { stops.push_back({p, blocking, why}); });
  return {go, stops};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tracing)

BOOST_AUTO_TEST_CASE(meeting_rules_at_one_vertex) {
  const int n = 4;
  const Quad_mesh m = make_quad_mesh(make_open_grid(n, n));
  const Quad_topology& t = m.topology;
  const index_t w = mr_vertex(n, 2, 2);
  const index_t from_west = mr_halfedge(t, mr_vertex(n, 1, 2), w), from_east = mr_halfedge(t, mr_vertex(n, 3, 2), w);
  const index_t from_south = mr_halfedge(t, mr_vertex(n, 2, 1), w), from_north = mr_halfedge(t, mr_vertex(n, 2, 3), w);

  // One particle goes on; nothing stops.
  auto one = mr_decide(t, w, {from_west}, false, null_index, Right_hand_rule::from_right_continues);
  BOOST_TEST(one.first == 0);
  BOOST_TEST(one.second.empty());

  // Opposite directions: both stop, each blocked by the other.
  auto opp = mr_decide(t, w, {from_west, from_east}, false, null_index, Right_hand_rule::from_right_continues);
  BOOST_TEST(opp.first == null_index);
  BOOST_REQUIRE(opp.second.size() == 2u);
  for (const Mr_stop& s : opp.second) {
    BOOST_TEST((s.why == Path_end::opposite_meeting));
    BOOST_TEST(s.blocking == 1 - s.particle);
  }

  // Perpendicular: the two readings of the right-hand rule let different particles go on;
  // the loser stops, blocked by the winner. The grid is counter-clockwise seen from +z, so
  // for a particle heading +x the one arriving from the south (heading +y) comes from its right.
  for (Right_hand_rule rule : {Right_hand_rule::from_right_continues, Right_hand_rule::from_left_continues}) {
    auto perp = mr_decide(t, w, {from_west, from_south}, false, null_index, rule);
    const index_t expected = rule == Right_hand_rule::from_right_continues ? 1 : 0;
    BOOST_TEST(perp.first == expected);
    BOOST_REQUIRE(perp.second.size() == 1u);
    BOOST_TEST(perp.second[0].particle == 1 - expected);
    BOOST_TEST(perp.second[0].blocking == expected);
    BOOST_TEST((perp.second[0].why == Path_end::right_hand_rule));
  }

  // Three at once: all stop.
  auto three = mr_decide(t, w, {from_west, from_south, from_north}, false, null_index, Right_hand_rule::from_right_continues);
  BOOST_TEST(three.first == null_index);
  BOOST_TEST(three.second.size() == 3u);
  for (const Mr_stop& s : three.second) BOOST_TEST((s.why == Path_end::multiple_meeting));

  // Traced before: all stop, blocked by whoever traced it.
  auto traced = mr_decide(t, w, {from_west, from_south}, true, 7, Right_hand_rule::from_right_continues);
  BOOST_TEST(traced.first == null_index);
  BOOST_TEST(traced.second.size() == 2u);
  for (const Mr_stop& s : traced.second) {
    BOOST_TEST((s.why == Path_end::traced_vertex));
    BOOST_TEST(s.blocking == 7);
  }

  // The mesh boundary stops every particle.
  const index_t b = mr_vertex(n, 2, 0);
  auto boundary = mr_decide(t, b, {mr_halfedge(t, mr_vertex(n, 2, 1), b)}, false, null_index, Right_hand_rule::from_right_continues);
  BOOST_TEST(boundary.first == null_index);
  BOOST_REQUIRE(boundary.second.size() == 1u);
  BOOST_TEST((boundary.second[0].why == Path_end::boundary));
}

BOOST_AUTO_TEST_CASE(meeting_rules_at_an_extraordinary_vertex) {
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(3));
  const Quad_topology& t = m.topology;
  index_t ev = null_index;
  for (index_t v = 0; v < t.num_vertices() && ev == null_index; ++v)
    if (t.is_extraordinary(v)) ev = v;
  BOOST_REQUIRE(ev != null_index);
  const index_t in = t.twin(t.vertex_halfedge(ev));
  auto r = mr_decide(t, ev, {in}, true, null_index, Right_hand_rule::from_right_continues);
  BOOST_TEST(r.first == null_index);
  BOOST_REQUIRE(r.second.size() == 1u);
  BOOST_TEST((r.second[0].why == Path_end::extraordinary_vertex));
}

BOOST_AUTO_TEST_CASE(meeting_rules_arrivals_and_head_on) {
  // Arrivals are grouped by vertex, ascending, each group by particle id.
  std::vector<index_t> batch = {5, 1, 4, 2, 3};
  const std::vector<index_t> target = {0, 9, 3, 9, 3, 1};  // per particle
  std::vector<std::vector<index_t>> groups;
  std::vector<index_t> vertices;
  decide_arrivals(batch, [&](index_t p) { return target[p]; }, [&](index_t w, const index_t* ps, std::size_t k) {
    vertices.push_back(w);
    groups.emplace_back(ps, ps + k);
  });
  BOOST_TEST(vertices == (std::vector<index_t>{1, 3, 9}));
  BOOST_REQUIRE(groups.size() == 3u);
  BOOST_TEST(groups[0] == (std::vector<index_t>{5}));
  BOOST_TEST(groups[1] == (std::vector<index_t>{2, 4}));
  BOOST_TEST(groups[2] == (std::vector<index_t>{1, 3}));

  // Head-on: the middle of the edge at equal departure times, else near the later one's vertex.
  const Head_on_meeting mid = head_on_meeting(10, 10, 4);
  BOOST_TEST((mid.end == Path_end::head_on_mid_edge));
  BOOST_TEST(mid.time == 12);
  const Head_on_meeting near = head_on_meeting(12, 10, 6);
  BOOST_TEST((near.end == Path_end::head_on_near_vertex));
  BOOST_TEST(near.time == 14);
}

BOOST_AUTO_TEST_SUITE_END()
