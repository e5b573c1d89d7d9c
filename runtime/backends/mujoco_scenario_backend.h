// Backend "mujoco" for `vrpc run`: the legged A1 in MuJoCo (MujocoBackend:
// the scene of the scenario's map, the MPC and leg controller) moves the
// robot, and the scenario's objects are bodies of that scene (people walk
// their routes, objects appear and vanish). The head camera is either
// rendered from the MuJoCo scene (MujocoCamera: colour and depth, boxes from
// the trained YOLO detector or from the segmentation render) or the
// scenario's simulated camera and detector (ScenarioSensors) seeing from the
// trunk's pose.
#pragma once

#include <memory>
#include <random>
#include <string>

#include "runtime/backends/mujoco_backend.h"
#include "runtime/backends/mujoco_camera.h"
#include "runtime/backends/scenario.h"
#include "runtime/backends/scenario_sensors.h"

namespace vrpc::perception {
class YoloDetector;
}

namespace vrpc::backends {

/// Where the mujoco backend's frames come from.
enum class CameraSource {
  kSimulated,  ///< ScenarioSensors: the 2-D ray-cast camera and the simulated detector
  kRendered,   ///< MujocoCamera: rendered colour and depth
};

/// Where a rendered frame's boxes come from.
enum class DetectorSource {
  kYolo,          ///< the trained detector (perception::YoloDetector) on the colour image
  kSegmentation,  ///< a perfect detector: the boxes of the segmentation render
};

/// Choices of the mujoco scenario backend.
struct MujocoScenarioOptions {
  MujocoOptions legs;                              ///< the A1 and its scene
  CameraSource camera = CameraSource::kRendered;   ///< the head camera
  DetectorSource detector = DetectorSource::kYolo;  ///< for rendered frames
  /// Directory of vrpc-yolo.{cfg,weights,names} (kYolo); empty: the model
  /// committed with the sources (default_detector_model_dir()).
  std::string model_dir;
  double detector_confidence = 0.3;  ///< boxes below this score are dropped
  double camera_up = 0.05;           ///< camera above the trunk's origin, m
};

/// The legged robot in a scenario.
class MujocoScenarioBackend : public Backend {
 public:
  /// Builds the MuJoCo scene of the scenario's map, with a body per scenario
  /// instance, and the robot at the map's start. Throws std::runtime_error if
  /// MuJoCo rejects the model, no rendering context can be made or the
  /// detector's files cannot be loaded.
  explicit MujocoScenarioBackend(Scenario scenario, const MujocoScenarioOptions& options = {});
  ~MujocoScenarioBackend() override;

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
  /// Steps the robot, then moves the objects' bodies to where they are.
  StepStatus step(double dt) override;
  /// At the scenario camera's rate: the rendered frame with its boxes, or the
  /// simulated camera at the trunk's planar pose.
  std::optional<perception::Frame> capture() override;
  std::vector<TrueInstance> truth() const override { return sensors_.truth(time()); }
  /// The scenario's speed limit, the command's rate limit as braking, and a
  /// margin for the legged controller's tracking error (the trunk sways and
  /// lags its command by up to about 0.1 m at the speeds missions use).
  MotionEnvelope envelope() const override {
    return {scenario_.limits.max_speed, accel_, 0.15};
  }

  /// The MuJoCo robot.
  const MujocoBackend& legs() const { return *legs_; }
  /// The head camera's pose now (optical frame, as in perception::Frame).
  Eigen::Isometry3d camera_pose() const;
  /// Renders the head camera now, with the segmentation (for tests and recordings).
  MujocoRender render_now(bool segmentation);
  /// Frames rendered so far (0 with the simulated camera).
  long frames() const { return frames_; }
  /// Mean seconds per rendered frame and per detector call so far.
  double render_seconds() const { return frames_ ? render_s_ / frames_ : 0; }
  double detect_seconds() const { return frames_ ? detect_s_ / frames_ : 0; }  ///< see render_seconds

 private:
  void place_objects();
  Scenario scenario_;
  MujocoScenarioOptions options_;
  std::unique_ptr<MujocoBackend> legs_;
  VelocityCommand target_, applied_;
  double accel_ = 0.6;      // m/s², planar
  double yaw_accel_ = 1.5;  // rad/s²
  ScenarioSensors sensors_;
  int trunk_body_ = -1;             // the robot's trunk (camera mount, hidden from the camera)
  std::vector<int> instance_body_;  // scenario instance → MuJoCo body
  std::vector<int> body_instance_;  // MuJoCo body → scenario instance, −1
  std::unique_ptr<MujocoCamera> camera_;
  std::unique_ptr<perception::YoloDetector> yolo_;
  std::mt19937_64 rng_;
  long next_frame_ = 0;
  long frames_ = 0;
  double render_s_ = 0, detect_s_ = 0;
};

/// runtime/perception/models of the source tree this build was made from.
std::string default_detector_model_dir();

}  // namespace vrpc::backends
