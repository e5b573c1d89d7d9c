// Emptiness check of a Büchi automaton, with an accepting lasso as witness.
#pragma once

#include <optional>
#include <vector>

#include "compiler/automata/nba.h"
#include "compiler/automata/word.h"

namespace vrpc::automata {

/// An accepting run q0 ... (prefix) then a cycle through an accepting state,
/// with one letter per edge taken.
struct AcceptingRun {
  std::vector<StateId> prefix;  ///< states before the cycle (starts at the initial state)
  std::vector<StateId> cycle;   ///< states of the cycle (first state repeated after the last)
  LassoWord word;               ///< letters read along prefix then cycle, over nba.aps
};

/// An accepting run if the language is non-empty (shortest prefix and cycle
/// found by BFS, so witnesses are short and deterministic), else nullopt.
std::optional<AcceptingRun> find_accepting_run(const Nba& nba);

/// True iff the automaton accepts no word.
bool is_empty(const Nba& nba);

}  // namespace vrpc::automata
