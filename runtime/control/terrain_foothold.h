// Footholds kept off step edges: a Raibert foothold that would land on a riser's nosing, or so
// close to the next riser that the foot touches it (and the following swing catches on it), is
// moved along the direction of travel onto the flat of a tread.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>

namespace vrpc::control {

/// Ground height at (x, y), world frame, m.
using GroundFn = std::function<double(double, double)>;

/// How far a foothold keeps from the edges of the tread it lands on, along the travel direction.
struct EdgeMargins {
  double before_riser = 0.06;  ///< from the riser ahead (the foot must not touch it), m
  double after_nosing = 0.06;  ///< from the nosing behind (the step it stands on), m
  double max_shift = 0.14;     ///< the farthest a foothold moves, m
  double resolution = 0.01;    ///< spacing of the ground samples, m
  double level_change = 0.02;  ///< a height difference that counts as an edge, m
};

/// The foothold nearest to `f` (xy; z is ignored and returned as the ground height there) along
/// the unit horizontal direction `dir` whose ground stays within `level_change` of its own
/// height from `after_nosing` behind to `before_riser` ahead. With `keep_height`, only footholds
/// on ground of that height (± level_change) are accepted, so a decision made earlier in a swing
/// does not flip between two treads. Shifts are multiples of `resolution` (so the margins hold
/// to within one sample). Returns `f` on its own ground when no shift within
/// `max_shift` satisfies the margins (or the ground is flat around it).
Eigen::Vector3d foothold_off_edges(const Eigen::Vector3d& f, const Eigen::Vector2d& dir,
                                   const GroundFn& ground, const EdgeMargins& margins = {},
                                   std::optional<double> keep_height = std::nullopt);

}  // namespace vrpc::control
