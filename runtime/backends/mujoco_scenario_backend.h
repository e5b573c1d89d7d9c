// Backend "mujoco" for `vrpc run`: the legged A1 in MuJoCo (MujocoBackend:
// the scene of the scenario's map, the MPC and leg controller) moves the
// robot, and the scenario's simulated camera and detector (ScenarioSensors)
// see the scenario's objects from the trunk's pose — the stand-in for a
// camera rendered from MuJoCo itself (the vision issue).
#pragma once

#include <memory>

#include "runtime/backends/mujoco_backend.h"
#include "runtime/backends/scenario.h"
#include "runtime/backends/scenario_sensors.h"

namespace vrpc::backends {

/// The legged robot in a scenario.
class MujocoScenarioBackend : public Backend {
 public:
  /// Builds the MuJoCo scene of the scenario's map with the robot at the
  /// map's start. Throws std::runtime_error if MuJoCo rejects the model.
  explicit MujocoScenarioBackend(Scenario scenario, const MujocoOptions& options = {});

  /// "mujoco".
  std::string name() const override { return "mujoco"; }
  double time() const override { return legs_->time(); }
  world::Pose2 pose() const override { return legs_->pose(); }
  /// Clamped to the scenario's speed limits; step() moves the controller's
  /// command toward it within `accel` / `yaw_accel` (a legged body does not
  /// take step changes of velocity).
  void command(const VelocityCommand& cmd) override;
  void request_gait(control::GaitKind gait) override { legs_->request_gait(gait); }
  control::GaitKind gait() const override { return legs_->gait(); }
  StepStatus step(double dt) override;
  /// The scenario's camera at the trunk's planar pose.
  std::optional<perception::Frame> capture() override;
  std::vector<TrueInstance> truth() const override { return sensors_.truth(time()); }

  /// The MuJoCo robot.
  const MujocoBackend& legs() const { return *legs_; }

 private:
  Scenario scenario_;
  std::unique_ptr<MujocoBackend> legs_;
  VelocityCommand target_, applied_;
  double accel_ = 0.6;      // m/s², planar
  double yaw_accel_ = 1.5;  // rad/s²
  ScenarioSensors sensors_;
};

}  // namespace vrpc::backends
