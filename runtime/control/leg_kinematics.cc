#include "runtime/control/leg_kinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace vrpc::control {

LegKinematics::LegKinematics(const model::A1Description& desc) : desc_(desc) {}

Eigen::Vector3d LegKinematics::hip(int leg) const {
  const model::Vec3 o = model::hip_origin(desc_, model::kLegs[leg]);
  return {o[0], o[1], o[2]};
}

Eigen::Vector3d LegKinematics::shoulder(int leg) const {
  return hip(leg) + Eigen::Vector3d(0, model::left_sign(model::kLegs[leg]) * desc_.thigh_offset, 0);
}

Eigen::Vector3d LegKinematics::foot(int leg, const Eigen::Vector3d& q) const {
  const double s = model::left_sign(model::kLegs[leg]);
  const double l1 = desc_.thigh_offset, l2 = desc_.thigh_length, l3 = desc_.calf_length;
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  // In the hip link frame (after abduction): x forward, lateral offset, leg along −z.
  const double x = -l2 * s1 - l3 * s12, y = s * l1, z = -l2 * c1 - l3 * c12;
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  return hip(leg) + Eigen::Vector3d(x, c0 * y - s0 * z, s0 * y + c0 * z);
}

Eigen::Matrix3d LegKinematics::jacobian(int leg, const Eigen::Vector3d& q) const {
  const double s = model::left_sign(model::kLegs[leg]);
  const double l1 = desc_.thigh_offset, l2 = desc_.thigh_length, l3 = desc_.calf_length;
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  const double y = s * l1, z = -l2 * c1 - l3 * c12;
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  // d(x, z)/d(q1, q2) in the hip link frame.
  const double dx1 = -l2 * c1 - l3 * c12, dx2 = -l3 * c12;
  const double dz1 = l2 * s1 + l3 * s12, dz2 = l3 * s12;
  Eigen::Matrix3d j;
  j << 0, dx1, dx2,                            //
      -s0 * y - c0 * z, -s0 * dz1, -s0 * dz2,  //
      c0 * y - s0 * z, c0 * dz1, c0 * dz2;
  return j;
}

Eigen::Vector3d LegKinematics::inverse(int leg, const Eigen::Vector3d& p_trunk) const {
  const double s = model::left_sign(model::kLegs[leg]);
  const double l1 = desc_.thigh_offset, l2 = desc_.thigh_length, l3 = desc_.calf_length;
  const Eigen::Vector3d p = p_trunk - hip(leg);
  // Abduction: the foot lies at lateral offset s·l1 and depth L in the rotated hip frame.
  const double r2 = p.y() * p.y() + p.z() * p.z();
  const double big_l = std::sqrt(std::max(r2 - l1 * l1, 1e-6));
  const double q0 = std::atan2(p.z(), p.y()) - std::atan2(-big_l, s * l1);
  // Sagittal plane: the two-link chain from the thigh joint to (x, −L).
  const double x = p.x();
  const double reach_max = l2 + l3 - 1e-6, reach_min = std::abs(l2 - l3) + 0.05;
  const double d = std::clamp(std::sqrt(x * x + big_l * big_l), reach_min, reach_max);
  const double cos_knee = std::clamp((d * d - l2 * l2 - l3 * l3) / (2 * l2 * l3), -1.0, 1.0);
  const double q2 = -std::acos(cos_knee);
  const double q1 = std::atan2(-x, big_l) - std::atan2(l3 * std::sin(q2), l2 + l3 * std::cos(q2));
  auto wrap = [](double a) { return std::remainder(a, 2 * M_PI); };
  auto clamp = [&](double a, model::LegJoint j) {
    const model::JointRange r = model::joint_range(desc_, j);
    return std::clamp(a, r.lower, r.upper);
  };
  return {clamp(wrap(q0), model::LegJoint::kHip), clamp(q1, model::LegJoint::kThigh),
          clamp(q2, model::LegJoint::kCalf)};
}

}  // namespace vrpc::control
