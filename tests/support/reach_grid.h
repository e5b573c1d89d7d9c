// Where the robot's footprint can go from its start: a flood fill of
// collision-free footprint positions on a grid, as the map loader's
// connectivity check does (compiler/world/map_check.h), kept so that the
// generators can place objects only where the robot can get to them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "compiler/world/world.h"

namespace vrpc::gen {

/// The reachable footprint positions of a world, on a grid.
class ReachGrid {
 public:
  /// Flood-fills `world` (which must outlive the grid) from its start on a
  /// grid of `resolution` metres, 4-connected, like check_map_connectivity.
  explicit ReachGrid(const world::World& world, double resolution = 0.1);

  /// The footprint at p is inside the bounds and collision-free.
  bool free(world::Point p) const;
  /// free(p), and p joins a reached cell centre next to it by a free straight
  /// motion: the robot can drive to p from its start.
  bool reachable(world::Point p) const;
  /// Reached and free-but-unreached cell centres inside the box.
  struct Count {
    std::size_t reached = 0;    ///< cells reached from the start
    std::size_t unreached = 0;  ///< free cells not reached (pockets)
  };
  /// Counts the cells whose centres lie in `box`.
  Count count(const world::Box2& box) const;
  /// The world it was filled in.
  const world::World& world() const { return world_; }

 private:
  enum : std::uint8_t { kUnknown = 0, kReached = 1, kBlocked = 2 };
  world::Point centre(int c, int r) const;
  const world::World& world_;
  double res_;
  int w_ = 0, h_ = 0;
  std::vector<std::uint8_t> cell_;
};

}  // namespace vrpc::gen
