// `vrpc verify --nba AUT.hoa --formula 'φ'`: does an automaton (from any
// tool, or ours) accept exactly the models of φ? Two independent ways:
// random lasso words judged by LTL semantics, and emptiness of the product
// with the automaton of ¬φ — whose witness is itself re-judged by the
// semantics, so a wrong translator cannot hide a wrong automaton.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "compiler/automata/nba.h"
#include "compiler/automata/word.h"
#include "compiler/ltl/formula.h"

namespace vrpc::verify {

/// Options of the check.
struct NbaCheckOptions {
  std::size_t words = 1000;  ///< random lasso words
  std::uint64_t seed = 1;    ///< for the words
};

/// The first disagreement found, if any.
struct NbaCheckResult {
  bool agree = true;                    ///< no disagreement found
  std::optional<automata::LassoWord> word;  ///< a word on which they disagree
  bool automaton_accepts = false;       ///< the automaton's verdict on `word`
  bool formula_holds = false;           ///< the semantics' verdict on `word`
  std::string how;                      ///< "random word k" or "product with ¬φ"
  std::size_t words_checked = 0;        ///< random words compared
};

/// Compares `nba` with `f`.
NbaCheckResult check_nba(const automata::Nba& nba, ltl::Formula f, const NbaCheckOptions& opts = {});

}  // namespace vrpc::verify
