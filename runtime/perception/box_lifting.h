// Box lifting: the world-frame 3D points inside one detector box.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "runtime/perception/frame.h"

namespace vrpc::perception {

/// Parameters of box lifting.
struct LiftingConfig {
  /// Points with world z below this (metres) are floor and dropped: a detector
  /// box around an object standing on the floor also covers floor pixels.
  double floor_z = 0.05;
  /// Points higher than this (metres) are dropped (ceiling, lamps).
  double max_z = 2.5;
  /// Upper bound on the pixels sampled per box: a box with more pixels is
  /// sampled on a regular grid with stride ceil(sqrt(pixels / max_samples)),
  /// which bounds the cost of clustering a near, large box. 0: every pixel.
  int max_samples = 2500;
  /// Metres: the stride also grows so that neighbouring samples are about this
  /// far apart at the box's median depth (stride ≈ target_spacing · fx / depth);
  /// clustering cost grows with the points per DBSCAN neighbourhood, and a
  /// near object needs no millimetre sampling. 0: off.
  double target_spacing = 0.03;
  /// The target spacing never cuts a box below this many sampled pixels (small
  /// boxes, such as a can's, keep every pixel).
  int min_samples = 400;
};

/// The points of one box.
struct BoxPoints {
  std::vector<Eigen::Vector3d> points;  ///< world frame, metres, in row-major pixel order
  int stride = 1;                       ///< pixel sampling stride used (1: every pixel)
  int sampled = 0;                      ///< pixels sampled (valid depth or not)
};

/// Lifts the pixels of `box` (clamped to the image) that have a valid depth
/// by the pinhole model (sampled with the stride above; the median depth comes
/// from a sparse pre-pass over the box) and maps them to the world by
/// `frame.world_from_camera`;
/// drops points below `config.floor_z` or above `config.max_z`. Deterministic.
BoxPoints lift_box(const Frame& frame, const DetectionBox& box, const LiftingConfig& config = {});

}  // namespace vrpc::perception
