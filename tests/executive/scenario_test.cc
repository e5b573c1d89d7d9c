// The paper's two demonstrations, end to end on the kinematic backend:
// bundle → executive (perception on simulated frames, gate, greedy,
// exploration) → event log → independent trace check.
#include <gtest/gtest.h>

#include <fstream>

#include "fixtures.h"
#include "runtime/backends/kinematic_backend.h"
#include "runtime/backends/scenario_loader.h"
#include "runtime/executive/executive.h"
#include "verify/trace_check.h"

namespace vrpc::executive {
namespace {

using nlohmann::json;

struct ScenarioRun {
  Outcome outcome;
  std::vector<json> events;
  std::string log_path;
};

ScenarioRun run_scenario(const std::string& mission, const std::string& scenario, int cycles = 1,
                         const std::function<void(backends::Scenario&)>& change = {}) {
  std::string path = std::string(VRPC_SOURCE_DIR) + "/examples/scenarios/" + scenario + ".yaml";
  backends::Scenario sc = backends::load_scenario_or_throw(path);
  if (change) change(sc);
  Diagnostics d;
  std::optional<MissionModel> m = MissionModel::load(testing::bundle_of(mission), sc.map_path, d);
  EXPECT_TRUE(m) << render_to_string(d);
  backends::KinematicBackend backend(sc);
  ScenarioRun r;
  // One log per test (ctest runs tests in parallel processes).
  r.log_path = std::string(VRPC_BINARY_DIR) + "/test_executive_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".jsonl";
  {
    EventLog log(r.log_path);
    log.set_keep(true);
    RunOptions opt;
    opt.cycles = cycles;
    opt.time_limit = 400;
    Executive ex(*m, backend, log, opt);
    r.outcome = ex.run();
    r.events = log.events();
  }
  return r;
}

/// Index of the first event of `type` after `from` for which `pred` holds; -1 if none.
int find(const ScenarioRun& r, const std::string& type, std::function<bool(const json&)> pred = {},
         int from = 0) {
  for (int i = from; i < static_cast<int>(r.events.size()); ++i)
    if (r.events[i]["type"] == type && (!pred || pred(r.events[i]))) return i;
  return -1;
}

bool in_region_c(const json& at) {
  return at[0].template get<double>() > 12 && at[1].template get<double>() > 3;
}

TEST(Scenario, HospitalGateDeclinesDoctorInBThenFindsHimInCAndGreedyTakesCanA) {
  ScenarioRun r = run_scenario("hospital", "hospital_paper");
  ASSERT_EQ(r.outcome.kind, OutcomeKind::kCompleted) << r.outcome.reason;
  // The nurse first, in A.
  int nurse = find(r, "transition", [](const json& e) { return e["label"] == "{nurse^{A}}"; });
  ASSERT_GE(nurse, 0);
  // The gate: doctor_1 is not in B; the planned transition is declined.
  int declined = find(r, "declined", [](const json& e) {
    return e["guard_of"]["target"].value("id", "") == "doctor_1";
  });
  ASSERT_GT(declined, nurse);
  // The doctor transition fires only in room C, after the decline.
  int doctor = find(
      r, "transition", [](const json& e) { return e["label"] == "{doctor^{B | C}}"; }, declined);
  ASSERT_GT(doctor, declined);
  EXPECT_TRUE(in_region_c(r.events[doctor]["at"])) << r.events[doctor].dump();
  // No doctor transition ever fired outside C (the gate never let one through in B).
  for (const json& e : r.events) {
    if (e["type"] == "transition" && e["label"] == "{doctor^{B | C}}") {
      EXPECT_TRUE(in_region_c(e["at"])) << e.dump();
    }
  }
  // The second can a (unknown to the map) is found by perception ...
  int can_a = find(r, "world", [](const json& e) {
    return e["change"] == "new" && e["class"] == "can" && e["at"][0].template get<double>() > 14;
  });
  ASSERT_GE(can_a, 0);
  std::string can_a_id = r.events[can_a]["id"];
  // ... and the greedy rule takes it over the map's can b.
  int greedy = find(r, "rebind", [&](const json& e) {
    return e["rule"] == "greedy" && e["from"].value("id", "") == "b" &&
           e["to"].value("id", "") == can_a_id;
  });
  ASSERT_GE(greedy, 0);
  EXPECT_LT(r.events[greedy]["d_new"].template get<double>(),
            r.events[greedy]["d_old"].template get<double>());
  int can_fired = find(
      r, "transition", [](const json& e) { return e["label"] == "{can}"; }, greedy);
  ASSERT_GT(can_fired, greedy);
  EXPECT_GT(r.events[can_fired]["at"][0].template get<double>(),
            13.5);  // at can a, not at b (x 12)
  EXPECT_GE(r.outcome.accepting_visits, 2);

  // The log passes the independent trace check.
  verify::TraceCheck c = verify::check_trace_file(r.log_path, testing::bundle_of("hospital"));
  ASSERT_TRUE(c.verdict) << render_to_string(c.diags);
  EXPECT_TRUE(c.verdict->ok()) << c.verdict->violations.front();
  EXPECT_EQ(c.verdict->accepting_visits, r.outcome.accepting_visits);
}

TEST(Scenario, LabExplorationFindsWaterAndBagInAAndThePersonInB) {
  ScenarioRun r = run_scenario("lab", "lab_paper");
  ASSERT_EQ(r.outcome.kind, OutcomeKind::kCompleted) << r.outcome.reason;
  // Neither prior is where the map says: both are found missing (gate).
  for (const char* id : {"bag_1", "water_1"})
    EXPECT_GE(
        find(r, "world", [&](const json& e) { return e["change"] == "missing" && e["id"] == id; }),
        0)
        << id;
  // Exploration finds both in area A (x < 5, y < 4) ...
  for (const char* cls : {"bag", "water"}) {
    int found = find(r, "world", [&](const json& e) {
      return e["change"] == "new" && e["class"] == cls && e["at"][0].template get<double>() < 5 &&
             e["at"][1].template get<double>() < 4;
    });
    EXPECT_GE(found, 0) << cls;
  }
  EXPECT_GE(find(r, "explore"), 0);
  // ... both fire there, then the person fires in B.
  int water = find(r, "transition", [](const json& e) { return e["label"] == "{water}"; });
  int bag = find(r, "transition", [](const json& e) { return e["label"] == "{bag}"; });
  ASSERT_GE(water, 0);
  ASSERT_GE(bag, 0);
  for (int i : {water, bag})
    EXPECT_LT(r.events[i]["at"][0].template get<double>(), 5) << r.events[i].dump();
  int human = find(r, "transition", [](const json& e) { return e["label"] == "{human^{A | B}}"; });
  ASSERT_GT(human, std::max(water, bag));
  EXPECT_GT(r.events[human]["at"][0].template get<double>(), 5);  // in B
  EXPECT_TRUE(r.events[human].value("accepting", false));

  verify::TraceCheck c = verify::check_trace_file(r.log_path, testing::bundle_of("lab"));
  ASSERT_TRUE(c.verdict) << render_to_string(c.diags);
  EXPECT_TRUE(c.verdict->ok());
  EXPECT_TRUE(c.verdict->good_prefix);
}

TEST(Scenario, APatientBesideHerMapPlaceIsFacedAndFoundAgain) {
  // The resting patient of ward E stands up to 0.9 m from where the map says (within her
  // radius). At (15.9, 14.7) perception found her place empty on the way, the gate refused her,
  // and when the look-around in E saw her again she stayed refused: infeasible (before 2026-12-12
  // session 4). Near (15.5, 14.2), in a Monte Carlo world, the robot had stopped by the map's
  // point facing it with her out of view; it now faces where she was seen.
  for (const world::Point at : {world::Point{15.5, 14.2}, world::Point{15.9, 14.7}}) {
    ScenarioRun r =
        run_scenario("hospital_large", "hospital_large", 1, [&](backends::Scenario& sc) {
          for (backends::SimInstance& si : sc.instances)
            if (si.id == "patient_2") si.position = at;
        });
    EXPECT_EQ(r.outcome.kind, OutcomeKind::kCompleted)
        << "patient at (" << at.x << ", " << at.y << "): " << r.outcome.reason;
  }
}

TEST(Scenario, ANurseBehindABlockedDoorIsNotRetriedForever) {
  // A bin (r 0.2 m) stands in the door of room A: the nurse inside can be seen past it but the
  // robot (footprint r 0.35 m) cannot get through. The run must end with a negative answer, not
  // wander until the time limit (before 2026-12-12 session 4's refusal rules it did: refused as
  // unreachable, seen again, retried, ... timeout at 400 s).
  ScenarioRun r = run_scenario("hospital", "hospital_paper", 1, [](backends::Scenario& sc) {
    backends::SimInstance bin;
    bin.id = "door_bin";
    bin.object_class = "can";
    bin.position = {3.0, 2.75};
    bin.shape = backends::Shape::cylinder(0.2, 0.6);
    sc.instances.push_back(bin);
  });
  EXPECT_NE(r.outcome.kind, OutcomeKind::kCompleted) << r.outcome.reason;
  EXPECT_NE(r.outcome.kind, OutcomeKind::kTimeout) << r.outcome.reason;
  EXPECT_LT(r.outcome.time, 300) << r.outcome.reason;
}

TEST(Scenario, BusyCorridorCompletesAroundWalkingPeople) {
  ScenarioRun r = run_scenario("hospital", "hospital_busy");
  EXPECT_EQ(r.outcome.kind, OutcomeKind::kCompleted) << r.outcome.reason;
  // Moving people were seen.
  bool moving = false;
  for (const json& e : r.events)
    if (e["type"] == "detections")
      for (const json& o : e["objects"]) moving |= o["moving"].get<bool>();
  EXPECT_TRUE(moving);
}

TEST(Scenario, TheLogIsOneCompleteEventPerLine) {
  ScenarioRun r = run_scenario("lab", "lab_paper");
  std::ifstream in(r.log_path);
  std::string line;
  std::size_t lines = 0;
  while (std::getline(in, line)) {
    json e = json::parse(line);  // every line is one complete event
    EXPECT_TRUE(e.contains("t") && e.contains("type"));
    ++lines;
  }
  EXPECT_EQ(lines, r.events.size());
  EXPECT_EQ(r.events.front()["type"], "run_start");
  EXPECT_EQ(r.events.back()["type"], "outcome");
}

}  // namespace
}  // namespace vrpc::executive

namespace vrpc::executive {
namespace {

// Faults (detector misses and false positives, a person standing in a
// doorway, a can that vanishes after it was seen): each run completes, and
// its log passes the independent trace check.
TEST(Scenario, FaultsRecoverAndKeepTheLogValid) {
  for (const char* name : {"hospital_noisy", "hospital_doorway", "hospital_vanish"}) {
    SCOPED_TRACE(name);
    ScenarioRun r = run_scenario("hospital", name);
    EXPECT_EQ(r.outcome.kind, OutcomeKind::kCompleted) << r.outcome.reason;
    EXPECT_EQ(r.events.back()["type"], "outcome");
    verify::TraceCheck c = verify::check_trace_file(r.log_path, testing::bundle_of("hospital"));
    ASSERT_TRUE(c.verdict) << render_to_string(c.diags);
    EXPECT_TRUE(c.verdict->ok());
    if (std::string(name) == "hospital_vanish") {
      // The can b was seen, then vanished: the gate finds it missing and
      // another can is used.
      EXPECT_GE(find(r, "world",
                     [](const json& e) { return e["id"] == "b" && e["change"] == "missing"; }),
                0);
    }
  }
}

}  // namespace
}  // namespace vrpc::executive
