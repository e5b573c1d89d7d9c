// LTL simplification before translation: negation normal form, syntactic
// implication, and the cheap sound rewrites of Spot's `tl_simplifier`
// (Etessami & Holzmann, "Optimizing Büchi automata", CONCUR 2000; Somenzi &
// Bloem, "Efficient Büchi automata from LTL formulae", CAV 2000; Babiak et
// al., "LTL to Büchi automata translation: fast and more deterministic",
// TACAS 2012).
#pragma once

#include "compiler/ltl/formula.h"

namespace vrpc::ltl {

/// The negation normal form of `f`: `->`, `<->`, xor expanded, negations
/// pushed down to propositions (`!(a U b)` -> `!a R !b`, `!X a` -> `X !a`, ...).
/// Equivalent to `f`.
Formula nnf(Formula f);

/// `nnf(!f)`, computed without building `!f`.
Formula negate_nnf(Formula f);

/// Sound but incomplete syntactic implication check on NNF formulas
/// (Somenzi–Bloem rules extended as in Spot): when it returns true, every
/// word satisfying `f` satisfies `g`. Results are memoized.
bool syntactic_implies(Formula f, Formula g);

/// Choices between rewrites that go either way.
struct SimplifyOptions {
  /// Gather suspendable formulas under F: `F a | G F b` -> `F(a | G F b)`,
  /// `F a & G F b` -> `F(a & G F b)` when that lets disjuncts share one F;
  /// when false, pull them out instead: `F(a & G F b)` -> `F a & G F b`.
  bool merge_under_f = true;
};

/// Simplifies `f` into an equivalent NNF formula, usually smaller. Rules:
/// pure eventualities (`F e` = `e`, `a U e` = `e`), pure universalities
/// (`G u` = `u`, `a R u` = `u`), suspension (`X s` = `s` for `s` both
/// eventual and universal), `F a | F b` = `F(a | b)`, `G a & G b` = `G(a & b)`,
/// `X a & X b` = `X(a & b)`, `G F a | G F b` = `G F(a | b)`, `F(a U b)` = `F b`,
/// `G(a R b)` = `G b`, `a U b` = `F b` when `F b` implies `a`, `a R b` = `G b`
/// when `a` implies `G b`, `a W e` = `e | G a` for eventual `e`, `a M u` =
/// `u & F a` for universal `u`, `(a U (b & e)) | !(a U b)` =
/// `(a & !b) W ((!a & !b) | (b & e))` for eventual `e` (and its dual), and
/// implication-based pruning of `&`/`|`
/// children and of `U`/`R`/`W`/`M` operands. Results are memoized.
Formula simplify(Formula f, const SimplifyOptions& opts = {});

}  // namespace vrpc::ltl
