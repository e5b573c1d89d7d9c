// Monte Carlo runs of a bundle (`vrpc sim`): randomized variations of a
// scenario (backends/scenario_variation.h) executed on the kinematic backend
// (or another one the caller builds), with the path length of a full-knowledge oracle for
// comparison.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "runtime/backends/backend.h"
#include "runtime/backends/scenario.h"
#include "runtime/backends/scenario_variation.h"
#include "runtime/executive/executive.h"

namespace vrpc::executive {

/// The series.
struct SimOptions {
  int runs = 20;                         ///< number of runs
  std::uint64_t seed = 1;                ///< seeds every variation
  int jobs = 1;                          ///< threads
  RunOptions run;                        ///< the executive's options (cycles, time limit, ...)
  backends::VariationOptions variation;  ///< how much each run differs
  /// Builds the backend of one run on its varied scenario (called under a
  /// lock); empty: the kinematic backend.
  std::function<std::unique_ptr<backends::Backend>(const backends::Scenario&)> backend;
  /// When set, run i writes its event log (docs/EVENTLOG.md) to
  /// `log_dir/run_<i>.jsonl` (the directory must exist).
  std::string log_dir;
};

/// One run of the series.
struct SimRun {
  int index = 0;               ///< 0-based
  Outcome outcome;             ///< how it ended
  bool oracle_feasible = false;  ///< the true world has a way that never breaks the task
  double oracle_length = 0;    ///< metres an oracle that knows the true world drives (inf: none)
  double perception_ms = 0;    ///< mean perception time per frame
};

/// What an oracle that knows the true world at time 0 finds.
struct OracleVerdict {
  /// An accepting lasso exists in the product of the NBA with the true
  /// world (the executive's own product, LabelField and Product, over the
  /// true instances and free space): a way that never breaks the task.
  bool feasible = false;
  /// Metres to complete the run as the executive counts completion (1 +
  /// cycles accepting visits, or fewer when one may stay forever); infinity
  /// when not feasible.
  double length = std::numeric_limits<double>::infinity();
};

/// The seed of run `index` of a series seeded with `seed`.
std::uint64_t run_seed(std::uint64_t seed, int index);

/// The full-knowledge oracle: the product of the NBA with the true world at
/// time 0 (every instance where it really is, absent ones absent, solid
/// objects that stand still as obstacles, no safety margin on free space),
/// the first letter the label at the start. Moving people count at their
/// start position.
OracleVerdict oracle(const MissionModel& mission, const backends::Scenario& truth, int cycles);

/// Runs the series; `progress(done)` is called (from the calling thread's
/// lock) after each run. Deterministic: run i depends only on (seed, i).
std::vector<SimRun> monte_carlo(const MissionModel& mission, const backends::Scenario& base,
                                const SimOptions& options,
                                const std::function<void(int done)>& progress = {});

}  // namespace vrpc::executive
