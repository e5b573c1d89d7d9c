// Degeneralization of a TGBA into a state-based Büchi automaton with
// SCC-aware levels: Babiak, Badie, Duret-Lutz, Křetínský, Strejček,
// "Compositional approach to suspension and other improvements to LTL
// translation", SPIN 2013, and Spot's `degeneralize()`.
#pragma once

#include <optional>
#include <vector>

#include "compiler/automata/nba.h"
#include "compiler/automata/tgba.h"

namespace vrpc::automata {

/// Returns a state-based Büchi automaton equivalent to `a`, whose marks must
/// be confined to accepting SCCs (as after scc_filter). States are pairs
/// (state of a, level in 0..num_sets); level num_sets is accepting. Within an
/// accepting SCC the level advances over every consecutive set an edge
/// carries ("skip levels"); entering an SCC (or starting) at a state uses the
/// highest level an edge of its SCC gives it, found by a first run (a level
/// cache knowing the levels in advance), else the level the state already
/// has ("level cache"), else the accepting level; states of
/// non-accepting SCCs get one copy. Within an SCC, a set implied by another
/// one (every edge of the SCC in the other is in it) is first put on all the
/// SCC's edges, so the levels skip it.
/// `order` lists the acceptance sets in the order the levels wait for them
/// (empty: 0, 1, ..., num_sets-1); the order changes the size of the result.
Nba degeneralize(const Tgba& a, const std::vector<unsigned>& order = {});

/// As degeneralize, but each accepting SCC gets its own order of the sets
/// its edges can lack: of all their permutations (at most 4 sets), the one
/// giving that SCC the fewest states (the levels of an SCC only depend on
/// its own order). nullopt when no SCC has two such sets, when one has more
/// than 4, or when that would take more than `max_runs` degeneralizations.
std::optional<Nba> degeneralize_per_scc(const Tgba& a, std::size_t max_runs = 24);

}  // namespace vrpc::automata
