// Tests of the LTL -> Büchi translation: exact sizes on small formulas, and
// a differential check against the LTL semantics on random lasso words.
#include "compiler/automata/translate.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "compiler/automata/degeneralize.h"
#include "compiler/automata/ltl_to_tgba.h"
#include "compiler/automata/tgba.h"
#include "compiler/automata/wdba.h"
#include "compiler/ltl/print.h"
#include "compiler/ltl/simplify.h"
#include "verify/lasso_semantics.h"
#include "verify/word_acceptance.h"

namespace vrpc::automata {
namespace {

using ltl::Formula;
Formula a() {
  return Formula::ap("a");
}
Formula b() {
  return Formula::ap("b");
}
Formula c() {
  return Formula::ap("c");
}

struct SizeCase {
  const char* name;
  Formula f;
  std::size_t states;
};

TEST(Translate, ExactStateCounts) {
  const std::vector<SizeCase> cases = {
      {"1", Formula::tt(), 1},
      {"0", Formula::ff(), 1},
      {"a", a(), 2},
      {"G F a", Formula::G(Formula::F(a())), 2},
      {"F a", Formula::F(a()), 2},
      {"a U b", Formula::U(a(), b()), 2},
      {"G a", Formula::G(a()), 1},
      {"F G a", Formula::F(Formula::G(a())), 2},
      {"G F a & G F b", Formula::And(Formula::G(Formula::F(a())), Formula::G(Formula::F(b()))), 3},
      {"F(a & F b)", Formula::F(Formula::And(a(), Formula::F(b()))), 3},
      {"a R b", Formula::R(a(), b()), 2},
      {"G(a -> F b)", Formula::G(Formula::Implies(a(), Formula::F(b()))), 2},
      {"F a & F b", Formula::And(Formula::F(a()), Formula::F(b())), 4},
      {"X a", Formula::X(a()), 3},
      // Reverse simulation merges (p0 | XX!p3) R p1 with X!p3 (same
      // predecessors); both loop or leave their SCC on the same letters.
      {"(a <-> X a) -> ((X X c -> a) R b)",
       Formula::Implies(Formula::Equiv(a(), Formula::X(a())),
                        Formula::R(Formula::Implies(Formula::X(Formula::X(c())), a()), b())),
       6},
      // X X F a | F G b = X X F(a | G b).
      {"F X X F a | F G b",
       Formula::Or(Formula::F(Formula::X(Formula::X(Formula::F(a())))),
                   Formula::F(Formula::G(b()))),
       5},

  };
  for (const auto& k : cases) {
    Nba n = translate(k.f);
    EXPECT_EQ(n.num_states(), k.states) << k.name;
  }
}

TEST(Translate, GeneralizedAutomatonSizes) {
  // One TGBA state with one set per G F conjunct.
  Tgba t = scc_filter(ltl_to_tgba(
      ltl::simplify(Formula::And(Formula::G(Formula::F(a())), Formula::G(Formula::F(b()))))));
  EXPECT_EQ(t.num_states(), 1u);
  EXPECT_EQ(t.num_sets, 2u);
  EXPECT_EQ(scc_filter(ltl_to_tgba(Formula::G(Formula::F(a())))).num_states(), 1u);
}

TEST(Translate, EmptyLanguageHasNoEdges) {
  Nba n = translate(Formula::And(Formula::G(a()), Formula::F(Formula::Not(a()))));
  EXPECT_EQ(n.num_states(), 1u);
  EXPECT_EQ(n.num_edges(), 0u);
}

TEST(Translate, ApsInFirstOccurrenceOrder) {
  Formula f = Formula::U(b(), Formula::And(c(), Formula::Or(a(), Formula::Not(a()))));
  Nba n = translate(f);
  EXPECT_EQ(n.aps, ltl::atomic_propositions(f));
}

/// A random formula over a, b, c in the manner of randltl (fixed seed).
Formula random_formula(std::mt19937_64& rng, int size) {
  const Formula leaves[] = {a(), b(), c(), a(), b(), c(), Formula::tt(), Formula::ff()};
  if (size <= 1) return leaves[rng() % 8];
  int op = static_cast<int>(rng() % (size == 2 ? 4 : 13));
  if (op < 4) {
    Formula x = random_formula(rng, size - 1);
    switch (op) {
      case 0:
        return Formula::Not(x);
      case 1:
        return Formula::X(x);
      case 2:
        return Formula::F(x);
      default:
        return Formula::G(x);
    }
  }
  int left = 1 + static_cast<int>(rng() % static_cast<unsigned>(size - 2));
  Formula l = random_formula(rng, left), r = random_formula(rng, size - 1 - left);
  switch (op) {
    case 4:
      return Formula::And(l, r);
    case 5:
      return Formula::Or(l, r);
    case 6:
      return Formula::Xor(l, r);
    case 7:
      return Formula::Implies(l, r);
    case 8:
      return Formula::Equiv(l, r);
    case 9:
      return Formula::U(l, r);
    case 10:
      return Formula::R(l, r);
    case 11:
      return Formula::W(l, r);
    default:
      return Formula::M(l, r);
  }
}

LassoWord random_word(std::mt19937_64& rng) {
  LassoWord w;
  w.aps = {a(), b(), c()};
  std::size_t pre = rng() % 4, cyc = 1 + rng() % 4;
  for (std::size_t i = 0; i < pre; ++i) w.prefix.push_back(rng() % 8);
  for (std::size_t i = 0; i < cyc; ++i) w.cycle.push_back(rng() % 8);
  return w;
}

void check_pipeline(const TranslateOptions& opts, int formulas, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int failures = 0;
  for (int i = 0; i < formulas && failures < 5; ++i) {
    Formula f = random_formula(rng, 2 + static_cast<int>(rng() % 14));
    Nba n = translate(f, opts);
    for (int k = 0; k < 12; ++k) {
      LassoWord w = random_word(rng);
      bool want = verify::holds(f, w);
      if (verify::accepts(n, w) != want) {
        ++failures;
        ADD_FAILURE() << ltl::to_string(f) << " on " << to_string(w) << ": expected "
                      << (want ? "accepted" : "rejected");
        break;
      }
    }
  }
}

TEST(Translate, AgreesWithSemanticsOnRandomWords) {
  check_pipeline({}, 3000, 42);
}

TEST(Translate, AgreesWithSemanticsWithoutReductions) {
  check_pipeline({.simplify = false, .reduce = false}, 1500, 7);
}

TEST(Translate, AgreesWithSemanticsWithoutSimplification) {
  check_pipeline({.simplify = false, .reduce = true}, 1500, 11);
}

TEST(Translate, ProductWithNegationIsEmpty) {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 1000; ++i) {
    Formula f = random_formula(rng, 2 + static_cast<int>(rng() % 12));
    ASSERT_TRUE(intersection_empty(translate(f), translate(Formula::Not(f)))) << ltl::to_string(f);
  }
}

TEST(Translate, SimplifiedFormulaAgreesWithSemantics) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 3000; ++i) {
    Formula f = random_formula(rng, 2 + static_cast<int>(rng() % 14));
    Formula g = ltl::simplify(f);
    for (int k = 0; k < 8; ++k) {
      LassoWord w = random_word(rng);
      ASSERT_EQ(verify::holds(f, w), verify::holds(g, w))
          << ltl::to_string(f) << " simplified to " << ltl::to_string(g) << " on " << to_string(w);
    }
  }
}

}  // namespace
}  // namespace vrpc::automata

namespace vrpc::automata {
namespace {

/// (a U (b & e)) | !(a U b) for eventual e, and its dual (a R (b | u)) &
/// !(a R b) for universal u, are rewritten by the simplifier into a weak
/// until (ltl/simplify.cc, pair_up): checked on random operands and words,
/// formula and automaton.
TEST(Translate, UntilImplicationRewriteAgreesWithSemantics) {
  std::mt19937_64 rng(2026);
  int rewritten = 0;
  for (int i = 0; i < 1500; ++i) {
    Formula x = random_formula(rng, 1 + static_cast<int>(rng() % 4));
    Formula y = random_formula(rng, 1 + static_cast<int>(rng() % 4));
    Formula z = random_formula(rng, 1 + static_cast<int>(rng() % 3));
    const bool dual = i % 2 == 1;
    Formula f = dual ? Formula::And(Formula::R(x, Formula::Or(y, Formula::G(Formula::F(z)))),
                                    Formula::Not(Formula::R(x, y)))
                     : Formula::Or(Formula::U(x, Formula::And(y, Formula::F(z))),
                                   Formula::Not(Formula::U(x, y)));
    Formula g = ltl::simplify(f);
    if (g.kind() == ltl::Op::kW || g.kind() == ltl::Op::kM) ++rewritten;
    Nba n = translate(f);
    for (int k = 0; k < 10; ++k) {
      LassoWord w = random_word(rng);
      const bool want = verify::holds(f, w);
      ASSERT_EQ(verify::holds(g, w), want)
          << ltl::to_string(f) << " simplified to " << ltl::to_string(g) << " on " << to_string(w);
      ASSERT_EQ(verify::accepts(n, w), want) << ltl::to_string(f) << " on " << to_string(w);
    }
  }
  EXPECT_GT(rewritten, 100);  // the rule did fire
}

}  // namespace
}  // namespace vrpc::automata
