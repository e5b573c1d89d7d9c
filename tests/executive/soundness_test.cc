// Issue 17's runtime cases, each a test that failed before routes, the
// shield and the outcomes moved into the product of the NBA with the world:
// missions that say where the robot must not go, people in the way, a search
// that looks behind furniture, and the oracle's count of feasible worlds.
#include <gtest/gtest.h>

#include <fstream>

#include "fixtures.h"
#include "runtime/backends/kinematic_backend.h"
#include "runtime/backends/scenario_loader.h"
#include "runtime/executive/executive.h"
#include "runtime/executive/monte_carlo.h"
#include "verify/trace_check.h"

namespace vrpc::executive {
namespace {

using nlohmann::json;

std::string scenario_path(const std::string& name) {
  return std::string(VRPC_SOURCE_DIR) + "/examples/scenarios/" + name + ".yaml";
}

/// One run of `bundle` in `sc`, its log kept (in memory and in the build tree).
struct OneRun {
  Outcome outcome;
  std::vector<json> events;
  std::string log_path;
};
OneRun run_once(const std::string& bundle, const backends::Scenario& sc, int cycles = 1) {
  MissionModel m = testing::model_at(bundle, sc.map_path);
  backends::KinematicBackend backend(sc);
  OneRun r;
  r.log_path = std::string(VRPC_BINARY_DIR) + "/test_soundness_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".jsonl";
  EventLog log(r.log_path);
  log.set_keep(true);
  RunOptions opt;
  opt.cycles = cycles;
  opt.time_limit = sc.time_limit;
  Executive ex(m, backend, log, opt);
  r.outcome = ex.run();
  r.events = log.events();
  return r;
}

/// A Monte Carlo series and the properties every series must have: no
/// violation by the robot's motion, no completion where the oracle finds no
/// way, and (returned) how many feasible worlds were completed.
struct Series {
  int runs = 0, feasible = 0, completed_feasible = 0, violated = 0, infeasible_in_feasible = 0;
};
Series run_series(const std::string& bundle, const std::string& scenario, int runs,
                  std::uint64_t seed) {
  backends::Scenario base = backends::load_scenario_or_throw(scenario_path(scenario));
  MissionModel m = testing::model_at(bundle, base.map_path);
  SimOptions o;
  o.runs = runs;
  o.seed = seed;
  o.jobs = 2;
  std::vector<SimRun> rs = monte_carlo(m, base, o);
  Series s;
  for (const SimRun& r : rs) {
    ++s.runs;
    const bool done = r.outcome.kind == OutcomeKind::kCompleted;
    EXPECT_FALSE(r.outcome.kind == OutcomeKind::kViolated && !r.outcome.caused_by_world)
        << scenario << " run " << r.index << ": " << r.outcome.reason;
    EXPECT_FALSE(done && !r.oracle_feasible)
        << scenario << " run " << r.index << " completed where the oracle found no way";
    s.violated += r.outcome.kind == OutcomeKind::kViolated;
    if (r.oracle_feasible) {
      ++s.feasible;
      s.completed_feasible += done;
      s.infeasible_in_feasible += r.outcome.kind == OutcomeKind::kInfeasible;
    }
  }
  return s;
}

bool any_label_with(const std::vector<json>& events, const std::string& prop) {
  for (const json& e : events)
    if (e["type"] == "label") {
      std::string l = e["label"];
      // Labels are `{a, b}` with canonical names.
      if (l == "{" + prop + "}" || l.find("{" + prop + ",") != std::string::npos ||
          l.find(" " + prop + ",") != std::string::npos || l.find(" " + prop + "}") != std::string::npos)
        return true;
    }
  return false;
}

TEST(Soundness, ARerouteNeverTakesTheRobotThroughAForbiddenRoom) {
  // G F A & G F C & G !B on the hospital: the B|C door is the short way from
  // C back to A. Before: a re-route after a declined step went through it.
  const std::string b =
      testing::bundle_for_task("safe_b", "G F A & G F C & G !B", testing::map_of("hospital"));
  backends::Scenario exact =
      backends::load_scenario_or_throw(scenario_path("hospital_paper"));
  exact.detector.miss_rate = exact.detector.false_positive_rate = 0;
  OneRun r = run_once(b, exact);
  EXPECT_EQ(r.outcome.kind, OutcomeKind::kCompleted) << r.outcome.reason;
  EXPECT_FALSE(any_label_with(r.events, "B"));
  verify::TraceCheck c = verify::check_trace_file(r.log_path, b);
  ASSERT_TRUE(c.verdict) << render_to_string(c.diags);
  EXPECT_TRUE(c.verdict->ok()) << c.verdict->violations.front();
  Series s = run_series(b, "hospital_paper", 10, 1);
  EXPECT_EQ(s.violated, 0);
  EXPECT_EQ(s.completed_feasible, s.feasible);
}

TEST(Soundness, TheDoctorInAForbiddenRoomIsNoTarget) {
  // The doctor of hospital_paper stands in C; G !C forbids going there.
  // Before: 34 of 40 runs walked into C to reach him.
  const std::string b = testing::bundle_for_task(
      "doctor_not_c", "G F nurse^{A} & G F doctor & G !C", testing::map_of("hospital"));
  Series s = run_series(b, "hospital_paper", 16, 1);
  EXPECT_EQ(s.violated, 0);
  EXPECT_EQ(s.completed_feasible, s.feasible);
  EXPECT_GT(s.feasible, 0);             // some worlds move the doctor out of C's reach
  EXPECT_LT(s.feasible, s.runs);        // and in most the only doctor is in C
}

TEST(Soundness, ReachingARoomThatMayBeHeldForeverCompletesTheRun) {
  // F C & G !B: in C the accepting state's self-loop (!B) holds where the
  // robot stands. Before: the run went on and ended `infeasible`.
  const std::string b =
      testing::bundle_for_task("reach_c", "F C & G !B", testing::map_of("hospital"));
  OneRun r = run_once(b, backends::load_scenario_or_throw(scenario_path("hospital_paper")));
  ASSERT_EQ(r.outcome.kind, OutcomeKind::kCompleted) << r.outcome.reason;
  EXPECT_NE(r.outcome.reason.find("staying here"), std::string::npos) << r.outcome.reason;
  EXPECT_FALSE(any_label_with(r.events, "B"));
  verify::TraceCheck c = verify::check_trace_file(r.log_path, b);
  ASSERT_TRUE(c.verdict);
  EXPECT_TRUE(c.verdict->ok());
  EXPECT_TRUE(c.verdict->hold);
}

TEST(Soundness, PeopleWalkingByAreWaitedForNotRejected) {
  // hospital_busy, hospital_doorway: people in the corridor and a doorway.
  // Before: 13 of 200 runs ended `infeasible` after one `blocked` event in
  // worlds where the oracle had a way.
  const std::string b = testing::bundle_of("hospital");
  for (const char* sc : {"hospital_busy", "hospital_doorway"}) {
    Series s = run_series(b, sc, 12, 1);
    EXPECT_EQ(s.infeasible_in_feasible, 0) << sc;
    EXPECT_GE(s.completed_feasible, s.feasible - 1) << sc;
  }
}

TEST(Soundness, TheOracleCountsTheWorldsTheRobotCompletes) {
  // Run 63 of hospital_paper, seed 1, completed where the old oracle (the
  // router over places) found no way; the oracle is now the executive's own
  // product over the true world (run_series checks every run).
  Series s = run_series(testing::bundle_of("hospital"), "hospital_paper", 12, 1);
  EXPECT_EQ(s.violated, 0);
  EXPECT_GE(s.completed_feasible, s.feasible - 1);
}

TEST(Soundness, ASearchLooksBehindTheTable) {
  // A room with a table; the water bottle stands in the table's shadow from
  // the door and from the room's middle. Before: one look-around from the
  // middle, the room `searched`, the run `infeasible`.
  const std::string dir = std::string(VRPC_BINARY_DIR) + "/test_soundness_table";
  std::filesystem::create_directories(dir);
  {
    std::ofstream map(dir + "/map.yaml");
    map << R"(format: vrpc-map
version: 1
name: table_room
bounds: {min: [0, 0], max: [10, 6]}
walls:
  - line: [[0, 0], [10, 0], [10, 6], [0, 6], [0, 0]]
  - line: [[4, 0], [4, 2.4]]
  - line: [[4, 3.6], [4, 6]]
obstacles:
  - {name: table, polygon: [[6.5, 2], [7.5, 2], [7.5, 4], [6.5, 4]]}
regions:
  - {name: H, polygon: [[0, 0], [4, 0], [4, 6], [0, 6]]}
  - {name: K, polygon: [[4, 0], [10, 0], [10, 6], [4, 6]]}
classes: [water]
start: {x: 1, y: 3}
)";
    std::ofstream world(dir + "/world.yaml");
    world << R"(format: vrpc-scenario
version: 1
name: table_room_water
map: map.yaml
seed: 5
time_limit: 400
objects:
  - {id: bottle, class: water, position: [8.3, 3.1]}
)";
  }
  const std::string b = testing::bundle_for_task("water_behind_table", "F water^{K}", dir + "/map.yaml");
  backends::Scenario sc = backends::load_scenario_or_throw(dir + "/world.yaml");
  OneRun r = run_once(b, sc);
  ASSERT_EQ(r.outcome.kind, OutcomeKind::kCompleted) << r.outcome.reason;
  int explores = 0;
  for (const json& e : r.events) explores += e["type"] == "explore";
  EXPECT_GE(explores, 1);
  // The water is read where it stands, east of the table.
  bool fired_east = false;
  for (const json& e : r.events)
    if (e["type"] == "transition" && e["label"] == "{water^{K}}")
      fired_east = e["at"][0].get<double>() > 7.3;
  EXPECT_TRUE(fired_east);
  for (const json& e : r.events)
    if (e["type"] == "explore") {
      EXPECT_GE(e["viewpoint"].get<int>(), 1);
      EXPECT_GE(e["seen"].get<double>(), 0.0);
    }

  // With no water anywhere: K is searched to 95 % of its observable floor,
  // then searched again thoroughly, and only then is the task infeasible.
  sc.instances.clear();
  OneRun none = run_once(b, sc);
  ASSERT_EQ(none.outcome.kind, OutcomeKind::kInfeasible) << none.outcome.reason;
  std::vector<json> searched;
  int research = 0;
  for (const json& e : none.events) {
    if (e["type"] == "searched") searched.push_back(e);
    research += e["type"] == "research";
  }
  ASSERT_EQ(searched.size(), 2u);
  EXPECT_EQ(research, 1);
  EXPECT_EQ(searched[0]["region"], "K");
  EXPECT_GE(searched[0]["coverage"].get<double>(), 0.95);
  EXPECT_GE(searched[1]["coverage"].get<double>(), searched[0]["coverage"].get<double>());
  EXPECT_GT(searched[0]["observable_m2"].get<double>(), 20);
  EXPECT_GE(searched[0]["viewpoints"].get<int>(), 2);  // one look-around does not see behind the table
}

}  // namespace
}  // namespace vrpc::executive
