// The simulated RGB-D head camera of the kinematic backend: depth by ray
// casting against the PrismScene (walls, obstacles, grid cells, objects) and
// the floor plane, a per-pixel object id, and for every object in view its
// visible and unoccluded pixel counts and the box of its visible pixels (the
// ground truth the simulated detector starts from).
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "compiler/world/geometry.h"
#include "runtime/backends/prism_scene.h"
#include "runtime/backends/scenario.h"
#include "runtime/perception/frame.h"

namespace vrpc::backends {

/// What the camera really sees of one object in one frame.
struct TrueView {
  int object = -1;           ///< PlacedObject::index
  int visible_pixels = 0;    ///< pixels where it is the nearest surface, depth within range
  int projected_pixels = 0;  ///< pixels it would cover with nothing else in the scene
  int x0 = 0;                ///< bounding box of the visible pixels, [x0, x1) × [y0, y1)
  int y0 = 0;                ///< top row (inclusive)
  int x1 = 0;                ///< right column (exclusive)
  int y1 = 0;                ///< bottom row (exclusive)
  /// visible / projected (0 when nothing projects).
  double visible_fraction() const {
    return projected_pixels ? static_cast<double>(visible_pixels) / projected_pixels : 0.0;
  }
};

/// One rendered frame: the perception::Frame (depth, intrinsics, pose; no
/// boxes yet), the id image and the true views.
struct CameraRender {
  perception::Frame frame;      ///< boxes empty: the detector fills them
  std::vector<int> object_at;   ///< per pixel (row-major): object index of a valid return, or -1
  std::vector<TrueView> views;  ///< one per object with projected_pixels > 0, by object index
};

/// The pinhole intrinsics of a camera model: square pixels, fx = fy =
/// (width / 2) / tan(hfov / 2), principal point at the image centre, the
/// model's depth range. Every camera of a scenario (simulated or rendered) uses it.
perception::CameraIntrinsics intrinsics_of(const CameraModel& model);

/// A pinhole depth camera on the robot's base.
class SimCamera {
 public:
  /// The camera `model` looking at `scene` (kept by reference: it must outlive the camera).
  SimCamera(const CameraModel& model, const PrismScene& scene);

  /// The intrinsics: fx = fy = (width / 2) / tan(hfov / 2), principal point
  /// at the image centre, the model's range.
  const perception::CameraIntrinsics& intrinsics() const { return intr_; }
  /// The optical frame (x right, y down, z forward) in the world for a base pose.
  Eigen::Isometry3d world_from_camera(const world::Pose2& base) const;

  /// Renders at base pose `base`, time `time`. Adds zero-mean noise of σ =
  /// depth_noise to each valid depth when `rng` is given (noise-free
  /// otherwise; one draw from rng per frame seeds the per-pixel stream; the
  /// noise is a sum of four uniforms, close to Gaussian, cut at 3.46σ). With pitch 0 one
  /// floor ray is cast per column and each row's hit follows from the
  /// heights; with pitch a floor ray is cast per pixel (slower, exact).
  CameraRender render(const world::Pose2& base, double time, std::mt19937_64* rng = nullptr) const;

 private:
  CameraModel model_;
  const PrismScene& scene_;
  perception::CameraIntrinsics intr_;
};

}  // namespace vrpc::backends
