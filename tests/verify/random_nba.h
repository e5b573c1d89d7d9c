// Random small Büchi automata for the differential tests (test-only).
#pragma once

#include <random>
#include <vector>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/nba.h"
#include "compiler/ltl/random_formula.h"

namespace vrpc::verify::testing {

/// A random automaton over `aps` (at most 4) with 1..max_states states: each
/// (src, dst) pair gets an edge with probability edge_percent/100, its guard
/// a random non-false function given by its truth table; each state is
/// accepting with probability acc_percent/100.
inline automata::Nba random_nba(std::mt19937_64& rng, const std::vector<ltl::Formula>& aps,
                                std::size_t max_states = 6, unsigned edge_percent = 35,
                                unsigned acc_percent = 30) {
  automata::ensure_bdd_init();
  automata::Nba n;
  n.aps = aps;
  std::size_t ns = ltl::uniform_index(rng, 1, max_states);
  for (std::size_t i = 0; i < ns; ++i) n.add_state(ltl::uniform_index(rng, 0, 99) < acc_percent);
  n.initial = static_cast<automata::StateId>(ltl::uniform_index(rng, 0, ns - 1));
  const std::size_t letters = std::size_t{1} << aps.size();
  for (automata::StateId p = 0; p < ns; ++p)
    for (automata::StateId q = 0; q < ns; ++q) {
      if (ltl::uniform_index(rng, 0, 99) >= edge_percent) continue;
      bdd g = bddfalse;
      while (g == bddfalse)
        for (std::size_t l = 0; l < letters; ++l) {
          if (rng() & 1U) continue;
          bdd cube = bddtrue;
          for (std::size_t k = 0; k < aps.size(); ++k) {
            bdd v = automata::bdd_of_ap(aps[k]);
            cube &= ((l >> k) & 1U) ? v : !v;
          }
          g |= cube;
        }
      n.add_edge(p, q, g);
    }
  return n;
}

}  // namespace vrpc::verify::testing
