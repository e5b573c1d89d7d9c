// Seeded random missions over a map's names, for property tests and
// benchmarks (tests/pipeline/mission_property_test.cc, bench/mission_bench.cc;
// the runtime's Monte Carlo runs can draw from it too). A mission is a
// conjunction of 1-4 parts, each drawn from the patterns robot missions
// are written in (safety, until, sequencing, response, recurrence, reach,
// disjunction) over the map's regions and object classes, objects bound to
// regions now and then (`doctor^{B | C}`, `nurse^{!A}`).
//
// Library `vrpc_mission_gen` (tests/support/CMakeLists.txt), built when the
// tests or the benchmarks are. Deterministic for a given seed on every
// standard library: it draws with ltl::uniform_index only.
#pragma once

#include <array>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "compiler/ltl/formula.h"
#include "compiler/world/names.h"

namespace vrpc::testing {

/// The shapes a part of a random mission takes (r, s regions; x, y, a, b
/// targets: a region, an object class, or a bound class).
enum class MissionPattern : std::size_t {
  kSafety,       ///< `G !r`
  kSafetyPair,   ///< `G !(r & s)`
  kUntil,        ///< `!r U x`
  kSequence,     ///< `F (a & X F b)`
  kResponse,     ///< `G (a -> F b)`
  kRecurrence,   ///< `G F x`
  kReach,        ///< `F x`
  kDisjunction,  ///< `F (x | y)`
};
/// Number of patterns.
inline constexpr std::size_t kMissionPatterns = 8;

/// The name of a pattern ("safety", "until", ...).
const char* to_string(MissionPattern p);

/// Options of random_mission.
struct MissionGenOptions {
  std::size_t min_parts = 1;  ///< fewest conjuncts
  std::size_t max_parts = 4;  ///< most conjuncts
  /// Per pattern (indexed by MissionPattern), relative weights; 0 disables.
  std::array<unsigned, kMissionPatterns> weights{2, 1, 1, 2, 1, 2, 2, 1};
  /// Per mille: how often an object target is bound (half `obj^{R | S}`, half `obj^{!R}`).
  unsigned binding_per_mille = 350;
  /// Per mille: how often a target is an object class rather than a region.
  unsigned object_per_mille = 500;
};

/// A random mission.
struct GeneratedMission {
  std::vector<MissionPattern> patterns;  ///< the pattern of each part
  std::vector<std::string> parts;        ///< each part's formula, mission syntax
  std::string task;                      ///< the task: the parts joined by `&`
  ltl::Formula formula;                  ///< the task, parsed
  std::string text;                      ///< a mission file: `mission`, `map`, `task` lines
};

/// Draws a mission over `names` (at least one region) whose file names the
/// map `map_path` (written as given; use an absolute path to write the file
/// anywhere). Throws std::invalid_argument when `names` has no region or
/// every weight is 0.
GeneratedMission random_mission(std::mt19937_64& rng, const world::MapNames& names,
                                const std::string& map_path, const MissionGenOptions& opts = {});

}  // namespace vrpc::testing
