// The front-end passes shared by check, compile and lint: parse the mission, load
// its map, resolve its names against the map.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "compiler/common/diagnostic.h"
#include "compiler/spec/mission.h"
#include "compiler/world/world.h"

namespace vrpc::front {

/// A parsed mission, with its map when it has one.
struct LoadedMission {
  std::shared_ptr<const SourceFile> spec;     ///< the mission file
  spec::Mission mission;                      ///< parsed and lowered
  std::string map_path;                       ///< "" when no map was loaded
  std::shared_ptr<const SourceFile> map_src;  ///< the map file's text
  std::unique_ptr<world::World> world;        ///< the loaded map (null without one)
};

/// How load_mission treats maps.
enum class MapUse {
  kRequired,  ///< a map must be found (compile)
  kIfNamed,   ///< load the mission's map when it names one (check); else names stay free
  kNone,      ///< never load a map
};

/// Parses `spec_path`, loads the map (`map_override`, else the mission's
/// `map` line relative to the spec's directory) and resolves the names.
/// Appends every diagnostic to `diags`; nullopt on errors.
std::optional<LoadedMission> load_mission(const std::string& spec_path,
                                          const std::string& map_override, MapUse use,
                                          Diagnostics& diags);

}  // namespace vrpc::front
