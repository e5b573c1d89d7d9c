#include "compiler/automata/product.h"

#include <gtest/gtest.h>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/emptiness.h"

namespace vrpc::automata {
namespace {

const ltl::Formula a = ltl::Formula::ap("a"), b = ltl::Formula::ap("b");

/// G F p: state 1 (accepting) is entered on p.
Nba gf(ltl::Formula p) {
  ensure_bdd_init();
  Nba n;
  n.aps = {p};
  n.add_state(false);
  n.add_state(true);
  bdd x = bdd_of_ap(p);
  for (StateId q = 0; q < 2; ++q) n.add_edge(q, 1, x), n.add_edge(q, 0, !x);
  return n;
}

/// F G !p: 0 -t-> 0, 0 -!p-> 1 (accepting) -!p-> 1.
Nba fg_not(ltl::Formula p) {
  ensure_bdd_init();
  Nba n;
  n.aps = {p};
  n.add_state(false);
  n.add_state(true);
  bdd x = bdd_of_ap(p);
  n.add_edge(0, 0, bddtrue);
  n.add_edge(0, 1, !x);
  n.add_edge(1, 1, !x);
  return n;
}

TEST(Product, GfaAndFgNotAIsEmpty) {
  EXPECT_TRUE(is_empty(intersect(gf(a), fg_not(a))));
}

TEST(Product, GfaAndGfbNeedsBoth) {
  Nba p = intersect(gf(a), gf(b));
  EXPECT_EQ(p.aps, (std::vector<ltl::Formula>{a, b}));
  auto run = find_accepting_run(p);
  ASSERT_TRUE(run);
  // The cycle must see a and b.
  Letter seen = 0;
  for (Letter l : run->word.cycle) seen |= l;
  EXPECT_EQ(seen, 0b11U);
  // Provenance names.
  ASSERT_EQ(p.names.size(), p.num_states());
  EXPECT_EQ(p.names[p.initial], "0,0,0");
  EXPECT_FALSE(is_empty(intersect(gf(a), fg_not(b))));
}

TEST(Product, OnlyReachableStatesAndNoFalseEdges) {
  Nba p = intersect(gf(a), fg_not(a));
  for (const auto& es : p.out)
    for (const NbaEdge& e : es) EXPECT_FALSE(e.guard == bddfalse);
  EXPECT_LE(p.num_states(), 8U);
  EXPECT_TRUE(is_empty(intersect(Nba{}, gf(a))));
}

}  // namespace
}  // namespace vrpc::automata
