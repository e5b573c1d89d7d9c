#include "runtime/control/swing_trajectory.h"

#include <algorithm>
#include <cmath>

namespace vrpc::control {

Eigen::Vector3d SwingTrajectory::position(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const double w = s - std::sin(2 * M_PI * s) / (2 * M_PI);
  Eigen::Vector3d p = start + w * (end - start);
  const double apex = std::max(start.z(), end.z()) + height;
  if (s < 0.5) {
    const double a = (1 - std::cos(2 * M_PI * s)) / 2;  // 0 → 1 over the first half
    p.z() = start.z() + (apex - start.z()) * a;
  } else {
    const double a = (1 - std::cos(2 * M_PI * s)) / 2;  // 1 → 0 over the second half
    p.z() = end.z() + (apex - end.z()) * a;
  }
  return p;
}

Eigen::Vector3d SwingTrajectory::velocity(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const double dw = (1 - std::cos(2 * M_PI * s)) / duration;
  Eigen::Vector3d v = dw * (end - start);
  const double apex = std::max(start.z(), end.z()) + height;
  const double da = M_PI * std::sin(2 * M_PI * s) / duration;
  v.z() = (s < 0.5 ? apex - start.z() : apex - end.z()) * da;
  return v;
}

Eigen::Vector3d raibert_foothold(const FootholdInput& in) {
  const Eigen::Vector3d& stride = in.stride_from_command ? in.velocity_cmd : in.velocity;
  Eigen::Vector3d off = stride * in.stance_duration / 2 + in.gain * (in.velocity - in.velocity_cmd);
  off.z() = 0;
  const double n = off.norm();
  if (n > in.max_step) off *= in.max_step / n;
  return in.shoulder_at_touchdown + off;
}

}  // namespace vrpc::control
