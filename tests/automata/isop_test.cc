// Tests of the tableau's irredundant covers: the truth-table recursion must
// give exactly the BDD recursion's cubes (the automata depend on them), and
// both must be irredundant covers of the function.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/ltl_to_tgba.h"

namespace vrpc::automata {
namespace {

bdd cube_bdd(const IsopCube& c) {
  bdd r = bddtrue;
  for (auto [v, pos] : c) r &= pos ? bdd_ithvar(v) : bdd_nithvar(v);
  return r;
}

bdd cover_bdd(const std::vector<IsopCube>& cover, std::size_t skip = SIZE_MAX) {
  bdd r = bddfalse;
  for (std::size_t i = 0; i < cover.size(); ++i)
    if (i != skip) r |= cube_bdd(cover[i]);
  return r;
}

/// A random function of `n` variables from `first` on, positive in those
/// from `positive_from` on: a disjunction of random conjunctions of literals.
bdd random_function(std::mt19937& rng, int first, int n, int positive_from) {
  std::uniform_int_distribution<int> terms(1, 8), lits(1, 5), var(first, first + n - 1),
      coin(0, 1);
  bdd f = bddfalse;
  for (int t = terms(rng); t > 0; --t) {
    bdd c = bddtrue;
    for (int l = lits(rng); l > 0; --l) {
      int v = var(rng);
      c &= (v >= positive_from || coin(rng)) ? bdd_ithvar(v) : bdd_nithvar(v);
    }
    f |= c;
  }
  return f;
}

TEST(IrredundantCover, TruthTablesGiveTheBddCubes) {
  ensure_bdd_init();
  const int first = 40;  // clear of the propositions other tests create
  if (bdd_varnum() < first + 16) bdd_extvarnum(first + 16 - bdd_varnum());
  std::mt19937 rng(20261218);
  int compared = 0;
  for (int round = 0; round < 800; ++round) {
    const int n = 1 + round % 16;  // 15 and 16 variables take the BDD path
    const int positive_from = first + n / 2;
    bdd f = random_function(rng, first, n, positive_from);
    std::vector<IsopCube> tt = irredundant_cover(f, positive_from, true);
    std::vector<IsopCube> bd = irredundant_cover(f, positive_from, false);
    ASSERT_EQ(tt, bd) << "round " << round;
    ASSERT_TRUE(cover_bdd(tt) == f) << "round " << round;
    for (std::size_t i = 0; i < tt.size(); ++i)
      ASSERT_FALSE(cover_bdd(tt, i) == f) << "cube " << i << " redundant, round " << round;
    compared += n <= 14;
  }
  EXPECT_GT(compared, 650);
}

TEST(IrredundantCover, Constants) {
  ensure_bdd_init();
  EXPECT_TRUE(irredundant_cover(bddfalse).empty());
  std::vector<IsopCube> one = irredundant_cover(bddtrue);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(one[0].empty());
}

}  // namespace
}  // namespace vrpc::automata
