// A camera rendered from a MuJoCo scene on the CPU: OSMesa (Mesa's software
// rasterizer; no GPU or display is needed) draws the scene from any pose with
// a pinhole perception::CameraIntrinsics, and reads back colour, depth (metres
// along the optical axis, as perception::Frame wants it) and, on request, a
// segmentation: which body each pixel shows. The robot's own body can be left
// out of the picture (a head camera does not see its own trunk).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "runtime/perception/frame.h"

struct mjModel_;
struct mjData_;

namespace vrpc::backends {

/// One rendered image.
struct MujocoRender {
  /// depth (metres, 0 = no return within the intrinsics' range), rgb, the
  /// intrinsics and world_from_camera; no boxes.
  perception::Frame frame;
  /// Per pixel, row-major: the MuJoCo body id seen there, −1 for none (only
  /// filled when segmentation was asked for).
  std::vector<int> body;
};

/// An offscreen camera over one mjModel. Holds its own OSMesa context, made
/// current on every render, so one camera is used by one thread at a time.
class MujocoCamera {
 public:
  /// A camera for `model` (which must outlive it and whose offscreen buffer,
  /// <visual><global offwidth offheight>, must hold the image) with
  /// `intrinsics` (square pixels: fx == fy). Geoms of the bodies whose root is
  /// `hidden_root_body` (e.g. the robot's trunk) are not drawn; −1 draws all.
  /// Throws std::runtime_error if the context cannot be made or the image
  /// does not fit.
  MujocoCamera(const mjModel_* model, const perception::CameraIntrinsics& intrinsics,
               int hidden_root_body = -1);
  ~MujocoCamera();
  MujocoCamera(const MujocoCamera&) = delete;
  MujocoCamera& operator=(const MujocoCamera&) = delete;

  /// Renders `data`'s state seen from `world_from_camera` (optical frame:
  /// x right, y down, z forward). With `segmentation`, also fills `body`
  /// (a second pass).
  MujocoRender render(const mjData_* data, const Eigen::Isometry3d& world_from_camera,
                      bool segmentation = false);

  /// Whether lights cast shadows (off by default: they double the cost of a
  /// software render).
  void set_shadows(bool on) { shadows_ = on; }

  /// The intrinsics every render has.
  const perception::CameraIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  struct Gl;
  const mjModel_* model_;
  perception::CameraIntrinsics intrinsics_;
  int hidden_root_ = -1;
  bool shadows_ = false;
  std::unique_ptr<Gl> gl_;
};

/// The pose of a camera `forward` m ahead of and `up` m above a base frame's
/// origin, pitched down by `pitch` rad, looking along the base's x axis:
/// world_from_camera for a base at `world_from_base` (x forward, z up).
Eigen::Isometry3d camera_on_base(const Eigen::Isometry3d& world_from_base, double forward,
                                 double up, double pitch);

}  // namespace vrpc::backends
