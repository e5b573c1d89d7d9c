// A task's automaton over the letters a map can produce, read from the
// start: the word of every path begins with L(start), and every later
// letter is a label the map has somewhere (world/map_letters.h computes
// those letters). `vrpc lint` and `vrpc check` decide with this whether a
// task can hold on its map at all.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/automata/emptiness.h"
#include "compiler/automata/nba.h"
#include "compiler/automata/word.h"
#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// How a task fares on a map's letters.
enum class MapVerdict {
  kSatisfiable,   ///< some accepted word is made of the letters and begins with the start letter
  kNoWord,        ///< no accepted word is made of the letters at all (whatever its first letter)
  kStartRefused,  ///< the initial state has no edge on the start letter
  kStartDeadEnd,  ///< the start letter leads only to states with no accepting cycle over the letters
};

/// The answer of satisfiable_over.
struct MapSatisfiability {
  MapVerdict verdict = MapVerdict::kNoWord;  ///< the verdict
  /// When satisfiable: an accepted word over `props` made of the letters,
  /// whose first letter is the start letter (shortest prefix and cycle).
  std::optional<AcceptingRun> example;
  /// The states the initial state reaches on the start letter.
  std::vector<StateId> after_start;
};

/// `nba` with every guard restricted to `letters` (valuations of `props`,
/// which must contain nba.aps; the result's aps are `props`); edges left
/// with no letter are dropped.
Nba restrict_to_letters(const Nba& nba, const std::vector<ltl::Formula>& props,
                        const std::vector<Letter>& letters);

/// Whether `nba` accepts a word made of `letters` that begins with `start`
/// (one of the letters), and if not, why.
MapSatisfiability satisfiable_over(const Nba& nba, const std::vector<ltl::Formula>& props,
                                   const std::vector<Letter>& letters, Letter start);

/// Why a task does not hold on the map's letters, in words (empty when
/// satisfiable): "the start's label {D} is refused by the automaton's
/// initial state", and so on.
std::string why_not(const MapSatisfiability& s, const std::vector<ltl::Formula>& props, Letter start);

}  // namespace vrpc::automata
