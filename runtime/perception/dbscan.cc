#include "runtime/perception/dbscan.h"

#include <nanoflann.hpp>
#include <stdexcept>
#include <string>

namespace vrpc::perception {
namespace {

/// nanoflann's dataset adaptor over packed float coordinates (x0 y0 z0 x1 ...):
/// floats halve the tree's memory traffic; centimetre-scale eps needs no more.
struct PointsAdaptor {
  const std::vector<float>& xyz;
  std::size_t kdtree_get_point_count() const { return xyz.size() / 3; }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return xyz[3 * i + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>,
                                        PointsAdaptor, 3, std::uint32_t>;

/// nanoflann result set that keeps only the indices within the radius.
struct IndexCollector {
  using DistanceType = float;
  using IndexType = std::uint32_t;
  std::vector<std::uint32_t>& out;
  float radius;
  std::size_t size() const { return out.size(); }
  bool full() const { return true; }
  bool addPoint(float dist, std::uint32_t index) {
    if (dist < radius) out.push_back(index);
    return true;
  }
  float worstDist() const { return radius; }
};

}  // namespace

int Clustering::largest() const {
  int best = -1;
  for (int c = 0; c < cluster_count(); ++c)
    if (best < 0 || sizes[c] > sizes[best]) best = c;
  return best;
}

Clustering dbscan(const std::vector<Eigen::Vector3d>& points, const DbscanConfig& config) {
  if (!(config.eps > 0))
    throw std::invalid_argument("dbscan: eps must be > 0, got " + std::to_string(config.eps));
  if (config.min_pts < 1)
    throw std::invalid_argument("dbscan: min_pts must be >= 1, got " +
                                std::to_string(config.min_pts));
  constexpr int kUnvisited = -2;
  Clustering out;
  const std::size_t n = points.size();
  out.labels.assign(n, kUnvisited);
  if (n == 0) return out;
  // Coordinates relative to the first point keep float precision for far clouds.
  std::vector<float> xyz(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) xyz[3 * i + d] = static_cast<float>(points[i][d] - points[0][d]);
  PointsAdaptor adaptor{xyz};
  KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  const float r2 = static_cast<float>(config.eps * config.eps);
  const nanoflann::SearchParams params(32, 0.0f, /*sorted=*/false);
  std::vector<std::uint32_t> hits;
  std::vector<std::uint32_t> queue;
  auto neighbours = [&](std::size_t i) {
    hits.clear();
    IndexCollector collect{hits, r2};
    tree.findNeighbors(collect, &xyz[3 * i], params);
    out.neighbour_visits += static_cast<long>(hits.size());
    return hits.size();
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (out.labels[i] != kUnvisited) continue;
    if (neighbours(i) < static_cast<std::size_t>(config.min_pts)) {
      out.labels[i] = kNoise;  // may become a border point of a later cluster
      continue;
    }
    const int c = out.cluster_count();
    out.sizes.push_back(0);
    out.labels[i] = c;
    ++out.sizes[c];
    queue.clear();
    queue.insert(queue.end(), hits.begin(), hits.end());
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::uint32_t j = queue[q];
      if (out.labels[j] == kNoise) {  // border point
        out.labels[j] = c;
        ++out.sizes[c];
        continue;
      }
      if (out.labels[j] != kUnvisited) continue;
      out.labels[j] = c;
      ++out.sizes[c];
      if (neighbours(j) >= static_cast<std::size_t>(config.min_pts))
        for (const std::uint32_t h : hits)
          if (out.labels[h] < 0) queue.push_back(h);
    }
  }
  return out;
}

}  // namespace vrpc::perception
