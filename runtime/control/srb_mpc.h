// Model-predictive control of the trunk over linearized single-rigid-body dynamics, solved as a
// QP by Ipopt: the stance feet's ground reaction forces over a short horizon.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "runtime/control/gait_schedule.h"

namespace vrpc::control {

/// The trunk's state as the MPC sees it, all in the world frame.
struct SrbState {
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();    ///< roll, pitch, yaw (Z-Y-X), rad
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();    ///< centre of mass, m
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< angular velocity, rad/s
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();    ///< linear velocity, m/s
};

/// What the trunk should do: a velocity in its own yaw frame, a yaw rate and a height.
struct MpcCommand {
  double vx = 0;         ///< m/s forward
  double vy = 0;         ///< m/s left
  double yaw_rate = 0;   ///< rad/s
  double height = 0.27;  ///< centre-of-mass height above the ground, m
  double ground = 0;     ///< ground height under the robot, m (stairs: the mean of the feet's)
  double roll = 0;       ///< roll reference, rad
  double pitch = 0;      ///< pitch reference, rad
  double x_error = 0;  ///< desired minus current x (world), m: the position reference starts there
  double y_error = 0;  ///< desired minus current y (world), m
  double yaw_error = 0;  ///< desired minus current yaw, rad: the yaw reference starts there
};

/// Problem data and solver choices.
struct MpcParams {
  double mass = 12.45;                        ///< kg (the whole robot)
  Eigen::Vector3d inertia{0.07, 0.26, 0.24};  ///< body-frame principal moments, kg·m²
  int horizon = 10;                           ///< steps
  double dt = 0.06;                           ///< s per step
  double mu = 0.6;                            ///< friction coefficient (pyramid)
  double fmax = 160;                          ///< max normal force per foot, N
  /// State weights: roll, pitch, yaw, x, y, z, ωx, ωy, ωz, vx, vy, vz.
  std::array<double, 12> q{25, 25, 10, 1, 1, 60, 0.5, 0.5, 0.3, 2, 2, 1};
  double alpha = 1e-5;     ///< force weight
  bool warm_start = true;  ///< warm-start Ipopt from the previous solution (shifted a step)
};

/// One solve's outcome.
struct MpcResult {
  bool ok = false;  ///< Ipopt reported success
  /// First-step ground reaction force at each foot (the force the ground exerts on the robot),
  /// world frame, N; zero for swing feet.
  std::array<Eigen::Vector3d, 4> force;
  double cpu_ms = 0;    ///< CPU time of the solve (this thread)
  double solve_ms = 0;  ///< wall time of the solve
  int iterations = 0;   ///< Ipopt iterations
  double cost = 0;      ///< objective value
};

/// The MPC. Decision variables are the states x_1..x_N and forces u_0..u_{N−1} (24·N); the
/// dynamics x_{k+1} = A_k x_k + B_k u_k + g·dt are equality constraints, the friction pyramid
/// |fx|, |fy| ≤ μ·fz 4 inequalities per foot and step, 0 ≤ fz ≤ fmax and swing feet at 0 are
/// bounds. The cost is quadratic (constant Hessian), every constraint linear, so Ipopt is told
/// so (hessian_constant, jac_c_constant, jac_d_constant, mehrotra_algorithm) and warm-started.
class SrbMpc {
 public:
  explicit SrbMpc(const MpcParams& params = {});
  ~SrbMpc();
  SrbMpc(const SrbMpc&) = delete;
  SrbMpc& operator=(const SrbMpc&) = delete;

  /// Parameters in use.
  const MpcParams& params() const { return params_; }
  /// Changes the step length (e.g. T/10 when the gait changes); keeps the warm start.
  void set_dt(double dt) { params_.dt = dt; }

  /// Solves from state `x0` for command `cmd`, with `contacts[k]` the stance legs at step k
  /// (horizon rows; shorter tables repeat their last row) and `feet[i]` the world position of
  /// foot i (its current point for a stance leg, its planned foothold for a swing leg).
  MpcResult solve(const SrbState& x0, const MpcCommand& cmd, const std::vector<Contacts>& contacts,
                  const std::array<Eigen::Vector3d, 4>& feet);

  /// Forgets the warm start.
  void reset();

 private:
  struct Impl;
  MpcParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vrpc::control
