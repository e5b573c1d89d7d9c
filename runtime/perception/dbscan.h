// DBSCAN (Ester et al., KDD 1996) over a nanoflann k-d tree on 3D points.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace vrpc::perception {

/// Parameters of DBSCAN.
struct DbscanConfig {
  double eps = 0.1;  ///< neighbourhood radius, metres (neighbours: distance < eps)
  int min_pts = 6;   ///< a core point has at least this many neighbours, itself included
};

/// Label of a point that belongs to no cluster.
inline constexpr int kNoise = -1;

/// The result of a clustering.
struct Clustering {
  std::vector<int> labels;  ///< per input point: cluster index in [0, cluster_count) or kNoise
  std::vector<int> sizes;   ///< per cluster: number of points
  /// Neighbours reported by all radius queries together (the cost driver:
  /// about n × mean neighbourhood size).
  long neighbour_visits = 0;
  /// Number of clusters.
  int cluster_count() const { return static_cast<int>(sizes.size()); }
  /// The index of the cluster with the most points (ties: the lower index), or
  /// -1 when there is none.
  int largest() const;
};

/// Clusters `points` by DBSCAN with Euclidean distance. Deterministic: points
/// are visited in input order, so cluster k is the one whose lowest-index core
/// point comes k-th, and a border point reachable from two clusters belongs to
/// the lower-numbered one. Neighbourhoods come from a nanoflann k-d tree
/// (one radius query per point) over single-precision coordinates relative to
/// the first point, so distances within ~1e-6 of eps may go either way. Throws
/// std::invalid_argument for eps <= 0 or min_pts < 1.
Clustering dbscan(const std::vector<Eigen::Vector3d>& points, const DbscanConfig& config = {});

}  // namespace vrpc::perception
