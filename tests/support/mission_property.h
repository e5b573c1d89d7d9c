// Compile, verify and lint must give one answer on a mission (issue 17):
// check_mission compiles one mission (random or not) with a small budget
// and cross-examines the answer with the independent tools. Shared by
// tests/pipeline/mission_property_test.cc and bench/mission_bench.cc.
//
// What each answer is checked against:
// - a bundle: `vrpc verify` accepts it, and lint reports no error;
// - `no plan (infeasible)`: TL-RRT* claims a proof (no accepting cycle is
//   reachable from the start's letter through guards whose propositions can
//   each hold somewhere on the map). Two independent checks must agree: the
//   automaton restricted to the letters the map produces from the start
//   (world::map_letters, automata::satisfiable_over — what lint and check
//   decide with) accepts nothing, and the grid-roadmap reference planner
//   (planner::reference_optimum) finds no lasso. Neither is exact: the
//   letter scan is a grid and ignores the order letters can follow each
//   other in, the roadmap is a grid; a lasso either of them finds would
//   still refute the claim (the roadmap's lassos are real plans);
// - `no plan (timeout)`: not a claim; optionally the reference planner
//   tells whether a plan existed on its roadmap.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/world/world.h"

namespace vrpc::testing {

/// How the compilation of a mission ended.
enum class MissionAnswer { kBundle, kInfeasible, kTimeout, kError };

/// Options of check_mission.
struct MissionCheckOptions {
  std::uint64_t iterations = 1500;  ///< planner budget
  double time_limit = 30;           ///< seconds (a bound, not the budget)
  std::uint64_t seed = 1;           ///< planner seed
  bool reference_on_timeout = false;  ///< run the reference planner on timeouts too
  double reference_cell = 0.25;     ///< roadmap spacing of the reference planner, metres
};

/// The outcome of check_mission.
struct MissionCheck {
  MissionAnswer answer = MissionAnswer::kError;  ///< compile's answer
  std::string explanation;                       ///< compile's reason when there is no plan
  std::vector<std::string> disagreements;        ///< every way the tools disagreed (empty: one answer)
  bool reference_run = false;                    ///< the reference planner was consulted
  bool reference_found = false;                  ///< and found a lasso on its roadmap
  /// No plan, and the automaton restricted to the map's letters from the
  /// start accepts nothing (for timeouts: the map rules the task out, though
  /// the planner has no proof).
  bool map_rules_out = false;
  double seconds = 0;                            ///< wall time of the whole check
};

/// Compiles the mission file `spec_path` (whose map must be `world`'s) and
/// checks the answer as described above. The bundle goes to
/// `spec_path + ".bundle.json"`.
MissionCheck check_mission(const std::string& spec_path, const world::World& world,
                           const MissionCheckOptions& opts = {});

/// "bundle", "infeasible", "timeout", "error".
const char* to_string(MissionAnswer a);

}  // namespace vrpc::testing
