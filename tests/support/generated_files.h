// Writing a generated map and its world into a directory as the files a user
// would write (map.yaml, and world.yaml whose `map:` names map.yaml), for
// tests that go through the loaders by path or compile bundles (bundles
// record map paths and hashes).
#pragma once

#include <string>

#include "tests/support/map_generator.h"
#include "tests/support/world_generator.h"

namespace vrpc::gen {

/// The paths written by write_generated.
struct GeneratedFiles {
  std::string dir;    ///< the directory (created when missing)
  std::string map;    ///< dir/map.yaml
  std::string world;  ///< dir/world.yaml (empty when no world was given)
};

/// Writes `map` to dir/map.yaml and, when `world` is given, its text to
/// dir/world.yaml (atomically, compiler/common/atomic_write.h). The world's
/// `map:` must name map.yaml (WorldOptions::map_path, the default); throws
/// std::invalid_argument otherwise, and std::runtime_error when a file
/// cannot be written.
GeneratedFiles write_generated(const std::string& dir, const GeneratedMap& map,
                               const GeneratedWorld* world = nullptr);

/// Generates the map of `map_seed` and the world of `world_seed` over it with
/// the given options and writes both into `dir`.
GeneratedFiles write_generated(const std::string& dir, std::uint64_t map_seed,
                               std::uint64_t world_seed, const MapOptions& map_options = {},
                               const WorldOptions& world_options = {});

}  // namespace vrpc::gen
