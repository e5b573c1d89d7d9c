// The scenario's simulated head camera and detector, for any backend that
// moves a robot through a scenario's world: the kinematic base, or the
// MuJoCo A1 with `--camera simulated` (its default is the camera rendered
// from the MuJoCo scene, mujoco_camera.h). Renders the
// scenario's objects where they are at a given time, seen from a given
// base pose, at the camera's rate.
#pragma once

#include <optional>
#include <random>
#include <vector>

#include "runtime/backends/backend.h"
#include "runtime/backends/prism_scene.h"
#include "runtime/backends/scenario.h"
#include "runtime/backends/sim_camera.h"
#include "runtime/backends/sim_detector.h"

namespace vrpc::backends {

/// Camera + detector over a scenario. `scenario` must outlive it; not
/// movable (the camera refers to the scene).
class ScenarioSensors {
 public:
  /// The sensors of `scenario`, randomness seeded with scenario.seed.
  explicit ScenarioSensors(const Scenario& scenario);
  ScenarioSensors(const ScenarioSensors&) = delete;
  ScenarioSensors& operator=(const ScenarioSensors&) = delete;

  /// A frame from base pose `pose` at `time` when the camera is due (it runs
  /// at camera.rate from t = 0): noisy depth and the detector's boxes.
  std::optional<perception::Frame> capture(const world::Pose2& pose, double time);
  /// A noise-free render, without consuming randomness or the schedule.
  CameraRender render_now(const world::Pose2& pose, double time);
  /// Every scenario instance at `time`.
  std::vector<TrueInstance> truth(double time) const;

  /// The camera.
  const SimCamera& camera() const { return camera_; }
  /// The detector.
  const SimDetector& detector() const { return detector_; }

 private:
  void place_objects(double time);
  const Scenario& scenario_;
  PrismScene scene_;
  SimCamera camera_;
  SimDetector detector_;
  std::mt19937_64 rng_;
  long next_frame_ = 0;  // index of the next due frame: due at next_frame_ / rate
};

}  // namespace vrpc::backends
