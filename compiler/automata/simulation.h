// Direct-simulation reduction of a TGBA (state-based Büchi automata are the
// one-set case, see tgba_of_nba): Somenzi & Bloem, "Efficient Büchi automata
// from LTL formulae", CAV 2000; Etessami & Holzmann, CONCUR 2000; signature
// refinement with BDDs as in Spot's `simulation()` (Babiak et al., TACAS 2012).
#pragma once

#include "compiler/automata/tgba.h"

namespace vrpc::automata {

/// Quotients `a` by direct-simulation equivalence and prunes "little
/// brothers": an edge s -σ-> d is dropped on the letters where s also has an
/// edge to d' with d strictly simulated by d' and at least the same marks.
/// The result accepts the same language. States t simulates s when every
/// edge of s is matched by an edge of t on the same letters, with a superset
/// of the marks, to a state simulating the destination (greatest fixpoint,
/// computed by iterative signature refinement).
Tgba direct_simulation(const Tgba& a);
/// The same, reusing `a` when the quotient would change nothing.
Tgba direct_simulation(Tgba&& a);

/// Quotients `a` by reverse-simulation (co-simulation) equivalence: t
/// co-simulates s when s initial implies t initial and every edge into s is
/// matched by an edge into t on the same letters, with a superset of the
/// marks, from a state co-simulating the source. A class gets the edges of
/// all its states; the result accepts the same language. With
/// `state_based`, states whose outgoing edges carry marks (accepting states
/// of a state-based automaton) only merge with each other, so the result
/// stays state-based.
Tgba reverse_simulation(const Tgba& a, bool state_based = false);

}  // namespace vrpc::automata
