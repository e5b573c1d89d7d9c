// scc_filter on a moved automaton (which may be returned as it is) must give
// exactly what filtering a copy gives, on random TGBAs.
#include <gtest/gtest.h>

#include <random>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/tgba.h"

namespace vrpc::automata {
namespace {

bool same(const Tgba& x, const Tgba& y) {
  if (x.num_states() != y.num_states() || x.initial != y.initial || x.num_sets != y.num_sets ||
      x.names != y.names)
    return false;
  for (StateId s = 0; s < x.num_states(); ++s) {
    if (x.out[s].size() != y.out[s].size()) return false;
    for (std::size_t i = 0; i < x.out[s].size(); ++i) {
      const TgbaEdge &e = x.out[s][i], &f = y.out[s][i];
      if (e.dst != f.dst || e.acc != f.acc || e.guard != f.guard) return false;
    }
  }
  return true;
}

TEST(SccFilter, MovedAutomatonGivesTheSameResult) {
  ensure_bdd_init();
  bdd a = bdd_of_ap(ltl::Formula::ap("a")), b = bdd_of_ap(ltl::Formula::ap("b"));
  const bdd guards[] = {a, !a, b, a & b, bddtrue, a | !b};
  std::mt19937 rng(1218);
  int unchanged = 0;
  for (int round = 0; round < 2000; ++round) {
    Tgba t;
    t.num_sets = rng() % 3;
    const unsigned n = 1 + rng() % 6;
    for (unsigned s = 0; s < n; ++s) {
      t.add_state();
      t.names.push_back("s" + std::to_string(s));
    }
    t.initial = rng() % n;
    for (unsigned e = rng() % (2 * n + 2); e > 0; --e) {
      const Marks acc = t.num_sets == 0 ? 0 : rng() % (Marks{1} << t.num_sets);
      t.add_edge(rng() % n, rng() % n, guards[rng() % 6], acc);
    }
    Tgba expected = scc_filter(t);
    Tgba copy = t;
    Tgba got = scc_filter(std::move(copy));
    ASSERT_TRUE(same(expected, got)) << "round " << round;
    // Filtering a filtered automaton changes nothing (the moved path).
    Tgba again = expected;
    ASSERT_TRUE(same(scc_filter(std::move(again)), expected)) << "round " << round;
    unchanged += same(t, expected);
  }
  EXPECT_GT(unchanged, 20);  // the identity case is exercised
}

}  // namespace
}  // namespace vrpc::automata
