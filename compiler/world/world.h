// The world model the planner works in: a loaded Map with its collision
// model, region lookup, terrain lookup and evaluation of region formulas
// (the bindings of object propositions).
#pragma once

#include <string>
#include <vector>

#include "compiler/ltl/formula.h"
#include "compiler/world/collision.h"
#include "compiler/world/map.h"
#include "compiler/world/names.h"

namespace vrpc::world {

/// A map made ready for queries. Immutable after construction; the planner
/// holds one per mission (it never opens files: it gets a World).
class World {
 public:
  /// Builds the collision model and the lookup tables of `map`.
  explicit World(Map map);

  /// The map, as loaded.
  const Map& map() const { return map_; }
  /// Region and object-class names, for name resolution in the spec layer.
  const MapNames& names() const { return names_; }
  /// The collision model of the map's solids.
  const CollisionChecker& collision() const { return collision_; }
  /// The robot's footprint radius, metres.
  double footprint_radius() const { return map_.robot.footprint_radius; }
  /// The start position.
  Point start() const { return map_.robot.start.position(); }

  /// The footprint at p lies inside the bounds and touches no solid.
  bool is_free(Point p) const;
  /// The footprint swept along a→b lies inside the bounds and touches no
  /// solid (the bounds are a box, so checking both ends suffices for them).
  bool is_motion_free(Point a, Point b) const;

  /// Whether p lies in (or on the boundary of) region r.
  bool in_region(const Region& r, Point p) const;
  /// The regions containing p, in map order.
  std::vector<const Region*> regions_at(Point p) const;
  /// The first terrain area containing p, or null for flat floor.
  const TerrainArea* terrain_at(Point p) const;

  /// Throws std::invalid_argument unless `b` is a Boolean formula over region
  /// names of this map (message names the bad name and lists the regions).
  void check_region_formula(ltl::Formula b) const;
  /// Evaluates the Boolean region formula `b` at p: a region name holds when
  /// p is in that region. A null formula is true. Precondition:
  /// check_region_formula(b) passed.
  bool region_formula_holds(ltl::Formula b, Point p) const;
  /// The prior instances of `object_class` whose position satisfies
  /// `binding` (null or tt(): every instance). Throws std::invalid_argument
  /// for an unknown class or a bad binding.
  std::vector<const ObjectInstance*> instances(const std::string& object_class,
                                               ltl::Formula binding = {}) const;

 private:
  Map map_;
  MapNames names_;
  CollisionChecker collision_;
  std::vector<Box2> region_boxes_;
};

}  // namespace vrpc::world
