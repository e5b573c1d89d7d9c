// LTL -> Büchi translation: the whole pipeline from a formula to a small
// state-based Büchi automaton (simplify, translate, reduce).
#pragma once

#include "compiler/automata/nba.h"
#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// Options of the translation pipeline (each stage can be switched off for
/// testing and for inspection).
struct TranslateOptions {
  bool simplify = true;  ///< rewrite the formula first (ltl/simplify.h)
  bool reduce = true;    ///< post-reductions: useless states, simulation, merging
};

/// Translates `f` (any LTL formula over up to 32 propositions in practice;
/// more are accepted but guards grow) into a state-based Büchi automaton that
/// accepts exactly the words satisfying `f`. `Nba::aps` lists the
/// propositions of `f` in order of first occurrence.
Nba translate(ltl::Formula f, const TranslateOptions& opts = {});

}  // namespace vrpc::automata
