// The product accepts exactly the words both factors accept.
#include <gtest/gtest.h>

#include <random>

#include "compiler/automata/product.h"
#include "compiler/automata/text.h"
#include "tests/verify/random_nba.h"
#include "verify/random_word.h"
#include "verify/word_acceptance.h"

namespace vrpc::verify {
namespace {

TEST(ProductCross, IntersectionOnRandomAutomataAndWords) {
  std::mt19937_64 rng(11);
  const ltl::Formula a = ltl::Formula::ap("a"), b = ltl::Formula::ap("b"),
                     c = ltl::Formula::ap("c");
  int both = 0;
  for (int iter = 0; iter < 300; ++iter) {
    automata::Nba x = testing::random_nba(rng, {a, b}, 4, 50, 40);
    automata::Nba y = testing::random_nba(rng, {c, b}, 4, 50, 40);
    automata::Nba p = automata::intersect(x, y);
    ASSERT_EQ(p.aps, (std::vector<ltl::Formula>{a, b, c}));
    for (int k = 0; k < 20; ++k) {
      automata::LassoWord w = random_word(rng, {a, b, c});
      bool ex = accepts(x, w) && accepts(y, w);
      both += ex;
      ASSERT_EQ(accepts(p, w), ex) << "A:\n"
                                   << automata::to_text(x) << "B:\n"
                                   << automata::to_text(y) << "word " << automata::to_string(w);
    }
  }
  EXPECT_GT(both, 100);
}

}  // namespace
}  // namespace vrpc::verify
