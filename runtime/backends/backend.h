// The interface between the executive and whatever moves the robot: the
// kinematic mission simulator, the MuJoCo A1, or the real A1. The executive
// only ever talks to a Backend.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/world/geometry.h"
#include "runtime/control/gait.h"
#include "runtime/perception/frame.h"

namespace vrpc::backends {

/// A body velocity command in the robot's own frame (x forward, y left).
struct VelocityCommand {
  double vx = 0;        ///< m/s forward
  double vy = 0;        ///< m/s left
  double yaw_rate = 0;  ///< rad/s counterclockwise
};

/// What one step of the backend did.
enum class StepStatus {
  kOk,        ///< moved as commanded (within limits)
  kBlocked,   ///< the commanded motion would collide; the base stopped at contact
  kFallen,    ///< legged backends: the body fell (the run cannot go on)
};

/// Where an object really is (simulated backends only: the oracle and the
/// tests compare against it; the executive never reads it).
struct TrueInstance {
  std::string id;            ///< scenario id
  std::string object_class;  ///< class
  world::Point position;     ///< metres, now
  bool present = true;       ///< false once it vanished (or before it appears)
  bool moving = false;       ///< walking a route right now
};

/// How far the robot may get from where it is before it can be stopped:
/// what the executive's shield bounds its motion with.
struct MotionEnvelope {
  double max_speed = 1.0;  ///< m/s, planar speed the base can reach
  double brake = 1.5;      ///< m/s², the deceleration it can count on when commanded to stop
  double margin = 0.02;    ///< m, how far the footprint centre may stray from the commanded motion
};

/// A robot the executive can drive.
class Backend {
 public:
  virtual ~Backend() = default;
  /// "kinematic", "mujoco", "a1".
  virtual std::string name() const = 0;
  /// Seconds since the run started.
  virtual double time() const = 0;
  /// The base pose on the floor plane.
  virtual world::Pose2 pose() const = 0;
  /// Sets the command held until the next call (clamped to the robot's limits).
  virtual void command(const VelocityCommand& cmd) = 0;
  /// Asks for a gait; legged backends switch at the next phase boundary.
  virtual void request_gait(control::GaitKind gait) = 0;
  /// The gait in use now.
  virtual control::GaitKind gait() const = 0;
  /// Advances the world by dt seconds under the held command.
  virtual StepStatus step(double dt) = 0;
  /// A camera frame at the current time, or nothing when the camera has no
  /// new frame yet (it runs at its own rate).
  virtual std::optional<perception::Frame> capture() = 0;
  /// The motion envelope of the base (speeds, braking, tracking error).
  virtual MotionEnvelope envelope() const { return {}; }
  /// The true world now (empty on hardware).
  virtual std::vector<TrueInstance> truth() const { return {}; }
};

}  // namespace vrpc::backends
