#include "runtime/control/locomotion_controller.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace vrpc::control {
namespace {

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
          std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Matrix3d rot_z(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Vector3d vec(const model::Vec3& v) {
  return {v[0], v[1], v[2]};
}

/// Mass and principal moments of the whole robot at the stance, as one rigid body: the trunk's
/// inertia plus every leg link as a point mass at its centre at the stance (parallel axes).
Eigen::Vector3d composite_inertia(const LegKinematics& kin, MpcParams& p) {
  const model::A1Description& d = kin.description();
  const Eigen::Vector3d q(d.stand_q[0], d.stand_q[1], d.stand_q[2]);
  struct PointMass {
    double m;
    Eigen::Vector3d at;
  };
  std::vector<PointMass> pts;
  pts.push_back({d.trunk.mass, vec(d.trunk.com)});
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d sh = kin.shoulder(leg);
    const Eigen::Vector3d knee =
        sh + Eigen::Vector3d(-d.thigh_length * std::sin(q[1]), 0, -d.thigh_length * std::cos(q[1]));
    const Eigen::Vector3d foot = kin.foot(leg, q);
    pts.push_back({d.hip.mass, kin.hip(leg)});
    pts.push_back({d.thigh.mass, (sh + knee) / 2});
    pts.push_back({d.calf.mass, (knee + foot) / 2});
  }
  double m = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (const auto& pm : pts) m += pm.m, com += pm.m * pm.at;
  com /= m;
  Eigen::Vector3d inertia = vec(d.trunk.diagonal);
  for (const auto& pm : pts) {
    const Eigen::Vector3d r = pm.at - com;
    inertia += pm.m * Eigen::Vector3d(r.y() * r.y() + r.z() * r.z(), r.x() * r.x() + r.z() * r.z(),
                                      r.x() * r.x() + r.y() * r.y());
  }
  p.mass = m;
  p.inertia = inertia;
  return com;
}

}  // namespace

LocomotionController::LocomotionController(const model::A1Description& desc,
                                           const ControllerParams& params, GaitKind gait)
    : kin_(desc),
      params_(params),
      gait_(gait),
      mpc_([&] {
        MpcParams p = params.mpc;
        com_b_ = composite_inertia(kin_, p);
        p.dt = params.mpc_dt > 0 ? params.mpc_dt : paper_gait(gait).period / p.horizon;
        return p;
      }()),
      ground_([](double, double) { return 0.0; }) {
  for (auto& f : force_) f.setZero();
}

void LocomotionController::set_command(double vx, double vy, double yaw_rate) {
  cmd_target_ = {std::clamp(vx, -params_.max_vx, params_.max_vx),
                 std::clamp(vy, -params_.max_vy, params_.max_vy),
                 std::clamp(yaw_rate, -params_.max_yaw_rate, params_.max_yaw_rate)};
}

void LocomotionController::update_terrain_pitch(const RobotState& s, const Eigen::Matrix3d& rz,
                                                double elapsed) {
  if (params_.terrain_pitch_gain == 0) return;
  // The ground averaged over ±window along the heading, around the front and the hind pair of
  // shoulders: a flight of steps seen as its ramp.
  const Eigen::Vector3d fwd = rz.col(0);
  const Eigen::Vector3d front = s.pos + rz * (kin_.shoulder(0) + kin_.shoulder(3)) / 2;
  const Eigen::Vector3d hind = s.pos + rz * (kin_.shoulder(1) + kin_.shoulder(2)) / 2;
  const double w = params_.terrain_window;
  const int n = 10;
  auto mean_ground = [&](const Eigen::Vector3d& c) {
    double sum = 0;
    for (int i = -n; i <= n; ++i) {
      const Eigen::Vector3d p = c + (w * i / n) * fwd;
      sum += ground_(p.x(), p.y());
    }
    return sum / (2 * n + 1);
  };
  const double len = std::max(0.1, fwd.dot(front - hind));
  const double target = std::clamp(
      -params_.terrain_pitch_gain * std::atan2(mean_ground(front) - mean_ground(hind), len),
      -params_.max_terrain_pitch, params_.max_terrain_pitch);
  terrain_pitch_ += std::min(1.0, elapsed / 0.2) * (target - terrain_pitch_);
}

void LocomotionController::solve_mpc(const RobotState& s, const Eigen::Vector3d& rpy,
                                     const std::array<Eigen::Vector3d, 4>& feet_w) {
  const double dt_mpc =
      params_.mpc_dt > 0 ? params_.mpc_dt : gait_.params().period / mpc_.params().horizon;
  mpc_.set_dt(dt_mpc);
  SrbState x0;
  x0.rpy = rpy;
  // The rigid body's point is the whole robot's centre of mass at the stance.
  const Eigen::Vector3d com_w = s.rot * com_b_;
  x0.pos = s.pos + com_w;
  x0.omega = s.omega;
  x0.vel = s.vel + s.omega.cross(com_w);
  MpcCommand c;
  c.vx = cmd_.x();
  c.vy = cmd_.y();
  c.yaw_rate = cmd_.z();
  const double slope = std::min(1.0, std::abs(terrain_pitch_) / 0.1);
  c.height = params_.height + slope * (params_.height_sloped - params_.height) + com_b_.z();
  c.ground = ground_est_;
  c.x_error = pos_des_.x() - s.pos.x();
  c.y_error = pos_des_.y() - s.pos.y();
  c.roll = roll_int_;
  c.pitch = terrain_pitch_ + pitch_int_;
  c.yaw_error = std::clamp(std::remainder(yaw_des_ - rpy.z(), 2 * M_PI), -0.3, 0.3);
  const auto table = gait_.contact_table(mpc_.params().horizon, dt_mpc);
  const MpcResult r = mpc_.solve(x0, c, table, feet_w);
  stats_.mpc_ms.push_back(r.solve_ms);
  stats_.mpc_cpu_ms.push_back(r.cpu_ms);
  if (r.ok) {
    force_ = r.force;
  } else {
    ++stats_.mpc_failures;
  }
}

std::array<double, 12> LocomotionController::update(const RobotState& s, double dt) {
  const model::A1Description& d = kin_.description();
  const Eigen::Vector3d rpy = rpy_of(s.rot);
  if (!yaw_init_) {
    yaw_des_ = rpy.z();
    yaw_init_ = true;
  }
  // Ramp the command, integrate the heading.
  // A static gait is slow: its speed limit holds from the request on.
  const bool walk = gait_.gait() == GaitKind::kWalk || gait_.next_gait() == GaitKind::kWalk;
  const double vx_lim = walk ? params_.max_vx_walk : params_.max_vx;
  const Eigen::Vector3d target(std::clamp(cmd_target_.x(), -vx_lim, vx_lim), cmd_target_.y(),
                               cmd_target_.z());
  const double dv = params_.max_accel * dt;
  for (int i = 0; i < 2; ++i) cmd_[i] += std::clamp(target[i] - cmd_[i], -dv, dv);
  cmd_.z() += std::clamp(target.z() - cmd_.z(), -2 * dv, 2 * dv);
  yaw_des_ += cmd_.z() * dt;
  yaw_des_ = rpy.z() + std::clamp(std::remainder(yaw_des_ - rpy.z(), 2 * M_PI), -0.3, 0.3);
  roll_int_ = std::clamp(roll_int_ - params_.tilt_integral * rpy.x() * dt, -0.3, 0.3);
  pitch_int_ =
      std::clamp(pitch_int_ - params_.tilt_integral * (rpy.y() - terrain_pitch_) * dt, -0.3, 0.3);

  const Eigen::Matrix3d rz = rot_z(rpy.z());
  const Eigen::Vector3d v_cmd_w = rz * Eigen::Vector3d(cmd_.x(), cmd_.y(), 0);
  const Eigen::Vector3d omega_b = s.rot.transpose() * s.omega;
  // The held position integrates the command (so a lasting velocity lag is corrected), kept
  // within max_position_error of the body.
  if (first_) pos_des_ = s.pos.head<2>();
  pos_des_ += v_cmd_w.head<2>() * dt;
  const Eigen::Vector2d lead = pos_des_ - s.pos.head<2>();
  if (lead.norm() > params_.max_position_error)
    pos_des_ = s.pos.head<2>() + lead * (params_.max_position_error / lead.norm());

  std::array<Eigen::Vector3d, 4> foot_b, foot_w, foot_v_b;
  std::array<Eigen::Matrix3d, 4> jac;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d q(s.q[3 * leg], s.q[3 * leg + 1], s.q[3 * leg + 2]);
    const Eigen::Vector3d dq(s.dq[3 * leg], s.dq[3 * leg + 1], s.dq[3 * leg + 2]);
    foot_b[leg] = kin_.foot(leg, q);
    jac[leg] = kin_.jacobian(leg, q);
    foot_w[leg] = s.pos + s.rot * foot_b[leg];
    foot_v_b[leg] = jac[leg] * dq;
  }

  const Contacts c = gait_.contacts();
  if (first_) {
    for (int leg = 0; leg < 4; ++leg) {
      leg_ground_[leg] = foot_w[leg].z() - d.foot_radius;
      swing_start_[leg] = foot_w[leg];
    }
  }
  bool contacts_changed = first_;
  for (int leg = 0; leg < 4; ++leg) {
    if (c[leg] != prev_contacts_[leg]) contacts_changed = true;
    if (prev_contacts_[leg] && !c[leg]) {
      swing_start_[leg] = foot_w[leg];
      foothold_level_[leg].reset();
    }
    if (c[leg]) leg_ground_[leg] = foot_w[leg].z() - d.foot_radius;
  }
  double g = 0;
  for (double lg : leg_ground_) g += lg / 4;
  ground_est_ = first_ ? g : ground_est_ + std::min(1.0, dt / 0.1) * (g - ground_est_);

  // Footholds of the swing legs (and of stance legs: where they are).
  Eigen::Vector2d travel = v_cmd_w.head<2>();
  travel = travel.norm() > 0.05 ? Eigen::Vector2d(travel.normalized())
                                : Eigen::Vector2d(rz(0, 0), rz(1, 0));
  for (int leg = 0; leg < 4; ++leg) {
    if (c[leg]) {
      foothold_[leg] = foot_w[leg];
      continue;
    }
    const double remaining = (1 - gait_.swing_progress(leg)) * gait_.swing_duration();
    FootholdInput in;
    Eigen::Vector3d v_h = s.vel;
    v_h.z() = 0;
    in.shoulder_at_touchdown = s.pos + rz * kin_.shoulder(leg) + v_h * remaining;
    in.velocity = v_h;
    in.velocity_cmd = v_cmd_w;
    in.stance_duration = gait_.stance_duration();
    in.gain = params_.foothold_gain;
    in.stride_from_command = std::abs(terrain_pitch_) > 0.05;
    Eigen::Vector3d f = raibert_foothold(in);
    if (params_.avoid_edges) {
      f = foothold_off_edges(f, travel, ground_, params_.edges, foothold_level_[leg]);
      if (gait_.swing_progress(leg) >= params_.tread_latch && !foothold_level_[leg])
        foothold_level_[leg] = f.z();
    } else {
      f.z() = ground_(f.x(), f.y());
    }
    f.z() += d.foot_radius;
    foothold_[leg] = f;
  }

  since_mpc_ += dt;
  if (contacts_changed || since_mpc_ >= params_.mpc_period - 1e-9) {
    update_terrain_pitch(s, rz, since_mpc_);
    solve_mpc(s, rpy, foothold_);
    since_mpc_ = 0;
  }

  std::array<double, 12> tau{};
  for (int leg = 0; leg < 4; ++leg) {
    Eigen::Vector3d t;
    const Eigen::Vector3d dq(s.dq[3 * leg], s.dq[3 * leg + 1], s.dq[3 * leg + 2]);
    if (c[leg]) {
      t = jac[leg].transpose() * (s.rot.transpose() * (-force_[leg])) - params_.kd_stance * dq;
    } else {
      SwingTrajectory traj;
      traj.start = swing_start_[leg];
      traj.end = foothold_[leg];
      traj.duration = gait_.swing_duration();
      traj.height = std::abs(traj.end.z() - traj.start.z()) > 0.02 ? params_.swing_height_step
                                                                   : params_.swing_height;
      const double sp = gait_.swing_progress(leg);
      const Eigen::Vector3d p_des_b = s.rot.transpose() * (traj.position(sp) - s.pos);
      const Eigen::Vector3d v_des_b =
          s.rot.transpose() * (traj.velocity(sp) - s.vel) - omega_b.cross(p_des_b);
      const Eigen::Vector3d f =
          params_.kp_swing * (p_des_b - foot_b[leg]) + params_.kd_swing * (v_des_b - foot_v_b[leg]);
      t = jac[leg].transpose() * f;
    }
    // Feed-forward: cancel the joints' known viscous damping (a pitch moment on the trunk when
    // the stance legs sweep back, otherwise unseen by the MPC).
    t += d.joint_damping * dq;
    for (int j = 0; j < 3; ++j)
      tau[3 * leg + j] = std::clamp(t[j], -d.torque_limit, d.torque_limit);
  }

  prev_contacts_ = c;
  first_ = false;
  if (gait_.advance(dt)) ++stats_.gait_switches;
  return tau;
}

}  // namespace vrpc::control
