#include "verify/word_acceptance.h"

#include <gtest/gtest.h>

#include "compiler/automata/bdd_dict.h"
#include "tests/verify/test_util.h"

namespace vrpc::verify {
namespace {

using automata::Nba;
using testing::word;

const ltl::Formula a = ltl::Formula::ap("a"), b = ltl::Formula::ap("b");

/// G F a: state 1 (accepting) is entered on a.
Nba gf_a() {
  automata::ensure_bdd_init();
  Nba n;
  n.aps = {a};
  n.add_state(false);
  n.add_state(true);
  bdd x = automata::bdd_of_ap(a);
  for (automata::StateId q = 0; q < 2; ++q) n.add_edge(q, 1, x), n.add_edge(q, 0, !x);
  return n;
}

/// a U b, with b only needed once: 0 -a&!b-> 0, 0 -b-> 1 (accepting), 1 -true-> 1.
Nba a_until_b() {
  automata::ensure_bdd_init();
  Nba n;
  n.aps = {a, b};
  n.add_state(false);
  n.add_state(true);
  bdd x = automata::bdd_of_ap(a), y = automata::bdd_of_ap(b);
  n.add_edge(0, 0, x & !y);
  n.add_edge(0, 1, y);
  n.add_edge(1, 1, bddtrue);
  return n;
}

TEST(WordAcceptance, GuardEvaluation) {
  automata::ensure_bdd_init();
  bdd g = automata::bdd_of_ap(a) & !automata::bdd_of_ap(b);
  EXPECT_TRUE(eval_guard(g, {a, b}, 0b01));
  EXPECT_FALSE(eval_guard(g, {a, b}, 0b11));
  EXPECT_TRUE(eval_guard(g, {b, a}, 0b10));
  EXPECT_TRUE(eval_guard(g, {a}, 0b1));   // b absent: false
  EXPECT_FALSE(eval_guard(g, {b}, 0b1));  // a absent: false
  EXPECT_TRUE(eval_guard(bddtrue, {}, 0));
  EXPECT_FALSE(eval_guard(bddfalse, {a}, 1));
}

TEST(WordAcceptance, InfinitelyOften) {
  Nba n = gf_a();
  EXPECT_TRUE(accepts(n, word("| a")));
  EXPECT_TRUE(accepts(n, word("- - | - - a")));
  EXPECT_FALSE(accepts(n, word("a a a | -")));
  EXPECT_FALSE(accepts(n, word("| b")));
}

TEST(WordAcceptance, Until) {
  Nba n = a_until_b();
  EXPECT_TRUE(accepts(n, word("a a b | -")));
  EXPECT_TRUE(accepts(n, word("| b")));
  EXPECT_FALSE(accepts(n, word("| a")));
  EXPECT_FALSE(accepts(n, word("a - b | b")));
  EXPECT_TRUE(accepts(n, word("| a ab")));
}

TEST(WordAcceptance, PropositionsMatchedByIdentity) {
  Nba n = a_until_b();
  automata::LassoWord w;
  w.aps = {ltl::Formula::ap("zz"), b, a};  // another order, an extra proposition
  w.prefix = {0b100 | 0b001};              // a, zz
  w.cycle = {0b010};                       // b
  EXPECT_TRUE(accepts(n, w));
  w.aps = {a};  // b absent: never true
  w.prefix = {1};
  w.cycle = {1};
  EXPECT_FALSE(accepts(n, w));
}

TEST(WordAcceptance, AcceptingStateOnlyInThePrefixPartDoesNotCount) {
  automata::ensure_bdd_init();
  Nba n;
  n.aps = {a};
  n.add_state(true);  // accepting, left forever after the first letter
  n.add_state(false);
  n.add_edge(0, 1, bddtrue);
  n.add_edge(1, 1, bddtrue);
  EXPECT_FALSE(accepts(n, word("a a | a")));
  Nba empty;
  EXPECT_FALSE(accepts(empty, word("| a")));
}

}  // namespace
}  // namespace vrpc::verify
