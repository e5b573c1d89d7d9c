// Cutting a lasso into reach subgoals (ARCHITECTURE.md, "Decomposition"):
// the lasso's word is replayed on the NBA, and every point where the NBA
// state changes ends a subgoal (q_i, guard_i, q_i+1).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compiler/automata/guard.h"
#include "compiler/planner/lasso.h"
#include "compiler/planner/nba_view.h"
#include "compiler/planner/workspace.h"

namespace vrpc::planner {

/// Which part of the lasso a subgoal belongs to.
enum class Phase { kPrefix, kSuffix };

/// One reach subgoal: travel from `start` while the NBA stays in `from`
/// (never making an `avoid` proposition true), until the label at `locate`
/// takes the NBA along `edges` to `to`.
struct Subgoal {
  Phase phase = Phase::kPrefix;       ///< prefix (once) or suffix (repeated)
  automata::StateId from = 0;         ///< NBA source state q_i
  automata::StateId to = 0;           ///< NBA target state q_i+1
  /// The NBA edges taken at `locate` (more than one when zero-length steps
  /// merged: the same place fires several transitions in a row).
  std::vector<std::pair<automata::StateId, automata::StateId>> edges;
  automata::Letter label = 0;         ///< the planned label at `locate`
  automata::Cube need;                ///< literals the edges' guards require of that label
  automata::Letter avoid = 0;         ///< propositions the self-loop of `from` forbids
  bool from_has_self_loop = true;     ///< false: the transition must happen at the next letter
  Point start;                       ///< where the subgoal begins
  Point locate;                      ///< where the firing label is first read (the target point)
  std::vector<Point> path;           ///< planned waypoints from start to locate
};

/// The NBA run along a lasso, letter by letter.
struct LassoRun {
  std::vector<WordLetter> prefix_letters;   ///< L(x0), then every prefix segment's word
  std::vector<automata::StateId> prefix_states;  ///< state after each prefix letter
  std::vector<WordLetter> cycle_letters;    ///< every suffix segment's word, closing one included
  std::vector<automata::StateId> cycle_states;   ///< state after each cycle letter
};

/// Replays the lasso's word on the NBA, choosing (deterministically) a run
/// that passes through the planned state at every waypoint. Throws
/// std::logic_error if no such run exists (the lasso is not a plan).
LassoRun replay(const Lasso& lasso, const NbaView& nba, const Workspace& ws);

/// The subgoals of a lasso, in execution order: those fired in the prefix,
/// then those of one cycle (a subgoal belongs to the phase of the letter that
/// fires it; its path starts where the previous one located). A cycle with no
/// state change yields one suffix subgoal with from == to (hold the accepting
/// state by looping its path).
std::vector<Subgoal> decompose(const Lasso& lasso, const NbaView& nba, const Workspace& ws);

}  // namespace vrpc::planner
