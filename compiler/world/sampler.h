// Sampling of collision-free robot positions: uniform over the bounds, over a
// region, or near a point (an object's interaction disc) — the three biases a
// TL-RRT* sampler mixes.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "compiler/world/world.h"

namespace vrpc::world {

/// A seeded sampler of free points (rejection sampling: uniform over the
/// free part of the chosen set). Deterministic for a given seed.
class FreeSpaceSampler {
 public:
  /// Samples in `world` (which must outlive the sampler) with a fixed seed.
  FreeSpaceSampler(const World& world, std::uint64_t seed) : world_(&world), rng_(seed) {}

  /// A free point uniform over the bounds, or nullopt after `max_tries`
  /// rejections.
  std::optional<Point> sample(int max_tries = 1000);
  /// A free point uniform over polygon `poly`, or nullopt.
  std::optional<Point> sample_in(const Polygon& poly, int max_tries = 1000);
  /// A free point uniform over the disc of `radius` around c, or nullopt.
  std::optional<Point> sample_near(Point c, double radius, int max_tries = 1000);
  /// A point uniform over the bounds, free or not (for testing and for
  /// planners that check validity themselves).
  Point uniform();

  /// The generator (to share its stream with other draws).
  std::mt19937_64& rng() { return rng_; }

 private:
  double u01() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  const World* world_;
  std::mt19937_64 rng_;
};

}  // namespace vrpc::world
