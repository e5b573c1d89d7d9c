#include "runtime/perception/cylinder_occupancy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "runtime/perception/box_lifting.h"
#include "runtime/perception/synthetic_scene.h"

namespace vrpc::perception {
namespace {

Eigen::Vector2d mean_xy(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& p : pts) m += p.head<2>();
  return m / static_cast<double>(pts.size());
}

// A person seen by the depth camera: only the camera-facing half of the body
// returns points, so the centroid lies in front of the person's centre.
TEST(CylinderOccupancy, RecoversPersonCentreFromHalfVisibleSurface) {
  for (int k = 0; k < 6; ++k) {
    SyntheticScene scene;
    const Eigen::Vector2d truth(2.0 + 0.5 * k, -0.6 + 0.25 * k);
    scene.cylinders.push_back({"person", truth, 0.2, 0.0, 1.75});
    RenderOptions opt;
    opt.depth_noise = 0.005;
    opt.seed = 100 + k;
    const Eigen::Vector3d eye(0, 0, 1.0);
    const double yaw = std::atan2(truth.y(), truth.x());
    const Frame f = render(scene, camera_pose(eye, yaw, 0.2), 0.0, opt);
    ASSERT_EQ(f.boxes.size(), 1u);
    const BoxPoints bp = lift_box(f, f.boxes[0]);
    ASSERT_GT(bp.points.size(), 200u);
    const Eigen::Vector2d centroid = mean_xy(bp.points);
    const CylinderFit fit = fit_cylinder(bp.points, centroid, {}, eye.head<2>());
    SCOPED_TRACE("case " + std::to_string(k));
    // Without the viewpoint the ties go to the centroid side: biased.
    const CylinderFit near_seed = fit_cylinder(bp.points, centroid);
    EXPECT_EQ(near_seed.inside, fit.inside);
    EXPECT_GT((near_seed.centre - truth).norm(), (fit.centre - truth).norm());
    EXPECT_GT((centroid - truth).norm(), 0.08);  // the centroid is biased towards the camera
    EXPECT_LT((fit.centre - truth).norm(), 0.05);
    std::printf("case %d: centroid off by %.3f m, cylinder by %.3f m (nearest-seed ties %.3f)\n", k,
                (centroid - truth).norm(), (fit.centre - truth).norm(),
                (near_seed.centre - truth).norm());
    EXPECT_GT(fit.frac(), 0.5);
    EXPECT_EQ(fit.total, static_cast<int>(bp.points.size()));
  }
}

TEST(CylinderOccupancy, FullRingIsCentredAndPointsAboveTheCylinderDoNotCount) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 72; ++i) {
    const double a = i * M_PI / 36;
    pts.emplace_back(1 + 0.15 * std::cos(a), 2 + 0.15 * std::sin(a), 1.0);
  }
  for (int i = 0; i < 10; ++i) pts.emplace_back(1, 2, 2.5);  // above h = 2 m
  const CylinderFit fit = fit_cylinder(pts, {1.1, 2.1});
  EXPECT_EQ(fit.inside, 72);
  EXPECT_EQ(fit.total, 82);
  // Every centre within 7 cm (0.2 + 0.02 margin - 0.15) of (1, 2) holds the
  // whole ring; the tie goes to the one nearest the seed.
  EXPECT_LT((fit.centre - Eigen::Vector2d(1, 2)).norm(), 0.07 + 1e-6);
  EXPECT_GT((fit.centre - Eigen::Vector2d(1, 2)).norm(), 0.06);
}

TEST(CylinderOccupancy, PicksTheDenserOfTwoGroups) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 0.03);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(0.3 + n(rng), n(rng), 1.0);
  for (int i = 0; i < 100; ++i) pts.emplace_back(-0.3 + n(rng), n(rng), 1.0);
  const CylinderFit fit = fit_cylinder(pts, {0, 0});
  // The cylinder holds the dense group and none of the sparse one.
  EXPECT_GE(fit.inside, 295);
  EXPECT_LE(fit.inside, 300);
  EXPECT_GT(fit.centre.x(), 0.1);
  EXPECT_EQ(fit_cylinder({}, {4, 5}).centre, Eigen::Vector2d(4, 5));
}

}  // namespace
}  // namespace vrpc::perception
