// The random mission generator: deterministic per seed, every pattern and
// both binding shapes drawn, every mission a well-formed mission file whose
// names the map resolves.
#include "tests/support/mission_gen.h"

#include <gtest/gtest.h>

#include <set>

#include "compiler/spec/parse.h"
#include "compiler/world/map_loader.h"

namespace vrpc::testing {
namespace {

world::MapNames hospital() {
  world::MapParse r =
      world::load_map_file(std::string(VRPC_SOURCE_DIR) + "/maps/hospital.yaml");
  EXPECT_TRUE(r.map) << render_to_string(r.diags);
  return world::MapNames::of(*r.map);
}

TEST(MissionGen, SameSeedSameMissions) {
  world::MapNames names = hospital();
  std::mt19937_64 a(42), b(42), c(43);
  std::string sa, sb, sc;
  for (int i = 0; i < 20; ++i) {
    sa += random_mission(a, names, "m.yaml").text;
    sb += random_mission(b, names, "m.yaml").text;
    sc += random_mission(c, names, "m.yaml").text;
  }
  EXPECT_EQ(sa, sb);
  EXPECT_NE(sa, sc);
}

TEST(MissionGen, MissionsUseEveryPatternAndResolveOnTheMap) {
  world::MapNames names = hospital();
  std::mt19937_64 rng(7);
  std::set<MissionPattern> seen;
  bool bound_or = false, bound_not = false;
  for (int i = 0; i < 300; ++i) {
    GeneratedMission m = random_mission(rng, names, "../maps/hospital.yaml");
    ASSERT_GE(m.parts.size(), 1u);
    ASSERT_LE(m.parts.size(), 4u);
    ASSERT_EQ(m.parts.size(), m.patterns.size());
    seen.insert(m.patterns.begin(), m.patterns.end());
    spec::MissionParse p = spec::parse_mission(std::make_shared<const SourceFile>("r.mission", m.text));
    ASSERT_TRUE(p.mission) << m.text << render_to_string(p.diags);
    EXPECT_EQ(p.mission->task, m.formula) << m.text;
    EXPECT_EQ(p.mission->conjuncts.size(), m.parts.size()) << m.text;
    for (ltl::Formula ap : ltl::atomic_propositions(m.formula)) {
      EXPECT_EQ(names.check_proposition(ap.prop()), "") << m.text;
      if (ap.prop().is_bound_object()) {
        ltl::Formula b = ap.prop().binding;
        bound_not = bound_not || b.kind() == ltl::Op::kNot;
        bound_or = bound_or || b.kind() == ltl::Op::kOr;
      }
    }
  }
  EXPECT_EQ(seen.size(), kMissionPatterns);
  EXPECT_TRUE(bound_or);
  EXPECT_TRUE(bound_not);
}

TEST(MissionGen, RefusesAMapWithoutRegions) {
  std::mt19937_64 rng(1);
  EXPECT_THROW(random_mission(rng, world::MapNames{}, "m.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace vrpc::testing
