// Randomized variations of a scenario for Monte Carlo runs (`vrpc sim`):
// the same map and mission, a different true world each run — objects
// displaced within their regions, some missing, extra instances, people
// walking random routes at random speeds and times, detector noise.
#pragma once

#include <cstdint>

#include "runtime/backends/scenario.h"

namespace vrpc::backends {

/// How much a variation changes. Every draw comes from one std::mt19937_64
/// seeded by the variation's seed.
struct VariationOptions {
  double position_sigma = 0.3;       ///< m, σ of the displacement of an object that does not walk
  double missing_probability = 0.1;  ///< per map instance that is not a person: absent
  double extra_probability = 0.3;    ///< per class of the scenario: one extra instance somewhere
  int max_walkers = 2;               ///< 0..max_walkers extra people (class `person`) walking
  double speed_jitter = 0.2;         ///< existing routes: speed × U(1 - j, 1 + j)
  double max_start_delay = 10;       ///< s, existing routes: start later by U(0, this)
  double max_miss_rate = 0.15;       ///< detector miss_rate drawn from U(0, this)
  double max_false_positive_rate = 0.05;  ///< detector false_positive_rate from U(0, this)
  double max_box_jitter = 3;              ///< detector box_jitter from U(0, this)
  double start_clearance = 1.0;           ///< m: nothing is placed this close to the robot's start
};

/// A variation of `base` drawn with `seed` (which also becomes the
/// scenario's seed). Displaced and extra objects stay in free space, clear
/// of each other and of the start, and a displaced object stays in the
/// same regions as before (so "the doctor in B or C" stays true or false);
/// walkers' routes are straight segments through free space. An object
/// that cannot be placed within 200 tries keeps its position (or is not
/// added). Deterministic: the same base and seed give the same scenario.
Scenario vary_scenario(const Scenario& base, std::uint64_t seed,
                       const VariationOptions& options = {});

}  // namespace vrpc::backends
