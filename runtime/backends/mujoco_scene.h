// The MuJoCo world built from a map: floor, walls and obstacles as boxes, stairs (steps of
// 8–10 cm) for the map's stairs areas with a landing at the top, raised floors for regions on
// upper levels, and the A1 of runtime/model standing at the map's start pose.
#pragma once

#include <string>
#include <vector>

#include "compiler/world/map.h"
#include "runtime/model/a1_description.h"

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

/// Choices for building a scene.
struct SceneOptions {
  double wall_height = 2.5;       ///< m
  double max_step_height = 0.10;  ///< the stairs get ceil(rise / this) steps, m
  double landing_length = 1.0;    ///< flat top of every flight beyond its area, m
  double timestep = 0.001;        ///< simulator step, s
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

/// A map for trying locomotion alone: a 40 × 12 m floor, start at the origin facing +x and,
/// with `stairs`, a flight of `steps` steps of `step_height` (tread 0.30 m) starting 1.5 m ahead
/// with a level-1 floor after it.
world::Map test_map(bool stairs, int steps = 5, double step_height = 0.10);

}  // namespace vrpc::backends
