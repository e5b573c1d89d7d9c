// Direct and reverse simulation on hand-built automata.
#include "compiler/automata/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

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

TEST(Degeneralize, EntryLevelFromTheSccsOwnEdges) {
  ensure_bdd_init();
  bdd a = bdd_of_ap(Formula::ap("a")), b = bdd_of_ap(Formula::ap("b"));
  // 0 (transient) enters the SCC {1, 2} at both states; 1 -a-> 2 is in set
  // 0, 2 -b-> 1 in set 1, the self-loops in none. Inside the SCC, 2 is only
  // reached at level 1, so entering it there too needs three copies of the
  // SCC's states (1 at levels 2 and 0, 2 at level 1), not four.
  Tgba t;
  t.num_sets = 2;
  for (int i = 0; i < 3; ++i) t.add_state();
  t.add_edge(0, 1, a, 0);
  t.add_edge(0, 2, b, 0);
  t.add_edge(1, 1, !a, 0);
  t.add_edge(1, 2, a, 1);
  t.add_edge(2, 2, !b, 0);
  t.add_edge(2, 1, b, 2);
  Nba ba = degeneralize(t);
  EXPECT_EQ(ba.num_states(), 4u);
  EXPECT_EQ(std::count(ba.accepting.begin(), ba.accepting.end(), true), 1);
}

TEST(Degeneralize, PerSccOrders) {
  ensure_bdd_init();
  bdd a = bdd_of_ap(Formula::ap("a")), b = bdd_of_ap(Formula::ap("b"));
  bdd c = bdd_of_ap(Formula::ap("c"));
  // Two accepting SCCs, {0} then {1}, waiting for sets 0 and 1 (0 on a, 1
  // on b) and 2 and 3 (3 on c, 2 on !c): the per-SCC orders are at least
  // as small as the given one, and the language is the same on lassos.
  Tgba t;
  t.num_sets = 4;
  t.add_state();
  t.add_state();
  t.add_edge(0, 0, a & !b, 0b1101);
  t.add_edge(0, 0, b & !a, 0b1110);
  t.add_edge(0, 0, (!a) & (!b), 0b1100);
  t.add_edge(0, 1, a & b, 0);
  t.add_edge(1, 1, c, 0b1011);
  t.add_edge(1, 1, !c, 0b0111);
  std::optional<Nba> per_scc = degeneralize_per_scc(t);
  ASSERT_TRUE(per_scc.has_value());
  Nba plain = degeneralize(t);
  EXPECT_LE(per_scc->num_states(), plain.num_states());
  // Same language: each includes the other (checked through the products
  // with complements is costly; compare on the words u·v^ω over a, b, c).
  std::vector<bdd> letters;
  for (int m = 0; m < 8; ++m)
    letters.push_back(((m & 1) ? a : !a) & ((m & 2) ? b : !b) & ((m & 4) ? c : !c));
  auto accepts = [&](const Nba& n, const std::vector<int>& pre, const std::vector<int>& cyc) {
    // States reachable after the prefix, then a fixpoint over cycle
    // iterations looking for a repeated (state, position) through an
    // accepting state: small automata, brute force.
    std::vector<bool> cur(n.num_states(), false);
    cur[n.initial] = true;
    auto step = [&](const std::vector<bool>& from, int l) {
      std::vector<bool> to(n.num_states(), false);
      for (StateId s = 0; s < n.num_states(); ++s)
        if (from[s])
          for (const NbaEdge& e : n.out[s])
            if ((e.guard & letters[l]) != bddfalse) to[e.dst] = true;
      return to;
    };
    for (int l : pre) cur = step(cur, l);
    // Graph over (state, cycle position); accepted iff an accepting node
    // reachable from a start node lies on a cycle.
    const std::size_t ns = n.num_states(), len = cyc.size(), nodes = ns * len;
    std::vector<std::vector<std::size_t>> succ(nodes);
    for (std::size_t i = 0; i < len; ++i)
      for (StateId s = 0; s < ns; ++s)
        for (const NbaEdge& e : n.out[s])
          if ((e.guard & letters[cyc[i]]) != bddfalse)
            succ[i * ns + s].push_back(((i + 1) % len) * ns + e.dst);
    auto reach = [&](std::vector<std::size_t> stack) {
      std::vector<bool> seen(nodes, false);
      while (!stack.empty()) {
        std::size_t x = stack.back();
        stack.pop_back();
        for (std::size_t y : succ[x])
          if (!seen[y]) {
            seen[y] = true;
            stack.push_back(y);
          }
      }
      return seen;
    };
    std::vector<std::size_t> start;
    for (StateId s = 0; s < ns; ++s)
      if (cur[s]) start.push_back(s);
    std::vector<bool> from_start = reach(start);
    for (StateId s : start) from_start[s] = true;
    for (std::size_t x = 0; x < nodes; ++x)
      if (from_start[x] && n.accepting[x % ns] && reach({x})[x]) return true;
    return false;
  };
  for (int pre = 0; pre < 8; ++pre)
    for (int c1 = 0; c1 < 8; ++c1)
      for (int c2 = 0; c2 < 8; ++c2) {
        std::vector<int> p{pre}, cyc{c1, c2};
        EXPECT_EQ(accepts(*per_scc, p, cyc), accepts(plain, p, cyc))
            << pre << " " << c1 << " " << c2;
      }
}

}  // namespace
}  // namespace vrpc::automata
