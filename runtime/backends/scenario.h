// The true world of one simulated run: the map it starts from, where every
// object instance really is (which may differ from the map), people walking
// routes, objects that appear or vanish, the robot's limits, the sensor
// model, a seed and a time limit. Plain data; scenario_loader.h reads it from
// a YAML file (format "vrpc-scenario", version 1, docs/SCENARIO.md).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compiler/common/source.h"
#include "compiler/world/geometry.h"
#include "compiler/world/map.h"

namespace vrpc::backends {

/// The `format:` value every scenario file carries.
inline constexpr const char* kScenarioFormatName = "vrpc-scenario";
/// The scenario format version this build reads.
inline constexpr int kScenarioFormatVersion = 1;

/// The 3-D shape of an object: a vertical extrusion standing on the floor.
struct Shape {
  /// Which extrusion.
  enum Kind { kCylinder, kBox };
  Kind kind = kCylinder;  ///< cylinder (radius, height) or box (size_x, size_y, height)
  double radius = 0.2;    ///< cylinder radius, metres
  double size_x = 0.4;    ///< box extent along its own x, metres
  double size_y = 0.4;    ///< box extent along its own y, metres
  double height = 0.6;    ///< metres above the floor (cylinder and box)
  double yaw = 0;         ///< box heading, radians (a cylinder ignores it)

  /// An upright cylinder.
  static Shape cylinder(double r, double h) { return {kCylinder, r, 2 * r, 2 * r, h, 0}; }
  /// A box sx × sy × sz turned by yaw.
  static Shape box(double sx, double sy, double sz, double yaw = 0) {
    return {kBox, 0.5 * std::max(sx, sy), sx, sy, sz, yaw};
  }
  /// Radius of the disc around the centre that contains the footprint.
  double bounding_radius() const;
};

/// The default shape of a class: people (doctor, nurse, human, person,
/// patient, visitor, staff) an upright cylinder r 0.22 h 1.7; can r 0.2
/// h 0.6; water/bottle r 0.04 h 0.25; bag box 0.35 × 0.2 × 0.45; chair box
/// 0.45 × 0.45 × 0.9; anything else a cylinder r 0.2 h 0.5.
Shape default_shape(const std::string& object_class);
/// Whether `object_class` names people (the classes listed above).
bool is_person_class(const std::string& object_class);

/// One stop of a route.
struct Waypoint {
  world::Point position;  ///< metres
  double pause = 0;       ///< seconds spent standing here on arrival
};

/// A walk: from the instance's own position through the waypoints in order.
struct Route {
  std::vector<Waypoint> waypoints;  ///< at least one
  double speed = 1.0;               ///< m/s while walking
  bool loop = true;       ///< true: back to the start position and again; false: once, then stay
  double start_time = 0;  ///< seconds: rests at its position until then
};

/// An object instance as it really is in this run.
struct SimInstance {
  std::string id;            ///< unique id (the map's id for map instances)
  std::string object_class;  ///< detector class
  world::Point position;     ///< where it is at time 0 (the route's start), metres
  Shape shape;               ///< its 3-D shape
  std::array<std::uint8_t, 3> colour{200, 200, 200};  ///< RGB, for renderers that draw colour
  bool from_map = false;       ///< a prior instance of the map (possibly moved)
  bool moved = false;          ///< from_map and not where the map says
  bool absent = false;         ///< from_map but not in the world at all
  bool solid = true;           ///< blocks the robot's footprint
  std::optional<Route> route;  ///< people who walk
  double appear_time = 0;      ///< seconds: present from then on
  double vanish_time = std::numeric_limits<double>::infinity();  ///< seconds: gone from then on
  Span span;  ///< its id in the scenario file ({} for a map instance not listed)

  /// Present at time t: not absent and appear_time <= t < vanish_time.
  bool present_at(double t) const;
  /// Position at time t (its route, or `position`).
  world::Point position_at(double t) const;
  /// Whether it walks (not pausing, not resting) at time t.
  bool moving_at(double t) const;
};

/// Limits of the planar base (A1-like defaults).
struct RobotLimits {
  double max_speed = 1.0;          ///< m/s, forward and in total planar speed
  double max_reverse_speed = 0.5;  ///< m/s backwards
  double max_lateral_speed = 0.5;  ///< m/s sideways
  double max_yaw_rate = 1.5;       ///< rad/s
  double max_accel = 1.5;          ///< m/s², norm of the planar acceleration
  double max_yaw_accel = 3.0;      ///< rad/s²
};

/// The head camera: where it sits on the robot and its image.
struct CameraModel {
  double forward = 0.25;      ///< metres ahead of the base centre
  double height = 0.3;        ///< metres above the floor
  double pitch_deg = 0;       ///< degrees, positive looks down
  double hfov_deg = 60;       ///< horizontal field of view, degrees (square pixels)
  int width = 320;            ///< pixels
  int height_px = 240;        ///< pixels
  double rate = 5;            ///< frames per second
  double min_range = 0.1;     ///< metres of depth; nearer returns are invalid
  double max_range = 8.0;     ///< metres of depth; farther returns are invalid
  double depth_noise = 0.01;  ///< metres, σ of the zero-mean noise added to each valid depth
  bool rgb = false;           ///< also render a flat-shaded colour image (Frame::rgb)
};

/// The simulated detector's errors.
struct DetectorModel {
  double miss_rate = 0.05;            ///< probability a visible object yields no box
  double false_positive_rate = 0.02;  ///< probability per frame of one box on background
  double box_jitter = 2.0;            ///< pixels, σ of the noise on each box edge
  double min_visible_fraction = 0.3;  ///< visible / unoccluded pixels needed for a box
  int min_box_pixels = 16;            ///< fewer visible pixels give no box
};

/// Heights of the map's solids for the camera (they are vertical prisms).
struct SolidHeights {
  double walls = 2.5;      ///< metres
  double obstacles = 0.8;  ///< metres, every obstacle not in `named`
  double grid = 2.5;       ///< metres, every blocked occupancy cell
  /// Heights of single obstacles by their map name (e.g. {"bed_a", 0.6}).
  std::vector<std::pair<std::string, double>> named;

  /// The height of the obstacle called `name` (`obstacles` unless named).
  double obstacle(const std::string& name) const {
    for (const auto& [n, h] : named)
      if (n == name) return h;
    return obstacles;
  }
};

/// A whole scenario.
struct Scenario {
  std::string name;                    ///< display only
  std::string map_path;                ///< as resolved (for messages and logs)
  world::Map map;                      ///< the map it starts from, as loaded
  std::uint64_t seed = 1;              ///< seeds the run's std::mt19937_64
  double time_limit = 600;             ///< seconds
  world::Pose2 start;                  ///< the robot's start (the map's unless overridden)
  RobotLimits limits;                  ///< the base
  CameraModel camera;                  ///< the head camera
  DetectorModel detector;              ///< the detector's errors
  SolidHeights heights;                ///< heights of walls, obstacles, grid cells
  std::vector<SimInstance> instances;  ///< the map's instances (in map order), then the extra ones

  /// The instance with id `id`, or null.
  const SimInstance* find(const std::string& id) const;
  /// Every class of the scenario (map classes, declared classes, extra
  /// instances), sorted, without repeats: what false positives are drawn from.
  std::vector<std::string> classes() const;
};

/// The scenario of `map` as it stands: every prior instance where the map
/// says, default shapes, default models, the map's start, seed 1.
Scenario scenario_from_map(world::Map map);

}  // namespace vrpc::backends
