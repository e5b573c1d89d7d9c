#include "verify/random_word.h"

#include <gtest/gtest.h>

namespace vrpc::verify {
namespace {

const std::vector<ltl::Formula> kAps = {ltl::Formula::ap("a"), ltl::Formula::ap("b"),
                                        ltl::Formula::ap("c")};

TEST(RandomWord, RangesAndLetters) {
  std::mt19937_64 rng(17);
  RandomWordOptions o{.min_prefix = 1, .max_prefix = 3, .min_cycle = 2, .max_cycle = 5};
  automata::Letter seen = 0;
  for (int i = 0; i < 500; ++i) {
    automata::LassoWord w = random_word(rng, kAps, o);
    EXPECT_EQ(w.aps, kAps);
    EXPECT_GE(w.prefix.size(), 1U);
    EXPECT_LE(w.prefix.size(), 3U);
    EXPECT_GE(w.cycle.size(), 2U);
    EXPECT_LE(w.cycle.size(), 5U);
    for (const auto* part : {&w.prefix, &w.cycle})
      for (automata::Letter l : *part) {
        EXPECT_LT(l, 8U);
        seen |= l;
      }
  }
  EXPECT_EQ(seen, 7U);
}

TEST(RandomWord, DeterministicPerSeed) {
  std::mt19937_64 r1(3), r2(3);
  for (int i = 0; i < 50; ++i) {
    automata::LassoWord x = random_word(r1, kAps), y = random_word(r2, kAps);
    EXPECT_EQ(x.prefix, y.prefix);
    EXPECT_EQ(x.cycle, y.cycle);
  }
}

TEST(RandomWord, BadRangesThrow) {
  std::mt19937_64 rng(1);
  EXPECT_THROW(random_word(rng, kAps, {.min_cycle = 0, .max_cycle = 0}), std::invalid_argument);
  EXPECT_THROW(random_word(rng, kAps, {.min_prefix = 3, .max_prefix = 1}), std::invalid_argument);
  std::vector<ltl::Formula> many;
  for (int i = 0; i < 65; ++i) many.push_back(ltl::Formula::ap("p" + std::to_string(i)));
  EXPECT_THROW(random_word(rng, many), std::invalid_argument);
}

TEST(RandomWord, NoPropositionsGivesEmptyLetters) {
  std::mt19937_64 rng(1);
  automata::LassoWord w = random_word(rng, {});
  for (automata::Letter l : w.cycle) EXPECT_EQ(l, 0U);
  EXPECT_FALSE(w.cycle.empty());
}

}  // namespace
}  // namespace vrpc::verify
