// A prefix–suffix plan: the robot follows the prefix once, then the suffix
// cycle forever.
#pragma once

#include <vector>

#include "compiler/automata/nba.h"
#include "compiler/planner/workspace.h"

namespace vrpc::planner {

/// A waypoint with the NBA state reached on arriving there.
struct LassoStep {
  Point x;                ///< position
  automata::StateId q = 0; ///< NBA state after reading the letters up to x
};

/// prefix[0] is the start (its state is the one after reading L(start));
/// prefix.back() == suffix[0] (same point and state, an accepting state);
/// the suffix runs suffix[0] → … → suffix.back() and then closes back to
/// suffix[0] with one more segment (planned and checked like the others; it
/// has length 0 when the robot may stay at suffix[0]).
struct Lasso {
  std::vector<LassoStep> prefix;  ///< start → accepting product state
  std::vector<LassoStep> suffix;  ///< cycle through the accepting state (closing segment implicit)
  double prefix_cost = 0;         ///< length of the prefix (m)
  double suffix_cost = 0;         ///< length of the cycle, closing segment included (m)
  double cost = 0;                ///< prefix_cost + beta · suffix_cost

  bool empty() const { return prefix.empty(); }
};

}  // namespace vrpc::planner
