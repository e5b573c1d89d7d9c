// Property test of issue 17 over random missions (tests/support/mission_gen.h)
// on the three shipped maps, fixed seeds: every bundle compile writes
// verifies and lints clean, and every `no plan (infeasible)` is confirmed by
// the map-restricted automaton and the reference planner
// (tests/support/mission_property.h says what each check is worth). The
// larger run is bench_missions (docs/BENCHMARKS.md).
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "compiler/world/map_loader.h"
#include "tests/support/mission_gen.h"
#include "tests/support/mission_property.h"

namespace vrpc::testing {
namespace {

struct MapCase {
  const char* map;
  std::uint64_t seed;
  int missions;
};

class RandomMissions : public ::testing::TestWithParam<MapCase> {};

TEST_P(RandomMissions, CompileVerifyAndLintGiveOneAnswer) {
  const MapCase c = GetParam();
  const std::string map_path = std::string(VRPC_SOURCE_DIR) + "/maps/" + c.map + ".yaml";
  world::MapParse mp = world::load_map_file(map_path);
  ASSERT_TRUE(mp.map) << render_to_string(mp.diags);
  world::World w(std::move(*mp.map));
  std::mt19937_64 rng(c.seed);
  std::map<MissionAnswer, int> count;
  for (int i = 0; i < c.missions; ++i) {
    GeneratedMission m = random_mission(rng, w.names(), map_path);
    std::string spec = std::string(VRPC_BINARY_DIR) + "/property_" + c.map + "_" +
                       std::to_string(i) + ".mission";
    std::ofstream(spec) << m.text;
    MissionCheck r = check_mission(spec, w);
    ++count[r.answer];
    std::string all;
    for (const std::string& x : r.disagreements) all += x + "\n";
    EXPECT_TRUE(r.disagreements.empty()) << "mission " << i << ": task " << m.task << "\n" << all;
  }
  std::printf("[property] %s: %d missions, %d bundles, %d infeasible, %d timeouts\n", c.map,
              c.missions, count[MissionAnswer::kBundle], count[MissionAnswer::kInfeasible],
              count[MissionAnswer::kTimeout]);
  EXPECT_GT(count[MissionAnswer::kBundle], 0);
}

INSTANTIATE_TEST_SUITE_P(ShippedMaps, RandomMissions,
                         ::testing::Values(MapCase{"hospital", 17, 40}, MapCase{"lab", 18, 40},
                                           MapCase{"hospital_large", 19, 24}),
                         [](const auto& info) { return std::string(info.param.map); });

}  // namespace
}  // namespace vrpc::testing
