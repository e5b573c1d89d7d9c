// The transition-based generalized Büchi automaton (TGBA), the internal
// automaton of the LTL translation (as Spot's `twa_graph` with generalized
// Büchi acceptance). Guards are BDDs over the propositions of bdd_dict.h.
#pragma once

#include <bdd.h>

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/automata/nba.h"
#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// A set of acceptance sets, one bit per set (at most 64 sets).
using Marks = std::uint64_t;

/// One edge of a Tgba; at most one per (destination, marks) pair.
struct TgbaEdge {
  StateId dst = 0;  ///< destination state
  bdd guard;        ///< letters taking the edge; never bddfalse
  Marks acc = 0;    ///< acceptance sets the edge belongs to
};

/// A TGBA: a run is accepting when, for each of the `num_sets` acceptance
/// sets, it takes infinitely many edges of that set. `num_sets == 0` means
/// every infinite run is accepting.
struct Tgba {
  std::vector<ltl::Formula> aps;           ///< propositions, in first-occurrence order
  unsigned num_sets = 0;                   ///< number of acceptance sets (<= 64)
  StateId initial = 0;                     ///< the single initial state
  std::vector<std::vector<TgbaEdge>> out;  ///< outgoing edges per state
  std::vector<std::string> names;          ///< optional per-state labels

  std::size_t num_states() const { return out.size(); }
  /// All acceptance sets.
  Marks all_sets() const { return num_sets >= 64 ? ~Marks{0} : (Marks{1} << num_sets) - 1; }
  /// Adds a state and returns its id.
  StateId add_state();
  /// Adds `guard` to the edge (src, dst, acc), creating it if needed.
  void add_edge(StateId src, StateId dst, const bdd& guard, Marks acc);
};

/// Views a state-based Büchi automaton as a TGBA with one acceptance set:
/// the edges leaving an accepting state are in the set.
Tgba tgba_of_nba(const Nba& a);

/// Converts a TGBA with at most one set whose edges out of each state all
/// agree on that set (as produced by tgba_of_nba or by degeneralize) back to
/// an Nba; a state is accepting when its outgoing edges are in the set (and
/// every state is when num_sets == 0).
Nba nba_of_state_based_tgba(const Tgba& a);

/// Keeps only the states reachable from the initial state that can reach an
/// accepting cycle, and clears the marks of edges that lie on no cycle of an
/// accepting strongly connected component (Spot's `scc_filter`). The result
/// has at least the initial state (with no edge when the language is empty).
Tgba scc_filter(const Tgba& a);
/// The same, reusing `a` when nothing is to be removed or cleared (the
/// usual case in the reductions' repeated filtering).
Tgba scc_filter(Tgba&& a);

/// Strongly connected components of the states reachable from the initial
/// state (iterative Tarjan): `scc_of[s]` is the component of s (or -1 if
/// unreachable); components are numbered in reverse topological order
/// (a component's successors have smaller numbers).
struct SccInfo {
  std::vector<int> scc_of;      ///< per state, -1 when unreachable
  std::vector<Marks> marks;     ///< per component, union of its internal edges' marks
  std::vector<bool> has_cycle;  ///< per component, whether it has an internal edge
  int count = 0;                ///< number of components
};
/// Computes the SCCs of `a` (see SccInfo).
SccInfo compute_sccs(const Tgba& a);

}  // namespace vrpc::automata
