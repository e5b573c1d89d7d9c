// The translator against the LTL semantics, differentially (as Spot's
// ltlcross does): on random formulas and random lasso words,
// `holds(f, w) == accepts(translate(f), w)`; and translate(f) and
// translate(!f) partition the words (their product is empty, and every word
// is accepted by exactly one of them). All seeds are fixed.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "compiler/automata/emptiness.h"
#include "compiler/automata/hoa.h"
#include "compiler/automata/product.h"
#include "compiler/automata/translate.h"
#include "compiler/ltl/print.h"
#include "compiler/ltl/random_formula.h"
#include "tests/verify/test_util.h"
#include "verify/lasso_semantics.h"
#include "verify/random_word.h"
#include "verify/word_acceptance.h"

namespace vrpc::verify {
namespace {

using ltl::Formula;

/// 2, 3 or 4 propositions, cycling with the formula index.
std::vector<Formula> aps_for(std::size_t i) {
  static const std::vector<Formula> all = {Formula::ap("a"), Formula::ap("b"), Formula::ap("c"),
                                           Formula::ap("d")};
  return {all.begin(), all.begin() + 2 + static_cast<long>(i % 3)};
}

ltl::RandomFormulaOptions formula_options(std::size_t i) {
  ltl::RandomFormulaOptions o;
  o.aps = aps_for(i);
  o.min_size = 1;
  o.max_size = 15;
  // The constants mostly vanish in the builders' rewrites (a & 1 -> a) and
  // leave small formulas; keep them in one formula out of four.
  if (i % 4 != 0) {
    o.set_weight(ltl::Op::kTrue, 0);
    o.set_weight(ltl::Op::kFalse, 0);
  }
  return o;
}

const RandomWordOptions kWords{.min_prefix = 0, .max_prefix = 4, .min_cycle = 1, .max_cycle = 4};

/// Multiplies the number of formulas (VRPC_CROSS_CHECK_SCALE=10 for a longer
/// hunt; default 1).
int scale() {
  const char* e = std::getenv("VRPC_CROSS_CHECK_SCALE");
  int k = e ? std::atoi(e) : 1;
  return k > 0 ? k : 1;
}

/// One disagreement, printed in full.
struct Disagreement {
  Formula f;
  automata::LassoWord w;
  bool semantics, automaton;
  automata::TranslateOptions opts;
  std::string describe() const {
    return "formula " + ltl::to_string(f) + "\n  word " + automata::to_string(w) +
           "\n  holds (LTL semantics) = " + (semantics ? "true" : "false") +
           ", accepts (translated automaton) = " + (automaton ? "true" : "false") + "\n";
  }
};

/// What a run covered, printed so a reader can judge the test's strength.
struct Stats {
  int pairs = 0;               ///< (formula, word) pairs checked
  std::size_t length = 0;      ///< total formula length
  std::size_t states = 0;      ///< total automaton states
  std::size_t max_states = 0;  ///< largest automaton
  int accepted = 0;            ///< pairs where the formula holds
};

/// Runs `formulas` random formulas with `words` words each; returns the
/// disagreements (smallest formulas first) and fills `st`.
std::vector<Disagreement> cross_check(std::uint64_t seed, int formulas, int words,
                                      const automata::TranslateOptions& opts, Stats& st) {
  std::mt19937_64 rng(seed);
  std::vector<Disagreement> bad;
  for (int i = 0; i < formulas; ++i) {
    ltl::RandomFormulaOptions fo = formula_options(static_cast<std::size_t>(i));
    Formula f = ltl::random_formula(rng, fo);
    automata::Nba n = automata::translate(f, opts);
    st.length += f.length();
    st.states += n.num_states();
    st.max_states = std::max(st.max_states, n.num_states());
    for (int k = 0; k < words; ++k) {
      automata::LassoWord w = random_word(rng, fo.aps, kWords);
      bool s = holds(f, w), a = accepts(n, w);
      ++st.pairs;
      st.accepted += s;
      if (s != a) bad.push_back({f, w, s, a, opts});
    }
  }
  std::stable_sort(bad.begin(), bad.end(), [](const Disagreement& x, const Disagreement& y) {
    return x.f.length() < y.f.length();
  });
  return bad;
}

/// A smaller disagreement, for the report: alternately the smallest
/// subformula that still disagrees on the word, and the word with a letter
/// dropped, while that keeps a disagreement. `tr` is the translation under test (default: translate
/// with d.opts).
Disagreement shrink(Disagreement d, std::function<automata::Nba(Formula)> tr = nullptr) {
  if (!tr) tr = [&](Formula f) { return automata::translate(f, d.opts); };
  auto disagrees = [&](Formula f, const automata::LassoWord& w) {
    return holds(f, w) != accepts(tr(f), w);
  };
  for (bool progress = true; progress;) {
    progress = false;
    // The smallest proper subformula that still disagrees on the word.
    std::vector<Formula> subs, todo = d.f.children();
    while (!todo.empty()) {
      Formula g = todo.back();
      todo.pop_back();
      if (std::find(subs.begin(), subs.end(), g) != subs.end()) continue;
      subs.push_back(g);
      for (Formula c : g.children()) todo.push_back(c);
    }
    std::stable_sort(subs.begin(), subs.end(),
                     [](Formula x, Formula y) { return x.length() < y.length(); });
    for (Formula g : subs)
      if (disagrees(g, d.w)) {
        d.f = g;
        progress = true;
        break;
      }
    // One letter fewer (the cycle keeps one).
    for (std::vector<automata::Letter>* part : {&d.w.prefix, &d.w.cycle})
      for (std::size_t i = 0; i < part->size() && !progress; ++i) {
        if (part == &d.w.cycle && part->size() == 1) break;
        automata::LassoWord w = d.w;
        auto& p = part == &d.w.prefix ? w.prefix : w.cycle;
        p.erase(p.begin() + static_cast<long>(i));
        if (disagrees(d.f, w)) d.w = w, progress = true;
      }
  }
  d.semantics = holds(d.f, d.w);
  d.automaton = accepts(tr(d.f), d.w);
  return d;
}

std::string report(const std::vector<Disagreement>& bad) {
  std::string out = std::to_string(bad.size()) + " disagreement(s); the smallest:\n";
  for (std::size_t i = 0; i < bad.size() && i < 10; ++i) {
    out += bad[i].describe();
    if (i < 3) out += "  shrunk to: " + shrink(bad[i]).describe();
  }
  return out;
}

void print_stats(const char* what, const Stats& st, std::chrono::steady_clock::time_point t0) {
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int formulas = st.pairs / 5;
  std::printf(
      "[cross-check] %s: %d (formula, word) pairs, mean formula length %.1f, mean states %.1f "
      "(max %zu), %.0f%% of pairs satisfied, %.2f s\n",
      what, st.pairs, static_cast<double>(st.length) / formulas,
      static_cast<double>(st.states) / formulas, st.max_states, 100.0 * st.accepted / st.pairs, s);
}

TEST(CrossCheck, TranslateAgreesWithSemantics) {
  auto t0 = std::chrono::steady_clock::now();
  Stats st;
  std::vector<Disagreement> bad = cross_check(20261212, 2500 * scale(), 5, {}, st);
  EXPECT_GE(st.pairs, 10000);
  EXPECT_TRUE(bad.empty()) << report(bad);
  print_stats("default options", st, t0);
}

TEST(CrossCheck, TranslateWithoutSimplifyOrReduceAgreesWithSemantics) {
  auto t0 = std::chrono::steady_clock::now();
  Stats st;
  std::vector<Disagreement> bad = cross_check(
      777, 600 * scale(), 5, automata::TranslateOptions{.simplify = false, .reduce = false}, st);
  EXPECT_GE(st.pairs, 3000);
  EXPECT_TRUE(bad.empty()) << report(bad);
  print_stats("simplify=false reduce=false", st, t0);
}

// Larger formulas (size 10 to 25), fewer of them.
TEST(CrossCheck, LargerFormulasAgreeWithSemantics) {
  auto t0 = std::chrono::steady_clock::now();
  std::mt19937_64 rng(31337);
  Stats st;
  std::vector<Disagreement> bad;
  for (int i = 0; i < 500 * scale(); ++i) {
    ltl::RandomFormulaOptions fo = formula_options(static_cast<std::size_t>(i));
    fo.min_size = 10;
    fo.max_size = 25;
    Formula f = ltl::random_formula(rng, fo);
    automata::Nba n = automata::translate(f);
    st.length += f.length();
    st.states += n.num_states();
    st.max_states = std::max(st.max_states, n.num_states());
    for (int k = 0; k < 5; ++k) {
      automata::LassoWord w = random_word(rng, fo.aps, kWords);
      bool s = holds(f, w), a = accepts(n, w);
      ++st.pairs;
      st.accepted += s;
      if (s != a) bad.push_back({f, w, s, a, {}});
    }
  }
  EXPECT_TRUE(bad.empty()) << report(bad);
  print_stats("sizes 10-25", st, t0);
}

// Disagreements seen while the translator was being written (found by the
// translator's own randomized test on top of verify::holds / accepts; since
// fixed), kept as regression cases.
TEST(CrossCheck, EarlierDisagreements) {
  const Formula a = Formula::ap("a"), b = Formula::ap("b"), c = Formula::ap("c");
  using F = Formula;
  struct Case {
    Formula f;
    const char* w;
    bool expected;
  };
  const std::vector<Case> cases = {
      {F::X(F::G(F::F(F::R(F::Not(a), F::F(c))))), "a b | a -", false},
      {F::R(a, F::X(F::M(F::F(c), F::F(b)))), "- | a", false},
      {F::F(F::R(F::M(b, c), F::X(F::F(F::Not(a))))), "| ac a", false},
      {F::X(F::U(a, F::U(F::X(F::F(c)), F::Or(F::Not(b), F::Implies(a, c))))), "abc ab | b", true},
      {F::G(F::M(F::W(F::F(b), F::G(b)), F::Equiv(c, F::F(c)))), "c c | a", false},
      {F::U(F::Implies(c, F::F(a)), F::X(F::U(F::F(c), F::U(a, F::U(c, a))))), "- c - | a", true},
  };
  for (const Case& k : cases) {
    automata::LassoWord w = testing::word(k.w);
    EXPECT_EQ(holds(k.f, w), k.expected) << ltl::to_string(k.f) << " on " << automata::to_string(w);
    for (bool on : {true, false}) {
      automata::Nba n = automata::translate(k.f, {.simplify = on, .reduce = on});
      EXPECT_EQ(accepts(n, w), k.expected)
          << ltl::to_string(k.f) << " on " << automata::to_string(w) << " simplify/reduce=" << on;
    }
  }
}

// The check has teeth: translating `f` with every U made weak (W) must be
// caught on some pairs.
TEST(CrossCheck, AWrongTranslationIsCaught) {
  std::function<Formula(Formula)> weaken = [&](Formula g) -> Formula {
    if (g.kind() == ltl::Op::kAp || g.is_constant()) return g;
    std::vector<Formula> ch;
    for (Formula x : g.children()) ch.push_back(weaken(x));
    ltl::Op op = g.kind() == ltl::Op::kU ? ltl::Op::kW : g.kind();
    return Formula::make(op, ch);
  };
  auto wrong_translate = [&](Formula f) { return automata::translate(weaken(f)); };
  std::mt19937_64 rng(5);
  std::vector<Disagreement> caught;
  for (int i = 0; i < 300; ++i) {
    ltl::RandomFormulaOptions fo = formula_options(static_cast<std::size_t>(i));
    Formula f = ltl::random_formula(rng, fo);
    automata::Nba wrong = wrong_translate(f);
    for (int k = 0; k < 5; ++k) {
      automata::LassoWord w = random_word(rng, fo.aps, kWords);
      bool s = holds(f, w), a = accepts(wrong, w);
      if (s != a) caught.push_back({f, w, s, a, {}});
    }
  }
  EXPECT_GT(caught.size(), 5U);  // 13 with this seed
  // The shrinker keeps a disagreement and ends at an Until (the only
  // operator the wrong translation gets wrong).
  for (const Disagreement& d : caught) {
    Disagreement s = shrink(d, wrong_translate);
    EXPECT_NE(s.semantics, s.automaton);
    EXPECT_LE(s.f.length(), d.f.length());
    EXPECT_LE(s.w.prefix.size() + s.w.cycle.size(), d.w.prefix.size() + d.w.cycle.size());
    EXPECT_EQ(s.f.kind(), ltl::Op::kU) << s.describe();
  }
}

// Emptiness witnesses of translated automata satisfy the formula; an empty
// translation means no sampled word satisfies it; the HOA text of the
// translation reads back to an automaton with the same verdicts.
TEST(CrossCheck, WitnessesSatisfyTheFormulaAndHoaRoundTrips) {
  std::mt19937_64 rng(2718);
  int witnesses = 0, empties = 0;
  for (int i = 0; i < 400 * scale(); ++i) {
    ltl::RandomFormulaOptions fo = formula_options(static_cast<std::size_t>(i));
    Formula f = ltl::random_formula(rng, fo);
    automata::Nba n = automata::translate(f);
    auto run = automata::find_accepting_run(n);
    if (run) {
      ++witnesses;
      EXPECT_TRUE(holds(f, run->word))
          << "witness " << automata::to_string(run->word) << " of " << ltl::to_string(f);
      EXPECT_TRUE(accepts(n, run->word));
    } else {
      ++empties;
    }
    automata::HoaParse back = automata::parse_hoa(
        std::make_shared<SourceFile>("<hoa>", automata::to_hoa(n, ltl::to_string(f))));
    ASSERT_TRUE(back.nba) << render_to_string(back.diags);
    for (int k = 0; k < 5; ++k) {
      automata::LassoWord w = random_word(rng, fo.aps, kWords);
      bool s = holds(f, w);
      if (!run) {
        EXPECT_FALSE(s) << ltl::to_string(f) << " translated to an empty automaton, but "
                        << automata::to_string(w) << " satisfies it";
      }
      EXPECT_EQ(accepts(*back.nba, w), s) << "HOA round trip of " << ltl::to_string(f);
    }
  }
  EXPECT_GT(witnesses, 100);
  EXPECT_GT(empties, 5);
}

TEST(CrossCheck, FormulaAndNegationPartitionTheWords) {
  auto t0 = std::chrono::steady_clock::now();
  std::mt19937_64 rng(4242);
  int nonempty_products = 0, overlap_or_gap = 0, words = 0;
  std::string failures;
  for (int i = 0; i < 300 * scale(); ++i) {
    ltl::RandomFormulaOptions fo = formula_options(static_cast<std::size_t>(i));
    fo.max_size = 12;
    Formula f = ltl::random_formula(rng, fo);
    automata::Nba pos = automata::translate(f), neg = automata::translate(Formula::Not(f));
    auto run = automata::find_accepting_run(automata::intersect(pos, neg));
    if (run) {
      ++nonempty_products;
      if (nonempty_products <= 10)
        failures += "L(" + ltl::to_string(f) + ") and L(!(...)) share the word " +
                    automata::to_string(run->word) + "\n";
    }
    for (int k = 0; k < 10; ++k) {
      automata::LassoWord w = random_word(rng, fo.aps, kWords);
      ++words;
      bool p = accepts(pos, w), q = accepts(neg, w);
      if (p == q && ++overlap_or_gap <= 10)
        failures += "formula " + ltl::to_string(f) + ": word " + automata::to_string(w) +
                    (p ? " accepted by both translate(f) and translate(!f)\n"
                       : " accepted by neither translate(f) nor translate(!f)\n");
    }
  }
  EXPECT_EQ(nonempty_products, 0) << failures;
  EXPECT_EQ(overlap_or_gap, 0) << failures;
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[cross-check] %d formulas f/!f, %d words, %.2f s\n", 300 * scale(), words, s);
}

}  // namespace
}  // namespace vrpc::verify
