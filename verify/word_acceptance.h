// Whether a Büchi automaton accepts a lasso word, computed directly on the
// product of the word's positions with the automaton (independent of the
// translator and of automata/emptiness).
#pragma once

#include <bdd.h>

#include "compiler/automata/nba.h"
#include "compiler/automata/word.h"

namespace vrpc::verify {

/// Evaluates `guard` on the letter `l` over `aps` by walking the BDD from
/// its root (bdd_var / bdd_low / bdd_high); a proposition of the guard that
/// is not in `aps` is false.
bool eval_guard(const bdd& guard, const std::vector<ltl::Formula>& aps, automata::Letter l);

/// True iff `a` has an accepting run on w = u·v^ω. The product has nodes
/// (position i < |u|+|v|, state q); (i, q) -> (succ(i), q') when the guard of
/// q -> q' holds on letter i, where succ wraps the last cycle position to the
/// first. Every product cycle lies in the cycle part of the word, so the
/// word is accepted iff some reachable node with an accepting state reaches
/// itself again (checked by one BFS per such node). Letters are matched to
/// `a.aps` by proposition identity, so `w.aps` may list them in another
/// order or omit some (then false) or have extra ones (ignored).
bool accepts(const automata::Nba& a, const automata::LassoWord& w);

}  // namespace vrpc::verify
