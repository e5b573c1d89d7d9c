// The gait clock against the paper's tables (trot ρ 0.5, T 0.6 s, [0, 0.5, 0, 0.5]; walk ρ 0.75,
// T 1.2 s, [0, 0.75, 0.25, 0.5]; legs LF, LH, RH, RF) and switches at the phase boundary only.
#include "runtime/control/gait_schedule.h"

#include <gtest/gtest.h>

namespace vrpc::control {
namespace {

constexpr int kLF = 0, kLH = 1, kRH = 2, kRF = 3;

TEST(GaitSchedule, TrotMovesDiagonalPairsTogether) {
  GaitSchedule s(GaitKind::kTrot);
  EXPECT_EQ(s.stance_duration(), 0.3);
  // First half of the cycle: LF and RH in stance, LH and RF in swing.
  s.advance(0.1);
  EXPECT_EQ(s.contacts(), (Contacts{true, false, true, false}));
  EXPECT_NEAR(s.stance_progress(kLF), 1.0 / 3, 1e-12);
  EXPECT_NEAR(s.swing_progress(kLH), 1.0 / 3, 1e-12);
  EXPECT_EQ(s.swing_progress(kLF), 0);
  s.advance(0.3);  // t = 0.4: second half
  EXPECT_EQ(s.contacts(), (Contacts{false, true, false, true}));
  EXPECT_NEAR(s.leg_phase(kLF), 0.4 / 0.6, 1e-12);
  EXPECT_NEAR(s.leg_phase(kRF), 0.4 / 0.6 - 0.5, 1e-12);
}

TEST(GaitSchedule, WalkHasOneLegInSwingAtATimeInThePaperOrder) {
  GaitSchedule s(GaitKind::kWalk);
  // Swing windows (cycle phase): RH [0, .25), RF [.25, .5), LH [.5, .75), LF [.75, 1).
  const int expected_swing[4] = {kRH, kRF, kLH, kLF};
  for (int quarter = 0; quarter < 4; ++quarter) {
    GaitSchedule q = s;
    q.advance((quarter + 0.5) * 0.3);
    const Contacts c = q.contacts();
    int stance = 0;
    for (int leg = 0; leg < 4; ++leg) stance += c[leg];
    EXPECT_EQ(stance, 3) << "quarter " << quarter;
    EXPECT_FALSE(c[expected_swing[quarter]]) << "quarter " << quarter;
    EXPECT_NEAR(q.swing_progress(expected_swing[quarter]), 0.5, 1e-9);
  }
  EXPECT_NEAR(s.swing_duration(), 0.3, 1e-12);
}

TEST(GaitSchedule, ContactTableOverAHorizon) {
  GaitSchedule s(GaitKind::kTrot);
  const auto table = s.contact_table(10, 0.06);
  ASSERT_EQ(table.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    const bool first_half = k < 5;
    EXPECT_EQ(table[k], (Contacts{first_half, !first_half, first_half, !first_half})) << k;
  }
  // The table does not move the clock.
  EXPECT_EQ(s.phase(), 0);
}

TEST(GaitSchedule, SwitchesOnlyWhenTheCycleWraps) {
  GaitSchedule s(GaitKind::kTrot);
  s.advance(0.25);
  s.request(GaitKind::kWalk);
  EXPECT_EQ(s.gait(), GaitKind::kTrot);
  EXPECT_EQ(s.next_gait(), GaitKind::kWalk);
  // The horizon already shows the switch after the wrap at t = 0.6: walk's RH swing at phase 0.
  const auto table = s.contact_table(10, 0.05);
  EXPECT_EQ(table[6], (Contacts{false, true, false, true}));  // t = 0.55, still trot
  EXPECT_EQ(table[7], (Contacts{true, true, false, true}));   // t = 0.6, walk φ = 0
  EXPECT_FALSE(s.advance(0.3));                               // t = 0.55
  EXPECT_EQ(s.gait(), GaitKind::kTrot);
  EXPECT_TRUE(s.advance(0.1));  // wraps at 0.6, 0.05 s into the walk cycle
  EXPECT_EQ(s.gait(), GaitKind::kWalk);
  EXPECT_NEAR(s.phase(), 0.05 / 1.2, 1e-12);
  EXPECT_EQ(s.params().period, 1.2);
  // Requesting the gait in use cancels a pending switch.
  s.request(GaitKind::kTrot);
  s.request(GaitKind::kWalk);
  EXPECT_FALSE(s.advance(1.2));
  EXPECT_EQ(s.gait(), GaitKind::kWalk);
}

TEST(GaitSchedule, ManySmallStepsKeepThePhaseInRange) {
  GaitSchedule s(GaitKind::kWalk);
  for (int i = 0; i < 12000; ++i) {
    s.advance(0.001);
    ASSERT_GE(s.phase(), 0);
    ASSERT_LT(s.phase(), 1);
  }
  EXPECT_NEAR(s.time(), 12.0, 1e-9);
  EXPECT_NEAR(s.phase(), 0, 1e-6);
}

}  // namespace
}  // namespace vrpc::control
