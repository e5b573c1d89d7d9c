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

/// One NBA edge taken along a subgoal, with the letter that takes it.
struct FiredEdge {
  automata::StateId from = 0;  ///< source state
  automata::StateId to = 0;    ///< destination state
  automata::Cube cube;         ///< the cube of the edge's guard that `label` satisfies
  automata::Letter label = 0;  ///< the letter that fires it
  std::size_t letter = 0;      ///< that letter's index in the lasso's word u·v (0 is L(start))
  Point at;                    ///< where that letter is read
};

/// One reach subgoal: travel from `start` while the NBA stays in `from`
/// (never making an `avoid` proposition true), until the label at `locate`
/// takes the NBA along the fired edges to `to`.
///
/// `fired` lists every edge in order: first those of negation-only steps
/// folded into this one ("leave the nurse": they fire on the way, where
/// their letters are read), then those read at `locate` (more than one when
/// several letters are read at the same place, as at a waypoint on a region
/// boundary). `fired[fire]` is the first edge read at `locate`; the guard
/// is its cube: one satisfiable cube of that edge's guard, true on the
/// planned letter there.
struct Subgoal {
  Phase phase = Phase::kPrefix;       ///< prefix (once) or suffix (repeated)
  automata::StateId from = 0;         ///< NBA source state q_i
  automata::StateId to = 0;           ///< NBA target state q_i+1
  std::vector<FiredEdge> fired;       ///< the edges taken, in order (empty for a hold subgoal)
  std::size_t fire = 0;               ///< index in `fired` of the first edge read at `locate`
  automata::Cube guard;               ///< fired[fire].cube (the empty cube for a hold subgoal)
  automata::Letter label = 0;         ///< the planned letter at `locate` (fired[fire].label)
  automata::Letter targets = 0;       ///< positive propositions of the cubes read at `locate`
  /// The state the NBA waits in while the robot travels to `locate`
  /// (fired[fire].from; `from` unless negation-only steps were folded in).
  automata::StateId waits_in = 0;
  automata::Letter avoid = 0;         ///< propositions the self-loop of `waits_in` forbids, targets excepted
  bool from_has_self_loop = true;     ///< false: the first edge must fire at the next letter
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
