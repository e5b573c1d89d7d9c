// The nondeterministic Büchi automaton (state-based acceptance), with guards
// as BDDs over the propositions of automata/bdd_dict.h.
#pragma once

#include <bdd.h>

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// Index of a state in an Nba.
using StateId = std::uint32_t;

/// An edge: at most one per (source, destination) pair, with the merged guard.
struct NbaEdge {
  StateId dst = 0;  ///< destination state
  bdd guard;        ///< letters (valuations of the propositions) that take it; never bddfalse
};

/// A Büchi automaton with state-based acceptance: a run is accepting when it
/// visits an accepting state infinitely often.
struct Nba {
  std::vector<ltl::Formula> aps;              ///< propositions used, in HOA `AP:` order
  StateId initial = 0;                        ///< the single initial state
  std::vector<bool> accepting;                ///< per state
  std::vector<std::vector<NbaEdge>> out;      ///< outgoing edges per state, sorted by dst
  std::vector<std::string> names;             ///< optional per-state labels (formulas), may be empty

  std::size_t num_states() const { return out.size(); }
  /// Number of edges (distinct (source, destination) pairs).
  std::size_t num_edges() const;
  /// Adds a state and returns its id.
  StateId add_state(bool acc = false);
  /// Adds `guard` to the edge src->dst (creating it, or OR-ing into it).
  void add_edge(StateId src, StateId dst, const bdd& guard);
};

}  // namespace vrpc::automata
