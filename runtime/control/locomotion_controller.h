// The whole locomotion controller of the A1: gait clock → MPC (stance forces) → leg control
// (stance Jᵀf, swing trajectory with task-space PD) → joint torques. Independent of the simulator:
// it reads a RobotState and returns torques.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "runtime/control/gait_schedule.h"
#include "runtime/control/leg_kinematics.h"
#include "runtime/control/srb_mpc.h"
#include "runtime/control/swing_trajectory.h"
#include "runtime/control/terrain_foothold.h"
#include "runtime/model/a1_description.h"

namespace vrpc::control {

/// What the controller measures (or is told by a state estimator), world frame.
struct RobotState {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();      ///< trunk origin, m
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();  ///< trunk orientation (world ← trunk)
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();      ///< trunk linear velocity, m/s
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();    ///< trunk angular velocity, rad/s
  std::array<double, 12> q{};   ///< joint angles, legs LF LH RH RF × hip thigh calf, rad
  std::array<double, 12> dq{};  ///< joint velocities, rad/s
};

/// Tuning of the controller.
struct ControllerParams {
  double height = 0.27;             ///< trunk height above the ground, m
  double mpc_period = 0.02;         ///< s between MPC solves (50 Hz); also on contact changes
  double swing_height = 0.08;       ///< foot clearance on flat ground, m
  double swing_height_step = 0.10;  ///< clearance when the foothold is on another level, m
  double kp_swing = 500;            ///< task-space stiffness of a swing foot, N/m
  double kd_swing = 12;             ///< task-space damping of a swing foot, N·s/m
  double kd_stance = 0.3;           ///< joint damping added on stance legs, N·m·s/rad
  double max_accel = 1.5;           ///< ramp of the velocity command, m/s²
  double max_vx = 1.0;              ///< |vx| limit, m/s
  double max_vy = 0.4;              ///< |vy| limit, m/s
  double max_yaw_rate = 1.2;        ///< |yaw rate| limit, rad/s
  double max_vx_walk = 0.3;         ///< |vx| limit in the walk gait (and before switching to it)
  double foothold_gain = 0.08;      ///< Raibert velocity feedback, s
  /// Footholds moved off step edges along the direction of travel (`foothold_off_edges`); the
  /// choice of tread is kept from `tread_latch` of a swing on.
  bool avoid_edges = true;
  double tread_latch = 0.25;  ///< swing progress from which the foothold's tread is kept
  EdgeMargins edges;          ///< margins of footholds from step edges
  /// Body pitch follows the terrain: the pitch reference is this fraction of the slope of the
  /// ground from the hind to the front shoulders, so on stairs front and
  /// hind legs keep similar lengths (the ground averaged over `terrain_window` around each
  /// pair of shoulders). 0 keeps the body level.
  double terrain_pitch_gain = 0.8;
  /// Trunk height on sloped terrain (stairs), m: reached when the terrain pitch is 0.1 rad or
  /// more (linearly from `height` on level ground). Longer legs keep the calves off the nosings.
  double height_sloped = 0.30;
  double max_terrain_pitch = 0.35;  ///< clamp of that reference, rad
  double terrain_window = 0.2;      ///< the ground is averaged over ± this along the heading, m
  /// Integral gain on roll and pitch, 1/s: the MPC's roll/pitch reference moves against a
  /// lasting error (moments the rigid-body model does not see, e.g. leg dynamics).
  double tilt_integral = 1.0;
  double max_position_error = 0.0;  ///< clamp of the held position's lead over the body, m
  /// MPC step, s; 0 = the gait period / horizon. 0.06 s = trot's T/10 for both gaits: the walk's
  /// T/10 = 0.12 s was measured to track worse (a coarse Euler step of the dynamics).
  double mpc_dt = 0.06;
  MpcParams mpc;  ///< MPC problem (mass and inertia are set from the model)
};

/// Counters and timings since construction.
struct ControllerStats {
  std::vector<double> mpc_ms;      ///< wall time of every MPC solve, ms
  std::vector<double> mpc_cpu_ms;  ///< CPU time of every MPC solve, ms
  int mpc_failures = 0;            ///< solves Ipopt did not finish (the previous forces were kept)
  int gait_switches = 0;           ///< gait changes that took effect
};

/// The controller. `update` is called at the leg-control rate (500–1000 Hz).
class LocomotionController {
 public:
  /// A controller for robot `desc`, starting in `gait` at phase 0.
  LocomotionController(const model::A1Description& desc = {}, const ControllerParams& params = {},
                       GaitKind gait = GaitKind::kTrot);

  /// Holds a body velocity command (clamped to the limits; ramped at max_accel).
  void set_command(double vx, double vy, double yaw_rate);
  /// Asks for a gait from the next phase boundary on.
  void request_gait(GaitKind gait) { gait_.request(gait); }
  /// The gait in use.
  GaitKind gait() const { return gait_.gait(); }
  /// The gait clock.
  const GaitSchedule& schedule() const { return gait_; }
  /// Ground height at (x, y) (world), for footholds and the body height; flat 0 by default.
  void set_ground(std::function<double(double, double)> ground) { ground_ = std::move(ground); }
  /// Sets the desired heading (e.g. after placing the robot), rad.
  void set_heading(double yaw) { yaw_des_ = yaw; }

  /// Joint torques (N·m, clamped to the torque limit) for state `s`; then advances the gait
  /// clock by dt seconds.
  std::array<double, 12> update(const RobotState& s, double dt);

  /// Statistics so far.
  const ControllerStats& stats() const { return stats_; }
  /// The current (ramped) command: vx, vy, yaw rate.
  Eigen::Vector3d command() const { return cmd_; }
  /// The heading the controller holds, rad.
  double desired_yaw() const { return yaw_des_; }
  /// The estimated ground height under the robot (mean of the feet's), m.
  double ground_estimate() const { return ground_est_; }
  /// Each leg's foothold (world, foot centre): where a swing foot is going, where a stance foot
  /// stands.
  const std::array<Eigen::Vector3d, 4>& footholds() const { return foothold_; }
  /// The body pitch the controller aims at for the terrain (nose up < 0), rad.
  double terrain_pitch() const { return terrain_pitch_; }
  /// The MPC parameters in use (mass and inertia from the model).
  const MpcParams& mpc_params() const { return mpc_.params(); }

 private:
  void update_terrain_pitch(const RobotState& s, const Eigen::Matrix3d& rz, double elapsed);
  void solve_mpc(const RobotState& s, const Eigen::Vector3d& rpy,
                 const std::array<Eigen::Vector3d, 4>& feet_w);

  LegKinematics kin_;
  ControllerParams params_;
  Eigen::Vector3d com_b_ = Eigen::Vector3d::Zero();  // whole-robot centre of mass, trunk frame
  GaitSchedule gait_;
  SrbMpc mpc_;
  std::function<double(double, double)> ground_;
  Eigen::Vector3d cmd_target_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d cmd_ = Eigen::Vector3d::Zero();
  double yaw_des_ = 0;
  Eigen::Vector2d pos_des_ = Eigen::Vector2d::Zero();  // integrated velocity command, world xy
  double roll_int_ = 0, pitch_int_ = 0;                // integral terms of the tilt reference, rad
  double terrain_pitch_ = 0;                           // pitch of the terrain under the feet, rad
  bool yaw_init_ = false;
  double ground_est_ = 0;
  std::array<double, 4> leg_ground_{};
  Contacts prev_contacts_{true, true, true, true};
  std::array<Eigen::Vector3d, 4> swing_start_;
  std::array<Eigen::Vector3d, 4> foothold_;
  std::array<std::optional<double>, 4> foothold_level_;  // tread height kept for this swing
  std::array<Eigen::Vector3d, 4> force_;                 // MPC forces on the robot, world
  double since_mpc_ = 1e9;
  bool first_ = true;
  ControllerStats stats_;
};

}  // namespace vrpc::control
