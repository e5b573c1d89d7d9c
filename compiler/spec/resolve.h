// Name resolution of a mission against the names a map knows: every plain
// name must be a region or an object class, a superscript must sit on an
// object class, and a binding may name regions only.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compiler/common/diagnostic.h"
#include "compiler/spec/mission.h"

namespace vrpc::spec {

/// The names a map defines (the driver fills it from world::MapNames, so
/// that spec/ does not depend on world/).
struct NameTable {
  std::vector<std::string> regions;                            ///< region names, map order
  std::vector<std::pair<std::string, std::size_t>> classes;    ///< object class, prior instances
};

/// Checks every name of the task and of the definitions. Errors: an unknown
/// name (with the known names and a "did you mean"), a region used as an
/// object class, an object class inside a binding. Warning `no-instance`:
/// a class the map declares with no prior instance (its subgoals will rely
/// on exploration).
Diagnostics resolve_names(const Mission& m, const NameTable& names);

}  // namespace vrpc::spec
