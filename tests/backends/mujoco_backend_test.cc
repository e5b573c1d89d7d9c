// The MuJoCo A1 under the locomotion controller (short, deterministic runs): standing stays up,
// trot moves forward at about the command, and trot → walk → trot switches at phase boundaries
// without a fall.
#include "runtime/backends/mujoco_backend.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vrpc::backends {
namespace {

/// Runs `sim` for `seconds` in 20 ms frames; false on a fall.
bool run_for(MujocoBackend& sim, double seconds) {
  const double end = sim.time() + seconds;
  while (sim.time() < end - 1e-9)
    if (sim.step(0.02) == StepStatus::kFallen) return false;
  return true;
}

TEST(MujocoBackend, StandsAtTheMapStartAndKeepsItsHeight) {
  world::Map map = test_map(false);
  map.robot.start = {2.0, -1.0, 0.5};
  MujocoBackend sim(map);
  EXPECT_EQ(sim.name(), "mujoco");
  EXPECT_NEAR(sim.pose().x, 2.0, 1e-9);
  EXPECT_NEAR(sim.pose().yaw, 0.5, 1e-9);
  ASSERT_TRUE(run_for(sim, 1.0));
  const BodyState b = sim.body();
  EXPECT_NEAR(b.height, 0.27, 0.03);
  EXPECT_LT(std::abs(b.rpy.x()), 0.1);
  EXPECT_LT(std::abs(b.rpy.y()), 0.1);
  EXPECT_NEAR(sim.pose().x, 2.0, 0.1);
  EXPECT_NEAR(sim.pose().yaw, 0.5, 0.1);
  EXPECT_NEAR(sim.time(), 1.0, 1e-9);
  // MPC at 50 Hz of simulated time (plus solves at contact changes).
  const auto& st = sim.controller().stats();
  EXPECT_GE(st.mpc_ms.size(), 50u);
  EXPECT_EQ(st.mpc_failures, 0);
  EXPECT_FALSE(sim.capture().has_value());
}

TEST(MujocoBackend, TrotMovesForward) {
  MujocoBackend sim(test_map(false));
  sim.command({0.5, 0, 0});
  ASSERT_TRUE(run_for(sim, 3.0)) << "fell at " << sim.time();
  // Ramp 0.33 s, then about 0.5 m/s: well over a metre in 3 s, straight ahead.
  EXPECT_GT(sim.pose().x, 1.1);
  EXPECT_LT(std::abs(sim.pose().y), 0.25);
  EXPECT_NEAR(sim.body().vx, 0.5, 0.25);
  EXPECT_EQ(sim.gait(), control::GaitKind::kTrot);
}

TEST(MujocoBackend, TrotWalkTrotSwitchesStayUp) {
  MujocoBackend sim(test_map(false));
  sim.command({0.3, 0, 0});
  ASSERT_TRUE(run_for(sim, 1.0));
  sim.request_gait(control::GaitKind::kWalk);
  EXPECT_EQ(sim.gait(), control::GaitKind::kTrot);  // not before the cycle wraps
  ASSERT_TRUE(run_for(sim, 1.5)) << "fell after the switch to walk";
  EXPECT_EQ(sim.gait(), control::GaitKind::kWalk);
  sim.request_gait(control::GaitKind::kTrot);
  ASSERT_TRUE(run_for(sim, 1.5)) << "fell after the switch back to trot";
  EXPECT_EQ(sim.gait(), control::GaitKind::kTrot);
  EXPECT_EQ(sim.controller().stats().gait_switches, 2);
  EXPECT_GT(sim.pose().x, 0.6);
}

TEST(MujocoBackend, ReportsAFallAndStaysFallen) {
  MujocoOptions o;
  o.fall_height = 0.30;  // above the standing height: "fallen" at once
  MujocoBackend sim(test_map(false), o);
  EXPECT_EQ(sim.step(0.01), StepStatus::kFallen);
  EXPECT_TRUE(sim.fallen());
  EXPECT_EQ(sim.step(0.01), StepStatus::kFallen);
}

}  // namespace
}  // namespace vrpc::backends
