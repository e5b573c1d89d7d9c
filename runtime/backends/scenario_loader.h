// Reading a scenario file (YAML, format "vrpc-scenario", version 1; see
// docs/SCENARIO.md) into a Scenario, with located diagnostics in vrpc's
// style (`vrpc: file:line:col: error: ...`). The map the scenario names is
// loaded too; its diagnostics are passed on, located in the map file.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "compiler/common/diagnostic.h"
#include "compiler/common/source.h"
#include "runtime/backends/scenario.h"

namespace vrpc::backends {

/// Options of the loader.
struct ScenarioLoadOptions {
  /// Directory a relative `map:` path is resolved against; empty means the
  /// directory of the scenario file's path.
  std::string base_dir;
};

/// The result of loading: a scenario when there were no errors, and every
/// diagnostic found on the way.
struct ScenarioParse {
  std::optional<Scenario> scenario;  ///< set exactly when diags has no error
  Diagnostics diags;                 ///< located in the scenario (or the map) file
};

/// Parses a scenario. Errors: YAML syntax, unknown keys (with "did you
/// mean"), wrong types and ranges, a missing or bad map, an `instances:` id
/// the map does not have (listing the map's ids), an extra object whose id
/// the map already uses, an unknown shape kind (listing the kinds), routes
/// without waypoints, vanish before appear, a start in collision. Named
/// warning `instance-in-solid`: an instance placed inside a wall or obstacle.
ScenarioParse load_scenario(std::shared_ptr<const SourceFile> file,
                            const ScenarioLoadOptions& options = {});

/// Reads `path` and loads it; an unreadable file is an error without location.
ScenarioParse load_scenario_file(const std::string& path, const ScenarioLoadOptions& options = {});

/// What load_scenario_or_throw throws: what() is the rendered diagnostics.
class ScenarioError : public std::runtime_error {
 public:
  /// Wraps the rendered diagnostics.
  explicit ScenarioError(const std::string& rendered) : std::runtime_error(rendered) {}
};

/// Loads `path`; throws ScenarioError with every diagnostic rendered
/// (`vrpc: file:line:col: error: ...` lines) when there is an error.
Scenario load_scenario_or_throw(const std::string& path);

}  // namespace vrpc::backends
