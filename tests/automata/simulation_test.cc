// Direct and reverse simulation on hand-built automata.
#include "compiler/automata/simulation.h"

#include <gtest/gtest.h>

#include "compiler/automata/bdd_dict.h"

namespace vrpc::automata {
namespace {

using ltl::Formula;

/// s0 -a-> s1, s0 -a-> s2, s1 -b-> s3, s2 -!b-> s3, s3 loops (set 0):
/// s1 and s2 have the same predecessors on the same letters but different
/// futures, so only reverse simulation merges them.
Tgba diamond(bool s2_accepting) {
  ensure_bdd_init();
  bdd a = bdd_of_ap(Formula::ap("a")), b = bdd_of_ap(Formula::ap("b"));
  Tgba t;
  t.num_sets = 1;
  for (int i = 0; i < 4; ++i) t.add_state();
  t.initial = 0;
  t.add_edge(0, 1, a, 0);
  t.add_edge(0, 2, a, 0);
  t.add_edge(1, 3, b, 0);
  t.add_edge(2, 3, !b, s2_accepting ? 1 : 0);
  t.add_edge(3, 3, bddtrue, 1);
  return t;
}

TEST(ReverseSimulation, MergesStatesWithSamePredecessors) {
  Tgba t = diamond(false);
  EXPECT_EQ(direct_simulation(t).num_states(), 4u);
  Tgba r = reverse_simulation(t);
  ASSERT_EQ(r.num_states(), 3u);
  // The merged state keeps both futures.
  StateId m = r.out[r.initial][0].dst;
  bdd g = bddfalse;
  for (const TgbaEdge& e : r.out[m]) g |= e.guard;
  EXPECT_TRUE(g == bddtrue);
}

TEST(ReverseSimulation, StateBasedKeepsAcceptanceApart) {
  Tgba t = diamond(true);
  // As a TGBA, the edge marks out of s2 do not matter for co-simulation.
  EXPECT_EQ(reverse_simulation(t).num_states(), 3u);
  // State-based, s2 is accepting and s1 is not: they stay apart.
  EXPECT_EQ(reverse_simulation(t, true).num_states(), 4u);
}

TEST(ReverseSimulation, InitialStateStaysAlone) {
  ensure_bdd_init();
  Tgba t;
  t.num_sets = 0;
  t.add_state();
  t.add_state();
  t.initial = 0;
  t.add_edge(0, 1, bddtrue, 0);
  t.add_edge(1, 0, bddtrue, 0);
  // Both states have the same predecessors' letters, but only 0 is initial.
  EXPECT_EQ(reverse_simulation(t).num_states(), 2u);
}

}  // namespace
}  // namespace vrpc::automata

#include "compiler/automata/degeneralize.h"

namespace vrpc::automata {
namespace {

TEST(Degeneralize, ImpliedSetIsSkipped) {
  ensure_bdd_init();
  bdd a = bdd_of_ap(Formula::ap("a")), b = bdd_of_ap(Formula::ap("b"));
  // One state: a in {0, 1}, b & !a in {0}, !a & !b in none. Set 1 implies
  // set 0, so only set 1 needs a level: G F a in 2 states instead of 3.
  Tgba t;
  t.num_sets = 2;
  t.add_state();
  t.add_edge(0, 0, a, 3);
  t.add_edge(0, 0, b & !a, 1);
  t.add_edge(0, 0, (!a) & (!b), 0);
  Nba ba = degeneralize(t);
  EXPECT_EQ(ba.num_states(), 2u);
}

}  // namespace
}  // namespace vrpc::automata
