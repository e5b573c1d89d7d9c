#include "runtime/perception/box_lifting.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/perception/pinhole.h"
#include "runtime/perception/synthetic_scene.h"

namespace vrpc::perception {
namespace {

TEST(Pinhole, ProjectInvertsUnproject) {
  Frame f;
  f.world_from_camera = camera_pose({1, 2, 1.0}, 0.7, 0.2);
  for (int u : {0, 17, 160, 319})
    for (int v : {0, 99, 239}) {
      const Eigen::Vector3d w = f.world_from_camera * unproject(f.intrinsics, u, v, 2.5);
      const auto p = project(f, w);
      ASSERT_TRUE(p);
      EXPECT_NEAR(p->pixel.x(), u + 0.5, 1e-9);
      EXPECT_NEAR(p->pixel.y(), v + 0.5, 1e-9);
      EXPECT_NEAR(p->depth, 2.5, 1e-9);
    }
  EXPECT_FALSE(project(f, f.world_from_camera * Eigen::Vector3d(0, 0, -1)));
}

TEST(Pinhole, CameraPoseAxes) {
  // Looking along +x: the optical z axis is world +x, optical y (down) is world -z.
  const Eigen::Isometry3d t = camera_pose({0, 0, 1}, 0.0);
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));
}

TEST(BoxLifting, PointsLieOnTheObjectAndFloorIsDropped) {
  SyntheticScene scene;
  scene.cylinders.push_back({"can", {3.0, 0.5}, 0.1, 0.0, 0.4});
  const Frame f = render(scene, camera_pose({0, 0, 1.0}, 0.0, 0.25), 0.0);
  ASSERT_EQ(f.boxes.size(), 1u);
  LiftingConfig config;
  config.max_samples = 0;
  config.target_spacing = 0;
  const BoxPoints bp = lift_box(f, f.boxes[0], config);
  EXPECT_EQ(bp.stride, 1);
  ASSERT_GT(bp.points.size(), 50u);
  for (const auto& p : bp.points) {
    EXPECT_GE(p.z(), config.floor_z);
    // Every kept point is on the can (side or top): no floor, no background.
    const double r = std::hypot(p.x() - 3.0, p.y() - 0.5);
    EXPECT_LE(r, 0.1 + 1e-6);
    EXPECT_LE(p.z(), 0.4 + 1e-6);
  }
  // Without the floor filter the padded box brings in floor points.
  config.floor_z = -1;
  const BoxPoints with_floor = lift_box(f, f.boxes[0], config);
  EXPECT_GT(with_floor.points.size(), bp.points.size());
}

TEST(BoxLifting, LargeBoxesAreSampledWithAStride) {
  SyntheticScene scene;
  scene.boxes.push_back({"wall", {2.0, -5, 0}, {2.2, 5, 3}});
  const Frame f = render(scene, camera_pose({0, 0, 1.0}, 0.0), 0.0);
  DetectionBox all{"wall", 1.0, 0, 0, 320, 240};
  LiftingConfig config;
  config.max_samples = 2000;
  config.max_z = 10;
  const BoxPoints bp = lift_box(f, all, config);
  EXPECT_EQ(bp.stride, 7);  // ceil(sqrt(76800 / 2000)) = ceil(6.2)
  EXPECT_LE(bp.sampled, 2000);
  EXPECT_GT(bp.sampled, 1500);
  for (const auto& p : bp.points) EXPECT_NEAR(p.x(), 2.0, 1e-6);
}

TEST(BoxLifting, NearBoxesAreSampledAtTheTargetSpacing) {
  SyntheticScene scene;
  scene.cylinders.push_back({"person", {1.5, 0}, 0.2, 0, 1.7});
  const Frame f = render(scene, camera_pose({0, 0, 1.0}, 0.0, 0.2), 0.0);
  ASSERT_EQ(f.boxes.size(), 1u);
  LiftingConfig config;
  config.max_samples = 0;
  config.target_spacing = 0.03;
  const BoxPoints bp = lift_box(f, f.boxes[0], config);
  // Median depth about 1.3 m: stride floor(0.03 · 277 / 1.3) = 6.
  EXPECT_GE(bp.stride, 5);
  EXPECT_LE(bp.stride, 7);
  config.target_spacing = 0;
  EXPECT_EQ(lift_box(f, f.boxes[0], config).stride, 1);
}

TEST(BoxLifting, BoxOutsideTheImageIsEmpty) {
  Frame f;
  f.depth.assign(320 * 240, 2.0f);
  EXPECT_TRUE(lift_box(f, {"x", 1, 400, 0, 500, 10}).points.empty());
  EXPECT_TRUE(lift_box(f, {"x", 1, 10, 10, 10, 20}).points.empty());
}

}  // namespace
}  // namespace vrpc::perception
