// Leg kinematics against the model's figures: the stance height, a finite-difference Jacobian,
// and inverse ∘ forward = identity over the workspace (seeded random joint angles).
#include "runtime/control/leg_kinematics.h"

#include <gtest/gtest.h>

#include <random>

namespace vrpc::control {
namespace {

TEST(LegKinematics, StanceFootIsUnderTheThighJointAtTheStandingHeight) {
  const LegKinematics k;
  const model::A1Description& d = k.description();
  const Eigen::Vector3d q(d.stand_q[0], d.stand_q[1], d.stand_q[2]);
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d f = k.foot(leg, q);
    const Eigen::Vector3d sh = k.shoulder(leg);
    EXPECT_NEAR(f.x(), sh.x(), 1e-9) << leg;
    EXPECT_NEAR(f.y(), sh.y(), 1e-9) << leg;
    EXPECT_NEAR(-f.z() + d.foot_radius, model::standing_height(d), 1e-9) << leg;
  }
  EXPECT_GT(k.foot(0, q).y(), 0);  // LF is on the left
  EXPECT_LT(k.foot(2, q).x(), 0);  // RH is behind
}

TEST(LegKinematics, JacobianMatchesFiniteDifferences) {
  const LegKinematics k;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 50; ++trial) {
    const int leg = trial % 4;
    const Eigen::Vector3d q(u(rng), 0.9 + u(rng), -1.8 + u(rng));
    const Eigen::Matrix3d j = k.jacobian(leg, q);
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d dq = Eigen::Vector3d::Zero();
      dq[c] = 1e-6;
      const Eigen::Vector3d fd = (k.foot(leg, q + dq) - k.foot(leg, q - dq)) / 2e-6;
      EXPECT_LT((fd - j.col(c)).norm(), 1e-6) << "leg " << leg << " column " << c;
    }
  }
}

TEST(LegKinematics, InverseUndoesForward) {
  const LegKinematics k;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int trial = 0; trial < 200; ++trial) {
    const int leg = trial % 4;
    const Eigen::Vector3d q(u(rng), 0.9 + u(rng), -1.7 + u(rng) / 2);
    const Eigen::Vector3d back = k.inverse(leg, k.foot(leg, q));
    EXPECT_LT((back - q).norm(), 1e-6) << "leg " << leg << " q " << q.transpose();
  }
}

}  // namespace
}  // namespace vrpc::control
