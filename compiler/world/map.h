// The map a mission runs in, as plain data: bounds, walls and obstacles,
// an optional occupancy grid, named regions, prior object instances, terrain
// areas and the robot. maps/README.md documents the YAML form (format
// "vrpc-map", version 1) that map_loader.h reads.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/common/source.h"
#include "compiler/world/geometry.h"

namespace vrpc::world {

/// The `format:` value every map file carries.
inline constexpr const char* kMapFormatName = "vrpc-map";
/// The format version this build reads and writes.
inline constexpr int kMapFormatVersion = 1;

/// A wall piece: a solid polygon. A polyline wall of the file becomes one
/// rectangle per segment.
struct Wall {
  Polygon polygon;  ///< simple, counterclockwise
  Span span;        ///< the wall entry in the map file
};

/// A named solid obstacle (furniture, a pillar): a solid polygon.
struct Obstacle {
  std::string name;  ///< optional name (for messages); may be empty
  Polygon polygon;   ///< simple, counterclockwise
  Span span;         ///< the entry in the map file
};

/// A ROS map_server style occupancy grid, already thresholded.
struct OccupancyGrid {
  /// What a cell is after thresholding.
  enum Cell : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };
  std::string image;                ///< the image path as written in the map file
  int width = 0;                    ///< cells along x
  int height = 0;                   ///< cells along y
  double resolution = 0.05;         ///< metres per cell
  Point origin;                     ///< world position of the lower-left corner of cell (0, 0)
  bool unknown_is_occupied = true;  ///< whether kUnknown cells block the robot
  /// width * height cells, row 0 at the bottom (y = origin.y), i.e. the
  /// image's last row; cells[row * width + col].
  std::vector<std::uint8_t> cells;
  Span span;  ///< the `occupancy:` entry

  /// The cell at column col, row row (row 0 at the bottom).
  Cell at(int col, int row) const { return static_cast<Cell>(cells[row * width + col]); }
  /// Whether the cell blocks the robot.
  bool blocked(int col, int row) const {
    Cell c = at(col, row);
    return c == kOccupied || (c == kUnknown && unknown_is_occupied);
  }
  /// Whether the cell containing world point p blocks the robot (points
  /// outside the grid are not blocked).
  bool blocked_at(Point p) const {
    double fx = (p.x - origin.x) / resolution, fy = (p.y - origin.y) / resolution;
    if (fx < 0 || fy < 0 || fx >= width || fy >= height) return false;
    return blocked(static_cast<int>(fx), static_cast<int>(fy));
  }
  /// The blocked cells merged into rectangles (world coordinates): runs of a
  /// row, extended upward while the next row has the same run. A drawn or
  /// cleaned map gives few; raw SLAM speckle gives many.
  std::vector<Box2> blocked_rectangles() const;
};

/// A named region: a simple polygon whose name is a proposition of the
/// mission language. Regions may overlap.
struct Region {
  std::string name;  ///< the proposition name (`A`, `B`, ...)
  Polygon polygon;   ///< simple, counterclockwise
  int level = 0;     ///< floor level the region is on (0 = ground)
  Span span;         ///< the `name:` value in the map file
};

/// A prior object instance: where the map says an object of a class is.
struct ObjectInstance {
  std::string object_class;  ///< e.g. `doctor`
  std::string id;            ///< unique among all instances of the map
  Point position;            ///< metres
  double radius = 1.0;       ///< interaction radius: within it the robot "is at" the object
  bool movable = false;      ///< whether the object may move (people) or not (a trash can)
  Span span;                 ///< the `id:` value in the map file
};

/// The kind of a terrain area.
enum class TerrainKind {
  kStairs,  ///< a flight of stairs between two levels
  kRough,   ///< uneven ground (the runtime prefers a static gait)
};

/// An area whose ground is not flat floor; the runtime picks gaits from it.
struct TerrainArea {
  TerrainKind kind = TerrainKind::kStairs;  ///< stairs or rough ground
  std::string name;                         ///< unique among terrain areas
  Polygon polygon;                          ///< simple, counterclockwise
  int from_level = 0;                       ///< stairs: level at the bottom
  int to_level = 1;                         ///< stairs: level at the top
  double rise = 0;                          ///< stairs: total height difference, metres
  double step_height = 0;                   ///< stairs: height of one step, metres
  double up_yaw = 0;                        ///< stairs: heading of the ascent, radians
  Span span;                                ///< the `name:` value in the map file
};

/// The robot as the planner sees it: a disc footprint.
struct Robot {
  double footprint_radius = 0.35;  ///< metres (A1: about 0.35)
  Pose2 start;                     ///< where the mission starts
  std::string start_name;          ///< optional label of the start position (e.g. "1")
  Span start_span;                 ///< the `start:` entry in the map file
};

/// A whole map.
struct Map {
  std::string name;                           ///< `name:` of the file (display only)
  int version = kMapFormatVersion;            ///< format version the file declared
  Box2 bounds;                                ///< the workspace; the footprint stays inside it
  std::vector<Wall> walls;                    ///< solid wall pieces
  std::vector<Obstacle> obstacles;            ///< solid obstacles
  std::optional<OccupancyGrid> occupancy;     ///< optional occupancy image
  std::vector<Region> regions;                ///< named regions, file order
  std::vector<ObjectInstance> objects;        ///< prior instances, file order
  std::vector<std::string> declared_classes;  ///< `classes:`: classes known without prior instances
  std::vector<TerrainArea> terrain;           ///< terrain areas
  Robot robot;                                ///< footprint and start pose
  std::shared_ptr<const SourceFile> source;   ///< the file it was read from (may be null)

  /// The region called `name`, or null.
  const Region* find_region(const std::string& name) const;
  /// The instance with id `id`, or null.
  const ObjectInstance* find_object(const std::string& id) const;
};

}  // namespace vrpc::world
