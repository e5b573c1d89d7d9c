// Reading a YAML map file (format "vrpc-map", version 1; see maps/README.md)
// into a Map, with located diagnostics in vrpc's style. The loader prints
// nothing: it returns the map (when there is no error) and the diagnostics.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "compiler/common/diagnostic.h"
#include "compiler/common/source.h"
#include "compiler/world/map.h"

namespace vrpc::world {

/// Options of the loader.
struct MapLoadOptions {
  /// Directory that a relative `occupancy.image` path is resolved against;
  /// empty means the directory of the map file's path.
  std::string base_dir;
  /// Whether to run the geometric checks (objects in walls, start pose in
  /// collision, reachability, bounds); they build a CollisionChecker.
  bool geometric_checks = true;
  /// Whether to warn (`unreachable-from-start`) about regions and objects
  /// the robot cannot reach from its start (a grid flood fill, tens of
  /// milliseconds on the shipped maps). Needs geometric_checks.
  bool connectivity_checks = true;
};

/// The result of loading: a map when there were no errors, and every
/// diagnostic (errors and named warnings) found on the way.
struct MapParse {
  std::optional<Map> map;  ///< set exactly when diags has no error
  Diagnostics diags;       ///< located in the source file
};

/// Parses and checks a map. Errors: YAML syntax, unknown keys (with "did you
/// mean"), wrong types, polygons with fewer than 3 vertices, self-intersecting
/// or zero-area polygons, duplicate names and ids, names that are LTL
/// keywords, objects or the start outside the bounds, objects inside walls,
/// the start pose in collision, a bad occupancy image. Named warnings:
/// `region-outside-bounds`, `object-in-obstacle`, `object-unreachable`,
/// `unreachable-from-start`.
MapParse load_map(std::shared_ptr<const SourceFile> file, const MapLoadOptions& options = {});

/// Reads `path` and loads it; an unreadable file is an error without location.
MapParse load_map_file(const std::string& path, const MapLoadOptions& options = {});

}  // namespace vrpc::world
