// The executive's plan: reach steps in the spirit of the bundle's subgoals,
// with a target that rebinding may change.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compiler/world/geometry.h"
#include "runtime/executive/mission_model.h"

namespace vrpc::executive {

/// What a step goes to.
struct StepTarget {
  /// The kind of target.
  enum class Kind {
    kInstance,  ///< an instance (prior or perceived), by id
    kRegion,    ///< a region (its planned entry point)
    kExplore,   ///< no valid instance known: search a region for one
    kPoint,     ///< a point (negation-only steps, hold steps)
  };
  Kind kind = Kind::kPoint;  ///< which
  int prop = -1;             ///< the positive proposition it satisfies (-1: none)
  std::string id;            ///< instance id (kInstance)
  std::string region;        ///< region name (kRegion, kExplore)
  world::Point point;        ///< the instance's position, else where the letter is read
  /// Where the plan expects the step's letter to be read (a place inside the
  /// instance's disc, the region, ... where the whole guard holds).
  world::Point fire;
};

/// "instance", "region", "explore" or "point".
std::string to_string(StepTarget::Kind k);

/// One reach step: from NBA state `from`, fire `edges` in order (the last
/// one at the target), ending in `to`. An edge (q, q) is a visit of q by
/// its self-loop (a letter read there that keeps it).
struct PlanStep {
  State from = 0;                              ///< NBA state when the step starts
  State to = 0;                                ///< NBA state when it is done
  std::vector<std::pair<State, State>> edges;  ///< planned transitions in order
  StepTarget target;                           ///< where the last transition's label is read
  bool suffix = false;                         ///< part of the repeated cycle
  int subgoal = -1;                            ///< bundle subgoal index, -1 for re-routed steps
};

}  // namespace vrpc::executive
