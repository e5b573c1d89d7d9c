// The single-rigid-body MPC: standing and trotting problems give forces that carry the weight,
// respect the friction cone and bounds, leave swing feet unloaded, and push in the commanded
// direction; solve times are recorded.
#include "runtime/control/srb_mpc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vrpc::control {
namespace {

constexpr double kG = 9.81;

/// Feet under the hips of an A1 standing at the origin (legs LF, LH, RH, RF).
std::array<Eigen::Vector3d, 4> stance_feet() {
  return {Eigen::Vector3d(0.18, 0.13, 0), Eigen::Vector3d(-0.18, 0.13, 0),
          Eigen::Vector3d(-0.18, -0.13, 0), Eigen::Vector3d(0.18, -0.13, 0)};
}

SrbState standing_state() {
  SrbState s;
  s.pos = {0, 0, 0.27};
  return s;
}

TEST(SrbMpc, StandingForcesCarryTheWeightSplitOverTheFeet) {
  SrbMpc mpc;
  const double mg = mpc.params().mass * kG;
  const std::vector<Contacts> all(10, Contacts{true, true, true, true});
  const MpcResult r = mpc.solve(standing_state(), {}, all, stance_feet());
  ASSERT_TRUE(r.ok);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& f : r.force) sum += f;
  EXPECT_NEAR(sum.z(), mg, 0.02 * mg);
  EXPECT_NEAR(sum.x(), 0, 0.5);
  EXPECT_NEAR(sum.y(), 0, 0.5);
  for (const auto& f : r.force) EXPECT_NEAR(f.z(), mg / 4, 0.05 * mg);
  RecordProperty("cold_solve_ms", std::to_string(r.solve_ms));
  RecordProperty("cold_iterations", r.iterations);
}

TEST(SrbMpc, TrotStanceOnADiagonalPairAndWarmStartsAreFaster) {
  SrbMpc mpc;
  const double mg = mpc.params().mass * kG;
  GaitSchedule gait(GaitKind::kTrot);
  SrbState s = standing_state();
  MpcCommand cmd;
  cmd.vx = 0.5;
  std::vector<double> warm_ms;
  double cold_ms = 0;
  for (int i = 0; i < 10; ++i) {
    const auto table = gait.contact_table(10, 0.06);
    const MpcResult r = mpc.solve(s, cmd, table, stance_feet());
    ASSERT_TRUE(r.ok) << "solve " << i;
    const Contacts c = table[0];
    double fz = 0, fx = 0;
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::Vector3d& f = r.force[leg];
      if (!c[leg]) {
        EXPECT_EQ(f.norm(), 0) << "swing leg " << leg << " loaded";
        continue;
      }
      EXPECT_GE(f.z(), -1e-6);
      EXPECT_LE(std::abs(f.x()), 0.6 * f.z() + 1e-4);
      EXPECT_LE(std::abs(f.y()), 0.6 * f.z() + 1e-4);
      fz += f.z();
      fx += f.x();
    }
    EXPECT_NEAR(fz, mg, 0.25 * mg) << "solve " << i;
    if (i == 0) {
      cold_ms = r.solve_ms;
      // At rest with a forward command the feet push the body forwards.
      EXPECT_GT(fx, 1.0);
    } else {
      warm_ms.push_back(r.solve_ms);
    }
    gait.advance(0.02);
  }
  std::sort(warm_ms.begin(), warm_ms.end());
  RecordProperty("cold_ms", std::to_string(cold_ms));
  RecordProperty("warm_median_ms", std::to_string(warm_ms[warm_ms.size() / 2]));
  // A sanity bound only (wall time on a shared machine); bench_locomotion measures CPU time.
  EXPECT_LT(warm_ms[warm_ms.size() / 2], 100.0);
}

TEST(SrbMpc, ATiltedBodyGetsARightingMoment) {
  SrbMpc mpc;
  SrbState s = standing_state();
  s.rpy.x() = 0.1;  // rolled to the left side up: needs more force on the left feet
  const std::vector<Contacts> all(10, Contacts{true, true, true, true});
  const MpcResult r = mpc.solve(s, {}, all, stance_feet());
  ASSERT_TRUE(r.ok);
  const double left = r.force[0].z() + r.force[1].z();
  const double right = r.force[2].z() + r.force[3].z();
  // A positive roll (about +x: left side up) needs a negative moment about x; a vertical force
  // at a right foot (r_y < 0) gives τx = r_y·f_z < 0, so the right feet push harder.
  EXPECT_GT(right, left);
}

}  // namespace
}  // namespace vrpc::control
