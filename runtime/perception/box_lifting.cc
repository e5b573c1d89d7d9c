#include "runtime/perception/box_lifting.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "runtime/perception/pinhole.h"

namespace vrpc::perception {

BoxPoints lift_box(const Frame& frame, const DetectionBox& box, const LiftingConfig& config) {
  const CameraIntrinsics& k = frame.intrinsics;
  assert(frame.depth.size() == static_cast<std::size_t>(k.width) * k.height);
  BoxPoints out;
  const int x0 = std::clamp(box.x0, 0, k.width), x1 = std::clamp(box.x1, 0, k.width);
  const int y0 = std::clamp(box.y0, 0, k.height), y1 = std::clamp(box.y1, 0, k.height);
  if (x1 <= x0 || y1 <= y0) return out;
  const long pixels = static_cast<long>(x1 - x0) * (y1 - y0);
  int stride = 1;
  if (config.max_samples > 0 && pixels > config.max_samples)
    stride =
        static_cast<int>(std::ceil(std::sqrt(static_cast<double>(pixels) / config.max_samples)));
  if (config.target_spacing > 0) {
    // Median depth of the box from a sparse grid of about 100 pixels.
    const int s = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(pixels) / 100)));
    std::vector<float> depths;
    for (int v = y0 + s / 2; v < y1; v += s)
      for (int u = x0 + s / 2; u < x1; u += s)
        if (valid_depth(k, frame.depth_at(u, v))) depths.push_back(frame.depth_at(u, v));
    if (!depths.empty()) {
      std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
      const double median = depths[depths.size() / 2];
      const int by_spacing = static_cast<int>(std::lround(config.target_spacing * k.fx / median));
      const int by_min = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(pixels) /
                                                                std::max(1, config.min_samples))));
      stride = std::max(stride, std::min(by_spacing, by_min));
    }
  }
  out.stride = stride;
  // Start the grid at the box's centre modulo the stride so the sampled set is
  // symmetric about the box centre.
  const int ox = x0 + ((x1 - x0 - 1) % stride) / 2, oy = y0 + ((y1 - y0 - 1) % stride) / 2;
  const Eigen::Matrix3d r = frame.world_from_camera.linear();
  const Eigen::Vector3d t = frame.world_from_camera.translation();
  out.points.reserve(static_cast<std::size_t>(pixels / (stride * stride) + 1));
  for (int v = oy; v < y1; v += stride) {
    for (int u = ox; u < x1; u += stride) {
      ++out.sampled;
      const double z = frame.depth_at(u, v);
      if (!valid_depth(k, z)) continue;
      const Eigen::Vector3d w = r * unproject(k, u, v, z) + t;
      if (w.z() < config.floor_z || w.z() > config.max_z) continue;
      out.points.push_back(w);
    }
  }
  return out;
}

}  // namespace vrpc::perception
