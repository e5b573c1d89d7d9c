// Swing trajectory end points, clearance and velocity (finite differences); Raibert footholds.
#include "runtime/control/swing_trajectory.h"

#include <gtest/gtest.h>

namespace vrpc::control {
namespace {

TEST(SwingTrajectory, StartsAndEndsAtRestAndClearsTheHigherEnd) {
  SwingTrajectory t;
  t.start = {0, 0, 0.02};
  t.end = {0.2, 0.01, 0.12};  // onto a 10 cm step
  t.height = 0.08;
  t.duration = 0.3;
  EXPECT_LT((t.position(0) - t.start).norm(), 1e-12);
  EXPECT_LT((t.position(1) - t.end).norm(), 1e-12);
  EXPECT_LT(t.velocity(0).norm(), 1e-12);
  EXPECT_LT(t.velocity(1).norm(), 1e-9);
  EXPECT_NEAR(t.position(0.5).z(), 0.12 + 0.08, 1e-12);
  for (double s = 0.05; s < 1; s += 0.1) {
    const Eigen::Vector3d fd = (t.position(s + 1e-6) - t.position(s - 1e-6)) / 2e-6 / t.duration;
    EXPECT_LT((fd - t.velocity(s)).norm(), 1e-5) << s;
  }
}

TEST(RaibertFoothold, StepsAheadWithSpeedAndCorrectsLag) {
  FootholdInput in;
  in.shoulder_at_touchdown = {0.2, 0.13, 0.3};
  in.velocity = {0.5, 0, 0};
  in.velocity_cmd = {0.5, 0, 0};
  in.stance_duration = 0.3;
  in.gain = 0.05;
  EXPECT_NEAR(raibert_foothold(in).x(), 0.2 + 0.075, 1e-12);
  in.velocity_cmd = {0.7, 0, 0};  // too slow: step shorter to speed up
  EXPECT_NEAR(raibert_foothold(in).x(), 0.2 + 0.075 - 0.01, 1e-12);
  in.velocity = {5, 0, 0};  // clamped
  EXPECT_NEAR((raibert_foothold(in) - in.shoulder_at_touchdown).head<2>().norm(), in.max_step,
              1e-12);
}

TEST(RaibertFoothold, StrideFromCommandReachesForwardWhenSlowed) {
  FootholdInput in;
  in.shoulder_at_touchdown = {0, 0, 0.3};
  in.velocity = {0, 0, 0};  // stalled on a step
  in.velocity_cmd = {0.3, 0, 0};
  in.stance_duration = 0.9;
  in.gain = 0.08;
  EXPECT_NEAR(raibert_foothold(in).x(), -0.024, 1e-12);
  in.stride_from_command = true;
  EXPECT_NEAR(raibert_foothold(in).x(), 0.135 - 0.024, 1e-12);
}

}  // namespace
}  // namespace vrpc::control
