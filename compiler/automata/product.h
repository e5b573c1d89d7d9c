// Synchronous product of two Büchi automata (language intersection).
#pragma once

#include "compiler/automata/nba.h"

namespace vrpc::automata {

/// An automaton for L(a) ∩ L(b): the standard Büchi product with a two-copy
/// flag (the textbook intersection of Büchi automata, see Baier & Katoen,
/// Principles of Model Checking, ch. 4). State (p, q, c): copy 0 waits for
/// an accepting state of `a`, copy 1 for one of `b`; from copy 0 at an
/// accepting p the run moves to copy 1, from copy 1 at an accepting q back
/// to copy 0. The accepting states are (p, q, 0) with p accepting in `a`.
/// Edges carry g_a ∧ g_b (never false). Only states reachable from
/// (a.initial, b.initial, 0) are built. `aps` is the union: a.aps in order,
/// then b.aps not already present. `names` gives provenance `"p,q,c"` (the
/// states' ids in `a` and `b`, and the copy).
Nba intersect(const Nba& a, const Nba& b);

}  // namespace vrpc::automata
