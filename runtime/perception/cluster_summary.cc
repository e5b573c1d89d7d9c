#include "runtime/perception/cluster_summary.h"

#include <cassert>

namespace vrpc::perception {

ClusterSummary summarize_cluster(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<int>& labels, int label, bool with_hull) {
  assert(points.size() == labels.size());
  assert(label >= 0);
  ClusterSummary s;
  s.label = label;
  std::vector<Eigen::Vector2d> floor;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (labels[i] != label) continue;
    const Eigen::Vector3d& p = points[i];
    if (s.point_count == 0) {
      s.min = s.max = p;
    } else {
      s.min = s.min.cwiseMin(p);
      s.max = s.max.cwiseMax(p);
    }
    s.centroid += p;
    ++s.point_count;
    if (with_hull) floor.emplace_back(p.x(), p.y());
  }
  if (s.point_count > 0) s.centroid /= s.point_count;
  if (with_hull) s.hull = convex_hull_2d(floor);
  return s;
}

std::vector<ClusterSummary> summarize_clusters(const std::vector<Eigen::Vector3d>& points,
                                               const Clustering& clustering, bool with_hull) {
  std::vector<ClusterSummary> out;
  out.reserve(clustering.sizes.size());
  for (int c = 0; c < clustering.cluster_count(); ++c)
    out.push_back(summarize_cluster(points, clustering.labels, c, with_hull));
  return out;
}

std::vector<Eigen::Vector3d> cluster_points(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<int>& labels, int label) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (labels[i] == label) out.push_back(points[i]);
  return out;
}

}  // namespace vrpc::perception
