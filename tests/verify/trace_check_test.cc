// verify --trace on synthetic logs of the hospital bundle (its NBA:
// 0 -{}-> 3 -nurse-> 2 -doctor-> 1 -can-> 0, state 0 accepting): every run
// at once, the most accepting visits, `switch` events, `completed` claims.
#include "verify/trace_check.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace vrpc::verify {
namespace {

using nlohmann::json;

const std::string kBundle = std::string(VRPC_SOURCE_DIR) + "/tests/report/data/hospital.bundle.json";

/// Writes a log: run_start from the bundle, then `events` (each {type, ...}), then the outcome.
std::string write_log(const std::string& name, const std::vector<json>& events,
                      const std::string& outcome, int cycles = 1) {
  std::ifstream in(kBundle);
  json b = json::parse(in);
  std::string path = std::string(VRPC_BINARY_DIR) + "/trace_check_" + name + ".jsonl";
  std::ofstream out(path);
  out << json{{"t", 0.0},
              {"type", "run_start"},
              {"format", "vrpc-run"},
              {"version", 1},
              {"map_sha256", b["map"]["sha256"]},
              {"nba_hoa", b["nba"]["hoa"]},
              {"cycles", cycles}}
             .dump()
      << "\n";
  double t = 0;
  for (json e : events) {
    e["t"] = t += 0.5;
    out << e.dump() << "\n";
  }
  out << json{{"t", t + 0.5}, {"type", "outcome"}, {"outcome", outcome}}.dump() << "\n";
  return path;
}

json label(std::uint64_t bits) { return {{"type", "label"}, {"bits", bits}, {"label", "?"}}; }
json transition(int from, int to) {
  return {{"type", "transition"}, {"from", from}, {"to", to}, {"label", "?"}};
}

/// A cycle of the mission: nurse, doctor, can (an accepting visit), then leaving the can.
std::vector<json> cycle() {
  return {label(1), transition(3, 2), label(2), transition(2, 1), label(4), transition(1, 0),
          label(0), transition(0, 3)};
}

TEST(TraceCheck, CountsTheAcceptingVisitsOfTheRunsAndAcceptsTheCompletedClaim) {
  std::vector<json> ev{label(0), transition(0, 3)};
  for (int k = 0; k < 2; ++k)
    for (const json& e : cycle()) ev.push_back(e);
  TraceCheck c = check_trace_file(write_log("two_cycles", ev, "completed"), kBundle);
  ASSERT_TRUE(c.verdict) << render_to_string(c.diags);
  EXPECT_TRUE(c.verdict->ok()) << c.verdict->violations.front();
  EXPECT_EQ(c.verdict->accepting_visits, 2);
  EXPECT_EQ(c.verdict->final_state, 3);
}

TEST(TraceCheck, ACompletedRunNeedsTheVisitsTheCyclesAskFor) {
  std::vector<json> ev{label(0), transition(0, 3)};
  for (const json& e : cycle()) ev.push_back(e);
  TraceCheck c = check_trace_file(write_log("one_cycle_of_two", ev, "completed", 2), kBundle);
  ASSERT_TRUE(c.verdict);
  ASSERT_FALSE(c.verdict->ok());
  EXPECT_NE(c.verdict->violations.front().find("made 1"), std::string::npos)
      << c.verdict->violations.front();
}

TEST(TraceCheck, ASwitchMustGoToAStateSomeRunIsIn) {
  // After {} the only run is in 3: a switch to 2 is no run of the word.
  std::vector<json> bad{label(0), transition(0, 3), {{"type", "switch"}, {"from", 3}, {"to", 2}}};
  TraceCheck c = check_trace_file(write_log("bad_switch", bad, "timeout"), kBundle);
  ASSERT_TRUE(c.verdict);
  ASSERT_FALSE(c.verdict->ok());
  EXPECT_NE(c.verdict->violations.front().find("switch"), std::string::npos);
  // A switch to the state the runs are in is fine, and stands for the run's move on the letter.
  std::vector<json> good{label(0), {{"type", "switch"}, {"from", 0}, {"to", 3}}, label(1),
                         transition(3, 2)};
  TraceCheck g = check_trace_file(write_log("good_switch", good, "timeout"), kBundle);
  ASSERT_TRUE(g.verdict);
  EXPECT_TRUE(g.verdict->ok()) << g.verdict->violations.front();
  EXPECT_EQ(g.verdict->final_state, 2);
}

}  // namespace
}  // namespace vrpc::verify
