// verify --nba: deliberately wrong automata (an edge removed, an accepting
// state flipped) are caught; right ones from our translator and from HOA
// files agree.
#include "verify/nba_check.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "compiler/automata/translate.h"
#include "compiler/spec/parse.h"
#include "verify/lasso_semantics.h"
#include "verify/word_acceptance.h"

namespace vrpc::verify {
namespace {

ltl::Formula parse(const char* s) { return spec::parse_formula(std::string_view(s)).formula; }

const char* kFormulas[] = {
    "G F a & G F b",          "F(a & X F b)",        "a U b",           "G(a -> F b)",
    "F G a | G F b",          "!b U a",              "G(a -> X(!a U b))", "(a U b) U c",
    "F(water & X F(bag & X F human)) | F(bag & X F(water & X F human))",
};

TEST(VerifyNba, TranslatedAutomataAgree) {
  for (const char* s : kFormulas) {
    ltl::Formula f = parse(s);
    NbaCheckResult r = check_nba(automata::translate(f), f);
    EXPECT_TRUE(r.agree) << s;
    EXPECT_EQ(r.words_checked, 1000u);
  }
}

TEST(VerifyNba, RemovedEdgeIsCaught) {
  std::size_t caught = 0, tried = 0;
  for (const char* s : kFormulas) {
    ltl::Formula f = parse(s);
    automata::Nba good = automata::translate(f);
    for (automata::StateId q = 0; q < good.num_states(); ++q)
      for (std::size_t e = 0; e < good.out[q].size(); ++e) {
        automata::Nba bad = good;
        bad.out[q].erase(bad.out[q].begin() + static_cast<std::ptrdiff_t>(e));
        NbaCheckResult r = check_nba(bad, f);
        ++tried;
        if (r.agree) continue;
        ++caught;
        ASSERT_TRUE(r.word);
        // The reported word really is a disagreement.
        EXPECT_EQ(accepts(bad, *r.word), r.automaton_accepts);
        EXPECT_EQ(holds(f, *r.word), r.formula_holds);
        EXPECT_NE(r.automaton_accepts, r.formula_holds);
      }
  }
  // On these reduced automata every edge is needed, so every removal changes
  // the language and must be caught (59 removals today).
  EXPECT_EQ(caught, tried);
  EXPECT_GE(tried, 50u);
  std::printf("edge removals caught: %zu of %zu\n", caught, tried);
}

TEST(VerifyNba, FlippedAcceptanceIsCaught) {
  std::size_t caught = 0, tried = 0;
  for (const char* s : kFormulas) {
    ltl::Formula f = parse(s);
    automata::Nba good = automata::translate(f);
    for (automata::StateId q = 0; q < good.num_states(); ++q) {
      automata::Nba bad = good;
      bad.accepting[q] = !bad.accepting[q];
      NbaCheckResult r = check_nba(bad, f);
      ++tried;
      caught += !r.agree;
    }
  }
  EXPECT_EQ(caught, tried);  // every flip changes the language here (28 today)
  EXPECT_GE(tried, 20u);
  std::printf("acceptance flips caught: %zu of %zu\n", caught, tried);
}

TEST(VerifyNba, AcceptingTooMuchIsFoundThroughTheProduct) {
  // An automaton for F a checked against a U b: accepts words where b never holds.
  ltl::Formula f = parse("a U b");
  NbaCheckOptions o;
  o.words = 0;  // only the product
  NbaCheckResult r = check_nba(automata::translate(parse("F b")), f, o);
  ASSERT_FALSE(r.agree);
  EXPECT_TRUE(r.automaton_accepts);
  EXPECT_FALSE(r.formula_holds);
  EXPECT_EQ(r.how, "product with the automaton of the negation");
}

}  // namespace
}  // namespace vrpc::verify
