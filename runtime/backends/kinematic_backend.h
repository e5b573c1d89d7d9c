// The kinematic mission simulator (backend "kinematic"): a planar base under
// velocity commands with A1-like speed and acceleration limits, footprint
// collisions against the map's solids and the objects of the scenario
// (people included), the scenario's moving and appearing objects, and the
// simulated RGB-D camera with its detector. Deterministic for a seed.
#pragma once

#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "compiler/world/world.h"
#include "runtime/backends/backend.h"
#include "runtime/backends/prism_scene.h"
#include "runtime/backends/scenario.h"
#include "runtime/backends/scenario_sensors.h"
#include "runtime/backends/sim_camera.h"
#include "runtime/backends/sim_detector.h"

namespace vrpc::backends {

/// A Backend that simulates a scenario with kinematics only.
class KinematicBackend : public Backend {
 public:
  /// Starts the run of `scenario` at time 0, the robot at scenario.start at
  /// rest, gait trot, the random generator seeded with scenario.seed.
  explicit KinematicBackend(Scenario scenario);
  /// Loads a scenario file and starts its run; throws ScenarioError (its
  /// what() is the rendered `vrpc: file:line:col: error: ...` diagnostics).
  static std::unique_ptr<KinematicBackend> from_file(const std::string& scenario_path);

  KinematicBackend(const KinematicBackend&) = delete;
  KinematicBackend& operator=(const KinematicBackend&) = delete;

  /// "kinematic".
  std::string name() const override { return "kinematic"; }
  /// Seconds since the start.
  double time() const override { return time_; }
  /// The base pose.
  world::Pose2 pose() const override { return pose_; }
  /// Holds cmd, clamped: vx to [-max_reverse_speed, max_speed], vy to
  /// ±max_lateral_speed, the planar speed to max_speed, the yaw rate to
  /// ±max_yaw_rate. Non-finite components count as 0.
  void command(const VelocityCommand& cmd) override;
  /// Stores the gait; the kinematic base switches at once and moves the same.
  void request_gait(control::GaitKind gait) override { gait_ = gait; }
  /// The last gait requested (trot at the start).
  control::GaitKind gait() const override { return gait_; }
  /// Advances by dt (> 0) in sub-steps of at most 10 ms: the velocity moves
  /// toward the held command within max_accel / max_yaw_accel, the pose is
  /// integrated, and a move whose footprint would touch a wall, an
  /// obstacle, a blocked cell, the bounds or a solid object (closer than
  /// before) stops at contact (1 mm short of it, so that sliding along or
  /// backing away stays free): the planar velocity drops to 0, the rest of
  /// the step only turns, and kBlocked is returned.
  StepStatus step(double dt) override;
  /// A frame when the camera is due (it runs at camera.rate from t = 0):
  /// noisy depth and the detector's boxes; otherwise nothing.
  std::optional<perception::Frame> capture() override;
  /// Every scenario instance now (absent ones with present = false).
  std::vector<TrueInstance> truth() const override;
  /// The scenario's speed and acceleration limits; the base follows its
  /// command exactly otherwise (margin 1 cm).
  MotionEnvelope envelope() const override {
    return {scenario_.limits.max_speed, scenario_.limits.max_accel, 0.01};
  }

  /// The base velocity now, in the robot frame (after limits).
  VelocityCommand velocity() const { return velocity_; }
  /// The command held (after clamping).
  VelocityCommand held_command() const { return command_; }
  /// The scenario being run.
  const Scenario& scenario() const { return scenario_; }
  /// The map's world model (collision, regions).
  const world::World& world() const { return world_; }
  /// The camera.
  const SimCamera& camera() const { return sensors_.camera(); }
  /// The detector.
  const SimDetector& detector() const { return sensors_.detector(); }
  /// A noise-free render at the current pose and time, without consuming
  /// randomness or the camera's schedule (tests, oracles, pictures).
  CameraRender render_now();
  /// Whether the footprint at p touches a solid object present now
  /// (ignoring the map's solids).
  bool touches_object(world::Point p) const;

 private:
  double object_clearance(world::Point p) const;
  bool blocked_move(world::Point a, world::Point b, double margin) const;

  Scenario scenario_;
  world::World world_;
  ScenarioSensors sensors_;
  double time_ = 0;
  world::Pose2 pose_;
  VelocityCommand command_;
  VelocityCommand velocity_;
  control::GaitKind gait_ = control::GaitKind::kTrot;
};

}  // namespace vrpc::backends
