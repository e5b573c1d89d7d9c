// The path of a swinging foot: from lift-off to a foothold, raised by a clearance height, with
// zero velocity at both ends; and the Raibert-style foothold it aims at.
#pragma once

#include <Eigen/Core>

namespace vrpc::control {

/// A swing from `start` to `end` (world frame) over `duration` seconds, peaking `height` above
/// the higher end point. Horizontally a cycloid s − sin(2πs)/2π, vertically a raised cosine up
/// to the apex in the first half and down to `end` in the second.
struct SwingTrajectory {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< lift-off point, m
  Eigen::Vector3d end = Eigen::Vector3d::Zero();    ///< foothold, m
  double height = 0.08;                             ///< clearance above max(start.z, end.z), m
  double duration = 0.3;                            ///< s

  /// Position at progress s ∈ [0, 1].
  Eigen::Vector3d position(double s) const;
  /// Velocity (m/s) at progress s ∈ [0, 1].
  Eigen::Vector3d velocity(double s) const;
};

/// Inputs of the foothold rule, all in the world frame.
struct FootholdInput {
  Eigen::Vector3d shoulder_at_touchdown;  ///< where the leg's shoulder will be at touchdown
  Eigen::Vector3d velocity;               ///< trunk velocity now
  Eigen::Vector3d velocity_cmd;           ///< commanded trunk velocity
  double stance_duration = 0.3;           ///< s
  double gain = 0.03;                     ///< k of the velocity feedback term, s
  double max_step = 0.18;                 ///< clamp of the offset from the shoulder, m
  /// The stride term uses the commanded velocity instead of the measured one (on stairs: a
  /// robot slowed by a step still reaches forward instead of stepping in place).
  bool stride_from_command = false;
};

/// Raibert's rule: the shoulder at touchdown + v·T_stance/2 + k·(v − v_cmd), horizontal only
/// (z of the result is the shoulder's; callers put it on the ground); with `stride_from_command`
/// the stride term is v_cmd·T_stance/2.
Eigen::Vector3d raibert_foothold(const FootholdInput& in);

}  // namespace vrpc::control
