// A readable plain-text dump of automata (for `--dump` and test failures).
#pragma once

#include <string>

#include "compiler/automata/nba.h"

namespace vrpc::automata {

/// A summary of `nba`: a header line (states, edges, accepting states,
/// initial state), the propositions, then per state its number, name (if
/// any), `(accepting)` when it is, and its outgoing edges `-> dst : guard`
/// with guards in Spot syntax. Deterministic.
///
///     Nba: 2 states, 3 edges, 1 accepting, initial 0
///     APs: a b
///     State 0 "G F a":
///       -> 0 : !a
///       -> 1 : a
///     State 1 (accepting):
///       -> 0 : 1
std::string to_text(const Nba& nba);

}  // namespace vrpc::automata
