#include "runtime/backends/mujoco_scenario_backend.h"

#include <algorithm>
#include <cmath>

namespace vrpc::backends {

MujocoScenarioBackend::MujocoScenarioBackend(Scenario scenario, const MujocoOptions& options)
    : scenario_(std::move(scenario)),
      legs_(std::make_unique<MujocoBackend>(scenario_.map, options)),
      sensors_(scenario_) {}

void MujocoScenarioBackend::command(const VelocityCommand& cmd) {
  const RobotLimits& l = scenario_.limits;
  VelocityCommand c;
  c.vx = std::clamp(std::isfinite(cmd.vx) ? cmd.vx : 0.0, -l.max_reverse_speed, l.max_speed);
  c.vy =
      std::clamp(std::isfinite(cmd.vy) ? cmd.vy : 0.0, -l.max_lateral_speed, l.max_lateral_speed);
  c.yaw_rate =
      std::clamp(std::isfinite(cmd.yaw_rate) ? cmd.yaw_rate : 0.0, -l.max_yaw_rate, l.max_yaw_rate);
  target_ = c;
}

StepStatus MujocoScenarioBackend::step(double dt) {
  auto toward = [](double from, double to, double max_delta) {
    return from + std::clamp(to - from, -max_delta, max_delta);
  };
  applied_.vx = toward(applied_.vx, target_.vx, accel_ * dt);
  applied_.vy = toward(applied_.vy, target_.vy, accel_ * dt);
  applied_.yaw_rate = toward(applied_.yaw_rate, target_.yaw_rate, yaw_accel_ * dt);
  legs_->command(applied_);
  return legs_->step(dt);
}

std::optional<perception::Frame> MujocoScenarioBackend::capture() {
  return sensors_.capture(legs_->pose(), legs_->time());
}

}  // namespace vrpc::backends
