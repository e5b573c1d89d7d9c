#include "compiler/automata/emptiness.h"

#include <gtest/gtest.h>

#include "compiler/automata/bdd_dict.h"

namespace vrpc::automata {
namespace {

const ltl::Formula a = ltl::Formula::ap("a"), b = ltl::Formula::ap("b");

TEST(Emptiness, NoStatesIsEmpty) {
  EXPECT_TRUE(is_empty(Nba{}));
}

TEST(Emptiness, AcceptingStateNotOnACycleIsEmpty) {
  ensure_bdd_init();
  Nba n;
  n.aps = {a};
  n.add_state(true);
  n.add_state(false);
  n.add_edge(0, 1, bddtrue);
  n.add_edge(1, 1, bddtrue);
  EXPECT_TRUE(is_empty(n));
}

TEST(Emptiness, UnreachableAcceptingCycleIsEmpty) {
  ensure_bdd_init();
  Nba n;
  n.aps = {a};
  n.add_state(false);
  n.add_state(true);
  n.add_edge(0, 0, bddtrue);
  n.add_edge(1, 1, bddtrue);
  EXPECT_TRUE(is_empty(n));
}

TEST(Emptiness, ShortestPrefixAndCycle) {
  ensure_bdd_init();
  bdd x = bdd_of_ap(a), y = bdd_of_ap(b);
  // 0 -a-> 1 -b-> 2 (acc) -!a-> 3 -t-> 2 ; 0 -!a-> 4 -t-> 5 -t-> 2 ; 2 -a&b-> 1.
  Nba n;
  n.aps = {a, b};
  for (int i = 0; i < 6; ++i) n.add_state(i == 2);
  n.add_edge(0, 1, x);
  n.add_edge(1, 2, y);
  n.add_edge(2, 3, !x);
  n.add_edge(3, 2, bddtrue);
  n.add_edge(0, 4, !x);
  n.add_edge(4, 5, bddtrue);
  n.add_edge(5, 2, bddtrue);
  n.add_edge(2, 1, x & y);
  auto run = find_accepting_run(n);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->prefix, (std::vector<StateId>{0, 1}));
  EXPECT_EQ(run->cycle,
            (std::vector<StateId>{2, 1, 2}));  // 2->1->2 and 2->3->2 tie: lower id first
  EXPECT_EQ(run->word.aps, n.aps);
  EXPECT_EQ(run->word.prefix, (std::vector<Letter>{0b01, 0b10}));  // a&!b (b false), then b
  EXPECT_EQ(run->word.cycle, (std::vector<Letter>{0b11, 0b10}));
  EXPECT_FALSE(is_empty(n));
  EXPECT_EQ(to_string(run->word), "a & !b; !a & b; cycle{a & b; !a & b}");
}

TEST(Emptiness, InitialStateOnTheCycleHasEmptyPrefix) {
  ensure_bdd_init();
  Nba n;
  n.aps = {a};
  n.add_state(true);
  n.add_edge(0, 0, !bdd_of_ap(a));
  auto run = find_accepting_run(n);
  ASSERT_TRUE(run);
  EXPECT_TRUE(run->prefix.empty());
  EXPECT_EQ(run->cycle, (std::vector<StateId>{0, 0}));
  EXPECT_EQ(run->word.cycle, (std::vector<Letter>{0}));
  EXPECT_EQ(to_string(run->word), "cycle{!a}");
}

TEST(Emptiness, GuardOutsideApsThrows) {
  ensure_bdd_init();
  Nba n;
  n.aps = {a};
  n.add_state(true);
  n.add_edge(0, 0, bdd_of_ap(b));
  EXPECT_THROW(find_accepting_run(n), std::invalid_argument);
}

TEST(Word, ToStringWithoutPropositions) {
  LassoWord w;
  w.prefix = {0};
  w.cycle = {0, 0};
  EXPECT_EQ(to_string(w), "1; cycle{1; 1}");
}

}  // namespace
}  // namespace vrpc::automata
