// The simulated world as the camera sees it: everything is a vertical prism
// standing on the floor (walls, obstacles, blocked occupancy cells, and the
// objects as cylinders or boxes), so a camera ray is a 2-D ray on the floor
// plane plus a height. PrismScene answers the 2-D part: the intervals along
// a floor ray where it is inside each prism.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "compiler/world/geometry.h"
#include "compiler/world/map.h"
#include "runtime/backends/scenario.h"

namespace vrpc::backends {

/// What a camera ray hits: a wall, an obstacle, a grid cell, an object, or
/// the floor.
enum class Surface : std::uint8_t { kWall, kObstacle, kGrid, kObject, kFloor };

/// Where a floor ray is inside one prism: s in [s_in, s_out] (metres along
/// the unit ray), the prism's height, and which object it is (-1: a solid of
/// the map).
struct PrismInterval {
  double s_in = 0;                   ///< entry distance (clamped to 0 when the ray starts inside)
  double s_out = 0;                  ///< exit distance
  double height = 0;                 ///< metres above the floor
  int object = -1;                   ///< object index, or -1 for walls, obstacles and grid cells
  Surface surface = Surface::kWall;  ///< which kind of prism
};

/// An object placed in the scene for one frame.
struct PlacedObject {
  int index = -1;         ///< caller's index (e.g. into Scenario::instances), >= 0
  world::Point position;  ///< centre of its footprint
  Shape shape;            ///< its extrusion
  std::array<std::uint8_t, 3> colour{200, 200, 200};  ///< RGB, for the colour image
};

/// The static solids of a map as prisms, plus the objects of the moment.
class PrismScene {
 public:
  /// Walls at heights.walls, obstacles at heights.obstacles, blocked grid
  /// cells at heights.grid; non-convex polygons are split into convex pieces.
  /// Blocked cells are merged into rectangles; up to max_grid_rectangles of
  /// them become pieces, more are walked cell by cell along each ray
  /// (Amanatides–Woo). Both give the same intervals up to rounding.
  PrismScene(const world::Map& map, const SolidHeights& heights,
             std::size_t max_grid_rectangles = 512);

  /// Replaces the objects.
  void set_objects(std::vector<PlacedObject> objects) { objects_ = std::move(objects); }
  /// The objects.
  const std::vector<PlacedObject>& objects() const { return objects_; }

  /// Appends to `out` every interval along the ray o + s·d (d a unit
  /// vector), s > 0: static solids up to s_max, objects at any distance.
  /// Unsorted; grid runs of consecutive blocked cells are merged.
  void cast(world::Point o, world::Point d, double s_max, std::vector<PrismInterval>& out) const;

  /// A subset of the prisms: indices of static pieces and of objects.
  struct Candidates {
    std::vector<int> pieces;   ///< into the static pieces
    std::vector<int> objects;  ///< into objects()
  };
  /// The prisms that rays from o with headings in [theta0, theta1] (the
  /// short way round) can meet: static pieces within s_max, objects at any
  /// distance (as cast() does); a bounding-circle test.
  void candidates(world::Point o, double theta0, double theta1, double s_max,
                  Candidates& out) const;
  /// cast() restricted to `only` (grid cells, when walked, are always cast).
  void cast(world::Point o, world::Point d, double s_max, const Candidates& only,
            std::vector<PrismInterval>& out) const;

  /// Number of convex static pieces (walls, obstacles, grid rectangles).
  std::size_t piece_count() const { return pieces_.size(); }
  /// Whether the grid is walked cell by cell (too many rectangles).
  bool walks_grid() const { return has_grid_; }

 private:
  struct Piece {
    std::vector<world::Point> vertices;  // counterclockwise
    std::vector<world::Point> normals;   // outward, per edge i (vertex i to i+1)
    world::Point centre;
    double radius = 0;  // bounding circle around centre
    double height = 0;
    Surface surface = Surface::kWall;
  };
  void add_polygon(const world::Polygon& poly, double height, Surface surface);
  bool cast_piece(const Piece& p, world::Point o, world::Point d, double s_max,
                  PrismInterval& out) const;
  bool cast_object(const PlacedObject& ob, world::Point o, world::Point d,
                   PrismInterval& out) const;
  void cast_grid(world::Point o, world::Point d, double s_max,
                 std::vector<PrismInterval>& out) const;

  std::vector<Piece> pieces_;
  bool has_grid_ = false;
  int grid_width_ = 0, grid_rows_ = 0;
  double grid_resolution_ = 0.05;
  world::Point grid_origin_;
  std::vector<std::uint8_t> blocked_;  // per cell, row 0 at the bottom
  double grid_height_ = 2.5;
  std::vector<PlacedObject> objects_;
};

}  // namespace vrpc::backends
