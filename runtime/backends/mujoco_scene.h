// The MuJoCo world built from a map: floor, walls, obstacles and an occupancy image's blocked
// cells as boxes, stairs (steps of 8–10 cm) for the map's stairs areas with a landing at the
// top, raised floors for regions on upper levels, the A1 of runtime/model standing at the map's
// start pose, and the task objects as visual mocap bodies (object_appearance.h).
#pragma once

#include <string>
#include <vector>

#include "compiler/world/map.h"
#include "runtime/backends/scenario.h"
#include "runtime/model/a1_description.h"

struct mjModel_;

namespace vrpc::backends {

/// One static box of the scene.
struct SceneBox {
  std::string name;       ///< geom name
  double cx = 0, cy = 0;  ///< centre on the floor plane, m
  double z0 = 0, z1 = 0;  ///< bottom and top, m
  double hx = 0, hy = 0;  ///< half extents along the box's own x and y, m
  double yaw = 0;         ///< rotation of the box's x axis from the world's, rad
  bool walkable = false;  ///< a floor piece (step, landing, raised floor) the feet stand on

  /// Whether (x, y) lies in the box's footprint.
  bool covers(double x, double y) const;
};

/// A task object drawn in the scene (object_appearance.h): a mocap body the
/// backend moves, visual only.
struct SceneObject {
  std::string name;                                   ///< body name (unique)
  std::string object_class;                           ///< decides its look
  Shape shape;                                        ///< its size
  std::array<std::uint8_t, 3> colour{200, 200, 200};  ///< cans take it
};

/// Geom group of the drawn task objects (the robot and the static scene are in group 0).
inline constexpr int kObjectGeomGroup = 3;

/// Depth at which a hidden object body waits, m: below the floor, out of every camera's view.
inline constexpr double kHiddenObjectZ = -20;

/// Choices for building a scene.
struct SceneOptions {
  double wall_height = 2.5;       ///< m
  double max_step_height = 0.10;  ///< the stairs get ceil(rise / this) steps, m
  double landing_length = 1.0;    ///< flat top of every flight beyond its area, m
  double timestep = 0.001;        ///< simulator step, s
  /// An occupancy image's blocked cells become wall boxes when they merge
  /// into at most this many rectangles (else they are left out).
  std::size_t max_grid_boxes = 3000;
  /// Task objects, each a mocap body hidden at kHiddenObjectZ until moved.
  std::vector<SceneObject> objects;
  int offscreen_width = 640;   ///< largest offscreen render, pixels
  int offscreen_height = 480;  ///< largest offscreen render, pixels
};

/// A built scene: the boxes, the MJCF text (the robot's model with the boxes added to its world)
/// and the robot's start on the floor.
struct MujocoScene {
  std::vector<SceneBox> boxes;  ///< every static box, walls first
  std::string mjcf;             ///< the whole MuJoCo model
  world::Pose2 start;           ///< the map's start pose
  double start_ground = 0;      ///< ground height at the start, m

  /// The height of the walkable surface at (x, y): the top of the highest walkable box covering
  /// it, or 0 (the floor).
  double ground_height(double x, double y) const;
};

/// Builds the scene of `map` for robot `desc`. Walls, obstacles and terrain polygons that are
/// rectangles become oriented boxes; any other polygon becomes its axis-aligned bounding box.
/// A stairs area of rise R climbs along its `up_yaw` in ceil(R / max_step_height) equal steps
/// (a rise of 0 takes the map's step height, clamped to 8–10 cm, as one step); every region of
/// level L > 0 is raised to the summed rise of the flights up to L.
MujocoScene build_scene(const world::Map& map, const model::A1Description& desc = {},
                        const SceneOptions& options = {});

/// Compiles an MJCF text (e.g. MujocoScene::mjcf) through MuJoCo's virtual file system; the
/// caller owns the model (mj_deleteModel). Throws std::runtime_error with MuJoCo's message if
/// it is rejected.
mjModel_* load_mjcf(const std::string& mjcf);

/// A map for trying locomotion alone: a 40 × 12 m floor, start at the origin facing +x and,
/// with `stairs`, a flight of `steps` steps of `step_height` (tread 0.30 m) starting 1.5 m ahead
/// with a level-1 floor after it.
world::Map test_map(bool stairs, int steps = 5, double step_height = 0.10);

}  // namespace vrpc::backends
