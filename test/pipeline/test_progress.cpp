// Progress through the pipeline visitor (progress.h): every sub-mesh enumeration of a
// cut-and-merge run and every path-flipping operation reaches a visitor with a
// `progress` member, in order, with the figures the results report; a fallback's
// progress reaches the enclosing visitor; listening changes no result.
#include <quadpart/fitting/fit_bspline_patches.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_cut_and_merge.h>
#include <quadpart/partition_path_flipping.h>
#include <quadpart/progress.h>

#include "common/mesh_types.h"

#include <boost/test/unit_test.hpp>

#include <string>
#include <vector>

using namespace quadpart;

namespace {

struct Recorder {
  std::vector<Progress_event>* events;
  std::vector<std::string>* stages;
  bool stage_started(const char* name, const Pipeline_state&) {
    stages->push_back(name);
    return true;
  }
  void stage_finished(const Stage_record&, const Pipeline_state&) {}
  void progress(const Progress_event& e) { events->push_back(e); }
};

} // namespace

BOOST_AUTO_TEST_SUITE(pipeline)
BOOST_AUTO_TEST_SUITE(progress)

BOOST_AUTO_TEST_CASE(every_sub_mesh_enumeration_reaches_the_visitor) {
  // chi = 2 cuts the L-shape into many sub-meshes; PMG and CMG enumerate each.
  const Quad_mesh m = make_quad_mesh(make_l_shape(2));
  Cut_and_merge_options o;
  o.cut.chi = 2;
  std::vector<Progress_event> events;
  std::vector<std::string> stages;
  const Cut_and_merge_partition r = partition_cut_and_merge(m, o, Recorder{&events, &stages});
  BOOST_TEST_REQUIRE(r.converged);
  BOOST_TEST(r.merge.enumerations.size() > 3u);
  BOOST_TEST_REQUIRE(events.size() == r.merge.enumerations.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    BOOST_TEST(events[i].stage == "enumeration");
    BOOST_TEST(events[i].done == i + 1);
    BOOST_TEST(events[i].total == r.sub_meshes.size());
    BOOST_TEST(!events[i].detail.empty());
    if (i > 0) BOOST_TEST(events[i].graphs >= events[i - 1].graphs);
  }
  BOOST_TEST(events.back().graphs == r.merge.graphs);
  BOOST_TEST((stages.front() == std::string("feature_particles") || stages.front() == std::string("mesh_cut")));
  // Listening changes nothing.
  const Cut_and_merge_partition quiet = partition_cut_and_merge(m, o);
  BOOST_TEST((quiet.layout.face_patch == r.layout.face_patch));
  BOOST_TEST(quiet.merge.graphs == r.merge.graphs);
}

BOOST_AUTO_TEST_CASE(every_path_flipping_operation_reaches_the_visitor) {
  const Quad_mesh m = make_quad_mesh(quadpart_test::read_real_mesh("fandisk_pmp.off"));
  std::vector<Progress_event> events;
  std::vector<std::string> stages;
  const Path_flipping_partition r = partition_path_flipping(m, {}, Recorder{&events, &stages});
  BOOST_TEST_REQUIRE(r.pf_operations > 0u);
  BOOST_TEST_REQUIRE(events.size() == r.pf_operations);
  double previous = 1e300;
  for (std::size_t i = 0; i < events.size(); ++i) {
    BOOST_TEST(events[i].stage == "path_flipping");
    BOOST_TEST(events[i].done == i + 1);
    BOOST_TEST(events[i].global_cost < previous);  // every operation lowers G_W
    previous = events[i].global_cost;
  }
  for (const Pipeline_stage& s : r.stages)
    if (s.name == "path_flipping") BOOST_TEST(events.back().global_cost == s.global_cost, boost::test_tools::tolerance(1e-9));
  const Path_flipping_partition quiet = partition_path_flipping(m);
  BOOST_TEST((quiet.layout.face_patch == r.layout.face_patch));
}

BOOST_AUTO_TEST_CASE(a_fallback_reports_to_the_enclosing_visitor) {
  const Quad_mesh m = make_quad_mesh(make_l_shape(2));
  Cut_and_merge_options o;
  o.cut.chi = 2;
  o.seed.seed = Enumeration_seed::none;  // seeded, max_graphs ends the descent, not the merge
  o.merge.enumeration.max_graphs = 1;     // the merge stops: pf runs as the fallback
  std::vector<Progress_event> events;
  std::vector<std::string> stages;
  const Cut_and_merge_partition r = partition_cut_and_merge(m, o, Recorder{&events, &stages});
  BOOST_TEST_REQUIRE(!r.converged);
  BOOST_TEST_REQUIRE(!events.empty());
  BOOST_TEST(events.front().stage == "enumeration");
  std::size_t flips = 0;
  for (const Progress_event& e : events) flips += e.stage == "path_flipping";
  BOOST_TEST(flips == partition_path_flipping(m).pf_operations);
}

BOOST_AUTO_TEST_CASE(every_fitted_patch_reaches_the_visitor) {
  const Quad_mesh m = make_quad_mesh(make_l_shape(1));
  const Path_flipping_partition pf = partition_path_flipping(m);
  BOOST_TEST_REQUIRE(pf.layout.checks.all());
  for (Fit_method method : {Fit_method::interpolate, Fit_method::approximate}) {
    std::vector<Progress_event> events;
    Fit_options o;
    o.method = method;
    o.progress = [&](const Progress_event& e) { events.push_back(e); };
    const Patch_surfaces s = fit_bspline_patches(m, pf.layout, o);
    BOOST_TEST_REQUIRE(events.size() == s.surfaces.size());
    for (std::size_t i = 0; i < events.size(); ++i) {
      BOOST_TEST(events[i].stage == "fitting");
      BOOST_TEST(events[i].done == i + 1);
      BOOST_TEST(events[i].total == pf.layout.num_patches());
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
BOOST_AUTO_TEST_SUITE_END()
