#include "runtime/perception/dbscan.h"

#include <gtest/gtest.h>

#include <random>

namespace vrpc::perception {
namespace {

/// Textbook DBSCAN with brute-force neighbourhoods, the same visiting order
/// and the same single-precision distances (relative to the first point).
std::vector<int> brute_force_dbscan(const std::vector<Eigen::Vector3d>& pts, double eps,
                                    int min_pts) {
  const int n = static_cast<int>(pts.size());
  std::vector<Eigen::Vector3f> f;
  for (const auto& p : pts) f.push_back((p - pts[0]).cast<float>());
  const float r2 = static_cast<float>(eps * eps);
  auto region = [&](int i) {
    std::vector<int> out;
    for (int j = 0; j < n; ++j) {
      float d2 = 0;
      for (int d = 0; d < 3; ++d) {
        const float diff = f[i][d] - f[j][d];
        d2 += diff * diff;
      }
      if (d2 < r2) out.push_back(j);
    }
    return out;
  };
  std::vector<int> label(n, -2);
  int c = 0;
  for (int i = 0; i < n; ++i) {
    if (label[i] != -2) continue;
    std::vector<int> nb = region(i);
    if (static_cast<int>(nb.size()) < min_pts) {
      label[i] = -1;
      continue;
    }
    label[i] = c;
    std::vector<int> seeds = nb;
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      const int j = seeds[k];
      if (label[j] == -1) label[j] = c;
      if (label[j] != -2) continue;
      label[j] = c;
      std::vector<int> nj = region(j);
      if (static_cast<int>(nj.size()) >= min_pts) seeds.insert(seeds.end(), nj.begin(), nj.end());
    }
    ++c;
  }
  return label;
}

std::vector<Eigen::Vector3d> random_blobs(std::mt19937& rng, int blobs, int per_blob, int noise) {
  std::uniform_real_distribution<double> box(-3, 3);
  std::normal_distribution<double> spread(0, 0.08);
  std::vector<Eigen::Vector3d> pts;
  for (int b = 0; b < blobs; ++b) {
    const Eigen::Vector3d c(box(rng), box(rng), box(rng) / 3);
    for (int i = 0; i < per_blob; ++i)
      pts.push_back(c + Eigen::Vector3d(spread(rng), spread(rng), spread(rng)));
  }
  for (int i = 0; i < noise; ++i) pts.emplace_back(box(rng), box(rng), box(rng));
  std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

TEST(Dbscan, AgreesWithBruteForceOnRandomPoints) {
  std::mt19937 rng(20261212);
  for (int trial = 0; trial < 30; ++trial) {
    const auto pts = random_blobs(rng, 1 + trial % 6, 40 + 7 * trial, 30 + trial * 5);
    const double eps = 0.05 + 0.01 * (trial % 8);
    const int min_pts = 2 + trial % 7;
    const Clustering got = dbscan(pts, {eps, min_pts});
    const std::vector<int> want = brute_force_dbscan(pts, eps, min_pts);
    ASSERT_EQ(got.labels, want) << "trial " << trial;
    std::vector<int> sizes(got.cluster_count(), 0);
    for (int l : got.labels)
      if (l >= 0) ++sizes[l];
    EXPECT_EQ(sizes, got.sizes);
  }
}

TEST(Dbscan, SeparatesTwoBlobsAndMarksIsolatedPointsNoise) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      pts.emplace_back(0.02 * i, 0.02 * j, 0.5);
      pts.emplace_back(2 + 0.02 * i, 0.02 * j, 0.5);
    }
  pts.emplace_back(5, 5, 5);
  const Clustering c = dbscan(pts, {0.05, 4});
  ASSERT_EQ(c.cluster_count(), 2);
  EXPECT_EQ(c.sizes[0], 100);
  EXPECT_EQ(c.sizes[1], 100);
  EXPECT_EQ(c.labels.back(), kNoise);
  EXPECT_EQ(c.labels[0], 0);
  EXPECT_EQ(c.labels[1], 1);
  EXPECT_EQ(c.largest(), 0);
}

TEST(Dbscan, EmptyInputAndBadParameters) {
  EXPECT_EQ(dbscan({}, {}).cluster_count(), 0);
  EXPECT_EQ(dbscan({}, {}).largest(), -1);
  EXPECT_THROW(dbscan({{0, 0, 0}}, {0.0, 3}), std::invalid_argument);
  EXPECT_THROW(dbscan({{0, 0, 0}}, {0.1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace vrpc::perception
