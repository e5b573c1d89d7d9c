// Guards as plain cubes over an automaton's proposition list, for code that
// evaluates guards on concrete valuations (planner, runtime, other threads)
// without touching BuDDy.
#pragma once

#include <bdd.h>

#include <cstdint>
#include <vector>

#include "compiler/automata/word.h"
#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// A conjunction of literals: bit i of `pos` requires aps[i], of `neg` forbids it.
struct Cube {
  Letter pos = 0;  ///< propositions that must be true
  Letter neg = 0;  ///< propositions that must be false
  /// True if `l` satisfies the cube.
  bool holds(Letter l) const { return (l & pos) == pos && (l & neg) == 0; }
};

/// A guard as a disjunction of cubes (an irredundant sum of products).
struct CubeGuard {
  std::vector<Cube> cubes;  ///< empty means false; one empty cube means true
  /// True if some cube holds on `l`.
  bool holds(Letter l) const {
    for (const Cube& c : cubes)
      if (c.holds(l)) return true;
    return false;
  }
  /// True if the guard is the constant true (it has an empty cube).
  bool is_true() const {
    for (const Cube& c : cubes)
      if (c.pos == 0 && c.neg == 0) return true;
    return false;
  }
};

/// The cubes of `guard` over `aps` (at most 64; a BDD variable of a
/// proposition not in `aps` throws std::invalid_argument).
CubeGuard cube_guard(const bdd& guard, const std::vector<ltl::Formula>& aps);

}  // namespace vrpc::automata
