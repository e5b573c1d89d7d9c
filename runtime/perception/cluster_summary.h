// Cluster summaries: centroid, bounds and floor-plane convex hull of a cluster.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "runtime/perception/convex_hull.h"
#include "runtime/perception/dbscan.h"

namespace vrpc::perception {

/// What a cluster of world points looks like.
struct ClusterSummary {
  int label = kNoise;                                  ///< cluster index in its Clustering
  int point_count = 0;                                 ///< points in the cluster
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< mean of the points, world frame
  Eigen::Vector3d min = Eigen::Vector3d::Zero();       ///< axis-aligned lower bound
  Eigen::Vector3d max = Eigen::Vector3d::Zero();       ///< axis-aligned upper bound
  Hull2d hull;  ///< convex hull of the floor projection (x, y); empty when not computed
  /// max - min: the axis-aligned size (x, y extent and height), metres.
  Eigen::Vector3d extent() const { return max - min; }
};

/// Summarizes the points of `points` whose label is `label` (all of them for
/// label == kNoise is not allowed; an absent label gives point_count 0).
/// The hull is computed when `with_hull`.
ClusterSummary summarize_cluster(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<int>& labels, int label, bool with_hull = true);

/// Summaries of every cluster of `clustering`, in cluster order.
std::vector<ClusterSummary> summarize_clusters(const std::vector<Eigen::Vector3d>& points,
                                               const Clustering& clustering, bool with_hull = true);

/// The points of one cluster, in input order.
std::vector<Eigen::Vector3d> cluster_points(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<int>& labels, int label);

}  // namespace vrpc::perception
