// A slice of bench_runtime_missions in ctest: random missions over the
// shipped maps and two generated ones are compiled, verified and run in
// randomized worlds; every run is judged against the oracle (issue 17's
// "Must show"). Fixed seeds.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/support/runtime_trial.h"

namespace vrpc::testing {
namespace {

void expect_sound(const TrialStats& s) {
  for (const TrialFailure& f : s.failures)
    ADD_FAILURE() << f.map << ": '" << f.task << "' world " << f.world << ": " << f.outcome << " — "
                  << f.reason;
  EXPECT_EQ(s.unverified, 0);
  EXPECT_EQ(s.errors, 0);
  EXPECT_EQ(s.violated_motion, 0);
  EXPECT_EQ(s.completed_infeasible, 0);
  EXPECT_EQ(s.completed_feasible, s.feasible);
}

void print(const char* what, const TrialStats& s) {
  std::printf("%s: %d missions, %d bundles (%d infeasible, %d timeouts), %d runs, %d/%d feasible "
              "completed, %d violated (world), %ld shield, %.1f s\n",
              what, s.missions, s.bundles, s.infeasible, s.timeouts, s.runs, s.completed_feasible,
              s.feasible, s.violated_world, s.shield, s.seconds);
}

TrialOptions options(int missions, int worlds, std::uint64_t seed) {
  TrialOptions o;
  o.missions = missions;
  o.worlds = worlds;
  o.seed = seed;
  o.iterations = 3000;
  o.time_limit = 400;
  o.work_dir = std::string(VRPC_BINARY_DIR) + "/test_mission_runs";
  return o;
}

TEST(MissionRuns, RandomMissionsOnTheShippedMaps) {
  TrialStats all;
  for (const TrialWorld& w : shipped_worlds(VRPC_SOURCE_DIR)) all.add(run_trial(w, options(3, 4, 11)));
  print("shipped maps", all);
  EXPECT_GE(all.bundles, 5);
  expect_sound(all);
}

TEST(MissionRuns, RandomMissionsOnGeneratedMaps) {
  TrialStats all;
  for (const TrialWorld& w :
       generated_worlds(std::string(VRPC_BINARY_DIR) + "/test_mission_runs", 3, 2))
    all.add(run_trial(w, options(3, 4, 5)));
  print("generated maps", all);
  EXPECT_GE(all.bundles, 3);
  expect_sound(all);
}

}  // namespace
}  // namespace vrpc::testing
