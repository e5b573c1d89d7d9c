// The shipped paper scenarios show what they claim: driving the obvious way
// through them, the robot sees (noise-free true boxes) what the story says
// it sees, and not what it should not.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "runtime/backends/kinematic_backend.h"
#include "runtime/backends/scenario_loader.h"
#include "tests/backends/backends_test_util.h"

namespace vrpc::backends {
namespace {

/// Classes of the true boxes (a perfect detector) at the current pose.
std::set<std::string> seen_now(KinematicBackend& k) {
  std::set<std::string> out;
  for (const perception::DetectionBox& b : k.detector().true_boxes(k.render_now()))
    out.insert(b.object_class);
  return out;
}

/// Turns toward `goal`, then drives there (a straight line), collecting
/// what is seen every 0.2 s. Fails the test when blocked.
std::set<std::string> drive_to(KinematicBackend& k, world::Point goal) {
  std::set<std::string> seen;
  for (int i = 0; i < 4000; ++i) {
    world::Pose2 p = k.pose();
    world::Point d = goal - p.position();
    if (world::norm(d) < 0.05) break;
    double err = std::remainder(std::atan2(d.y, d.x) - p.yaw, 2 * M_PI);
    double v = std::abs(err) < 0.2 ? std::min(1.0, world::norm(d)) : 0.0;
    k.command({v, 0, std::clamp(3.0 * err, -1.5, 1.5)});
    if (i % 10 == 0)
      for (const std::string& c : seen_now(k)) seen.insert(c);
    if (k.step(0.02) != StepStatus::kOk) {
      ADD_FAILURE() << "blocked at " << p.x << ", " << p.y;
      break;
    }
  }
  return seen;
}

Scenario shipped(const std::string& name) {
  return load_scenario_or_throw(testing::source_path("examples/scenarios/" + name + ".yaml"));
}

TEST(PaperScenarios, LabWaterAndBagAreNotSeenOnTheWayToDAndC) {
  KinematicBackend k(shipped("lab_paper"));
  EXPECT_EQ(seen_now(k).count("water"), 0u);
  EXPECT_EQ(seen_now(k).count("bag"), 0u);
  std::set<std::string> seen = drive_to(k, {2.0, 5.6});  // the map's bag, in D
  std::set<std::string> more = drive_to(k, {8.0, 5.6});  // the map's water, in C
  seen.insert(more.begin(), more.end());
  EXPECT_EQ(seen.count("water"), 0u);
  EXPECT_EQ(seen.count("bag"), 0u);
  // Coming back into A, facing its west part, both show up.
  drive_to(k, {7.0, 3.5});
  drive_to(k, {4.0, 3.5});
  drive_to(k, {2.0, 3.2});
  k.command({0, 0, 1.5});
  std::set<std::string> in_a;
  for (int i = 0; i < 250; ++i) {  // a full turn on the spot
    if (i % 10 == 0)
      for (const std::string& c : seen_now(k)) in_a.insert(c);
    k.step(0.02);
  }
  EXPECT_EQ(in_a.count("water"), 1u);
  EXPECT_EQ(in_a.count("bag"), 1u);
}

TEST(PaperScenarios, HospitalDoctorIsInCAndCanAIsSeenLeavingC) {
  KinematicBackend k(shipped("hospital_paper"));
  EXPECT_EQ(seen_now(k).count("can"), 0u);  // both cans beyond range from the start
  // Room B (through its door) has no doctor; room C has.
  drive_to(k, {4.0, 2.4});
  drive_to(k, {9.0, 2.4});
  drive_to(k, {9.0, 4.5});
  std::set<std::string> in_b;
  k.command({0, 0, 1.5});
  for (int i = 0; i < 250; ++i) {
    if (i % 10 == 0)
      for (const std::string& c : seen_now(k)) in_b.insert(c);
    k.step(0.02);
  }
  EXPECT_EQ(in_b.count("doctor"), 0u);
  drive_to(k, {9.0, 2.4});
  drive_to(k, {15.0, 2.4});
  std::set<std::string> seen = drive_to(k, {15.0, 4.5});
  EXPECT_EQ(seen.count("doctor"), 1u);
  // Back out of C through its door: can a below it is in view.
  seen = drive_to(k, {15.0, 2.6});
  EXPECT_EQ(seen.count("can"), 1u);
}

TEST(PaperScenarios, HospitalBusyPeopleStayInTheCorridor) {
  Scenario s = shipped("hospital_busy");
  world::World w(s.map);
  const world::Region* d = s.map.find_region("D");
  ASSERT_TRUE(d);
  for (const SimInstance& si : s.instances) {
    if (!si.route) continue;
    for (double t = 0; t < 200; t += 0.25) {
      world::Point p = si.position_at(t);
      EXPECT_TRUE(world::contains(d->polygon, p)) << si.id << " at " << t;
      EXPECT_GT(w.collision().clearance(p), si.shape.radius) << si.id << " at " << t;
    }
  }
}

}  // namespace
}  // namespace vrpc::backends
