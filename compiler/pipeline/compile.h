// `vrpc compile`: the compiler as a pipeline of named passes — parse,
// resolve names against the map, translate, plan (TL-RRT*), decompose,
// emit the bundle. Prints nothing; returns diagnostics and the bundle.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "compiler/bundle/bundle.h"
#include "compiler/common/diagnostic.h"
#include "compiler/planner/params.h"
#include "compiler/planner/tl_rrt_star.h"

namespace vrpc::pipeline {

/// Inputs and knobs of a compilation.
struct CompileOptions {
  std::string spec_path;                 ///< the mission file
  std::string map_path;                  ///< overrides the mission's `map` line when not empty
  planner::PlannerParams params;         ///< TL-RRT* parameters
  planner::Termination termination;      ///< planning budget
  bool explore = true;                   ///< plan objects without instances by exploration
  std::string generator = "vrpc";        ///< written into the bundle
};

/// How a compilation ended (maps to the exit codes 0 / 1 / 2).
enum class Outcome {
  kBundle,  ///< a plan was found: `bundle` is set
  kNoPlan,  ///< a negative answer: `explanation` says why
  kError,   ///< bad input: see `diags`
};

/// The result of compile().
struct CompileResult {
  Outcome outcome = Outcome::kError;      ///< how it ended
  Diagnostics diags;                      ///< errors and warnings of every pass
  std::optional<bundle::Bundle> bundle;   ///< the bundle when outcome == kBundle
  planner::PlanStatus status = planner::PlanStatus::kTimeout;  ///< the planner's status
  std::string explanation;                ///< why there is no plan
  /// The propositions planned by exploration (no qualifying prior instance:
  /// taken to hold wherever their binding holds), in Spot syntax.
  std::vector<std::string> explored;
};

/// Called between planning rounds with the planner's counters and the best
/// cost so far (infinity when none).
using Progress = std::function<void(const planner::PlannerStats&, double best_cost)>;

/// Runs every pass.
CompileResult compile(const CompileOptions& opts, const Progress& progress = {});

}  // namespace vrpc::pipeline
