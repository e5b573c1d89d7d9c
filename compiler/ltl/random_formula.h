// Seeded random LTL formulas, in the manner of Spot's randltl: a tree of a
// target size over given propositions, operators drawn by weight.
#pragma once

#include <array>
#include <cstddef>
#include <random>
#include <vector>

#include "compiler/ltl/formula.h"

namespace vrpc::ltl {

/// Options of random_formula. Weights are relative priorities per operator
/// (0 disables it), indexed by `Op`; the defaults follow randltl (AP 3,
/// every other operator 1).
struct RandomFormulaOptions {
  std::vector<Formula> aps;   ///< the propositions to draw from (non-empty)
  std::size_t min_size = 1;   ///< smallest target tree size (>= 1)
  std::size_t max_size = 15;  ///< largest target tree size (>= min_size)
  std::array<unsigned, 16> weights = default_weights();  ///< per Op, see weight()

  /// randltl's default priorities: kAp 3, every other operator 1.
  static std::array<unsigned, 16> default_weights();
  /// The weight of `op`.
  unsigned weight(Op op) const { return weights[static_cast<std::size_t>(op)]; }
  /// Sets the weight of `op` (0 disables it).
  void set_weight(Op op, unsigned w) { weights[static_cast<std::size_t>(op)] = w; }
};

/// A random formula. The target size n is drawn uniformly from
/// [min_size, max_size]; a tree of size 1 is a leaf (proposition drawn
/// uniformly from `aps`, or true / false), of size 2 a unary operator over a
/// leaf, and of size n >= 3 a unary operator over a tree of size n-1 or a
/// binary one (And, Or, Xor, Implies, Equiv, U, R, W, M) over trees of sizes
/// k and n-1-k, k uniform in [1, n-2]. The builders' trivial rewrites may
/// make the result smaller than n. Deterministic for a given generator
/// state (it only uses `rng()` itself, not the std distributions).
/// Throws std::invalid_argument when `aps` is empty (and kAp weighted), the
/// sizes are inconsistent, or no leaf has a positive weight.
Formula random_formula(std::mt19937_64& rng, const RandomFormulaOptions& opts);

/// A uniform integer in [lo, hi] from `rng()` (portable across standard
/// libraries, unlike std::uniform_int_distribution).
std::size_t uniform_index(std::mt19937_64& rng, std::size_t lo, std::size_t hi);

}  // namespace vrpc::ltl
