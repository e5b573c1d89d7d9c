// The pinhole camera model of a Frame: lifting a pixel with its depth to a
// world point, and projecting a world point to a pixel.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "runtime/perception/frame.h"

namespace vrpc::perception {

/// The optical-frame point seen at the centre of pixel (u, v) at depth `z`
/// (metres along the optical axis): x = (u + 0.5 - cx) z / fx, y = (v + 0.5 - cy) z / fy.
Eigen::Vector3d unproject(const CameraIntrinsics& k, int u, int v, double z);

/// A world point's projection: the continuous pixel coordinates (u, v) (pixel
/// (i, j) spans [i, i+1) × [j, j+1)) and the depth along the optical axis.
struct Projection {
  Eigen::Vector2d pixel;  ///< continuous (u, v)
  double depth = 0;       ///< metres along the optical axis (z of the optical frame)
};

/// Projects a world point into the frame's camera; nullopt when it is behind
/// the camera (depth <= 1e-6). The result may lie outside the image.
std::optional<Projection> project(const Frame& frame, const Eigen::Vector3d& world_point);

/// Whether a continuous pixel position lies inside the image, at least
/// `margin` pixels from every border.
bool in_image(const CameraIntrinsics& k, const Eigen::Vector2d& pixel, double margin = 0);

/// Whether a depth value is a valid return for these intrinsics
/// (finite and within [min_range, max_range]).
bool valid_depth(const CameraIntrinsics& k, double z);

}  // namespace vrpc::perception
