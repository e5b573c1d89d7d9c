// Footholds moved off step edges: a step profile along +x with risers every 0.4 m.
#include "runtime/control/terrain_foothold.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vrpc::control {
namespace {

/// Steps of 10 cm with risers at x = 1.0, 1.4, 1.8, … (flat 0 before x = 1).
double stairs(double x, double) {
  return x < 1.0 ? 0.0 : 0.1 * (1 + std::floor((x - 1.0) / 0.4));
}

TEST(FootholdOffEdges, FlatGroundIsUnchanged) {
  const Eigen::Vector3d f(0.3, 0.2, 0.5);
  const Eigen::Vector3d r = foothold_off_edges(f, {1, 0}, stairs);
  EXPECT_DOUBLE_EQ(r.x(), 0.3);
  EXPECT_DOUBLE_EQ(r.y(), 0.2);
  EXPECT_DOUBLE_EQ(r.z(), 0.0);
}

// Shifts come in steps of the sample spacing: the margin kept is within one sample above it.
#define EXPECT_SHIFTED_TO(actual, expected) EXPECT_NEAR(actual, expected, m.resolution + 1e-9)

TEST(FootholdOffEdges, KeepsOffTheRiserAheadAndTheNosingBehind) {
  EdgeMargins m;
  // 2 cm before the riser at 1.4: back onto the tread, before_riser from the riser.
  Eigen::Vector3d r = foothold_off_edges({1.38, 0, 0}, {1, 0}, stairs, m);
  EXPECT_SHIFTED_TO(r.x(), 1.4 - m.before_riser);
  EXPECT_LE(r.x(), 1.4 - m.before_riser + 1e-9);
  EXPECT_NEAR(r.z(), 0.1, 1e-12);
  // 1 cm past the nosing at 1.4: forward onto the upper tread.
  r = foothold_off_edges({1.41, 0, 0}, {1, 0}, stairs, m);
  EXPECT_SHIFTED_TO(r.x(), 1.4 + m.after_nosing);
  EXPECT_GE(r.x(), 1.4 + m.after_nosing - 1e-9);
  EXPECT_NEAR(r.z(), 0.2, 1e-12);
  // Mid-tread: unchanged.
  r = foothold_off_edges({1.6, 0, 0}, {1, 0}, stairs, m);
  EXPECT_NEAR(r.x(), 1.6, 1e-9);
  // Travelling along −x the roles swap: the riser is behind.
  r = foothold_off_edges({1.41, 0, 0}, {-1, 0}, stairs, m);
  EXPECT_SHIFTED_TO(r.x(), 1.4 + m.before_riser);
  EXPECT_GE(r.x(), 1.4 + m.before_riser - 1e-9);
}

TEST(FootholdOffEdges, KeptTreadDoesNotFlip) {
  EdgeMargins m;
  // 3 cm past the riser the nearest valid point is forward on the upper tread; with the lower
  // tread kept it goes back before the riser.
  const Eigen::Vector3d r = foothold_off_edges({1.43, 0, 0}, {1, 0}, stairs, m, 0.1);
  EXPECT_NEAR(r.z(), 0.1, 1e-12);
  EXPECT_SHIFTED_TO(r.x(), 1.4 - m.before_riser);
}

TEST(FootholdOffEdges, TooNarrowTreadsFallBackToTheRaibertPoint) {
  auto narrow = [](double x, double) { return 0.1 * std::floor(x / 0.08); };  // 8 cm treads
  const Eigen::Vector3d r = foothold_off_edges({0.41, 0, 0}, {1, 0}, narrow);
  EXPECT_NEAR(r.x(), 0.41, 1e-12);
  EXPECT_NEAR(r.z(), narrow(0.41, 0), 1e-12);
}

}  // namespace
}  // namespace vrpc::control
