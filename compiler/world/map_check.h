// The geometric checks of a parsed map: things that need the collision model
// (objects inside walls, the start pose in collision, reachability) and the
// bounds. load_map runs them; they are separate so a map built in code (a
// test, a generator) can be checked the same way.
#pragma once

#include "compiler/common/diagnostic.h"
#include "compiler/world/map.h"

namespace vrpc::world {

/// Whether the disc of radius r at p lies inside the box.
inline bool disk_inside(const Box2& box, Point p, double r) {
  return p.x - r >= box.min.x && p.x + r <= box.max.x && p.y - r >= box.min.y &&
         p.y + r <= box.max.y;
}

/// Adds to `diags` (located in map.source): errors for objects outside the
/// bounds or inside a wall or an occupied cell, for a start pose outside the
/// bounds or in collision, and for regions wholly outside the bounds; named
/// warnings `region-outside-bounds` (a region or terrain area reaching past
/// the bounds), `object-in-obstacle` (an instance on an obstacle, e.g. a
/// table) and `object-unreachable` (no collision-free footprint position
/// within the instance's interaction radius).
void check_map_geometry(const Map& map, Diagnostics& diags);

/// Adds the named warning `unreachable-from-start` for every region and
/// every object instance that the robot cannot reach from its start pose,
/// found by a flood fill over collision-free footprint positions on a grid of
/// `resolution` metres (4-connected). Approximate: a passage narrower than
/// the grid can resolve may be missed (a false warning), and neighbouring
/// free cells are taken as connected without a swept check. Precondition:
/// the start pose is free (check_map_geometry found no error).
void check_map_connectivity(const Map& map, Diagnostics& diags, double resolution = 0.1);

}  // namespace vrpc::world
