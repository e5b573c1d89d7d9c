// automata::satisfiable_over: a task's automaton on the letters a map
// produces, read from the start's letter.
#include "compiler/automata/map_language.h"

#include <gtest/gtest.h>

#include "compiler/automata/translate.h"
#include "verify/lasso_semantics.h"

namespace vrpc::automata {
namespace {

using ltl::Formula;

struct Fx {
  Formula A = Formula::ap("A"), B = Formula::ap("B"), D = Formula::ap("D");
  std::vector<Formula> props{A, B, D};
  // Three rooms that never overlap, and a corridor outside them.
  std::vector<Letter> letters{0, 1, 2, 4};
};

TEST(MapLanguage, StartInAForbiddenRegionIsRefused) {
  Fx f;
  Formula task = Formula::And({Formula::G(Formula::Not(f.D)), Formula::G(Formula::F(f.A)),
                               Formula::G(Formula::F(f.B))});
  Nba nba = translate(task);
  MapSatisfiability from_d = satisfiable_over(nba, f.props, f.letters, 4);
  EXPECT_EQ(from_d.verdict, MapVerdict::kStartRefused);
  EXPECT_FALSE(from_d.example);
  EXPECT_NE(why_not(from_d, f.props, 4).find("the start's label {D} is refused"), std::string::npos);
  // From the corridor outside D the same task holds, and the example is made
  // of the map's letters (never A & B), beginning with the start's letter.
  MapSatisfiability from_out = satisfiable_over(nba, f.props, f.letters, 0);
  ASSERT_EQ(from_out.verdict, MapVerdict::kSatisfiable);
  ASSERT_TRUE(from_out.example);
  const LassoWord& w = from_out.example->word;
  ASSERT_FALSE(w.prefix.empty());
  EXPECT_EQ(w.prefix[0], 0u);
  for (std::size_t i = 0; i < w.prefix.size() + w.cycle.size(); ++i)
    EXPECT_NE(std::find(f.letters.begin(), f.letters.end(), w.at(i)), f.letters.end()) << i;
  EXPECT_TRUE(verify::holds(task, w));
  EXPECT_EQ(why_not(from_out, f.props, 0), "");
}

TEST(MapLanguage, LettersThatNeverOccurTogether) {
  Fx f;
  Nba nba = translate(Formula::G(Formula::F(Formula::And(f.A, f.B))));
  MapSatisfiability s = satisfiable_over(nba, f.props, f.letters, 0);
  EXPECT_EQ(s.verdict, MapVerdict::kNoWord);
  // With a letter where A and B overlap it holds.
  EXPECT_EQ(satisfiable_over(nba, f.props, {0, 1, 2, 3}, 0).verdict, MapVerdict::kSatisfiable);
}

TEST(MapLanguage, StartLetterLeadingToADeadEnd) {
  Fx f;
  // Starting in A requires A & B again and again, which this map never
  // produces; starting elsewhere requires nothing.
  Formula task = Formula::Implies(f.A, Formula::G(Formula::F(Formula::And(f.A, f.B))));
  Nba nba = translate(task);
  EXPECT_EQ(satisfiable_over(nba, f.props, f.letters, 1).verdict, MapVerdict::kStartDeadEnd);
  EXPECT_EQ(satisfiable_over(nba, f.props, f.letters, 0).verdict, MapVerdict::kSatisfiable);
}

}  // namespace
}  // namespace vrpc::automata
