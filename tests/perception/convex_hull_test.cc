#include "runtime/perception/convex_hull.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/perception/cluster_summary.h"

namespace vrpc::perception {
namespace {

TEST(ConvexHull, FilledRectangleHasItsArea) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0, 0.6), y(0, 0.4);
  std::vector<Eigen::Vector2d> pts = {{0, 0}, {0.6, 0}, {0.6, 0.4}, {0, 0.4}};
  for (int i = 0; i < 500; ++i) pts.emplace_back(x(rng), y(rng));
  const Hull2d h = convex_hull_2d(pts);
  EXPECT_EQ(h.vertices.size(), 4u);
  EXPECT_NEAR(h.area, 0.24, 1e-6);
  EXPECT_NEAR(h.diameter, std::hypot(0.6, 0.4), 1e-6);
}

TEST(ConvexHull, DiscSamplesApproachPiRSquared) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> a(0, 2 * M_PI), r01(0, 1);
  std::vector<Eigen::Vector2d> pts;
  const double r = 0.3;
  for (int i = 0; i < 4000; ++i) {
    const double t = a(rng), s = r * std::sqrt(r01(rng));
    pts.emplace_back(5 + s * std::cos(t), -2 + s * std::sin(t));
  }
  const Hull2d h = convex_hull_2d(pts);
  EXPECT_NEAR(h.area, M_PI * r * r, 0.02 * M_PI * r * r);
  EXPECT_LT(h.area, M_PI * r * r);
  EXPECT_NEAR(h.diameter, 2 * r, 0.01);
}

TEST(ConvexHull, TriangleAndDegenerateInputs) {
  EXPECT_NEAR(convex_hull_2d({{0, 0}, {1, 0}, {0, 2}, {0.1, 0.1}}).area, 1.0, 1e-6);
  EXPECT_TRUE(convex_hull_2d({}).vertices.empty());
  const Hull2d one = convex_hull_2d({{1, 1}, {1, 1}});
  EXPECT_EQ(one.vertices.size(), 1u);
  EXPECT_EQ(one.area, 0);
  const Hull2d line = convex_hull_2d({{0, 0}, {1, 1}, {0.5, 0.5}, {2, 2}});
  EXPECT_EQ(line.vertices.size(), 2u);
  EXPECT_EQ(line.area, 0);
  EXPECT_NEAR(line.diameter, std::sqrt(8.0), 1e-9);
}

TEST(ConvexHull, PolygonAreaShoelace) {
  EXPECT_NEAR(polygon_area({{0, 0}, {2, 0}, {2, 3}, {0, 3}}), 6.0, 1e-12);
  EXPECT_NEAR(polygon_area({{0, 3}, {2, 3}, {2, 0}, {0, 0}}), 6.0, 1e-12);
}

TEST(ClusterSummary, CentroidBoundsAndHullPerCluster) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> labels;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      pts.emplace_back(0.05 * i, 0.02 * j, 0.1 * (i % 3));  // 0.5 × 0.2 square
      labels.push_back(0);
      pts.emplace_back(3 + 0.01 * i, 0.01 * j, 1.0);  // 0.1 × 0.1 square
      labels.push_back(1);
    }
  pts.emplace_back(9, 9, 9);
  labels.push_back(kNoise);
  Clustering c;
  c.labels = labels;
  c.sizes = {121, 121};
  const auto s = summarize_clusters(pts, c);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].point_count, 121);
  EXPECT_NEAR(s[0].centroid.x(), 0.25, 1e-9);
  EXPECT_NEAR(s[0].centroid.y(), 0.1, 1e-9);
  EXPECT_NEAR(s[0].hull.area, 0.1, 1e-6);
  EXPECT_NEAR(s[0].extent().x(), 0.5, 1e-9);
  EXPECT_NEAR(s[0].extent().z(), 0.2, 1e-9);
  EXPECT_NEAR(s[1].hull.area, 0.01, 1e-6);
  EXPECT_NEAR(s[1].centroid.x(), 3.05, 1e-9);
  EXPECT_EQ(cluster_points(pts, labels, 1).size(), 121u);
  EXPECT_TRUE(summarize_cluster(pts, labels, 0, false).hull.vertices.empty());
}

}  // namespace
}  // namespace vrpc::perception
