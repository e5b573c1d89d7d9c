// Seeded random lasso words, for differential tests of the translator.
#pragma once

#include <cstddef>
#include <random>
#include <vector>

#include "compiler/automata/word.h"

namespace vrpc::verify {

/// Length ranges of random_word (inclusive).
struct RandomWordOptions {
  std::size_t min_prefix = 0;  ///< shortest prefix u
  std::size_t max_prefix = 4;  ///< longest prefix u
  std::size_t min_cycle = 1;   ///< shortest cycle v (>= 1)
  std::size_t max_cycle = 4;   ///< longest cycle v
};

/// A word u·v^ω over `aps` (at most 64): |u| and |v| uniform in their
/// ranges, every letter uniform over the 2^|aps| valuations. Deterministic
/// for a given generator state (uses `rng()` only). Throws
/// std::invalid_argument on inconsistent ranges or more than 64 propositions.
automata::LassoWord random_word(std::mt19937_64& rng, const std::vector<ltl::Formula>& aps,
                                const RandomWordOptions& opts = {});

}  // namespace vrpc::verify
