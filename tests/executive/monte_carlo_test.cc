#include "runtime/executive/monte_carlo.h"

#include <gtest/gtest.h>

#include "fixtures.h"
#include "runtime/backends/kinematic_backend.h"
#include "runtime/backends/scenario_loader.h"

namespace vrpc::executive {
namespace {

backends::Scenario scenario(const std::string& name) {
  return backends::load_scenario_or_throw(std::string(VRPC_SOURCE_DIR) + "/examples/scenarios/" +
                                          name + ".yaml");
}

TEST(MonteCarlo, DeterministicAndIndependentOfThreads) {
  MissionModel m = testing::model_of("lab");
  SimOptions o;
  o.runs = 3;
  o.seed = 11;
  o.run.time_limit = 200;
  o.jobs = 1;
  std::vector<SimRun> a = monte_carlo(m, scenario("lab_paper"), o);
  o.jobs = 2;
  int calls = 0;
  std::vector<SimRun> b = monte_carlo(m, scenario("lab_paper"), o, [&](int) { ++calls; });
  EXPECT_EQ(calls, 3);
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, static_cast<int>(i));
    EXPECT_EQ(a[i].outcome.kind, b[i].outcome.kind) << i;
    EXPECT_DOUBLE_EQ(a[i].outcome.path_length, b[i].outcome.path_length) << i;
    EXPECT_DOUBLE_EQ(a[i].oracle_length, b[i].oracle_length) << i;
  }
  // Different seeds give different worlds.
  EXPECT_NE(run_seed(11, 0), run_seed(11, 1));
  EXPECT_NE(run_seed(11, 0), run_seed(12, 0));
}

TEST(MonteCarlo, EachRunUsesTheGivenBackendOnItsVariation) {
  // The factory sees every run's varied scenario once; a backend that does not move the robot
  // makes every run time out, so the factory's backend is the one that ran.
  MissionModel m = testing::model_of("lab");
  SimOptions o;
  o.runs = 2;
  o.seed = 3;
  o.run.time_limit = 5;
  std::vector<std::uint64_t> seeds;
  o.backend = [&](const backends::Scenario& sc) -> std::unique_ptr<backends::Backend> {
    seeds.push_back(sc.seed);
    backends::Scenario frozen = sc;
    frozen.limits.max_speed = frozen.limits.max_reverse_speed = frozen.limits.max_lateral_speed = 0;
    return std::make_unique<backends::KinematicBackend>(frozen);
  };
  std::vector<SimRun> runs = monte_carlo(m, scenario("lab_paper"), o);
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_NE(seeds[0], seeds[1]);
  for (const SimRun& r : runs) {
    EXPECT_EQ(r.outcome.kind, OutcomeKind::kTimeout);
    EXPECT_LT(r.outcome.path_length, 0.01);
  }
}

TEST(MonteCarlo, OracleKnowsTheTrueWorld) {
  MissionModel m = testing::model_of("lab");
  backends::Scenario truth = scenario("lab_paper");  // water and bag in A, by the start
  backends::Scenario as_map = backends::scenario_from_map(truth.map);
  OracleVerdict near = oracle(m, truth, 1);
  OracleVerdict far = oracle(m, as_map, 1);
  EXPECT_TRUE(near.feasible);
  EXPECT_TRUE(far.feasible);
  EXPECT_TRUE(std::isfinite(near.length));
  EXPECT_TRUE(std::isfinite(far.length));
  EXPECT_LT(near.length, far.length);  // the true objects are closer to the start than the map's
  // Nothing where the task needs it: no way at all.
  backends::Scenario none = truth;
  for (backends::SimInstance& si : none.instances)
    if (si.object_class == "water") si.absent = true;
  OracleVerdict no = oracle(m, none, 1);
  EXPECT_FALSE(no.feasible);
  EXPECT_TRUE(std::isinf(no.length));
}

}  // namespace
}  // namespace vrpc::executive
