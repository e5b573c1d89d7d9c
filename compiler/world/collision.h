// Collision queries of the robot footprint against the solid parts of a map
// (walls, obstacles, blocked cells of the occupancy grid), over FCL. FCL stays
// inside collision.cc: this header shows only plain types.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "compiler/world/geometry.h"
#include "compiler/world/map.h"

namespace vrpc::world {

/// The solid geometry of a map, prepared for FCL: every wall and obstacle
/// polygon is split into convex pieces and extruded to a prism; blocked
/// occupancy cells are merged into boxes. A disc footprint at a point is a
/// sphere, a swept footprint along a segment is a capsule; both lie in the
/// z = 0 plane, so 3-D contact with a prism is exactly 2-D contact with its
/// polygon. Queries are const and allocate their query shape per call; one
/// checker may be shared by threads only if FCL's broadphase is (it is not
/// documented to be, so use one per thread).
class CollisionChecker {
 public:
  /// Builds the solids of `map`.
  explicit CollisionChecker(const Map& map);
  ~CollisionChecker();
  /// Movable, not copyable (FCL objects are owned).
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;

  /// True when the closed disc of radius r at c touches a solid (r >= 0;
  /// r = 0 asks whether c itself is inside a solid).
  bool disk_collides(Point c, double r) const;
  /// True when the disc of radius r swept along segment a→b (a capsule)
  /// touches a solid.
  bool capsule_collides(Point a, Point b, double r) const;
  /// Exact 2-D distance from p to the nearest solid (0 when inside one;
  /// +infinity when the map has no solids). Linear in the number of convex
  /// pieces; for diagnostics and tests, not for inner loops.
  double clearance(Point p) const;

  /// The convex solid pieces (counterclockwise), as handed to FCL.
  const std::vector<Polygon>& pieces() const;
  /// Number of FCL collision objects.
  std::size_t object_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vrpc::world
