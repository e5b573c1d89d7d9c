// The shield (runtime/executive/shield.h) on the hospital with G !B: a
// motion that could carry the footprint centre into B before the robot can
// stop is refused, naming the letter; one away from B, or far enough, is not.
#include "runtime/executive/shield.h"

#include <gtest/gtest.h>

#include "fixtures.h"
#include "runtime/executive/nba_runs.h"

namespace vrpc::executive {
namespace {

struct Fixture {
  MissionModel m;
  NavGrid grid;
  LabelField field;
  Knowledge k;
  Product product;
  Fixture()
      : m(testing::model_at(
            testing::bundle_for_task("shield_gb", "G F A & G F C & G !B", testing::map_of("hospital")))),
        grid(m.world()),
        field(m, grid),
        k(m),
        product(m, field, grid) {
    field.update(k);
    product.refresh();
  }
  /// The states some run is in after reading the letter at x from the start.
  std::vector<State> states_at(world::Point x) {
    NbaRuns runs(m);
    runs.read(field.at(x).may);
    return runs.states();
  }
};

TEST(Shield, RefusesAMotionThatCouldEnterAForbiddenRoomBeforeStopping) {
  Fixture f;
  const backends::MotionEnvelope env{1.0, 1.5, 0.01};
  const int b = f.m.prop_index("B");
  ASSERT_GE(b, 0);
  // Below B's door (x 8.4..9.6, B starts at y 3): heading north at 0.8 m/s.
  world::Point x{9.0, 2.8};
  std::vector<State> s = f.states_at(x);
  Letter here = f.field.at(x).may;
  std::optional<ShieldHit> hit = shield_check(f.product, f.field, s, here, x, {0, 0.8}, 0.05, env);
  ASSERT_TRUE(hit.has_value());
  EXPECT_TRUE((hit->letter >> b) & 1);
  EXPECT_NEAR(hit->where.y, 3.0, 0.02);
  // South, away from B: fine. Standing: fine.
  EXPECT_FALSE(shield_check(f.product, f.field, s, here, x, {0, -0.8}, 0.05, env));
  EXPECT_FALSE(shield_check(f.product, f.field, s, here, x, {0, 0}, 0.05, env));
  // Farther from B the same speed stops in time (0.04 m + 0.21 m braking).
  world::Point y{9.0, 2.6};
  EXPECT_FALSE(shield_check(f.product, f.field, f.states_at(y), f.field.at(y).may, y, {0, 0.8}, 0.05, env));
  // Slower braking (the MuJoCo envelope) needs more room: 0.04 + 0.53 m.
  const backends::MotionEnvelope legged{0.35, 0.6, 0.15};
  EXPECT_TRUE(shield_check(f.product, f.field, f.states_at(y), f.field.at(y).may, y, {0, 0.8}, 0.05, legged));
  // Passing B's door along the corridor: the tracking margin decides.
  world::Point z{8.0, 2.9};
  EXPECT_FALSE(shield_check(f.product, f.field, f.states_at(z), f.field.at(z).may, z, {0.8, 0}, 0.05, env));
  EXPECT_TRUE(shield_check(f.product, f.field, f.states_at(z), f.field.at(z).may, z, {0.8, 0}, 0.05, legged));
}

TEST(Shield, LetsALetterThroughThatTheTaskAllows) {
  // Entering C (G F C) from its door is a letter the runs can take.
  Fixture f;
  const backends::MotionEnvelope env{1.0, 1.5, 0.01};
  world::Point x{15.0, 2.8};
  EXPECT_FALSE(shield_check(f.product, f.field, f.states_at(x), f.field.at(x).may, x, {0, 0.8}, 0.05, env));
}

}  // namespace
}  // namespace vrpc::executive
