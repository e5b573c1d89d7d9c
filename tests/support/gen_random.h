// The random draws of the map and world generators: std::mt19937_64 (whose
// output sequence the standard fixes) with the conversions to numbers written
// out here, because std::uniform_*_distribution may differ between standard
// libraries and the generators promise the same text for the same seed
// everywhere.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace vrpc::gen {

/// A seeded source of uniform draws, portable across standard libraries.
class Rng {
 public:
  /// Seeds the engine (the same seed gives the same draws on every platform).
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// A double uniform in [0, 1) (the top 53 bits of one engine output).
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// A double uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// An integer uniform in [lo, hi] (inclusive; lo when hi <= lo).
  int integer(int lo, int hi) {
    if (hi <= lo) return lo;
    auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(engine_() % span);  // bias below 2^-50: irrelevant here
  }
  /// True with probability p.
  bool chance(double p) { return unit() < p; }
  /// An index into a non-empty container of `n` elements.
  std::size_t index(std::size_t n) {
    return static_cast<std::size_t>(integer(0, static_cast<int>(n) - 1));
  }
  /// A fresh seed for a sub-generator (so one part's draws do not shift another's).
  std::uint64_t fork() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace vrpc::gen
