// The kinematic base: limits, integration, collisions (walls, bounds,
// people), moving and appearing objects, truth, determinism.
#include "runtime/backends/kinematic_backend.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/backends/backends_test_util.h"

namespace vrpc::backends {
namespace {

using testing::scenario_from_text;
using testing::scenario_header;

/// Runs the backend for `seconds` in steps of dt.
StepStatus run_for(KinematicBackend& k, double seconds, double dt = 0.02) {
  StepStatus last = StepStatus::kOk;
  int n = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) {
    StepStatus s = k.step(dt);
    if (s != StepStatus::kOk) last = s;
  }
  return last;
}

TEST(KinematicBackend, CommandsAreClampedToTheLimits) {
  KinematicBackend k(scenario_from_text(scenario_header()));
  k.command({5.0, 0, 9.0});
  EXPECT_DOUBLE_EQ(k.held_command().vx, 1.0);
  EXPECT_DOUBLE_EQ(k.held_command().yaw_rate, 1.5);
  k.command({-3.0, -2.0, -9.0});
  EXPECT_DOUBLE_EQ(k.held_command().vx, -0.5);
  EXPECT_DOUBLE_EQ(k.held_command().vy, -0.5);
  EXPECT_DOUBLE_EQ(k.held_command().yaw_rate, -1.5);
  k.command({1.0, 0.5, NAN});
  EXPECT_NEAR(std::hypot(k.held_command().vx, k.held_command().vy), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(k.held_command().yaw_rate, 0);
}

TEST(KinematicBackend, AcceleratesWithinTheLimitAndReachesMaxSpeed) {
  KinematicBackend k(scenario_from_text(scenario_header()));
  EXPECT_EQ(k.name(), "kinematic");
  k.command({2.0, 0, 0});
  double prev_v = 0;
  for (int i = 0; i < 50; ++i) {
    ASSERT_EQ(k.step(0.02), StepStatus::kOk);
    double v = k.velocity().vx;
    EXPECT_LE(v - prev_v, 1.5 * 0.02 + 1e-9);  // max_accel 1.5 m/s²
    EXPECT_LE(v, 1.0 + 1e-12);
    prev_v = v;
  }
  // After 1 s: v = 1.0 (reached at 2/3 s); x = 1 + 1.5/2·(2/3)² + 1.0·(1/3).
  EXPECT_NEAR(k.velocity().vx, 1.0, 1e-9);
  // (1e-4: the sub-step in which the limit is reached averages its ends.)
  EXPECT_NEAR(k.pose().x, 1 + 0.75 * 4.0 / 9 + 1.0 / 3, 1e-4);
  EXPECT_NEAR(k.pose().y, 3.0, 1e-12);
  EXPECT_NEAR(k.time(), 1.0, 1e-9);
  // Braking also obeys the limit.
  k.command({0, 0, 0});
  k.step(0.1);
  EXPECT_NEAR(k.velocity().vx, 1.0 - 0.15, 1e-9);
}

TEST(KinematicBackend, TurnsAtTheYawRateLimit) {
  KinematicBackend k(scenario_from_text(scenario_header()));
  k.command({0, 0, 3.0});
  run_for(k, 2.0);
  // yaw accel 3 rad/s² up to 1.5 rad/s: 0.5 s ramp (0.375 rad) + 1.5 s at 1.5.
  EXPECT_NEAR(k.velocity().yaw_rate, 1.5, 1e-9);
  EXPECT_NEAR(k.pose().yaw, std::remainder(0.375 + 2.25, 2 * M_PI), 1e-6);
  EXPECT_NEAR(k.pose().x, 1.0, 1e-12);
}

TEST(KinematicBackend, StopsAtAWallAndReportsBlocked) {
  Scenario s = scenario_from_text(scenario_header());
  s.instances.clear();
  KinematicBackend k(std::move(s));
  k.command({1.0, 0, 0});
  StepStatus st = StepStatus::kOk;
  for (int i = 0; i < 500 && st == StepStatus::kOk; ++i) st = k.step(0.02);
  ASSERT_EQ(st, StepStatus::kBlocked);
  // The wall's face is x = 5; the footprint radius 0.35.
  EXPECT_NEAR(k.pose().x, 5.0 - 0.35 - 0.75e-3, 0.26e-3);  // 0.5-1 mm short of contact
  EXPECT_LE(k.pose().x, 5.0 - 0.35);
  EXPECT_DOUBLE_EQ(k.velocity().vx, 0);
  // Still commanded forward: stays blocked and does not move into the wall.
  EXPECT_EQ(k.step(0.1), StepStatus::kBlocked);
  EXPECT_LE(k.pose().x, 5.0 - 0.35);
  // Sliding along the wall is free (the base stops just short of contact).
  k.command({0, 0.4, 0});
  EXPECT_EQ(run_for(k, 0.5), StepStatus::kOk);
  EXPECT_GT(k.pose().y, 3.1);
  // So is turning on the spot.
  k.command({0, 0, 1.0});
  EXPECT_EQ(run_for(k, 0.5), StepStatus::kOk);
  // Backing off is free.
  k.command({-0.5, 0, 0});
  EXPECT_EQ(run_for(k, 0.5), StepStatus::kOk);
  EXPECT_LT(k.pose().x, 4.6);
}

TEST(KinematicBackend, AtACornerSlidingAndBackingAwayStayFree) {
  const char* map = R"(format: vrpc-map
version: 1
name: corner
bounds: {min: [0, 0], max: [10, 6]}
obstacles:
  - {name: block, polygon: [[5, 3], [6, 3], [6, 5], [5, 5]]}
start: {x: 3, y: 1.6, yaw: 0.6}
)";
  world::Point corner{5, 3};
  for (double yaw : {0.5, 0.6, 0.7}) {
    Scenario s = scenario_from_text(scenario_header(), map);
    s.start.yaw = yaw;
    KinematicBackend k(std::move(s));
    k.command({1.0, 0, 0});
    ASSERT_EQ(run_for(k, 5.0), StepStatus::kBlocked) << yaw;
    world::Point p = k.pose().position();
    double d = world::distance(p, corner);
    ASSERT_NEAR(d, 0.35 + 0.75e-3, 0.26e-3) << yaw;
    // Every body-frame direction that does not approach the corner is free.
    for (int i = 0; i < 24; ++i) {
      double a = i * M_PI / 12;
      world::Point dir{std::cos(k.pose().yaw + a), std::sin(k.pose().yaw + a)};
      if (world::dot(dir, p - corner) < 0) continue;
      Scenario t = scenario_from_text(scenario_header(), map);
      t.start = k.pose();
      KinematicBackend m(std::move(t));
      m.command({0.2 * std::cos(a), 0.2 * std::sin(a), 0});
      EXPECT_EQ(m.step(0.05), StepStatus::kOk) << yaw << " " << a;
    }
  }
}

TEST(KinematicBackend, TheBoundsBlock) {
  Scenario s =
      scenario_from_text(scenario_header() + "robot: {start: {x: 1, y: 3, yaw: 3.14159}}\n");
  s.instances.clear();
  KinematicBackend k(std::move(s));
  k.command({1.0, 0, 0});
  EXPECT_EQ(run_for(k, 3.0), StepStatus::kBlocked);
  EXPECT_NEAR(k.pose().x, 0.35 + 0.75e-3, 0.26e-3);
}

TEST(KinematicBackend, APersonBlocks) {
  // A person standing at (3, 3), in the robot's way.
  Scenario s = scenario_from_text(scenario_header() +
                                  "objects:\n  - {id: p, class: person, position: [3, 3]}\n");
  KinematicBackend k(std::move(s));
  k.command({1.0, 0, 0});
  EXPECT_EQ(run_for(k, 4.0), StepStatus::kBlocked);
  EXPECT_NEAR(k.pose().x, 3 - 0.22 - 0.35 - 0.75e-3, 0.26e-3);
  EXPECT_EQ(k.step(0.1), StepStatus::kBlocked);
  EXPECT_NEAR(k.pose().x, 3 - 0.22 - 0.35 - 0.75e-3, 0.26e-3);
  EXPECT_TRUE(k.touches_object({k.pose().x + 0.0011, 3}));
  EXPECT_FALSE(k.touches_object(k.pose().position()));
}

TEST(KinematicBackend, ANonSolidObjectDoesNotBlock) {
  Scenario s = scenario_from_text(
      scenario_header() + "objects:\n  - {id: p, class: person, position: [3, 3], solid: false}\n");
  KinematicBackend k(std::move(s));
  k.command({1.0, 0, 0});
  EXPECT_EQ(run_for(k, 2.0), StepStatus::kOk);
  EXPECT_GT(k.pose().x, 2.5);
}

TEST(KinematicBackend, WalkingPeopleFollowTheirRouteAtTheirSpeed) {
  Scenario s = scenario_from_text(scenario_header() + R"(objects:
  - id: walker
    class: person
    position: [1, 1]
    route: {waypoints: [{at: [4, 1], pause: 2}, [4, 5]], speed: 0.5, mode: loop, start: 1}
  - id: once
    class: person
    position: [8, 1]
    route: {waypoints: [[8, 5]], speed: 1.0, mode: once}
)");
  const SimInstance& w = *s.find("walker");
  EXPECT_EQ(w.position_at(0.5).x, 1);  // resting until t = 1
  EXPECT_FALSE(w.moving_at(0.5));
  EXPECT_NEAR(w.position_at(3.0).x, 2.0, 1e-12);  // 2 s at 0.5 m/s
  EXPECT_TRUE(w.moving_at(3.0));
  EXPECT_NEAR(w.position_at(7.5).x, 4.0, 1e-12);  // arrived at 7, pausing to 9
  EXPECT_FALSE(w.moving_at(7.5));
  EXPECT_NEAR(w.position_at(11.0).y, 2.0, 1e-12);  // 2 s up
  // Back to the start along the diagonal (5 m, 10 s), then again: period 6+2+8+10 = 26 s.
  EXPECT_NEAR(w.position_at(1 + 6 + 2 + 8 + 5).x, 2.5, 1e-9);
  EXPECT_NEAR(w.position_at(1 + 26 + 3).x, w.position_at(1 + 3).x, 1e-9);
  const SimInstance& o = *s.find("once");
  EXPECT_NEAR(o.position_at(2.0).y, 3.0, 1e-12);
  EXPECT_NEAR(o.position_at(100.0).y, 5.0, 1e-12);
  EXPECT_FALSE(o.moving_at(100.0));

  // The backend's truth follows the same timeline.
  KinematicBackend k(std::move(s));
  run_for(k, 3.0);
  for (const TrueInstance& t : k.truth())
    if (t.id == "walker") {
      EXPECT_NEAR(t.position.x, 2.0, 1e-9);
      EXPECT_TRUE(t.moving);
      EXPECT_TRUE(t.present);
    }
}

TEST(KinematicBackend, AppearAndVanishTimesAreHonoured) {
  Scenario s = scenario_from_text(scenario_header() + R"(instances:
  - {id: can_1, vanish: 2}
  - {id: doctor_1, absent: true}
objects:
  - {id: late, class: can, position: [3, 3], appear: 1}
)");
  KinematicBackend k(std::move(s));
  auto present = [&](const std::string& id) {
    for (const TrueInstance& t : k.truth())
      if (t.id == id) return t.present;
    ADD_FAILURE() << "no " << id;
    return false;
  };
  EXPECT_TRUE(present("can_1"));
  EXPECT_FALSE(present("late"));
  EXPECT_FALSE(present("doctor_1"));
  EXPECT_EQ(k.truth().size(), 3u);
  run_for(k, 1.0);
  EXPECT_TRUE(present("late"));
  EXPECT_TRUE(present("can_1"));
  run_for(k, 1.0);
  EXPECT_FALSE(present("can_1"));
  EXPECT_TRUE(present("late"));
  EXPECT_FALSE(present("doctor_1"));
}

TEST(KinematicBackend, GaitIsStored) {
  KinematicBackend k(scenario_from_text(scenario_header()));
  EXPECT_EQ(k.gait(), control::GaitKind::kTrot);
  k.request_gait(control::GaitKind::kWalk);
  EXPECT_EQ(k.gait(), control::GaitKind::kWalk);
}

TEST(KinematicBackend, CameraRunsAtItsRate) {
  KinematicBackend k(scenario_from_text(scenario_header()));
  int frames = 0;
  for (int i = 0; i < 100; ++i) {  // 2 s at 50 Hz
    if (auto f = k.capture()) {
      ++frames;
      EXPECT_NEAR(f->time, k.time(), 1e-12);
    }
    EXPECT_FALSE(k.capture().has_value());  // not twice at one time
    k.step(0.02);
  }
  EXPECT_EQ(frames, 10);  // 5 Hz: t = 0, 0.2, ..., 1.8
}

TEST(KinematicBackend, SameSeedSameFrames) {
  std::string text = scenario_header() +
                     "seed: 99\ndetector: {miss_rate: 0.3, false_positive_rate: 0.5, "
                     "box_jitter: 3}\ncamera: {depth_noise: 0.05}\n"
                     "robot: {start: {x: 1, y: 3, yaw: 0.6}}\n";
  auto frames_of = [&](const std::string& t) {
    KinematicBackend k(scenario_from_text(t));
    std::vector<perception::Frame> out;
    k.command({0.5, 0, -0.3});
    for (int i = 0; i < 50; ++i) {
      if (auto f = k.capture()) out.push_back(std::move(*f));
      k.step(0.02);
    }
    return out;
  };
  std::vector<perception::Frame> a = frames_of(text), b = frames_of(text);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 5u);
  std::size_t boxes = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].depth, b[i].depth);
    ASSERT_EQ(a[i].boxes.size(), b[i].boxes.size());
    boxes += a[i].boxes.size();
    for (std::size_t j = 0; j < a[i].boxes.size(); ++j) {
      EXPECT_EQ(a[i].boxes[j].x0, b[i].boxes[j].x0);
      EXPECT_EQ(a[i].boxes[j].y1, b[i].boxes[j].y1);
      EXPECT_EQ(a[i].boxes[j].object_class, b[i].boxes[j].object_class);
    }
  }
  EXPECT_GT(boxes, 0u);
  // Another seed gives other noise.
  std::string other = text;
  other.replace(other.find("seed: 99"), 8, "seed: 98");
  std::vector<perception::Frame> c = frames_of(other);
  EXPECT_NE(a[0].depth, c[0].depth);
}

TEST(KinematicBackend, FromFileThrowsRenderedDiagnostics) {
  EXPECT_THROW(KinematicBackend::from_file("/nonexistent/scenario.yaml"), ScenarioError);
  auto k =
      KinematicBackend::from_file(testing::source_path("examples/scenarios/hospital_paper.yaml"));
  EXPECT_NEAR(k->pose().x, 1.0, 1e-12);
  EXPECT_NEAR(k->pose().y, 1.5, 1e-12);
  EXPECT_EQ(k->truth().size(), 4u);
}

}  // namespace
}  // namespace vrpc::backends
