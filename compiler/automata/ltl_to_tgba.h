// LTL -> TGBA by symbolic tableau expansion: Couvreur, "On-the-fly
// verification of linear temporal logic", FM 1999, as implemented in Spot's
// `ltl_to_tgba_fm` (Duret-Lutz & Poitrenaud, "SPOT: an extensible model
// checking library using transition-based generalized Büchi automata",
// MASCOTS 2004).
#pragma once

#include <string>
#include <vector>

#include "compiler/automata/tgba.h"
#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// Translates an NNF formula `f` into a TGBA accepting exactly its models.
/// States are formulas (each a conjunction of obligations; states with the
/// same expansion BDD are merged, Spot's "symbolic merge" — rewriting
/// destination formulas semantically would be unsound with transition
/// acceptance, since a dropped implied eventuality stops being tracked by
/// its promise); the expansion of a state
/// is a BDD over the propositions, one "next" variable per X-obligation and
/// one "promise" variable per eventuality `b` of `a U b` / `F b` (`a` of
/// `a M b`); each cube of its irredundant sum of products is an edge. There
/// is one acceptance set per eventuality: an edge is in it unless it
/// postpones the eventuality. Edges into the same state whose marks are
/// included in another's lose the letters of the bigger one. When
/// `merge_states` is false, only syntactically equal formulas merge (for
/// testing). Throws std::length_error above 64 eventualities.
Tgba ltl_to_tgba(ltl::Formula f, bool merge_states = true);

/// The first character of a deferred state name (see below).
inline constexpr char kDeferredName[] = "\x01";

/// As above, but the state names are only placeholders (kDeferredName
/// followed by an index into `state_formulas`, where the state formulas are
/// appended): printing formulas is left to resolve_deferred_names, once, on
/// the names that survive the reductions (which keep or extend names).
Tgba ltl_to_tgba(ltl::Formula f, bool merge_states, std::vector<ltl::Formula>& state_formulas);

/// Replaces, in each name that starts with a placeholder of
/// ltl_to_tgba(f, merge_states, state_formulas), the placeholder by the
/// printed state formula (the rest of the name, like " @1", is kept).
void resolve_deferred_names(std::vector<std::string>& names,
                            const std::vector<ltl::Formula>& state_formulas);

/// A cube of an irredundant cover: (BDD variable, positive) literals.
using IsopCube = std::vector<std::pair<int, bool>>;

/// The Minato–Morreale irredundant sum of products of `f`, as the tableau
/// computes its edges: on truth tables when `f` depends on at most 14
/// variables and `truth_tables` is set, else on BDDs (both give the same
/// cubes in the same order). `f` must be positive unate in the variables
/// from `positive_from` on.
std::vector<IsopCube> irredundant_cover(const bdd& f, int positive_from = 1 << 30,
                                        bool truth_tables = true);

}  // namespace vrpc::automata
