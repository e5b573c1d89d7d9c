// Guards over up to 32 propositions (the bound): translation stays
// exact and fast when a task names 32 propositions.
#include <gtest/gtest.h>

#include <random>

#include "compiler/automata/emptiness.h"
#include "compiler/automata/translate.h"
#include "verify/lasso_semantics.h"
#include "verify/random_word.h"
#include "verify/word_acceptance.h"

namespace vrpc::automata {
namespace {

using ltl::Formula;

TEST(ManyPropositions, ThirtyTwoPropositionsTranslateExactly) {
  std::vector<Formula> ps, gf;
  for (int i = 0; i < 32; ++i) ps.push_back(Formula::ap("q" + std::to_string(i)));
  for (Formula p : ps) gf.push_back(Formula::G(Formula::F(p)));
  // A conjunction over all 32 at once; recurrence over 8 with one guard
  // over the other 24 (never all of them together) and an until.
  Formula all = Formula::F(Formula::And(ps));
  std::vector<Formula> parts(gf.begin(), gf.begin() + 8);
  std::vector<Formula> rest(ps.begin() + 8, ps.end());
  parts.push_back(Formula::G(Formula::Not(Formula::And(rest))));
  parts.push_back(Formula::U(ps[30], ps[31]));
  Formula mixed = Formula::And(parts);
  std::mt19937_64 rng(32);
  for (Formula f : {all, mixed}) {
    Nba nba = translate(f);
    EXPECT_EQ(nba.aps.size(), 32u);
    ASSERT_FALSE(is_empty(nba));
    auto run = find_accepting_run(nba);
    ASSERT_TRUE(run);
    EXPECT_TRUE(verify::holds(f, run->word));
    verify::RandomWordOptions wo;
    for (int k = 0; k < 200; ++k) {
      LassoWord w = verify::random_word(rng, ps, wo);
      EXPECT_EQ(verify::holds(f, w), verify::accepts(nba, w));
    }
  }
}

}  // namespace
}  // namespace vrpc::automata
