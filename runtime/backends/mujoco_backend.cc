#include "runtime/backends/mujoco_backend.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace vrpc::backends {
namespace {

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace

MujocoBackend::MujocoBackend(const world::Map& map, const MujocoOptions& options)
    : options_(options),
      scene_(build_scene(map, model::A1Description{}, options.scene)),
      controller_(model::A1Description{}, options.controller, options.gait),
      rng_(options.seed) {
  m_ = load_mjcf(scene_.mjcf);
  d_ = mj_makeData(m_);
  trunk_body_ = mj_name2id(m_, mjOBJ_BODY, "trunk");
  // The stance keyframe, moved to the start pose.
  const int key = mj_name2id(m_, mjOBJ_KEY, "stand");
  if (key >= 0) mj_resetDataKeyframe(m_, d_, key);
  d_->qpos[0] = scene_.start.x;
  d_->qpos[1] = scene_.start.y;
  d_->qpos[2] += scene_.start_ground;
  d_->qpos[3] = std::cos(scene_.start.yaw / 2);
  d_->qpos[4] = d_->qpos[5] = 0;
  d_->qpos[6] = std::sin(scene_.start.yaw / 2);
  mj_forward(m_, d_);
  controller_.set_heading(scene_.start.yaw);
  const MujocoScene* sc = &scene_;
  controller_.set_ground([sc](double x, double y) { return sc->ground_height(x, y); });
  if (options_.push_force > 0) {
    std::exponential_distribution<double> gap(1.0 / options_.push_interval);
    next_push_ = 1.0 + gap(rng_);
  }
}

MujocoBackend::~MujocoBackend() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

double MujocoBackend::time() const {
  return d_->time;
}

world::Pose2 MujocoBackend::pose() const {
  const BodyState b = body();
  return {b.pos.x(), b.pos.y(), b.rpy.z()};
}

void MujocoBackend::command(const VelocityCommand& cmd) {
  controller_.set_command(cmd.vx, cmd.vy, cmd.yaw_rate);
}

control::RobotState MujocoBackend::read_state() const {
  control::RobotState s;
  s.pos = {d_->qpos[0], d_->qpos[1], d_->qpos[2]};
  const Eigen::Quaterniond q(d_->qpos[3], d_->qpos[4], d_->qpos[5], d_->qpos[6]);
  s.rot = q.normalized().toRotationMatrix();
  s.vel = {d_->qvel[0], d_->qvel[1], d_->qvel[2]};
  // A free joint's angular velocity is in the body frame.
  s.omega = s.rot * Eigen::Vector3d(d_->qvel[3], d_->qvel[4], d_->qvel[5]);
  for (int i = 0; i < 12; ++i) {
    s.q[i] = d_->qpos[7 + i];
    s.dq[i] = d_->qvel[6 + i];
  }
  return s;
}

BodyState MujocoBackend::body() const {
  const control::RobotState s = read_state();
  BodyState b;
  b.pos = s.pos;
  const Eigen::Matrix3d& r = s.rot;
  b.rpy = {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
           std::atan2(r(1, 0), r(0, 0))};
  const double c = std::cos(b.rpy.z()), sn = std::sin(b.rpy.z());
  b.vx = c * s.vel.x() + sn * s.vel.y();
  b.vy = -sn * s.vel.x() + c * s.vel.y();
  b.yaw_rate = s.omega.z();
  // The ground averaged over ±0.25 m along the heading: a flight of steps counts as its ramp,
  // so crossing a riser does not drop the height by a step.
  double g = 0;
  const int n = 10;
  for (int i = -n; i <= n; ++i) {
    const double a = 0.25 * i / n;
    g += scene_.ground_height(s.pos.x() + a * c, s.pos.y() + a * sn);
  }
  b.height = s.pos.z() - g / (2 * n + 1);
  return b;
}

StepStatus MujocoBackend::step(double dt) {
  if (fallen_) return StepStatus::kFallen;
  const double h = m_->opt.timestep;
  const long n = static_cast<long>(std::floor((dt + carry_) / h + 1e-9));
  carry_ = dt + carry_ - n * h;
  const int dec = std::max(1, options_.control_decimation);
  for (long i = 0; i < n; ++i) {
    if (steps_ % dec == 0) {
      const double t0 = thread_cpu_s();
      tau_ = controller_.update(read_state(), h * dec);
      controller_cpu_ += thread_cpu_s() - t0;
    }
    for (int u = 0; u < m_->nu && u < 12; ++u) d_->ctrl[u] = tau_[u];
    // Pushes.
    if (options_.push_force > 0) {
      if (d_->time >= next_push_) {
        std::uniform_real_distribution<double> dir(-M_PI, M_PI);
        const double a = dir(rng_);
        push_ = options_.push_force * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
        push_end_ = d_->time + options_.push_duration;
        std::exponential_distribution<double> gap(1.0 / options_.push_interval);
        next_push_ = push_end_ + 0.5 + gap(rng_);
      }
      const bool on = d_->time < push_end_;
      for (int k = 0; k < 3; ++k) d_->xfrc_applied[6 * trunk_body_ + k] = on ? push_[k] : 0;
    }
    const double t1 = thread_cpu_s();
    mj_step(m_, d_);
    sim_cpu_ += thread_cpu_s() - t1;
    ++steps_;
    const BodyState b = body();
    if (!std::isfinite(b.pos.z()) || b.height < options_.fall_height ||
        std::abs(b.rpy.x()) > options_.fall_tilt || std::abs(b.rpy.y()) > options_.fall_tilt) {
      fallen_ = true;
      return StepStatus::kFallen;
    }
  }
  return StepStatus::kOk;
}

}  // namespace vrpc::backends
