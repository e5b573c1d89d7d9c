// Analytic kinematics of one A1 leg in the trunk frame: foot position, its Jacobian, and the
// inverse (closed form), from the figures of runtime/model's A1Description.
#pragma once

#include <Eigen/Core>

#include "runtime/model/a1_description.h"

namespace vrpc::control {

/// Kinematics of the four legs of an A1Description. Joint vectors are (hip, thigh, calf) of
/// one leg, with runtime/model's axes (hip +x, thigh and calf +y) and signs; the foot point is
/// the centre of the foot sphere.
class LegKinematics {
 public:
  explicit LegKinematics(const model::A1Description& desc = {});

  /// Foot centre of `leg` in the trunk frame at joint angles q.
  Eigen::Vector3d foot(int leg, const Eigen::Vector3d& q) const;
  /// ∂foot/∂q (trunk frame) at q.
  Eigen::Matrix3d jacobian(int leg, const Eigen::Vector3d& q) const;
  /// Joint angles that put the foot centre at `p` (trunk frame), knee backwards (calf < 0);
  /// unreachable points are pulled onto the workspace boundary. Results are clamped to the
  /// joint ranges.
  Eigen::Vector3d inverse(int leg, const Eigen::Vector3d& p) const;
  /// The hip (abduction) joint's position in the trunk frame.
  Eigen::Vector3d hip(int leg) const;
  /// The point under the thigh joint at the hip's height (hip + lateral thigh offset): where a
  /// foot stands at the nominal stance, seen from above.
  Eigen::Vector3d shoulder(int leg) const;
  /// The description used.
  const model::A1Description& description() const { return desc_; }

 private:
  model::A1Description desc_;
};

}  // namespace vrpc::control
