// State and motion validity for planners, after OMPL's StateValidityChecker
// and MotionValidator (without depending on OMPL): a point is valid when the
// robot footprint there is inside the bounds and collision-free; a motion is
// valid when the footprint swept along the straight segment is.
#pragma once

#include <cstddef>

#include "compiler/world/world.h"

namespace vrpc::world {

/// Counts its queries (for planner statistics); not thread-safe because of
/// the counters — use one per thread.
class ValidityChecker {
 public:
  /// Checks against `world`, which must outlive the checker.
  explicit ValidityChecker(const World& world) : world_(&world) {}

  /// The footprint at p is inside the bounds and touches no solid.
  bool is_valid(Point p) const {
    ++state_checks_;
    return world_->is_free(p);
  }
  /// The footprint swept from a to b (a capsule) is inside the bounds and
  /// touches no solid. Exact, not sampled at a resolution.
  bool is_motion_valid(Point a, Point b) const {
    ++motion_checks_;
    return world_->is_motion_free(a, b);
  }
  /// Distance from p to the nearest solid minus the footprint radius
  /// (negative in collision); linear time, for diagnostics.
  double clearance(Point p) const {
    return world_->collision().clearance(p) - world_->footprint_radius();
  }

  /// Number of is_valid calls so far.
  std::size_t state_checks() const { return state_checks_; }
  /// Number of is_motion_valid calls so far.
  std::size_t motion_checks() const { return motion_checks_; }
  /// The world checked against.
  const World& world() const { return *world_; }

 private:
  const World* world_;
  mutable std::size_t state_checks_ = 0;
  mutable std::size_t motion_checks_ = 0;
};

}  // namespace vrpc::world
