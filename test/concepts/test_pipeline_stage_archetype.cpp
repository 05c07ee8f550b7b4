// Archetype test of PipelineStage (doc/concepts/PipelineStage.md): a stage with exactly
// the documented expressions, no default constructor and no assignment, runs inside a
// Pipeline between shipped stages.
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/pipeline/path_flipping_stages.h>
#include <quadpart/pipeline/pipeline.h>
#include <quadpart/pipeline/tracing_stages.h>

#include <boost/test/unit_test.hpp>

#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace quadpart;

struct Archetype_log {
  int runs = 0;
  long long seed = -1;
  std::size_t paths_seen = 0;
};

class Stage_archetype {
public:
  static constexpr const char* name = "archetype";
  Stage_archetype(Archetype_log* log, bool applies) : log_(log), applies_(applies) {}
  Stage_archetype(const Stage_archetype&) = default;
  Stage_archetype& operator=(const Stage_archetype&) = delete;
  static std::vector<std::string> keys() { return {"seed"}; }
  const Parameter_info* parameter(const std::string& key) const {
    static const Parameter_info seed = [] {
      Parameter_info i{"seed", "", "integer", 0, 1000, "the archetype's seed"};
      i.kind = Parameter_kind::integer;
      return i;
    }();
    return key == "seed" ? &seed : nullptr;
  }
  void set(const std::string&, const Parameter_value& v) { seed_ = v.integer; }
  Parameter_value get(const std::string&) const {
    Parameter_value v;
    v.kind = Parameter_kind::integer;
    v.integer = seed_;
    return v;
  }
  void check() const {
    if (seed_ == 13) throw Invalid_parameter("archetype: seed 13");
  }
  bool applies(const Pipeline_state&) const { return applies_; }
  void run(Pipeline_state& s, Stage_record& record) const {
    ++log_->runs;
    log_->seed = seed_;
    log_->paths_seen = s.has_graph ? s.graph.num_paths() : 0;
    record.name = name;
    record.paths = log_->paths_seen;
  }

private:
  Archetype_log* log_;
  bool applies_;
  long long seed_ = 0;
};

static_assert(is_pipeline_stage<Stage_archetype>(), "the archetype models PipelineStage");
static_assert(!is_pipeline_stage<int>(), "an int is no stage");

// A pipeline that brings its own state: the engine knows only Pipeline_state_base.
struct Face_count_state : Pipeline_state_base {
  std::size_t faces = 0;
  std::vector<std::string> order;
};
// Its state deduced from `applies`.
struct Count_faces_stage : No_parameters {
  static constexpr const char* name = "count_faces";
  void check() const {}
  bool applies(const Face_count_state&) const { return true; }
  void run(Face_count_state& s, Stage_record& record) const {
    s.faces = static_cast<std::size_t>(s.topology().num_faces());
    s.order.push_back(name);
    record.name = name;
    record.patches = s.faces;
  }
};
// Its state declared (`state_type`), for stages whose `applies` is a template.
struct Declared_state_stage : No_parameters {
  using state_type = Face_count_state;
  static constexpr const char* name = "declared";
  void check() const {}
  template <class S>
  bool applies(const S& s) const { return s.faces > 0; }
  template <class S>
  void run(S& s, Stage_record&) const { s.order.push_back(name); }
};
static_assert(std::is_same<stage_state_t<Count_faces_stage>, Face_count_state>::value, "deduced from applies");
static_assert(std::is_same<stage_state_t<Declared_state_stage>, Face_count_state>::value, "declared");
static_assert(std::is_same<stage_state_t<Flat_path_removal_stage>, Pipeline_state>::value, "the thesis state");
static_assert(is_pipeline_stage<Count_faces_stage>() && is_pipeline_stage<Declared_state_stage>(), "both stages");
struct Not_a_state {};
struct Wrong_state_stage : No_parameters {
  static constexpr const char* name = "wrong";
  void check() const {}
  bool applies(const Not_a_state&) const { return true; }
  void run(Not_a_state&, Stage_record&) const {}
};
static_assert(!is_pipeline_stage<Wrong_state_stage>(), "a state must derive from Pipeline_state_base");

struct Stopping_visitor {
  std::vector<std::string> started, finished;
  bool stage_started(const char* n, const Pipeline_state&) {
    started.push_back(n);
    return std::string(n) != Flat_path_removal_stage::name;
  }
  void stage_finished(const Stage_record& r, const Pipeline_state&) { finished.push_back(r.name); }
};

} // namespace

BOOST_AUTO_TEST_SUITE(concepts)

BOOST_AUTO_TEST_CASE(pipeline_stage_archetype) {
  const Quad_mesh m = make_quad_mesh(make_l_shape(1));
  Archetype_log log;
  using P = Pipeline<Eppstein_tracing_stage, Stage_archetype, Flat_path_removal_stage>;
  P p(Eppstein_tracing_stage{}, Stage_archetype(&log, true), Flat_path_removal_stage{});
  p.set("seed", 7);   // owned by the archetype only
  p.set("eta", 0.5);  // owned by the flat-path removal
  BOOST_TEST(p.stage<Flat_path_removal_stage>().options.eta == 0.5);
  BOOST_CHECK_THROW(p.set("chi", 10), Invalid_parameter);        // another pipeline's key: no stage reads it
  BOOST_CHECK_THROW(p.set("no_such_key", 1), Invalid_parameter); // no stage binds it
  BOOST_CHECK_THROW(p.set("seed", -1), Invalid_parameter);       // outside the key's range

  const Pipeline_state s = p.run(m);
  BOOST_TEST(log.runs == 1);
  BOOST_TEST(log.seed == 7);
  BOOST_TEST(log.paths_seen == s.stages[0].paths);  // it saw the tracing stage's graph
  BOOST_TEST(log.paths_seen > 0u);
  BOOST_REQUIRE(s.stages.size() == 3u);
  BOOST_TEST(s.stages[1].name == "archetype");
  BOOST_TEST(s.stages[2].name == "flat_path_removal");

  // check() runs on every stage before any stage runs.
  p.set("seed", 13);
  log = {};
  BOOST_CHECK_THROW(p.run(m), Invalid_parameter);
  BOOST_TEST(log.runs == 0);
  p.set("seed", 7);

  // A switched-off stage and one whose `applies` is false are skipped and not listed.
  p.enable<Stage_archetype>(false);
  log = {};
  BOOST_TEST(p.run(m).stages.size() == 2u);
  BOOST_TEST(log.runs == 0);
  P q(Eppstein_tracing_stage{}, Stage_archetype(&log, false), Flat_path_removal_stage{});
  BOOST_TEST(q.run(m).stages.size() == 2u);
  BOOST_TEST(log.runs == 0);

  // A visitor stops before the flat-path removal.
  p.enable<Stage_archetype>(true);
  Stopping_visitor v;
  const Pipeline_state t = p.run(m, v);
  BOOST_TEST(t.stopped_before == "flat_path_removal");
  BOOST_TEST(t.stages.size() == 2u);
  BOOST_TEST(v.finished.size() == 2u);
  BOOST_TEST(v.started.size() == 3u);
}

BOOST_AUTO_TEST_CASE(a_pipeline_brings_its_own_state) {
  const Quad_mesh m = make_quad_mesh(make_subdivided_box(2));
  Pipeline<Count_faces_stage, Declared_state_stage> p;
  static_assert(std::is_same<decltype(p)::State, Face_count_state>::value, "the stages' state");
  const Face_count_state s = p.run(m);
  BOOST_TEST(s.faces == 24u);
  BOOST_TEST(s.order == (std::vector<std::string>{"count_faces", "declared"}), boost::test_tools::per_element());
  BOOST_TEST(s.stages.size() == 1u);  // "declared" does not list itself
  BOOST_TEST(s.theta.size() == static_cast<std::size_t>(m.topology.num_edges()));
  BOOST_TEST(s.mesh == &m);
}

BOOST_AUTO_TEST_SUITE_END()
