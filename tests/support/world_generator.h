// A seeded generator of true worlds (vrpc-scenario files, docs/SCENARIO.md)
// over a generated map: the structural part of "the map is wrong" — prior
// instances moved to another room or elsewhere in their room, or absent;
// instances the map does not know (of its classes, its declared classes
// included, some hidden from a room's doors behind furniture); optionally a
// person walking between two rooms. Per-run noise (small displacements,
// random misses, walkers anywhere, detector errors) is what
// runtime/backends/scenario_variation.h adds on top in Monte Carlo runs, so
// it is left out here. docs/GENERATED_WORLDS.md describes the split.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/world/geometry.h"
#include "tests/support/map_generator.h"

namespace vrpc::gen {

/// What generate_world varies. Probabilities are per prior instance or per class.
struct WorldOptions {
  double absent_probability = 0.15;        ///< a prior is not in the world
  double moved_room_probability = 0.25;    ///< a prior stands in another room
  double moved_within_probability = 0.15;  ///< a prior stands elsewhere in its room
  /// At least this many priors are wrong (moved or absent) when the map has
  /// that many: the world is never exactly the map.
  int min_wrong_priors = 1;
  double extra_probability =
      0.4;  ///< per class with priors: 1..max_extras_per_class unknown instances
  int max_extras_per_class = 2;  ///< see extra_probability
  /// Per class declared without priors: 1..max_extras_per_class unknown
  /// instances (always, by default, so missions over it are feasible once the
  /// robot has explored).
  double declared_present_probability = 1.0;
  /// Every class of the map keeps at least one instance in the world (an
  /// unknown one is added when all its priors are absent).
  bool keep_every_class = true;
  double hidden_probability =
      0.5;  ///< an unknown instance is put behind furniture, out of sight of the room's doors
  int max_walkers = 1;  ///< 0..max_walkers people (class `person`) walking through a door and back
  double time_limit = 900;            ///< the scenario's `time_limit`, seconds
  std::string map_path = "map.yaml";  ///< the scenario's `map:` (relative to the scenario file)
};

/// What generate_world made of each thing, for tests to check.
struct WorldSummary {
  /// What happened to a prior instance.
  enum class Fate {
    kKept,         ///< where the map says
    kMovedRoom,    ///< in another room
    kMovedWithin,  ///< elsewhere in its room, farther than its interaction radius
    kAbsent,       ///< not in the world
  };
  /// A prior instance as it really is.
  struct Prior {
    std::string id;              ///< the map's id
    std::string object_class;    ///< its class
    Fate fate = Fate::kKept;     ///< what happened to it
    world::Point map_position;   ///< where the map says
    world::Point true_position;  ///< where it is (= map_position unless moved)
    int map_room = 0;            ///< room index of map_position
    int true_room = 0;           ///< room index of true_position
  };
  /// An instance the map does not have.
  struct Extra {
    std::string id;            ///< scenario id
    std::string object_class;  ///< its class
    world::Point position;     ///< where it stands (a walker: where it starts)
    int room = 0;              ///< room index
    bool hidden = false;       ///< every sight line from the room's doors crosses furniture
    bool walker = false;       ///< walks a route through a door
  };
  std::uint64_t seed = 0;     ///< the seed (also the scenario's `seed`)
  std::vector<Prior> priors;  ///< map order
  std::vector<Extra> extras;  ///< file order

  /// The number of priors with fate `f`.
  int count(Fate f) const;
};

/// A generated world: the scenario file's text and what it contains.
struct GeneratedWorld {
  std::string yaml;      ///< the text of a vrpc-scenario file
  WorldSummary summary;  ///< the same world as data
};

/// Generates the true world of `seed` over `map` (its text is loaded with
/// world::load_map to check placements). Everything placed is in free space,
/// reachable by the robot and clear of doorways, as generate_map places
/// priors; a moved prior leaves its room (kMovedRoom) or its interaction
/// disc (kMovedWithin). Deterministic: the same map, seed and options give
/// byte-identical text. Throws std::logic_error when the map does not load.
GeneratedWorld generate_world(const GeneratedMap& map, std::uint64_t seed,
                              const WorldOptions& options = {});

/// The name of a fate ("kept", "moved-room", "moved-within", "absent").
const char* fate_name(WorldSummary::Fate f);

}  // namespace vrpc::gen
