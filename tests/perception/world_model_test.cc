#include "runtime/perception/world_model.h"

#include <gtest/gtest.h>

#include "runtime/perception/synthetic_scene.h"

namespace vrpc::perception {
namespace {

const Eigen::Isometry3d kCamera = camera_pose({0, 0, 1.0}, 0.0, 0.2);

PriorInstance can_at(const std::string& id, double x, double y) {
  return {id, "can", {x, y}, 0.5, false, 0.15};
}

Observation seen(const std::string& cls, int track, int hits, double x, double y, double z = 0.2) {
  Observation o;
  o.object_class = cls;
  o.track_id = track;
  o.track_hits = hits;
  o.position = {x, y, z};
  o.raw_position = o.position;
  return o;
}

TEST(WorldModel, InstanceInViewWithoutDetectionGoesMissingAfterKFrames) {
  WorldModelConfig cfg;
  cfg.missing_after = 4;
  WorldModel wm({can_at("can_a", 3, 0)}, cfg);
  SyntheticScene empty;  // floor only: nothing is at (3, 0)
  for (int i = 0; i < 10; ++i) {
    const Frame f = render(empty, kCamera, 0.1 * i);
    ASSERT_TRUE(wm.expected_visible(f, wm.instances()[0].info));
    const auto changes = wm.update(f, {});
    if (i == 3) {
      ASSERT_EQ(changes.size(), 1u);
      EXPECT_EQ(changes[0].kind, ChangeKind::kMissing);
      EXPECT_EQ(changes[0].id, "can_a");
      EXPECT_STREQ(to_string(changes[0].kind), "missing");
    } else {
      EXPECT_TRUE(changes.empty()) << "frame " << i;
    }
  }
  EXPECT_TRUE(wm.find("can_a")->missing);
  // Seen again near its place: re-found, at its (immovable) map position.
  const auto back = wm.update(render(empty, kCamera, 1.0), {seen("can", 7, 1, 3.1, 0.05)});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].kind, ChangeKind::kRefound);
  EXPECT_EQ(back[0].position, Eigen::Vector2d(3, 0));
  EXPECT_FALSE(wm.find("can_a")->missing);
}

TEST(WorldModel, OccludedOutOfViewOrDetectedInstancesDoNotGoMissing) {
  SyntheticScene scene;
  scene.boxes.push_back({"", {1.5, -0.2, 0}, {1.6, 2, 2.5}});  // a wall in front of (3, 1)
  WorldModel wm({can_at("behind_wall", 3, 1), can_at("behind_camera", -3, 0),
                 can_at("too_far", 7.5, 0), can_at("detected", 3, -0.8)});
  for (int i = 0; i < 20; ++i) {
    const Frame f = render(scene, kCamera, 0.1 * i);
    EXPECT_FALSE(wm.expected_visible(f, wm.find("behind_wall")->info));
    EXPECT_TRUE(wm.update(f, {seen("can", 1, i + 1, 3.05, -0.8)}).empty()) << "frame " << i;
  }
  for (const Instance& in : wm.instances()) EXPECT_FALSE(in.missing) << in.info.id;
  // Without the wall, the first one does go missing.
  WorldModel open({can_at("behind_wall", 3, 1)});
  int missing = 0;
  for (int i = 0; i < 20; ++i) missing += open.update(render({}, kCamera, 0.1 * i), {}).size();
  EXPECT_EQ(missing, 1);
}

TEST(WorldModel, ANewCanBecomesANewInstance) {
  WorldModel wm({can_at("can", 4, 1)});
  const Frame f = render({}, kCamera, 0);
  // Track 4 is the known can, seen in every frame; track 5 is a can 2 m from
  // it, which needs confirm_hits (3) frames to become an instance.
  int hits = 0;
  auto with_known = [&](std::vector<Observation> more) {
    more.insert(more.begin(), seen("can", 4, ++hits, 4.05, 1.0));
    return more;
  };
  EXPECT_TRUE(wm.update(f, with_known({seen("can", 5, 1, 2.5, -0.5)})).empty());
  EXPECT_TRUE(wm.update(f, with_known({seen("can", 5, 2, 2.5, -0.5)})).empty());
  const auto c = wm.update(f, with_known({seen("can", 5, 3, 2.5, -0.5)}));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ChangeKind::kNew);
  EXPECT_EQ(c[0].id, "can#2");
  EXPECT_EQ(c[0].track_id, 5);
  EXPECT_EQ(c[0].position, Eigen::Vector2d(2.5, -0.5));
  EXPECT_EQ(wm.instances().size(), 2u);
  EXPECT_FALSE(wm.find("can#2")->from_prior);
  EXPECT_EQ(wm.find("can")->track_id, 4);
  // The same track again: no further change; a third can is can#3.
  EXPECT_TRUE(wm.update(f, with_known({seen("can", 5, 4, 2.5, -0.5)})).empty());
  const auto d = wm.update(f, with_known({seen("can", 5, 5, 2.5, -0.5), seen("can", 6, 9, 1, 1)}));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].id, "can#3");
  // A fresh track at the known can's place while track 4 holds it: nothing
  // until it is confirmed, then a can of its own.
  EXPECT_TRUE(wm.update(f, with_known({seen("can", 8, 1, 4.1, 1.4)})).empty());
  const auto e = wm.update(f, with_known({seen("can", 8, 3, 4.1, 1.4)}));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].id, "can#4");
}

TEST(WorldModel, ANewFixedObjectIsPlacedByItsNearestSightings) {
  // A bottle at (5, 0) first placed 0.4 m off from 4.5 m away (a loose box), then seen from
  // 1 m at its true place as the robot walks up: the estimate follows the near sightings. The
  // map's can keeps the map's position whatever perception says.
  WorldModel wm({can_at("can", 2, 2)});
  auto frame_from = [](double x) { return render({}, camera_pose({x, 0, 0.3}, 0.0, 0.0), 0); };
  for (int h = 1; h <= 6; ++h)
    wm.update(frame_from(0.5), {seen("water", 7, h, 5.3, 0.3), seen("can", 4, h, 2.3, 2.0)});
  ASSERT_NE(wm.find("water#1"), nullptr);
  EXPECT_LT((wm.find("water#1")->info.position - Eigen::Vector2d(5.3, 0.3)).norm(), 1e-9);
  for (int h = 7; h <= 12; ++h)
    wm.update(frame_from(4.0), {seen("water", 7, h, 5.0, 0.0), seen("can", 4, h, 2.3, 2.0)});
  EXPECT_LT((wm.find("water#1")->info.position - Eigen::Vector2d(5.0, 0.0)).norm(), 0.05);
  EXPECT_EQ(wm.find("can")->info.position, Eigen::Vector2d(2, 2));
}

TEST(WorldModel, MissingMovablePersonFoundElsewhereHasMoved) {
  WorldModelConfig cfg;
  cfg.missing_after = 2;
  WorldModel wm({{"doctor", "doctor", {3, 0}, 1.0, true, 1.2}}, cfg);
  const Frame f = render({}, kCamera, 0);
  wm.update(f, {});
  ASSERT_EQ(wm.update(f, {}).size(), 1u);  // missing
  const Frame away = render({}, camera_pose({0, 0, 1.0}, 3.1, 0.2), 1.0);
  wm.update(away, {seen("doctor", 3, 1, -4, 2, 0.9)});
  wm.update(away, {seen("doctor", 3, 2, -4, 2, 0.9)});
  const auto c = wm.update(away, {seen("doctor", 3, 3, -4, 2, 0.9)});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ChangeKind::kMoved);
  EXPECT_EQ(c[0].id, "doctor");
  EXPECT_EQ(c[0].position, Eigen::Vector2d(-4, 2));
  // It walks on: kMoved each time it is 0.5 m from its last report.
  EXPECT_TRUE(wm.update(away, {seen("doctor", 3, 4, -4.3, 2, 0.9)}).empty());
  const auto w = wm.update(away, {seen("doctor", 3, 5, -4.6, 2, 0.9)});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].kind, ChangeKind::kMoved);
  EXPECT_EQ(wm.instances().size(), 1u);
}

TEST(WorldModel, AMovableInstanceSeenElsewhereHasMovedUnlessHeld) {
  const PriorInstance doctor{"doctor", "doctor", {-3, 0}, 1.0, true, 1.2};  // behind the camera
  const Frame f = render({}, kCamera, 0);
  auto confirmed = [&](WorldModel& wm, int track, double x, double y) {
    std::vector<WorldChange> all;
    for (int h = 1; h <= 3; ++h) {
      const auto c = wm.update(f, {seen("doctor", track, h, x, y, 0.9)});
      all.insert(all.end(), c.begin(), c.end());
    }
    return all;
  };
  WorldModel relocating({doctor});
  auto c = confirmed(relocating, 1, 3, 1);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ChangeKind::kMoved);
  EXPECT_EQ(c[0].id, "doctor");
  // A second doctor seen while the first is held by its track: a new one.
  std::vector<WorldChange> second;
  for (int h = 1; h <= 3; ++h) {
    const auto d = relocating.update(
        f, {seen("doctor", 1, 3 + h, 3, 1, 0.9), seen("doctor", 2, h, 4, -1, 0.9)});
    second.insert(second.end(), d.begin(), d.end());
  }
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].kind, ChangeKind::kNew);
  EXPECT_EQ(second[0].id, "doctor#2");

  WorldModelConfig cfg;
  cfg.relocate_movables = false;
  WorldModel strict({doctor}, cfg);
  c = confirmed(strict, 1, 3, 1);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ChangeKind::kNew);
  EXPECT_EQ(c[0].id, "doctor#2");
}

TEST(WorldModel, DuplicateIdsAreRejected) {
  EXPECT_THROW(WorldModel({can_at("a", 0, 0), can_at("a", 1, 1)}), std::invalid_argument);
  EXPECT_THROW(WorldModel({can_at("", 0, 0)}), std::invalid_argument);
}

}  // namespace
}  // namespace vrpc::perception

namespace vrpc::perception {
namespace {

TEST(WorldModel, APersonIsExpectedInViewOnlyWithMostOfTheBodyInView) {
  // A camera 0.3 m above the floor, level (a quadruped's head camera).
  const Eigen::Isometry3d low = camera_pose({0, 0, 0.3}, 0.0, 0.0);
  PriorInstance near_person{"human_1", "human", {0.8, 0}, 1.0, true, 1.0, 1.7};
  PriorInstance far_person{"human_2", "human", {4.0, 0}, 1.0, true, 1.0, 1.7};
  WorldModel wm({near_person, far_person});
  const Frame f = render(SyntheticScene{}, low, 0);
  // 0.8 m away only the shins are in the 47° vertical field: no detector could name them.
  EXPECT_FALSE(wm.expected_visible(f, wm.find("human_1")->info));
  EXPECT_TRUE(wm.expected_visible(f, wm.find("human_2")->info));
  // Without an extent the single visibility point decides (at 0.5 m it is in view up close).
  near_person.extent = 0;
  near_person.height = 0.5;
  EXPECT_TRUE(wm.expected_visible(f, near_person));
}

}  // namespace
}  // namespace vrpc::perception
