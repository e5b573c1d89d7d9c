// Minimal weak deterministic Büchi automata for obligation properties:
// Dax, Eisinger, Klaedtke, "Mechanizing the powerset construction for
// restricted classes of ω-automata", ATVA 2007 (Spot's `minimize_wdba`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "compiler/automata/nba.h"

namespace vrpc::automata {

/// Subset construction of `a`, followed by weak acceptance (a strongly
/// connected component of subsets is accepting when the product of it with
/// `a` has a cycle through an accepting state of `a`), removal of states
/// that cannot reach an accepting component, and Moore minimization. The
/// result is deterministic; it accepts exactly L(a) when L(a) is an
/// obligation language (e.g. `a` translates a syntactic obligation formula)
/// and in general a superset-or-subset approximation, so callers must only
/// use it for obligations. Returns nothing when more than `max_states`
/// subsets are reached, or when the result would not be smaller than
/// `smaller_than` (fewer states, or as many and fewer edges): its guards are
/// then never built.
struct WdbaBound {
  std::size_t states = SIZE_MAX;  ///< states of the automaton to beat
  std::size_t edges = SIZE_MAX;   ///< its edges
};
std::optional<Nba> minimize_wdba(const Nba& a, std::size_t max_states,
                                 WdbaBound smaller_than = {});

/// Whether no word is accepted by both `a` and `b` (emptiness of the
/// synchronous product, with one acceptance set per operand).
bool intersection_empty(const Nba& a, const Nba& b);

/// The complement of a deterministic automaton whose strongly connected
/// components are each all-accepting or all-rejecting (as minimize_wdba
/// returns): completed with a rejecting sink, then acceptance flipped.
Nba complement_weak_dba(const Nba& d);

}  // namespace vrpc::automata
