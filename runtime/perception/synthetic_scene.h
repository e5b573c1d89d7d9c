// A small ray caster that renders Frames of simple scenes (floor, upright
// cylinders, axis-aligned boxes) with their ideal detector boxes; used by the
// perception tests and benchmark, and handy for anything that needs a Frame
// without a simulator.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/perception/frame.h"

namespace vrpc::perception {

/// An upright cylinder standing on [z0, z1] (a person, a can, a bottle).
struct SceneCylinder {
  std::string object_class;  ///< detector class; empty: not detected (scenery)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< floor position, metres
  double radius = 0.2;                               ///< metres
  double z0 = 0;                                     ///< bottom, metres
  double z1 = 1.8;                                   ///< top, metres
};

/// An axis-aligned box (a wall, a table, a bag).
struct SceneBox {
  std::string object_class;                       ///< detector class; empty: scenery (walls)
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< lower corner, metres
  Eigen::Vector3d max = Eigen::Vector3d::Ones();  ///< upper corner, metres
};

/// A scene: the floor z = 0 plus shapes.
struct SyntheticScene {
  std::vector<SceneCylinder> cylinders;  ///< upright cylinders
  std::vector<SceneBox> boxes;           ///< axis-aligned boxes
};

/// How to render.
struct RenderOptions {
  CameraIntrinsics intrinsics;  ///< image size and model
  double depth_noise = 0.0;     ///< standard deviation of additive Gaussian depth noise, metres
  std::uint64_t seed = 1;       ///< noise seed
  int box_padding = 2;          ///< detector boxes grow by this many pixels on each side
  int min_box_pixels = 20;      ///< objects with fewer visible pixels get no box
};

/// The world_from_camera pose of a camera at `eye` looking along heading
/// `yaw` (radians, world x towards y), pitched down by `pitch` radians.
Eigen::Isometry3d camera_pose(const Eigen::Vector3d& eye, double yaw, double pitch = 0);

/// Renders the depth image of `scene` seen from `world_from_camera`, and one
/// detector box (the visible pixels' bounding rectangle, padded) per shape
/// with a class and enough visible pixels; boxes of cylinders come first, in
/// scene order, then those of boxes. Occlusion is respected.
Frame render(const SyntheticScene& scene, const Eigen::Isometry3d& world_from_camera, double time,
             const RenderOptions& options = {});

}  // namespace vrpc::perception
