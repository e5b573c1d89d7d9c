// Emptiness witnesses checked by the independent word acceptance, and
// emptiness verdicts against random words, on random automata.
#include <gtest/gtest.h>

#include <random>

#include "compiler/automata/emptiness.h"
#include "compiler/automata/text.h"
#include "tests/verify/random_nba.h"
#include "verify/random_word.h"
#include "verify/word_acceptance.h"

namespace vrpc::verify {
namespace {

TEST(EmptinessCross, WitnessesAreAcceptedAndEmptyMeansNoWord) {
  std::mt19937_64 rng(7);
  const std::vector<ltl::Formula> aps = {ltl::Formula::ap("a"), ltl::Formula::ap("b")};
  int nonempty = 0, empty = 0;
  for (int iter = 0; iter < 600; ++iter) {
    automata::Nba n = testing::random_nba(rng, aps);
    auto run = automata::find_accepting_run(n);
    if (run) {
      ++nonempty;
      ASSERT_TRUE(accepts(n, run->word))
          << automata::to_text(n) << "witness " << automata::to_string(run->word);
      // Shape: the prefix starts at the initial state, the cycle is closed
      // and starts at an accepting state.
      automata::StateId first = run->prefix.empty() ? run->cycle.front() : run->prefix.front();
      EXPECT_EQ(first, n.initial);
      ASSERT_GE(run->cycle.size(), 2U);
      EXPECT_EQ(run->cycle.front(), run->cycle.back());
      EXPECT_TRUE(n.accepting[run->cycle.front()]);
      EXPECT_EQ(run->word.prefix.size(), run->prefix.size());
      EXPECT_EQ(run->word.cycle.size(), run->cycle.size() - 1);
    } else {
      ++empty;
      for (int k = 0; k < 30; ++k) {
        automata::LassoWord w = random_word(rng, aps);
        ASSERT_FALSE(accepts(n, w)) << automata::to_text(n) << automata::to_string(w);
      }
    }
  }
  // Both verdicts are exercised.
  EXPECT_GT(nonempty, 100);
  EXPECT_GT(empty, 100);
}

TEST(EmptinessCross, NonEmptyWhenARandomWordIsAccepted) {
  std::mt19937_64 rng(8);
  const std::vector<ltl::Formula> aps = {ltl::Formula::ap("a"), ltl::Formula::ap("b"),
                                         ltl::Formula::ap("c")};
  for (int iter = 0; iter < 400; ++iter) {
    automata::Nba n = testing::random_nba(rng, aps, 5, 40, 25);
    bool some = false;
    for (int k = 0; k < 20 && !some; ++k) some = accepts(n, random_word(rng, aps));
    if (some) {
      EXPECT_FALSE(automata::is_empty(n)) << automata::to_text(n);
    }
  }
}

}  // namespace
}  // namespace vrpc::verify
