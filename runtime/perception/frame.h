// One camera frame as the perception pipeline consumes it: a depth image
// with its intrinsics and pose, an optional colour image, and the detector's
// boxes. The simulated camera (runtime/backends), the rendered MuJoCo camera
// and a real detector all produce exactly this.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace vrpc::perception {

/// Pinhole intrinsics of a depth camera, in pixels. The optical frame is
/// x right, y down, z forward; pixel (u, v) has its centre at (u + 0.5, v + 0.5).
struct CameraIntrinsics {
  int width = 320;         ///< pixels
  int height = 240;        ///< pixels
  double fx = 277.0;       ///< focal length along u, pixels
  double fy = 277.0;       ///< focal length along v, pixels
  double cx = 160.0;       ///< principal point u, pixels
  double cy = 120.0;       ///< principal point v, pixels
  double min_range = 0.1;  ///< metres: nearer returns are invalid
  double max_range = 8.0;  ///< metres: farther returns are invalid
};

/// A detector box in pixel coordinates, [x0, x1) × [y0, y1).
struct DetectionBox {
  std::string object_class;  ///< detector class name (`doctor`, `can`, ...)
  double score = 1.0;        ///< confidence in [0, 1]
  int x0 = 0;                ///< left column (inclusive)
  int y0 = 0;                ///< top row (inclusive)
  int x1 = 0;                ///< right column (exclusive)
  int y1 = 0;                ///< bottom row (exclusive)
};

/// One frame of the robot's head camera.
struct Frame {
  double time = 0;              ///< seconds since the run started
  CameraIntrinsics intrinsics;  ///< of this frame
  /// Camera pose: maps optical-frame points to world points (world: x, y on
  /// the floor plane as in the map, z up).
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  /// Depth along the optical axis (z), metres, row-major width × height;
  /// 0 (or anything outside [min_range, max_range]) means no return.
  std::vector<float> depth;
  /// Optional RGB, row-major width × height × 3 (empty when not rendered).
  std::vector<std::uint8_t> rgb;
  /// Detector output for this frame.
  std::vector<DetectionBox> boxes;

  /// Depth at pixel (u, v).
  float depth_at(int u, int v) const {
    return depth[static_cast<std::size_t>(v) * intrinsics.width + u];
  }
};

}  // namespace vrpc::perception
