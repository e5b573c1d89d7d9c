// An object observation: what the perception pipeline reports per detector
// box that survives clustering.
#pragma once

#include <Eigen/Core>
#include <string>

namespace vrpc::perception {

/// One object seen in one frame.
struct Observation {
  std::string object_class;  ///< detector class
  int track_id = 0;          ///< stable across frames (Tracker ids, from 1)
  int track_hits = 0;        ///< frames in which the track has been observed, this one included
  int box_index = -1;        ///< index of the box in Frame::boxes
  /// World position, metres: for persons the cylinder-occupancy centre (x, y)
  /// with the cluster centroid's z, for other classes the cluster centroid;
  /// then smoothed by drift classification (jitter averaged out; a moving
  /// track's least-squares position now).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// This frame's unsmoothed position (same rule, no drift smoothing).
  Eigen::Vector3d raw_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< axis-aligned extent of the object cluster
  double hull_area = 0;  ///< floor-projection convex hull area, square metres
  double score = 0;      ///< detector confidence
  bool person = false;   ///< the class is a person class (cylinder rule applied)
  double frac = 0;       ///< persons: the cylinder's share n / N of the box's points
  bool moving = false;   ///< drift classification: speed above the threshold
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< floor-plane velocity, m/s
  int point_count = 0;  ///< points of the object cluster (the box's largest)
  int box_points = 0;   ///< N: points lifted from the box (floor dropped)
  /// The world-model instance the track is bound to after this frame's update
  /// (empty: none yet, e.g. a track not yet confirmed).
  std::string instance_id;
};

}  // namespace vrpc::perception
