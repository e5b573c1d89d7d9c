#include "verify/lasso_semantics.h"

#include <gtest/gtest.h>

#include <random>

#include "compiler/ltl/print.h"
#include "compiler/ltl/random_formula.h"
#include "tests/verify/test_util.h"
#include "verify/random_word.h"

namespace vrpc::verify {
namespace {

using ltl::Formula;
using testing::word;

const Formula a = Formula::ap("a"), b = Formula::ap("b"), c = Formula::ap("c");
Formula Not(Formula f) {
  return Formula::Not(f);
}
Formula X(Formula f) {
  return Formula::X(f);
}
Formula F(Formula f) {
  return Formula::F(f);
}
Formula G(Formula f) {
  return Formula::G(f);
}
Formula And(Formula f, Formula g) {
  return Formula::And(f, g);
}
Formula Or(Formula f, Formula g) {
  return Formula::Or(f, g);
}
Formula U(Formula f, Formula g) {
  return Formula::U(f, g);
}
Formula R(Formula f, Formula g) {
  return Formula::R(f, g);
}
Formula W(Formula f, Formula g) {
  return Formula::W(f, g);
}
Formula M(Formula f, Formula g) {
  return Formula::M(f, g);
}

struct Case {
  Formula f;
  const char* w;
  bool expected;
};

TEST(LassoSemantics, HandMadeCases) {
  const std::vector<Case> cases = {
      {a, "a | -", true},
      {a, "- | a", false},
      {Not(a), "- | a", true},
      {Formula::tt(), "- | -", true},
      {Formula::ff(), "a | a", false},
      {X(a), "- a | -", true},
      {X(a), "| a -", false},  // successor of 0 is the second cycle letter
      {X(a), "| - a", true},
      {X(X(a)), "| - a", false},  // wraps to the first cycle letter
      {X(X(a)), "| a -", true},
      {X(X(X(a))), "- | a -", true},  // position 3 is position 1
      {X(X(X(a))), "- | - a", false},
      {G(F(a)), "a a | -", false},  // a only in the prefix
      {G(F(a)), "| - a", true},
      {G(F(a)), "| - - - a -", true},
      {F(G(a)), "- | a", true},
      {F(G(a)), "- | a -", false},
      {U(a, b), "a b | -", true},      // b only in the prefix, reached in time
      {G(U(a, b)), "a b | a", false},  // from the cycle on, b never comes
      {X(X(U(a, b))), "b b | a", false},
      {U(a, b), "| a", false},  // a forever but b never: U fails ...
      {W(a, b), "| a", true},   // ... and W holds
      {U(a, b), "| b", true},
      {W(a, b), "a - | b", false},  // a fails before b
      {W(a, b), "a a | b", true},
      {R(a, b), "| b", true},   // b forever: R holds ...
      {M(a, b), "| b", false},  // ... M needs a to come
      {M(a, b), "b ab | -", true},
      {R(a, b), "b ab | -", true},
      {R(a, b), "b - | ab", false},  // b fails before a released it
      {M(a, b), "b | b ab", true},   // a & b in the cycle
      {Formula::Xor(a, b), "| a", true},
      {Formula::Xor(a, b), "| ab", false},
      {Formula::Implies(a, X(b)), "a - | b", false},
      {Formula::Implies(a, X(b)), "- | -", true},
      {G(Formula::Equiv(a, X(b))), "| a b", true},
      {G(Formula::Equiv(a, X(b))), "| ab", true},
      {G(Formula::Equiv(a, X(b))), "| a", false},
      {G(a), "a a | a -", false},
      {F(a), "a | -", true},
      {G(Formula::Implies(a, F(b))), "| a - b", true},
      {G(Formula::Implies(a, F(b))), "b | a -", false},
      {And(G(F(a)), G(F(b))), "| a b", true},
      {And(G(F(a)), G(F(b))), "b | a", false},
      {U(U(a, b), c), "a b a | c", false},  // position 2 satisfies neither
      {U(U(a, b), c), "a b b | c", true},
      {F(And(a, X(Not(a)))), "| a", false},
      {F(And(a, X(Not(a)))), "| a -", true},
      {G(W(a, b)), "| a", true},
      {G(U(a, b)), "| a", false},
      {F(c), "a b | ab", false},  // c never true in these words
      {G(Not(c)), "a | b", true},
      {M(b, a), "a | a", false},
      {R(b, a), "a | a", true},
      {U(a, X(b)), "a a - b | -", true},   // X b holds at position 2
      {U(a, X(b)), "a - - b | -", false},  // a fails at 1, before X b holds
  };
  int i = 0;
  for (const Case& k : cases) {
    automata::LassoWord w = word(k.w);
    EXPECT_EQ(holds(k.f, w), k.expected)
        << "case " << i << ": " << ltl::to_string(k.f) << " on " << automata::to_string(w);
    ++i;
  }
  EXPECT_GE(cases.size(), 30U);
}

TEST(LassoSemantics, HoldsAtGivesEveryPosition) {
  automata::LassoWord w = word("a - | b a");
  // F a: true at 0 (a), at 1 (a at 3), at 2 and 3 (cycle contains a).
  EXPECT_EQ(holds_at(F(a), w), (std::vector<bool>{true, true, true, true}));
  // a U b: 0: a then 1 is neither -> false; 1 false; 2 b; 3 a then b.
  EXPECT_EQ(holds_at(U(a, b), w), (std::vector<bool>{false, false, true, true}));
  // X a: successor of 3 is 2.
  EXPECT_EQ(holds_at(X(a), w), (std::vector<bool>{false, false, true, false}));
  automata::LassoWord only_prefix_a = word("a | -");
  EXPECT_EQ(holds_at(F(a), only_prefix_a), (std::vector<bool>{true, false}));
}

TEST(LassoSemantics, WordPropositionOrderDoesNotMatter) {
  automata::LassoWord w;
  w.aps = {b, a};  // bit 0 is b
  w.prefix = {0b10};
  w.cycle = {0b01};
  EXPECT_TRUE(holds(a, w));
  EXPECT_FALSE(holds(b, w));
  EXPECT_TRUE(holds(X(G(And(b, Not(a)))), w));
}

TEST(LassoSemantics, EmptyCycleThrows) {
  automata::LassoWord w;
  w.aps = {a};
  w.prefix = {1};
  EXPECT_THROW(holds(a, w), std::invalid_argument);
}

// The fixpoint equations and the dualities between the operators, at every
// position of random words: a check of the evaluator by itself.
TEST(LassoSemantics, IdentitiesOnRandomFormulasAndWords) {
  std::mt19937_64 rng(20261212);
  ltl::RandomFormulaOptions fo;
  fo.aps = {a, b, c};
  fo.max_size = 6;
  RandomWordOptions wo;
  wo.max_prefix = 3;
  wo.max_cycle = 4;
  for (int iter = 0; iter < 1500; ++iter) {
    Formula f = ltl::random_formula(rng, fo), g = ltl::random_formula(rng, fo);
    automata::LassoWord w = random_word(rng, fo.aps, wo);
    auto same = [&](Formula l, Formula r) {
      EXPECT_EQ(holds_at(l, w), holds_at(r, w))
          << ltl::to_string(l) << " vs " << ltl::to_string(r) << " on " << automata::to_string(w);
    };
    same(U(f, g), Or(g, And(f, X(U(f, g)))));
    same(R(f, g), And(g, Or(f, X(R(f, g)))));
    same(W(f, g), Or(U(f, g), G(f)));
    same(M(f, g), And(R(f, g), F(f)));
    same(R(f, g), Not(U(Not(f), Not(g))));
    same(M(f, g), Not(W(Not(f), Not(g))));
    same(U(f, g), And(W(f, g), F(g)));
    same(G(f), Not(F(Not(f))));
    same(F(f), U(Formula::tt(), f));
    same(X(Not(f)), Not(X(f)));
    same(Formula::Xor(f, g), Not(Formula::Equiv(f, g)));
    same(Formula::Implies(f, g), Or(Not(f), g));
  }
}

}  // namespace
}  // namespace vrpc::verify
