// The map's free space as a grid for the runtime: where the robot's centre
// may be (footprint already accounted for by world::World::is_free), A*
// paths and geodesic distance fields, with temporary obstacles (people seen).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "compiler/world/world.h"

namespace vrpc::executive {

/// A disc the robot's centre must stay out of (a person, inflated).
struct DiscObstacle {
  world::Point centre;  ///< metres
  double radius = 0;    ///< metres, already inflated by the footprint
};

/// An 8-connected grid over the map's bounds.
class NavGrid {
 public:
  /// Rasterizes `world`'s free space at `resolution` metres per cell, with
  /// the footprint grown by about `margin` metres.
  NavGrid(const world::World& world, double resolution = 0.1, double margin = 0.07);

  /// Metres per cell.
  double resolution() const { return res_; }
  /// Cells along x and y.
  int width() const { return w_; }
  int height() const { return h_; }
  /// The cell index of p (clamped to the grid).
  int cell_of(world::Point p) const;
  /// The centre of cell c.
  world::Point centre(int c) const;
  /// Whether the robot's centre may be in cell c (static map only), the
  /// footprint grown by the margin.
  bool free(int c) const { return free_[c] != 0; }
  /// Whether the footprint itself fits at cell c's centre (no margin): the
  /// robot can be there, narrowly (free(c) implies free_exact(c)).
  bool free_exact(int c) const { return exact_[c] != 0; }
  /// The free cell nearest to p within `max_dist` metres, if any
  /// (`exact`: free_exact cells count too).
  std::optional<int> nearest_free(world::Point p, double max_dist = 1.5,
                                  const std::vector<DiscObstacle>& extra = {},
                                  bool exact = false) const;

  /// A* from a to b avoiding `extra`; the waypoints (cell centres, line-of-
  /// sight shortened, a first, b last) or nothing when b is unreachable.
  std::optional<std::vector<world::Point>> path(world::Point a, world::Point b,
                                                const std::vector<DiscObstacle>& extra = {}) const;
  /// Geodesic distances (metres) from p to every cell (infinity where
  /// unreachable), static map only.
  std::vector<double> distance_field(world::Point p) const;
  /// The geodesic distance from the field's source to q (nearest free cell).
  double distance_in(const std::vector<double>& field, world::Point q) const;
  /// Geodesic distances from anywhere in the disc (c, r): every free cell
  /// within r of c is a source at distance 0 (the nearest free cell, at its
  /// distance, when none is); r = 0 is distance_field(c).
  std::vector<double> distance_field_from_disc(world::Point c, double r) const;
  /// The geodesic distance from the field's source to the nearest free cell
  /// within r of c (distance_in(field, c) when r = 0 or no cell is free there).
  double distance_to_disc(const std::vector<double>& field, world::Point c, double r) const;
  /// Whether the straight segment a–b stays in free cells (free_exact ones
  /// when `exact`) and out of `extra`.
  bool line_free(world::Point a, world::Point b, const std::vector<DiscObstacle>& extra = {},
                 bool exact = false) const;

 private:
  bool blocked(int c, const std::vector<DiscObstacle>& extra, bool exact = false) const;
  double res_;
  world::Point origin_;
  int w_ = 0, h_ = 0;
  std::vector<std::uint8_t> free_;
  std::vector<std::uint8_t> exact_;
};

/// A free point of region r for the robot to go to: the free cell of r
/// nearest to the mean of its vertices (the mean itself when r has no free cell).
world::Point region_point(const world::World& world, const NavGrid& grid, const world::Region& r);

}  // namespace vrpc::executive
