// Where the generators may put an object: inside a room, clear of walls and
// furniture, out of the doorways, with a footprint position the robot can
// reach within its interaction radius, and never where it would cut a
// passage: either against a wall or with room for the robot all around it.
#pragma once

#include <optional>
#include <vector>

#include "compiler/world/geometry.h"
#include "tests/support/gen_random.h"
#include "tests/support/map_generator.h"
#include "tests/support/reach_grid.h"

namespace vrpc::gen {

/// The clear width the generators keep between solids that are not
/// touching (furniture, walls, standing objects): the footprint's diameter
/// and 0.3 m, so the robot passes every gap they leave.
inline double passage_width(double footprint_radius) {
  return 2 * footprint_radius + 0.3;
}

/// The box around a door (both sides) that no furniture or standing object
/// enters: the opening and 0.3 m either side along the wall, the passage
/// width and 0.3 m deep into each room.
world::Box2 door_keepout(const MapSummary::Door& door, double wall_thickness,
                         double footprint_radius);

/// A solid disc an object occupies.
struct Disc {
  world::Point centre;  ///< metres
  double radius = 0;    ///< metres
};

/// Distance from p to a polygon (0 inside it).
double distance_to_polygon(world::Point p, const world::Polygon& poly);

/// Placement rules over one generated map and its reachable grid.
class Placer {
 public:
  /// Checks against `map` and `grid` (both must outlive the placer).
  Placer(const MapSummary& map, const ReachGrid& grid);

  /// Whether an object of shape radius `shape_r` and interaction radius
  /// `interaction_r` may stand at p in room `room`: its disc is 5 cm clear of
  /// every solid; against a wall (within shape_r + 0.3 m of it) or a passage
  /// width from it, for every wall of the room; a passage width from the
  /// room's furniture and from every disc of `others` (and 1.5 m from the
  /// start); outside every door keep-out by the footprint; and some footprint
  /// position at shape_r + footprint + 5 cm from p is reachable and clear of
  /// `others`.
  bool fits(int room, world::Point p, double shape_r, double interaction_r,
            const std::vector<Disc>& others) const;
  /// A position in room `room` (drawn uniformly, rounded to 1 cm) that fits,
  /// or nothing after `tries` draws.
  std::optional<world::Point> sample(int room, double shape_r, double interaction_r,
                                     const std::vector<Disc>& others, Rng& rng,
                                     int tries = 150) const;
  /// The room's floor inside the wall faces.
  world::Box2 interior(int room) const;
  /// A point `depth` metres from door `door`'s centre into room `room`.
  world::Point door_point(int door, int room, double depth) const;

 private:
  const MapSummary& map_;
  const ReachGrid& grid_;
  std::vector<world::Box2> keepouts_;
};

/// p rounded to 1 cm (what the generators write).
world::Point round_cm(world::Point p);

}  // namespace vrpc::gen
