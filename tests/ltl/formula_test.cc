#include "compiler/ltl/formula.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <thread>
#include <vector>

#include "compiler/ltl/print.h"
#include "compiler/ltl/random_formula.h"

namespace vrpc::ltl {
namespace {

using F = Formula;

TEST(Formula, InterningMakesEqualFormulasIdentical) {
  F a = F::ap("a"), b = F::ap("b");
  EXPECT_EQ(F::U(a, b), F::U(F::ap("a"), F::ap("b")));
  EXPECT_NE(F::U(a, b), F::U(b, a));
  EXPECT_EQ(F::And(a, b), F::And(b, a));  // commutative: children sorted
  EXPECT_EQ(F::And({a, F::And(b, a)}), F::And(a, b));  // flattened, deduplicated
}

TEST(Formula, TrivialIdentitiesInBuilders) {
  F a = F::ap("a"), b = F::ap("b");
  EXPECT_EQ(F::Not(F::Not(a)), a);
  EXPECT_EQ(F::F(F::F(a)), F::F(a));
  EXPECT_EQ(F::G(F::G(a)), F::G(a));
  EXPECT_EQ(F::X(F::tt()), F::tt());
  EXPECT_EQ(F::And(a, F::Not(a)), F::ff());
  EXPECT_EQ(F::Or(a, F::Not(a)), F::tt());
  EXPECT_EQ(F::And(a, F::tt()), a);
  EXPECT_EQ(F::Or(a, F::tt()), F::tt());
  EXPECT_EQ(F::U(F::tt(), a), F::F(a));
  EXPECT_EQ(F::R(F::ff(), a), F::G(a));
  EXPECT_EQ(F::W(a, F::ff()), F::G(a));
  EXPECT_EQ(F::M(a, F::tt()), F::F(a));
  EXPECT_EQ(F::U(a, a), a);
  EXPECT_EQ(F::Implies(a, F::ff()), F::Not(a));
  EXPECT_EQ(F::Equiv(a, F::ff()), F::Not(a));
  EXPECT_EQ(F::Xor(a, b), F::Xor(b, a));
  EXPECT_EQ(F::Xor(a, a), F::ff());
}

TEST(Formula, ObjectPropositionsPerClassAndBinding) {
  F A = F::ap("A"), B = F::ap("B"), C = F::ap("C");
  F d1 = F::object("doctor", F::Or(B, C));
  F d2 = F::object("doctor", F::Or(C, B));
  F d3 = F::object("doctor", A);
  EXPECT_EQ(d1, d2);  // same (class, binding) pair: one proposition
  EXPECT_NE(d1, d3);
  EXPECT_EQ(F::object("doctor", F::tt()), F::ap("doctor"));
  EXPECT_TRUE(d1.prop().is_bound_object());
  EXPECT_EQ(d1.prop().object_class, "doctor");
  EXPECT_EQ(d1.ap_name(), "doctor^{B | C}");
  EXPECT_THROW(F::object("doctor", F::F(A)), std::invalid_argument);
}

TEST(Formula, SyntacticClasses) {
  F a = F::ap("a"), b = F::ap("b");
  EXPECT_TRUE(F::F(a).is_eventual());
  EXPECT_TRUE(F::G(F::F(a)).is_eventual());
  EXPECT_TRUE(F::G(F::F(a)).is_universal());
  EXPECT_FALSE(a.is_eventual());
  EXPECT_TRUE(F::G(a).is_syntactic_safety());
  EXPECT_FALSE(F::G(a).is_syntactic_guarantee());
  EXPECT_TRUE(F::U(a, b).is_syntactic_guarantee());
  EXPECT_TRUE(F::And(F::G(a), F::F(b)).is_syntactic_obligation());
  EXPECT_FALSE(F::G(F::F(a)).is_syntactic_obligation());
  EXPECT_TRUE(F::And(a, F::Not(b)).is_boolean());
  EXPECT_TRUE(F::U(a, F::Not(b)).is_nnf());
  EXPECT_FALSE(F::Not(F::X(a)).is_nnf());
  EXPECT_EQ(F::U(a, F::Not(b)).length(), 4u);
}

TEST(Formula, AtomicPropositionsInFirstOccurrenceOrder) {
  F a = F::ap("a"), b = F::ap("b"), c = F::ap("c");
  std::vector<F> aps = atomic_propositions(F::U(c, F::Implies(a, F::X(c))));
  ASSERT_EQ(aps.size(), 2u);
  EXPECT_EQ(aps[0], c);
  EXPECT_EQ(aps[1], a);
  F m = map_aps(F::U(a, b), [&](F p) { return p == a ? c : F(); });
  EXPECT_EQ(m, F::U(c, b));
}

// The print tests use propositions no other test creates, so the order of
// &/| children (creation ids) is the same whether a test runs alone (as
// ctest runs them) or after the others.
TEST(Print, SpotSyntaxWithMinimalParentheses) {
  F a = F::ap("pa"), b = F::ap("pb"), c = F::ap("pc");
  EXPECT_EQ(to_string(F::G(F::F(a))), "GFpa");
  EXPECT_EQ(to_string(F::Equiv(a, F::Implies(b, c))), "pa <-> (pb -> pc)");
  EXPECT_EQ(to_string(F::Or(a, F::Xor(b, c))), "pa | (pb xor pc)");
  EXPECT_EQ(to_string(F::U(a, F::U(b, c))), "pa U (pb U pc)");
  EXPECT_EQ(to_string(F::And(F::Or(a, b), c)), "pc & (pa | pb)");  // children by id
  F gfb = F::G(F::F(b));
  EXPECT_EQ(to_string(F::And({F::G(F::F(a)), gfb, c})), "pc & GFpa & GFpb");
  EXPECT_EQ(to_string(F::G(F::Implies(a, F::F(b)))), "G(pa -> Fpb)");
  EXPECT_EQ(to_string(F::Not(F::U(a, b))), "!(pa U pb)");
  EXPECT_EQ(to_string(F::tt()), "1");
  EXPECT_EQ(to_string(F::F(F::ap("Abc"))), "F Abc");
  EXPECT_EQ(to_string(F::F(F::ap("Fa"))), "F\"Fa\"");
  EXPECT_EQ(to_string(F::ap("U")), "\"U\"");
  EXPECT_EQ(to_string(F::G(F::F(F::object("doctor", F::Or(F::ap("B"), F::ap("C")))))),
            "GFdoctor^{B | C}");
}

TEST(Print, UnicodeAndLatex) {
  F a = F::ap("ua"), b = F::ap("ub");
  F gfa = F::G(F::F(a));
  F u = F::U(a, F::Not(b));
  EXPECT_EQ(to_string(F::And(gfa, u), Syntax::kUnicode), "□◇ua ∧ (ua 𝒰 ¬ub)");
  EXPECT_EQ(to_string(gfa, Syntax::kLatex), "\\square \\lozenge \\mathit{ua}");
}

TEST(Print, BareNames) {
  EXPECT_TRUE(is_bare_ap_name("room_a"));
  EXPECT_TRUE(is_bare_ap_name("A"));
  EXPECT_TRUE(is_bare_ap_name("FA"));  // F followed by an uppercase letter stays a name
  EXPECT_FALSE(is_bare_ap_name("Fa"));
  EXPECT_FALSE(is_bare_ap_name("GF"));
  EXPECT_FALSE(is_bare_ap_name("xor"));
  EXPECT_FALSE(is_bare_ap_name("a b"));
  EXPECT_FALSE(is_bare_ap_name("1a"));
}

TEST(Formula, PrintingDoesNotDependOnWhatWasPrintedBefore) {
  // The printer caches the text of subformulas (per thread): printing in
  // opposite orders, and each formula in a fresh thread, gives the same text.
  RandomFormulaOptions o;
  o.aps = {F::ap("pc1"), F::ap("pc2"), F::ap("Fpc3"), F::ap("G")};  // quoted names too
  o.min_size = 4;
  o.max_size = 16;
  std::mt19937_64 rng(20261218);
  std::vector<F> fs;
  for (int i = 0; i < 300; ++i) {
    F f = random_formula(rng, o);
    fs.push_back(f);
    if (i % 3 == 0) fs.push_back(F::And(f, fs[fs.size() / 2]));
    if (i % 5 == 0) fs.push_back(F::X(F::Not(F::U(f, fs.front()))));
  }
  std::vector<std::string> forward, backward(fs.size()), fresh(fs.size());
  for (F f : fs) forward.push_back(to_string(f));
  std::thread([&] {
    for (std::size_t i = fs.size(); i-- > 0;) backward[i] = to_string(fs[i]);
  }).join();
  for (std::size_t i = 0; i < fs.size(); i += 7)
    std::thread([&, i] { fresh[i] = to_string(fs[i]); }).join();
  for (std::size_t i = 0; i < fs.size(); ++i) {
    EXPECT_EQ(forward[i], backward[i]) << i;
    if (i % 7 == 0) {
      EXPECT_EQ(forward[i], fresh[i]) << i;
    }
  }
}

}  // namespace
}  // namespace vrpc::ltl
