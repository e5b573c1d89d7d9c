#include "compiler/ltl/random_formula.h"

#include <gtest/gtest.h>

#include <set>

#include "compiler/ltl/print.h"

namespace vrpc::ltl {
namespace {

std::vector<Formula> aps() {
  return {Formula::ap("p"), Formula::ap("q"), Formula::ap("r")};
}

TEST(RandomFormula, DeterministicPerSeed) {
  RandomFormulaOptions o;
  o.aps = aps();
  std::mt19937_64 r1(42), r2(42), r3(43);
  std::vector<Formula> x, y, z;
  for (int i = 0; i < 200; ++i) {
    x.push_back(random_formula(r1, o));
    y.push_back(random_formula(r2, o));
    z.push_back(random_formula(r3, o));
  }
  EXPECT_EQ(x, y);
  EXPECT_NE(x, z);
}

TEST(RandomFormula, SizesAndPropositions) {
  RandomFormulaOptions o;
  o.aps = aps();
  o.min_size = 1;
  o.max_size = 10;
  std::mt19937_64 rng(1);
  std::set<Op> ops;
  for (int i = 0; i < 3000; ++i) {
    Formula f = random_formula(rng, o);
    EXPECT_LE(f.length(), 10U) << to_string(f);
    for (Formula p : atomic_propositions(f))
      EXPECT_TRUE(p == o.aps[0] || p == o.aps[1] || p == o.aps[2]);
    std::vector<Formula> todo{f};
    while (!todo.empty()) {
      Formula g = todo.back();
      todo.pop_back();
      ops.insert(g.kind());
      for (Formula c : g.children()) todo.push_back(c);
    }
  }
  // Every operator shows up (the builders may rewrite some, not all of them).
  for (Op op : {Op::kAp, Op::kNot, Op::kX, Op::kF, Op::kG, Op::kAnd, Op::kOr, Op::kXor,
                Op::kImplies, Op::kEquiv, Op::kU, Op::kR, Op::kW, Op::kM})
    EXPECT_TRUE(ops.count(op)) << op_name(op);
}

TEST(RandomFormula, SizeOneIsALeafAndWeightsDisableOperators) {
  RandomFormulaOptions o;
  o.aps = aps();
  o.min_size = o.max_size = 1;
  o.set_weight(Op::kTrue, 0);
  o.set_weight(Op::kFalse, 0);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(random_formula(rng, o).kind(), Op::kAp);

  RandomFormulaOptions u;
  u.aps = aps();
  u.min_size = 5;
  u.max_size = 12;
  for (Op op : {Op::kU, Op::kR, Op::kW, Op::kM, Op::kX, Op::kF, Op::kG}) u.set_weight(op, 0);
  for (int i = 0; i < 300; ++i) EXPECT_TRUE(random_formula(rng, u).is_boolean());
}

TEST(RandomFormula, BadOptionsThrow) {
  RandomFormulaOptions o;
  std::mt19937_64 rng(1);
  EXPECT_THROW(random_formula(rng, o), std::invalid_argument);  // no APs
  o.aps = aps();
  o.min_size = 4;
  o.max_size = 3;
  EXPECT_THROW(random_formula(rng, o), std::invalid_argument);
  o.min_size = 1;
  for (Op op : {Op::kAp, Op::kTrue, Op::kFalse}) o.set_weight(op, 0);
  EXPECT_THROW(random_formula(rng, o), std::invalid_argument);
}

TEST(RandomFormula, UniformIndexStaysInRange) {
  std::mt19937_64 rng(9);
  std::vector<int> count(5, 0);
  for (int i = 0; i < 5000; ++i) {
    std::size_t k = uniform_index(rng, 2, 6);
    ASSERT_GE(k, 2U);
    ASSERT_LE(k, 6U);
    ++count[k - 2];
  }
  for (int c : count) EXPECT_GT(c, 800);
  EXPECT_EQ(uniform_index(rng, 3, 3), 3U);
}

}  // namespace
}  // namespace vrpc::ltl
