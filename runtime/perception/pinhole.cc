#include "runtime/perception/pinhole.h"

#include <cmath>

namespace vrpc::perception {

Eigen::Vector3d unproject(const CameraIntrinsics& k, int u, int v, double z) {
  return {(u + 0.5 - k.cx) * z / k.fx, (v + 0.5 - k.cy) * z / k.fy, z};
}

std::optional<Projection> project(const Frame& frame, const Eigen::Vector3d& world_point) {
  const Eigen::Vector3d c = frame.world_from_camera.inverse() * world_point;
  if (c.z() <= 1e-6) return std::nullopt;
  const CameraIntrinsics& k = frame.intrinsics;
  Projection p;
  p.pixel = {k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy};
  p.depth = c.z();
  return p;
}

bool in_image(const CameraIntrinsics& k, const Eigen::Vector2d& pixel, double margin) {
  return pixel.x() >= margin && pixel.y() >= margin && pixel.x() < k.width - margin &&
         pixel.y() < k.height - margin;
}

bool valid_depth(const CameraIntrinsics& k, double z) {
  return std::isfinite(z) && z >= k.min_range && z <= k.max_range;
}

}  // namespace vrpc::perception
