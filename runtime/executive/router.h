// Re-choosing the NBA path at run time (ARCHITECTURE.md, "Beyond the
// paper"): a Dijkstra search over NBA states × known places (instances,
// region points, unsearched regions as exploration places) for the cheapest
// sequence of reach steps to the next accepting visit — milliseconds, no
// TL-RRT*. The same search over the true world is the Monte Carlo oracle.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "runtime/executive/knowledge.h"
#include "runtime/executive/nav_grid.h"
#include "runtime/executive/plan_step.h"

namespace vrpc::executive {

/// A place the router may send the robot to, with the label expected there.
struct Place {
  StepTarget target;  ///< what going there means
  Letter label = 0;   ///< the label expected at `target.point`
  /// How far from `target.point` the label already holds for the robot
  /// (instances: most of the interaction radius; 0 otherwise). A leg costs
  /// the geodesic distance from the start place's disc to the end place's.
  double reach = 0;
};

/// The router's answer.
struct Route {
  std::vector<PlanStep> steps;  ///< in order; the last one ends in an accepting state
  double cost = 0;              ///< metres (geodesic)
};

/// Finds the cheapest steps from (q, x) to the next visit of an accepting
/// state (at least one step). `travel_label` is the label read between
/// places (region propositions may change on the way; the router does not
/// model that). `start_reach`: the robot may be anywhere within this of x
/// (it just reached a place's disc). Returns nothing when no accepting state is reachable
/// through the places.
std::optional<Route> route_to_acceptance(const MissionModel& mission, const NavGrid& grid, State q,
                                         world::Point x, const std::vector<Place>& places,
                                         Letter travel_label, double start_reach = 0);

/// The places of the current knowledge: every non-missing instance valid
/// for some object proposition, a point of each region proposition, and
/// (when `explore`) one exploration place per unsearched region for each
/// object proposition without a known valid instance.
std::vector<Place> places_from(const MissionModel& mission, const Knowledge& knowledge,
                               const NavGrid& grid, bool explore);

/// A free point of region r for the robot to go to: the free cell of r
/// nearest to the mean of its vertices.
world::Point region_point(const world::World& world, const NavGrid& grid, const world::Region& r);

}  // namespace vrpc::executive
