// Satisfiability analysis of a task given as top-level conjuncts: an example
// word when satisfiable, the smallest conflicting set of conjuncts when not,
// and the vacuity warnings (valid task, implied conjunct).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "compiler/automata/emptiness.h"
#include "compiler/automata/nba.h"
#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// What `vrpc check` reports about a task.
struct SatReport {
  ltl::Formula task;                  ///< the conjunction analysed
  Nba nba;                            ///< its automaton
  std::optional<AcceptingRun> example;  ///< an accepting run (null iff unsatisfiable)
  /// When unsatisfiable: indices into the conjunct list of a smallest subset
  /// that is unsatisfiable on its own (exact for up to `exact_core_limit`
  /// conjuncts, else a minimal subset found by deletion).
  std::vector<std::size_t> core;
  bool core_is_minimum = false;       ///< the core is a smallest one, not only minimal
  bool valid = false;                 ///< the task holds on every word
  /// Conjuncts implied by the other conjuncts (indices). A repeated conjunct
  /// is reported once, at its later occurrence.
  std::vector<std::size_t> implied;
  /// For each implied conjunct that repeats an earlier one: that earlier index.
  std::vector<std::optional<std::size_t>> repeats;
  double translate_ms = 0;            ///< time to translate the task itself
};

/// Options of the analysis.
struct SatOptions {
  std::size_t exact_core_limit = 10;  ///< search all subsets up to this many conjuncts
  bool vacuity = true;                ///< compute `valid` and `implied`
};

/// Analyses the conjunction of `conjuncts` (at least one).
SatReport analyze_satisfiability(const std::vector<ltl::Formula>& conjuncts,
                                 const SatOptions& opts = {});

}  // namespace vrpc::automata
