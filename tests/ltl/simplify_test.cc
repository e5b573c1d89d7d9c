// Tests of the LTL simplifier: negation normal form, syntactic implication
// and the rewrite rules (each checked on its canonical example). Semantic
// soundness on random formulas is checked against the lasso-word semantics
// in tests/automata/translate_test.cc.
#include "compiler/ltl/simplify.h"

#include <gtest/gtest.h>

#include "compiler/ltl/print.h"

namespace vrpc::ltl {
namespace {

using F = Formula;
F a() {
  return F::ap("a");
}
F b() {
  return F::ap("b");
}
F c() {
  return F::ap("c");
}

std::string s(F f) {
  return to_string(simplify(f));
}

TEST(Nnf, PushesNegations) {
  EXPECT_EQ(nnf(F::Not(F::U(a(), b()))), F::R(F::Not(a()), F::Not(b())));
  EXPECT_EQ(nnf(F::Not(F::W(a(), b()))), F::M(F::Not(a()), F::Not(b())));
  EXPECT_EQ(nnf(F::Not(F::X(F::F(a())))), F::X(F::G(F::Not(a()))));
  EXPECT_EQ(nnf(F::Implies(a(), b())), F::Or(F::Not(a()), b()));
  EXPECT_TRUE(nnf(F::Equiv(F::F(a()), b())).is_nnf());
  EXPECT_TRUE(nnf(F::Not(F::Xor(F::G(a()), F::U(b(), c())))).is_nnf());
  EXPECT_EQ(negate_nnf(F::G(a())), F::F(F::Not(a())));
}

TEST(SyntacticImplies, Examples) {
  EXPECT_TRUE(syntactic_implies(b(), F::U(a(), b())));
  EXPECT_TRUE(syntactic_implies(F::G(a()), F::F(a())));
  EXPECT_TRUE(syntactic_implies(F::G(a()), F::W(a(), b())));
  EXPECT_TRUE(syntactic_implies(F::And(a(), b()), F::R(a(), b())));
  EXPECT_TRUE(syntactic_implies(F::F(F::And(a(), F::F(b()))), F::F(b())));
  EXPECT_TRUE(syntactic_implies(F::U(a(), b()), F::F(b())));
  EXPECT_FALSE(syntactic_implies(F::F(a()), F::G(a())));
  EXPECT_FALSE(syntactic_implies(a(), b()));
  EXPECT_FALSE(syntactic_implies(F::U(a(), b()), b()));
}

TEST(Simplify, EventualityAndUniversality) {
  EXPECT_EQ(s(F::U(a(), F::F(b()))), "Fb");    // a U e = e
  EXPECT_EQ(s(F::R(a(), F::G(b()))), "Gb");    // a R u = u
  EXPECT_EQ(s(F::F(F::G(F::F(a())))), "GFa");  // F G F a = G F a
  EXPECT_EQ(s(F::G(F::F(F::G(a())))), "FGa");  // G F G a = F G a
  EXPECT_EQ(s(F::X(F::G(F::F(a())))), "GFa");  // X s = s
  EXPECT_EQ(s(F::F(F::U(a(), b()))), "Fb");    // F(a U b) = F b
  EXPECT_EQ(s(F::G(F::R(a(), b()))), "Gb");    // G(a R b) = G b
}

TEST(Simplify, UntilAndReleaseWithImpliedOperand) {
  // a U b = F b when F b implies a; a R b = G b when a implies G b.
  EXPECT_EQ(s(F::U(F::F(a()), a())), "Fa");
  EXPECT_EQ(s(F::R(F::G(a()), a())), "Ga");
  EXPECT_EQ(s(F::Not(F::R(F::G(a()), a()))), "F!a");
  // Not when the implication fails.
  EXPECT_EQ(s(F::U(F::F(b()), a())), "Fb U a");
}

TEST(Simplify, UntilImplyingUntilWithEventuality) {
  // (a U (b & F c)) | !(a U b) = (a & !b) W ((!a & !b) | (b & F c)), and
  // the dual (a R (b | G c)) & !(a R b).
  F fc = F::F(c()), gc = F::G(c());
  F f = F::Or(F::U(a(), F::And(b(), fc)), F::Not(F::U(a(), b())));
  F want = F::W(F::And(a(), F::Not(b())), F::Or(F::And(F::Not(a()), F::Not(b())), F::And(b(), fc)));
  EXPECT_EQ(simplify(f), simplify(want));
  EXPECT_EQ(simplify(f).kind(), Op::kW);
  F d = F::And(F::R(a(), F::Or(b(), gc)), F::Not(F::R(a(), b())));
  EXPECT_EQ(simplify(d).kind(), Op::kM);
}

TEST(Simplify, WeakUntilWithEventualAndStrongReleaseWithUniversal) {
  // a W e = e | G a for eventual e; a M u = u & F a for universal u.
  EXPECT_EQ(simplify(F::W(b(), F::F(a()))), F::Or(F::F(a()), F::G(b())));
  EXPECT_EQ(simplify(F::M(F::F(b()), F::G(a()))), F::And(F::G(a()), F::F(b())));
}

TEST(Simplify, Merging) {
  // Children of & and | are ordered by creation id, so compare formulas.
  EXPECT_EQ(simplify(F::Or(F::F(a()), F::F(b()))), F::F(F::Or(a(), b())));
  EXPECT_EQ(simplify(F::And(F::G(a()), F::G(b()))), F::G(F::And(a(), b())));
  EXPECT_EQ(simplify(F::And(F::X(a()), F::X(b()))), F::X(F::And(a(), b())));
  EXPECT_EQ(simplify(F::Or(F::G(F::F(a())), F::G(F::F(b())))), F::G(F::F(F::Or(a(), b()))));
  EXPECT_EQ(s(F::Or(F::U(a(), b()), F::G(a()))), "a W b");
  EXPECT_EQ(s(F::And(F::R(a(), b()), F::F(a()))), "a M b");
}

TEST(Simplify, ImplicationPruning) {
  EXPECT_EQ(s(F::Or(F::U(a(), b()), b())), "a U b");
  EXPECT_EQ(s(F::U(a(), F::U(a(), b()))), "a U b");
  EXPECT_EQ(s(F::And(F::G(a()), F::F(a()))), "Ga");
  EXPECT_EQ(s(F::And(F::G(a()), F::F(F::Not(a())))), "0");
  EXPECT_EQ(s(F::Or(F::F(a()), F::G(F::Not(a())))), "1");
}

TEST(Simplify, RecurrenceSplitting) {
  // G F(a & X F(b & X F c)) = G F a & G F b & G F c.
  F inner = F::X(F::F(F::And(b(), F::X(F::F(c())))));
  F f = F::G(F::F(F::And(a(), inner)));
  F g = simplify(f);
  EXPECT_EQ(g.kind(), Op::kAnd);
  EXPECT_EQ(g.size(), 3u);
  // G(a & X F b) = G a & G F b.
  EXPECT_EQ(s(F::G(F::And(a(), F::X(F::F(b()))))), to_string(F::And(F::G(a()), F::G(F::F(b())))));
}

TEST(Simplify, ResultIsNnfAndIdempotent) {
  F f = F::Equiv(F::U(a(), F::G(b())), F::Not(F::X(F::Implies(c(), F::F(a())))));
  F g = simplify(f);
  EXPECT_TRUE(g.is_nnf());
  EXPECT_EQ(simplify(g), g);
}

}  // namespace
}  // namespace vrpc::ltl

namespace vrpc::ltl {
namespace {

TEST(Simplify, NextPulledOverSuspendableDisjunct) {
  auto s2 = [](F f) { return to_string(simplify(f)); };
  F a = F::ap("a"), b = F::ap("b");
  // X X F a | F G b = X X F(a | G b): the disjunction merges under one F.
  EXPECT_EQ(s2(F::Or(F::X(F::X(F::F(a))), F::F(F::G(b)))), "XXF(a | Gb)");
  // X G a | G F b: the inner disjunction would not merge, so X stays inside.
  EXPECT_EQ(s2(F::Or(F::X(F::G(a)), F::G(F::F(b)))),
            to_string(F::Or(F::X(F::G(a)), F::G(F::F(b)))));
}

}  // namespace
}  // namespace vrpc::ltl
