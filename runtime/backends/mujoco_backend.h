// Backend "mujoco": the A1 of runtime/model simulated by MuJoCo in a scene built from a map,
// walking under runtime/control's LocomotionController (MPC at 50 Hz of simulated time, leg
// control at every 1 kHz simulator step).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "compiler/world/map.h"
#include "runtime/backends/backend.h"
#include "runtime/backends/mujoco_scene.h"
#include "runtime/control/locomotion_controller.h"

struct mjModel_;
struct mjData_;

namespace vrpc::backends {

/// Choices of the MuJoCo backend.
struct MujocoOptions {
  control::GaitKind gait = control::GaitKind::kTrot;  ///< gait at the start
  control::ControllerParams controller;               ///< controller tuning
  SceneOptions scene;                                 ///< scene (timestep = simulator step)
  int control_decimation = 1;  ///< leg control every this many simulator steps
  double fall_height = 0.14;   ///< fallen when the trunk is lower above the ground, m
  double fall_tilt = 0.8;      ///< fallen when the trunk tilts more, rad
  // Disturbances (off by default): horizontal pushes on the trunk at random times and directions.
  unsigned seed = 1;           ///< seed of the disturbances
  double push_force = 0;       ///< N; 0 = no pushes
  double push_interval = 2.0;  ///< mean seconds between pushes
  double push_duration = 0.1;  ///< s
};

/// The trunk's state in a form for reports.
struct BodyState {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  ///< trunk origin, world, m
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw, rad
  double vx = 0, vy = 0;  ///< velocity in the yaw frame (forward, left), m/s
  double yaw_rate = 0;    ///< rad/s
  /// Above the ground around it (averaged over ±0.25 m along the heading, so stairs count as
  /// their ramp), m.
  double height = 0;
};

/// The MuJoCo A1 backend.
class MujocoBackend : public Backend {
 public:
  /// Builds the scene of `map` and stands the robot at the map's start pose. Throws
  /// std::runtime_error if MuJoCo rejects the model.
  explicit MujocoBackend(const world::Map& map, const MujocoOptions& options = {});
  ~MujocoBackend() override;
  MujocoBackend(const MujocoBackend&) = delete;
  MujocoBackend& operator=(const MujocoBackend&) = delete;

  std::string name() const override { return "mujoco"; }
  double time() const override;
  world::Pose2 pose() const override;
  void command(const VelocityCommand& cmd) override;
  void request_gait(control::GaitKind gait) override { controller_.request_gait(gait); }
  control::GaitKind gait() const override { return controller_.gait(); }
  /// Runs ⌊(dt + carried remainder) / timestep⌋ simulator steps; kFallen once the trunk is too
  /// low or tilted (and from then on).
  StepStatus step(double dt) override;
  /// No camera yet: always nothing.
  std::optional<perception::Frame> capture() override { return std::nullopt; }

  /// The trunk now.
  BodyState body() const;
  /// Whether the robot fell.
  bool fallen() const { return fallen_; }
  /// The controller (statistics, gait clock).
  const control::LocomotionController& controller() const { return controller_; }
  /// The scene.
  const MujocoScene& scene() const { return scene_; }
  /// CPU seconds spent in the controller and in the simulator so far.
  double controller_cpu_s() const { return controller_cpu_; }
  double simulator_cpu_s() const { return sim_cpu_; }  ///< see controller_cpu_s
  /// MuJoCo's model and data (for tests and recordings).
  const mjModel_* mj_model() const { return m_; }
  const mjData_* mj_data() const { return d_; }
  /// MuJoCo's data, for moving the scene's mocap bodies (the scenario's objects).
  mjData_* mj_data_mutable() { return d_; }

 private:
  control::RobotState read_state() const;

  MujocoOptions options_;
  MujocoScene scene_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  control::LocomotionController controller_;
  int trunk_body_ = -1;
  long steps_ = 0;
  double carry_ = 0;
  bool fallen_ = false;
  std::array<double, 12> tau_{};
  double controller_cpu_ = 0, sim_cpu_ = 0;
  std::mt19937 rng_;
  double next_push_ = 0, push_end_ = -1;
  Eigen::Vector3d push_{0, 0, 0};
};

}  // namespace vrpc::backends
