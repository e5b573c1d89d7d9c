// The LTL semantics itself, on ultimately periodic words: the reference the
// translator is checked against (it never builds an automaton).
#pragma once

#include <vector>

#include "compiler/automata/word.h"
#include "compiler/ltl/formula.h"

namespace vrpc::verify {

/// Truth of `f` at every distinct position of w = u·v^ω: entry i, for
/// i < |u| + |v|, is whether the suffix of w from position i satisfies `f`
/// (position |u|+|v|+k is the same as |u|+(k mod |v|)). Computed bottom-up
/// over the subformulas of `f` with one truth vector each: X by shifting
/// (the last cycle position's successor is the first cycle position), U and
/// M as least fixpoints, R and W as greatest fixpoints, evaluated by two
/// backward sweeps around the cycle (the second one starts from a correct
/// value at the first cycle position) and then one backward sweep over the
/// prefix. Every operator of ltl::Op is covered. Propositions of `f` not in
/// `w.aps` are false everywhere. Linear in |f|·(|u|+|v|).
std::vector<bool> holds_at(ltl::Formula f, const automata::LassoWord& w);

/// Whether w = u·v^ω satisfies `f` (at position 0).
bool holds(ltl::Formula f, const automata::LassoWord& w);

}  // namespace vrpc::verify
