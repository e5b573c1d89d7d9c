// TL-RRT*: sampling-based optimal temporal-logic planning over the product of
// the workspace and the NBA, built on the fly (Luo, Kantaros, Zavlanos, "An
// abstraction-free method for multirobot temporal logic optimal control
// synthesis", IEEE T-RO 2021), for one robot.
//
// A prefix tree grows from the start toward product states whose NBA state is
// accepting; from the best accepting prefix nodes, suffix trees grow back to
// the same product state. Sampling is biased toward product states closer (in
// the NBA) to acceptance and toward where the next guard's propositions hold.
// RRT* choose-parent and rewire over a shrinking near radius. Every tree edge
// is collision-checked, and its word — the labels of the pieces the segment
// crosses (segment_letters) — must drive the NBA, so guards are exact along
// every segment, the loop-closing one included.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "compiler/automata/nba.h"
#include "compiler/planner/lasso.h"
#include "compiler/planner/params.h"
#include "compiler/planner/workspace.h"

namespace vrpc::planner {

/// When solve() stops.
struct Termination {
  std::uint64_t iterations = 20000;  ///< sampling iterations in this call
  double seconds = 1e9;              ///< wall-clock limit of this call
};

/// Outcome of a solve.
enum class PlanStatus {
  kExact,       ///< a lasso satisfying the task was found
  kTimeout,     ///< no lasso within the budget (may exist)
  kInfeasible,  ///< provably none: no accepting cycle is reachable through guards the map can satisfy
};

/// Name of a status ("exact", "timeout", "infeasible").
const char* to_string(PlanStatus s);

/// One point of the convergence history.
struct CostSample {
  std::uint64_t iteration;  ///< total iterations so far
  double seconds;           ///< total planning time so far
  double cost;              ///< best lasso cost then
};

/// Counters of a planner's run.
struct PlannerStats {
  std::uint64_t iterations = 0;       ///< total over all solve() calls
  double seconds = 0;                 ///< total planning time
  std::size_t prefix_nodes = 0;       ///< product nodes in the prefix tree
  std::size_t suffix_nodes = 0;       ///< product nodes in all suffix trees
  std::size_t suffix_trees = 0;       ///< suffix trees grown
  double first_solution_seconds = -1; ///< time to the first lasso (-1: none yet)
  std::uint64_t first_solution_iteration = 0;
  std::vector<CostSample> history;    ///< every improvement of the best cost
};

/// The planner (OMPL-style life cycle: construct, solve repeatedly, read).
class TlRrtStar {
 public:
  /// Sets up over `nba` (its propositions must be among ws.props()) from
  /// `start`. Both must outlive the planner.
  TlRrtStar(const automata::Nba& nba, const Workspace& ws, Point start,
            const PlannerParams& params = {});
  ~TlRrtStar();
  TlRrtStar(const TlRrtStar&) = delete;
  TlRrtStar& operator=(const TlRrtStar&) = delete;

  /// Grows the trees until `t`; resumes where the previous call stopped.
  /// Deterministic for a given seed and iteration count.
  PlanStatus solve(const Termination& t);
  /// The best lasso so far (empty if none).
  const Lasso& best() const;
  /// Counters and convergence history.
  const PlannerStats& stats() const;
  /// Why no plan exists or was found (for status != kExact): which NBA edge
  /// or proposition blocks progress, in words.
  std::string explain() const;
  /// A multi-line description of the trees (accepting candidates, suffix
  /// trees, product nodes per NBA state), for inspection.
  std::string describe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vrpc::planner
