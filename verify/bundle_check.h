// `vrpc verify BUNDLE`: re-checks a mission bundle without the planner that
// made it — inputs not stale, every segment collision-free (loop closure
// included), the lasso's word (recomputed from the map) satisfying the task
// by LTL semantics on the formula itself, the bundle's automaton agreeing,
// subgoal targets satisfying their bindings, subgoals chaining through the
// automaton's edges, avoid sets respected.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/common/diagnostic.h"

namespace vrpc::verify {

/// The outcome of the checks on a readable bundle.
struct BundleVerdict {
  std::vector<std::string> passed;      ///< checks that passed, one line each
  std::vector<std::string> violations;  ///< counterexamples a person can act on
  std::vector<std::string> notes;       ///< what the checks assumed (exploration, an older bundle)
  bool ok() const { return violations.empty(); }
};

/// Errors (unreadable or malformed inputs) are diagnostics; a verdict is
/// returned when the checks could run.
struct BundleCheck {
  Diagnostics diags;                    ///< errors and warnings
  std::optional<BundleVerdict> verdict; ///< empty on errors
};

/// Verifies the bundle at `bundle_path` against `spec_path` and `map_path`
/// (empty: the paths recorded in the bundle).
BundleCheck verify_bundle_file(const std::string& bundle_path, const std::string& spec_path = "",
                               const std::string& map_path = "");

}  // namespace vrpc::verify
