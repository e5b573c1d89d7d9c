#include "runtime/perception/drift.h"

#include <gtest/gtest.h>

#include <random>

namespace vrpc::perception {
namespace {

TEST(Drift, StaticNoisyTrackIsJitterAndItsPositionIsSmoothed) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0, 0.04);  // 4 cm per-frame jitter
  DriftClassifier d;
  const Eigen::Vector3d truth(2, 1, 0.9);
  int moving_frames = 0;
  double max_err = 0;
  for (int i = 0; i < 100; ++i) {  // 10 s at 10 Hz
    d.add(0.1 * i, truth + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    const DriftState s = d.state();
    if (s.moving) ++moving_frames;
    if (i >= 10) max_err = std::max(max_err, (s.position - truth).head<2>().norm());
  }
  EXPECT_EQ(moving_frames, 0);
  EXPECT_LT(d.state().speed, 0.25);
  EXPECT_LT(max_err,
            0.04);  // smoothing beats the 4 cm per-sample noise (std of the 2D error ~5.6 cm)
  EXPECT_EQ(d.state().samples, 11);
}

TEST(Drift, WalkingTrackIsMovingWithItsVelocity) {
  std::mt19937 rng(43);
  std::normal_distribution<double> noise(0, 0.04);
  DriftClassifier d;
  const Eigen::Vector2d v(0.8, -0.6);  // 1 m/s
  for (int i = 0; i < 30; ++i) {
    const double t = 0.1 * i;
    const Eigen::Vector2d p = Eigen::Vector2d(1, 1) + v * t;
    d.add(t, Eigen::Vector3d(p.x() + noise(rng), p.y() + noise(rng), 1.0));
    if (i == 1) {
      EXPECT_FALSE(d.state().moving);  // too little history
    }
  }
  const DriftState s = d.state();
  EXPECT_TRUE(s.moving);
  EXPECT_NEAR(s.speed, 1.0, 0.15);
  EXPECT_NEAR(s.velocity.x(), 0.8, 0.15);
  EXPECT_NEAR(s.velocity.y(), -0.6, 0.15);
  // The smoothed position is at the latest time, not lagging half a window.
  const Eigen::Vector2d now = Eigen::Vector2d(1, 1) + v * 2.9;
  EXPECT_LT((s.position.head<2>() - now).norm(), 0.06);
}

TEST(Drift, SlowDriftBelowThresholdIsJitter) {
  DriftClassifier d;
  for (int i = 0; i < 30; ++i) d.add(0.1 * i, Eigen::Vector3d(0.1 * 0.1 * i, 0, 0));  // 0.1 m/s
  EXPECT_FALSE(d.state().moving);
  EXPECT_NEAR(d.state().speed, 0.1, 1e-9);
}

}  // namespace
}  // namespace vrpc::perception
