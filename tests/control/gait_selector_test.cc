// The gait rule: stairs → walk at once; a resting person nearby → walk; several moving people
// → trot; hysteresis on distances and a hold time against chatter.
#include "runtime/control/gait_selector.h"

#include <gtest/gtest.h>

namespace vrpc::control {
namespace {

SceneObservation stairs_at(double d) {
  SceneObservation o;
  o.stairs_ahead = d;
  o.stairs_name = "stairs_1";
  return o;
}

TEST(GaitSelector, StairsAheadSwitchToWalkAtOnce) {
  GaitSelector s;
  EXPECT_EQ(s.update({}, 0).gait, GaitKind::kTrot);
  EXPECT_EQ(s.update(stairs_at(3.0), 0.1).gait, GaitKind::kTrot);  // still far
  const GaitDecision d = s.update(stairs_at(1.2), 0.2);
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(d.gait, GaitKind::kWalk);
  EXPECT_EQ(d.reason, "stairs 'stairs_1' 1.2 m ahead");
  EXPECT_EQ(s.update(stairs_at(0), 1.0).reason, "stairs 'stairs_1' under the robot");
}

TEST(GaitSelector, LeavingTheStairsNeedsTheMarginAndTheHoldTime) {
  GaitSelector s;
  s.update(stairs_at(1.0), 0);
  ASSERT_EQ(s.current(), GaitKind::kWalk);
  EXPECT_EQ(s.update(stairs_at(1.8), 1).gait, GaitKind::kWalk);  // within 1.5 + 0.5
  EXPECT_EQ(s.update(stairs_at(2.5), 2).gait, GaitKind::kWalk);  // beyond, but not held yet
  EXPECT_EQ(s.update(stairs_at(2.5), 2.5).gait, GaitKind::kWalk);
  EXPECT_EQ(s.update({}, 3.1).gait, GaitKind::kWalk);  // held past hold_time: leaving walk waits 3 s
  EXPECT_EQ(s.update({}, 4.9).gait, GaitKind::kWalk);
  const GaitDecision d = s.update({}, 5.1);
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(d.gait, GaitKind::kTrot);
}

TEST(GaitSelector, AWalkForARestingPersonIsNotLeftForAMomentsAbsence) {
  GaitSelector s;
  SceneObservation resting;
  resting.people.push_back({1.5, false, 5.0});
  s.update(resting, 0);
  s.update(resting, 1.2);
  ASSERT_EQ(s.current(), GaitKind::kWalk);
  // Out of view for 2 s (the robot turns away), then seen again: no switch at all.
  int changes = 0;
  for (double t = 1.4; t < 3.4; t += 0.2) changes += s.update({}, t).changed;
  changes += s.update(resting, 3.4).changed;
  EXPECT_EQ(changes, 0);
  EXPECT_EQ(s.current(), GaitKind::kWalk);
}

TEST(GaitSelector, ARestingPersonNearbyMeansWalk) {
  GaitSelector s;
  SceneObservation o;
  o.people.push_back({2.0, false, 1.0});  // still for 1 s only: not resting yet
  EXPECT_EQ(s.update(o, 0).gait, GaitKind::kTrot);
  o.people[0].still_for = 3.5;
  EXPECT_EQ(s.update(o, 1).gait, GaitKind::kTrot);  // wants walk, hold time running
  const GaitDecision d = s.update(o, 2.1);
  EXPECT_EQ(d.gait, GaitKind::kWalk);
  EXPECT_EQ(d.reason, "resting person at 2.0 m (stay quiet)");
  // A resting person far away does not count.
  GaitSelector far;
  SceneObservation o2;
  o2.people.push_back({5.0, false, 10.0});
  far.update(o2, 0);
  EXPECT_EQ(far.update(o2, 5).gait, GaitKind::kTrot);
}

TEST(GaitSelector, SeveralMovingPeopleMeanTrot) {
  GaitSelector s({}, GaitKind::kWalk);
  SceneObservation o;
  o.people = {{1.5, true, 0}, {2.5, true, 0}};
  s.update(o, 0);
  EXPECT_EQ(s.update(o, 1.5).gait, GaitKind::kWalk);  // leaving walk waits leave_walk_time
  const GaitDecision d = s.update(o, 3.1);
  EXPECT_EQ(d.gait, GaitKind::kTrot);
  EXPECT_EQ(d.reason, "2 moving people within 3.0 m");
  // Stairs win over moving people.
  SceneObservation both = o;
  both.stairs_ahead = 0.5;
  EXPECT_EQ(s.update(both, 3.2).gait, GaitKind::kWalk);
}

TEST(GaitSelector, AFlickeringObservationDoesNotChatter) {
  GaitSelector s;
  SceneObservation resting;
  resting.people.push_back({2.0, false, 5.0});
  int changes = 0;
  for (int i = 0; i < 20; ++i)
    changes += s.update(i % 2 ? resting : SceneObservation{}, 0.3 * i).changed;
  EXPECT_EQ(changes, 0);
  EXPECT_EQ(s.current(), GaitKind::kTrot);
}

}  // namespace
}  // namespace vrpc::control
