// Lasso words u·v^ω over valuations of a list of propositions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// A valuation: bit i set iff proposition aps[i] is true (at most 64).
using Letter = std::uint64_t;

/// An ultimately periodic word prefix · cycle^ω. `cycle` is never empty.
struct LassoWord {
  std::vector<ltl::Formula> aps;  ///< the propositions the bits refer to
  std::vector<Letter> prefix;     ///< u
  std::vector<Letter> cycle;      ///< v (non-empty)

  /// The i-th letter of the infinite word.
  Letter at(std::size_t i) const {
    return i < prefix.size() ? prefix[i] : cycle[(i - prefix.size()) % cycle.size()];
  }
};

/// Spot's word syntax: `a & !b; c; cycle{!a & b}` (letters as full cubes).
std::string to_string(const LassoWord& w);

/// A letter as the set of its true propositions: `{D}`, `{A, nurse}`, `{}`.
std::string letter_set_string(Letter l, const std::vector<ltl::Formula>& aps);

}  // namespace vrpc::automata
