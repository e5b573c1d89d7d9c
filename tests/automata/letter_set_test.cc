// Explicit letter sets, and the explicit paths of direct simulation and WDBA
// minimization (guards over at most 8 variables; for WDBAs also machine
// words, up to 6) against their BDD paths.
#include "compiler/automata/letter_set.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/simulation.h"
#include "compiler/automata/wdba.h"

namespace vrpc::automata {
namespace {

using ltl::Formula;

bdd ap(const std::string& name) {
  return bdd_of_ap(Formula::ap(name));
}

TEST(LetterSpace, RoundTripsGuards) {
  ensure_bdd_init();
  bdd a = ap("ls_a"), b = ap("ls_b"), c = ap("ls_c");
  const std::vector<bdd> guards = {a & !b, b | c, !a, a ^ c, bddtrue, bddfalse};
  auto space = LetterSpace::of(guards);
  ASSERT_TRUE(space);
  EXPECT_EQ(space->num_letters(), 8u);
  for (const bdd& g : guards) EXPECT_TRUE(space->to_bdd(space->letters(g)) == g);
  EXPECT_TRUE(space->intersects(space->letters(a & !b), space->letters(!b)));
  EXPECT_FALSE(space->intersects(space->letters(a & !b), space->letters(b)));
  EXPECT_TRUE(space->subset(space->letters(a & b & c), space->letters(b | c)));
  EXPECT_FALSE(space->subset(space->letters(b), space->letters(a)));
  EXPECT_TRUE(space->empty(space->letters(bddfalse)));
}

TEST(LetterSpace, RefusesMoreThanEightVariables) {
  ensure_bdd_init();
  bdd cube = bddtrue;
  for (int i = 0; i < 8; ++i) cube &= ap("ls_v" + std::to_string(i));
  auto eight = LetterSpace::of({cube});
  ASSERT_TRUE(eight);
  EXPECT_EQ(eight->num_letters(), 256u);
  EXPECT_TRUE(eight->to_bdd(eight->letters(cube)) == cube);
  EXPECT_FALSE(LetterSpace::of({cube & ap("ls_v8")}));
}

/// A random TGBA over p, q, r (and s, t, u when `props` is 6) with `n`
/// states, one more copying one of them, and two sets.
Tgba random_tgba(std::mt19937& rng, int n, int props = 3) {
  std::vector<bdd> lits;
  for (const char* name : {"ls_p", "ls_q", "ls_r", "ls_s", "ls_t", "ls_u"})
    if (static_cast<int>(lits.size()) < props) lits.push_back(ap(name));
  auto guard = [&] {
    bdd g = bddtrue;
    for (const bdd& l : lits) {
      int pick = static_cast<int>(rng() % 3);
      if (pick == 1) g &= l;
      if (pick == 2) g &= !l;
    }
    return g;
  };
  Tgba t;
  t.num_sets = 2;
  for (int i = 0; i < n; ++i) t.add_state();
  for (int s = 0; s < n; ++s) {
    int k = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < k; ++e)
      t.add_edge(static_cast<StateId>(s), static_cast<StateId>(rng() % n), guard(), rng() % 4);
  }
  // A copy of a state, for the simulations to merge.
  StateId copy = t.add_state();
  t.out[copy] = t.out[rng() % n];
  t.add_edge(0, copy, guard(), rng() % 4);
  return t;
}

/// `t` with one more state, last and unreachable, looping on a guard over
/// nine other variables: the automaton's guards then need the BDD paths.
Tgba with_wide_state(Tgba t) {
  bdd wide = bddtrue;
  for (int i = 0; i < 9; ++i) wide &= ap("ls_w" + std::to_string(i));
  StateId d = t.add_state();
  t.add_edge(d, d, wide, 0);
  return t;
}

/// Whether `slow` is `fast` plus one last state (the wide one).
void expect_same_plus_one(const Tgba& fast, const Tgba& slow, int round) {
  ASSERT_EQ(slow.num_states(), fast.num_states() + 1) << "round " << round;
  EXPECT_EQ(slow.initial, fast.initial);
  for (StateId s = 0; s < fast.num_states(); ++s) {
    ASSERT_EQ(slow.out[s].size(), fast.out[s].size()) << "round " << round;
    for (std::size_t i = 0; i < fast.out[s].size(); ++i) {
      EXPECT_EQ(slow.out[s][i].dst, fast.out[s][i].dst);
      EXPECT_EQ(slow.out[s][i].acc, fast.out[s][i].acc);
      EXPECT_TRUE(slow.out[s][i].guard == fast.out[s][i].guard);
    }
  }
}

TEST(ExplicitPaths, SimulationsMatchBddPath) {
  ensure_bdd_init();
  std::mt19937 rng(7);
  int merged = 0;
  for (int round = 0; round < 200; ++round) {
    Tgba t = random_tgba(rng, 2 + round % 7);
    Tgba wide = with_wide_state(t);
    Tgba fast = direct_simulation(t);
    merged += fast.num_states() < t.num_states();
    expect_same_plus_one(fast, direct_simulation(wide), round);
    expect_same_plus_one(reverse_simulation(t), reverse_simulation(wide), round);
    expect_same_plus_one(reverse_simulation(t, true), reverse_simulation(wide, true), round);
  }
  EXPECT_GT(merged, 20);
}

/// Whether two results of minimize_wdba are the same automaton.
void expect_same_wdba(const std::optional<Nba>& x, const std::optional<Nba>& y, int round) {
  ASSERT_EQ(x.has_value(), y.has_value()) << "round " << round;
  if (!x) return;
  ASSERT_EQ(x->num_states(), y->num_states()) << "round " << round;
  EXPECT_EQ(x->initial, y->initial) << "round " << round;
  EXPECT_EQ(x->accepting, y->accepting) << "round " << round;
  for (StateId s = 0; s < x->num_states(); ++s) {
    ASSERT_EQ(x->out[s].size(), y->out[s].size()) << "round " << round;
    for (std::size_t i = 0; i < x->out[s].size(); ++i) {
      EXPECT_EQ(x->out[s][i].dst, y->out[s][i].dst) << "round " << round;
      EXPECT_TRUE(x->out[s][i].guard == y->out[s][i].guard) << "round " << round;
    }
  }
}

// minimize_wdba has three paths: machine words for automata of at most 64
// states over at most 6 variables (and at most 64 subsets), explicit letter
// sets up to 8 variables, BDDs beyond. The same automaton goes through each:
// as it is (the word path), with 64 more states, unreachable (the explicit
// path), and with a state looping on a guard over nine more variables (the
// BDD path); the answers must be the same automaton, or all none.
TEST(ExplicitPaths, WdbaPathsAgree) {
  ensure_bdd_init();
  std::mt19937 rng(11);
  int compared = 0, six = 0;
  for (int round = 0; round < 500; ++round) {
    const int props = round % 3 == 2 ? 6 : 3;
    // Up to 11 states, then up to 31 (more subsets than the word path takes).
    Tgba t = random_tgba(rng, round < 300 ? 2 + round % 9 : 12 + round % 20, props);
    t.num_sets = 1;
    for (auto& edges : t.out)
      for (TgbaEdge& e : edges) e.acc &= 1;
    Nba b = nba_of_state_based_tgba(t);
    for (StateId s = 0; s < b.num_states(); ++s) b.accepting[s] = rng() % 2 == 0;
    Nba padded = b;
    while (padded.num_states() <= 64) padded.add_state(false);
    Nba wide = nba_of_state_based_tgba(with_wide_state(t));
    for (StateId s = 0; s < b.num_states(); ++s) wide.accepting[s] = b.accepting[s];
    // A bound on the subsets low enough to be reached sometimes.
    const std::size_t max_states = round % 5 == 4 ? 4 : 64;
    auto words = minimize_wdba(b, max_states), letters = minimize_wdba(padded, max_states),
         bdds = minimize_wdba(wide, max_states);
    expect_same_wdba(words, letters, round);
    expect_same_wdba(words, bdds, round);
    // And against a bound: the automaton itself must be beaten.
    const WdbaBound bound{b.num_states(), b.num_edges()};
    expect_same_wdba(minimize_wdba(b, 64, bound), minimize_wdba(padded, 64, bound), round);
    expect_same_wdba(minimize_wdba(b, 64, bound), minimize_wdba(wide, 64, bound), round);
    if (words) {
      ++compared;
      six += props == 6;
    }
  }
  EXPECT_GT(compared, 300);
  EXPECT_GT(six, 100);
}

}  // namespace
}  // namespace vrpc::automata
