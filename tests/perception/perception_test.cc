#include "runtime/perception/perception.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "runtime/perception/synthetic_scene.h"

namespace vrpc::perception {
namespace {

// A room seen from a fixed camera: a static doctor, a person walking across,
// two cans (one of them on the map), a wall behind; 10 Hz frames with noise.
struct Room {
  SyntheticScene scene;
  Eigen::Vector2d doctor{3.5, 0.8};
  Eigen::Vector2d walker(double t) const { return {5.0, -2.0 + 0.8 * t}; }
  void at(double t) {
    scene = {};
    scene.cylinders.push_back({"doctor", doctor, 0.2, 0, 1.75});
    scene.cylinders.push_back({"person", walker(t), 0.2, 0, 1.7});
    scene.cylinders.push_back({"can", {4.0, -0.6}, 0.04, 0, 0.12});
    scene.cylinders.push_back({"can", {2.0, 0.4}, 0.04, 0, 0.12});
    scene.boxes.push_back({"", {6, -4, 0}, {6.2, 4, 2.5}});
  }
};

TEST(Perception, PipelineOnARenderedRoom) {
  Room room;
  std::vector<PriorInstance> priors = {{"can_b", "can", {4.0, -0.6}, 0.5, false, 0.06},
                                       {"can_gone", "can", {3.0, 0.0}, 0.3, false, 0.06},
                                       {"doctor", "doctor", {3.5, 0.8}, 1.0, true, 1.2}};
  Perception p({}, priors);
  const Eigen::Isometry3d cam = camera_pose({0, 0, 1.0}, 0.0, 0.2);
  std::map<std::string, int> track_of;  // class@start -> track
  std::vector<WorldChange> all_changes;
  bool walker_moving_late = true, doctor_static = true;
  double worst_doctor = 0, worst_walker = 0;
  for (int i = 0; i < 25; ++i) {
    const double t = 0.1 * i;
    room.at(t);
    RenderOptions opt;
    opt.depth_noise = 0.005;
    opt.seed = 1000 + i;
    const Frame f = render(room.scene, cam, t, opt);
    ASSERT_EQ(f.boxes.size(), 4u) << "frame " << i;
    const PerceptionResult r = p.process(f);
    ASSERT_EQ(r.observations.size(), 4u) << "frame " << i;
    EXPECT_GT(r.timings.total_us, 0);
    EXPECT_GE(r.timings.total_us, r.timings.cluster_us);
    for (const Observation& o : r.observations) {
      const std::string key = o.object_class + std::to_string(o.box_index);
      if (i == 0) track_of[key] = o.track_id;
      EXPECT_EQ(track_of[key], o.track_id) << key << " frame " << i;
      EXPECT_GT(o.point_count, 10);
      if (o.object_class == "doctor") {
        EXPECT_TRUE(o.person);
        worst_doctor = std::max(worst_doctor, (o.raw_position.head<2>() - room.doctor).norm());
        if (o.moving) doctor_static = false;
        EXPECT_GT(o.frac, 0.5);
        EXPECT_NEAR(o.size.z(), 1.75 - 0.05, 0.05);
      }
      if (o.object_class == "person") {
        worst_walker = std::max(worst_walker, (o.raw_position.head<2>() - room.walker(t)).norm());
        if (i >= 10 && !o.moving) walker_moving_late = false;
        if (i >= 10) {
          EXPECT_NEAR(o.velocity.y(), 0.8, 0.2);
        }
      }
      if (o.object_class == "can") {
        EXPECT_FALSE(o.person);
      }
    }
    all_changes.insert(all_changes.end(), r.changes.begin(), r.changes.end());
  }
  EXPECT_LT(worst_doctor, 0.05);
  EXPECT_LT(worst_walker, 0.06);
  EXPECT_TRUE(doctor_static);
  EXPECT_TRUE(walker_moving_late);
  // The unmapped can is new, the absent one missing; the walker is a new
  // person; the doctor and can_b stay as mapped.
  std::map<std::string, std::string> kinds;
  for (const WorldChange& c : all_changes) kinds[c.id] += std::string(to_string(c.kind)) + " ";
  EXPECT_EQ(kinds["can#3"], "new ");
  EXPECT_EQ(kinds["can_gone"], "missing ");
  EXPECT_EQ(kinds["person#1"].substr(0, 4), "new ");
  EXPECT_EQ(kinds.count("can_b"), 0u);
  EXPECT_EQ(kinds.count("doctor"), 0u);
  EXPECT_EQ(p.world().instances().size(), 5u);
  // Observations name the instance their track is bound to.
  room.at(2.5);
  const PerceptionResult last = p.process(render(room.scene, cam, 2.5));
  std::map<std::string, std::string> instance_of;  // by class and x (rounded)
  for (const Observation& o : last.observations)
    instance_of[o.object_class + "@" + std::to_string(std::lround(o.raw_position.x()))] =
        o.instance_id;
  EXPECT_EQ(instance_of["doctor@4"], "doctor");  // x = 3.5
  EXPECT_EQ(instance_of["can@4"], "can_b");
  EXPECT_EQ(instance_of["can@2"], "can#3");
  EXPECT_EQ(instance_of["person@5"], "person#1");
}

TEST(Perception, AOneFrameFalsePositiveMakesNoInstance) {
  SyntheticScene scene;
  scene.cylinders.push_back({"bag", {2.5, 0.3}, 0.15, 0, 0.4});
  Perception p;
  const Eigen::Isometry3d cam = camera_pose({0, 0, 1.0}, 0.0, 0.2);
  const PerceptionResult first = p.process(render(scene, cam, 0.0));
  ASSERT_EQ(first.observations.size(), 1u);
  EXPECT_TRUE(first.changes.empty());
  EXPECT_TRUE(first.observations[0].instance_id.empty());
  // The bag is gone in the next frames: no instance was ever made.
  for (int i = 1; i < 10; ++i) EXPECT_TRUE(p.process(render({}, cam, 0.1 * i)).changes.empty());
  EXPECT_TRUE(p.world().instances().empty());
  // Three frames in a row do make one.
  std::vector<WorldChange> changes;
  for (int i = 10; i < 13; ++i) {
    const auto r = p.process(render(scene, cam, 0.1 * i));
    changes.insert(changes.end(), r.changes.begin(), r.changes.end());
  }
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].id, "bag#1");
  EXPECT_EQ(changes[0].kind, ChangeKind::kNew);
}

// Garbage in (NaN and infinite depths, boxes outside or inverted, unknown
// classes, random poses): no crash, finite outputs, valid ids.
TEST(Perception, RandomFramesDoNotBreakThePipeline) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u01(0, 1);
  std::uniform_int_distribution<int> px(-50, 370);
  const std::vector<std::string> classes = {"person", "can", "doctor", "bag", "zebra"};
  Perception p({}, {{"can_b", "can", {2, 0}, 1.0, false, 0.1}});
  for (int i = 0; i < 60; ++i) {
    Frame f;
    f.time = 0.1 * i;
    f.world_from_camera =
        camera_pose({4 * u01(rng), 4 * u01(rng), 0.5 + u01(rng)}, 6.3 * u01(rng), u01(rng) - 0.3);
    f.depth.resize(320 * 240);
    for (float& d : f.depth) {
      const double r = u01(rng);
      d = r < 0.02 ? NAN : r < 0.04 ? INFINITY : r < 0.1 ? 0.0f : static_cast<float>(10 * r);
    }
    for (int b = 0; b < 6; ++b)
      f.boxes.push_back(
          {classes[b % classes.size()], u01(rng), px(rng), px(rng), px(rng), px(rng)});
    const PerceptionResult r = p.process(f);
    for (const Observation& o : r.observations) {
      EXPECT_TRUE(o.position.allFinite());
      EXPECT_GT(o.track_id, 0);
      EXPECT_GE(o.frac, 0);
      EXPECT_LE(o.frac, 1);
    }
    for (const WorldChange& c : r.changes) EXPECT_TRUE(c.position.allFinite());
  }
}

TEST(Perception, MalformedFrameThrowsNamingTheSizes) {
  Frame f;
  f.depth.resize(100);
  Perception p;
  try {
    p.process(f);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("100 depth values for a 320x240 image"), std::string::npos)
        << e.what();
  }
}

// The robot walks and its head jitters (2 cm, 1 degree per frame): a static
// person is jitter, not motion; a walking one is moving.
TEST(Perception, RobotJitterIsNotMotion) {
  std::mt19937 rng(77);
  std::normal_distribution<double> shake(0, 1.0);
  const Eigen::Vector2d doctor(5.0, 1.0);
  Perception p;
  int doctor_moving = 0, walker_moving = 0, frames = 0;
  double worst = 0;
  for (int i = 0; i < 40; ++i) {
    const double t = 0.1 * i;
    SyntheticScene scene;
    scene.cylinders.push_back({"doctor", doctor, 0.2, 0, 1.75});
    scene.cylinders.push_back({"patient", {5.5, -1.5 + 0.6 * t}, 0.2, 0, 1.7});
    const Eigen::Vector3d eye(0.4 * t + 0.02 * shake(rng), 0.02 * shake(rng), 1.0);
    const double yaw = 0.0175 * shake(rng), pitch = 0.2 + 0.0175 * shake(rng);
    RenderOptions opt;
    opt.depth_noise = 0.01;
    opt.seed = 500 + i;
    const PerceptionResult r = p.process(render(scene, camera_pose(eye, yaw, pitch), t, opt));
    ASSERT_EQ(r.observations.size(), 2u) << "frame " << i;
    if (i < 10) continue;
    ++frames;
    for (const Observation& o : r.observations) {
      if (o.object_class == "doctor") {
        doctor_moving += o.moving;
        worst = std::max(worst, (o.position.head<2>() - doctor).norm());
      } else {
        walker_moving += o.moving;
      }
    }
  }
  EXPECT_EQ(doctor_moving, 0);
  EXPECT_EQ(walker_moving, frames);
  EXPECT_LT(worst, 0.05);
}

// A person with her back near a wall: the box also holds wall points, which
// must not pull the cylinder.
TEST(Perception, PersonInFrontOfAWall) {
  for (double gap : {0.1, 0.2, 0.35, 0.6}) {
    SyntheticScene scene;
    const Eigen::Vector2d truth(3.0, 0.2);
    scene.cylinders.push_back({"nurse", truth, 0.2, 0, 1.7});
    scene.boxes.push_back({"", {truth.x() + 0.2 + gap, -3, 0}, {truth.x() + 0.4 + gap, 3, 2.5}});
    RenderOptions opt;
    opt.depth_noise = 0.005;
    opt.box_padding = 6;
    Perception p;
    const PerceptionResult r = p.process(render(scene, camera_pose({0, 0, 1.0}, 0.0, 0.2), 0, opt));
    ASSERT_EQ(r.observations.size(), 1u);
    EXPECT_LT((r.observations[0].raw_position.head<2>() - truth).norm(), 0.05) << "gap " << gap;
  }
}

TEST(Perception, LowScoresEmptyBoxesAndDuplicatesAreDropped) {
  SyntheticScene scene;
  scene.cylinders.push_back({"can", {2.0, 0.0}, 0.05, 0, 0.3});
  Frame f = render(scene, camera_pose({0, 0, 1.0}, 0.0, 0.2), 0);
  ASSERT_EQ(f.boxes.size(), 1u);
  f.boxes.push_back(f.boxes[0]);                  // the same can boxed twice
  f.boxes.push_back({"can", 0.1, 0, 0, 50, 50});  // low score
  f.boxes.push_back({"bag", 0.9, 0, 0, 10, 5});   // sky: no points
  Perception p;
  const PerceptionResult r = p.process(f);
  ASSERT_EQ(r.observations.size(), 1u);
  EXPECT_EQ(r.observations[0].box_index, 0);
  EXPECT_NEAR(r.observations[0].raw_position.x(), 2.0, 0.06);
  EXPECT_TRUE(p.is_person("nurse"));
  EXPECT_FALSE(p.is_person("can"));
}

}  // namespace
}  // namespace vrpc::perception

namespace vrpc::perception {
namespace {

/// A bottle (r 4 cm, 25 cm high) `distance` ahead of a camera 0.3 m up, a wall 0.4 m behind
/// it, seen with its box widened to `widths` bottle widths and its centre moved `shift` bottle
/// widths aside (a trained detector's boxes are neither tight nor centred); the observation's
/// error from the bottle's true place.
double bottle_error(double distance, int widths, double shift, int raise) {
  SyntheticScene scene;
  scene.cylinders.push_back({"water", {distance, 0.0}, 0.04, 0.0, 0.25});
  scene.boxes.push_back({"", {distance + 0.4, -3, 0}, {distance + 0.6, 3, 2.5}});
  Frame f = render(scene, camera_pose({0, 0, 0.3}, 0.0, 0.0), 0);
  EXPECT_EQ(f.boxes.size(), 1u);
  if (f.boxes.size() != 1) return 1e9;
  DetectionBox& b = f.boxes[0];
  const int w = b.x1 - b.x0;
  const int c = (b.x0 + b.x1) / 2 + static_cast<int>(shift * w);
  b.x0 = c - widths * w / 2, b.x1 = c + widths * w / 2;
  b.y0 -= raise;
  Perception p;
  const PerceptionResult r = p.process(f);
  EXPECT_EQ(r.observations.size(), 1u);
  if (r.observations.size() != 1) return 1e9;
  return (r.observations[0].raw_position.head<2>() - Eigen::Vector2d(distance, 0.0)).norm();
}

TEST(Perception, AThinObjectsLooseBoxPicksTheObjectNotTheWallBehind) {
  // 2 m ahead, the box three bottles wide: the wall has more points in the box than the bottle.
  EXPECT_LT(bottle_error(2.0, 3, 0.0, 4), 0.08);
}

TEST(Perception, AThinObjectsBoxOffCentreStillPicksTheObject) {
  // 1.2 m ahead, the box four bottles wide and shifted by 3/4 of the bottle's width, so that the
  // bottle fills under a third of its central window: the wall has more central points. The
  // bottle stands in front: it is the object.
  EXPECT_LT(bottle_error(1.2, 4, -0.75, 6), 0.08);
  EXPECT_LT(bottle_error(1.2, 4, 0.75, 6), 0.08);
}

}  // namespace
}  // namespace vrpc::perception
