// `vrpc lint SPEC`: a mission's problems found before planning — unknown
// names, objects nobody knows where to look for (planned by exploration),
// bindings with no free space, conjuncts that conflict or are implied,
// propositions that the automaton needs together but the map's geometry
// never makes true at once, and a start whose label the task refuses. The
// map's letters come from world::map_letters over world::TaskLabeling, the
// labeling the planner plans with.
#pragma once

#include <string>

#include "compiler/common/diagnostic.h"

namespace vrpc::verify {

/// Options of the lint.
struct LintOptions {
  std::string map_path;  ///< overrides the mission's map line
  double grid = 0.1;     ///< spacing (m) of the free-space scan for geometric checks
};

/// Lints a mission file; every finding is a located diagnostic (errors make
/// `vrpc lint` exit 1, warnings alone exit 0 — or 1 with --werror).
Diagnostics lint_mission(const std::string& spec_path, const LintOptions& opts = {});

}  // namespace vrpc::verify
