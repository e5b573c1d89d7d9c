// Automata read from HOA files (as Spot prints them) accept the language of
// the formula they were made for, by the independent LTL semantics.
#include <gtest/gtest.h>

#include <random>

#include "compiler/automata/hoa.h"
#include "compiler/automata/text.h"
#include "compiler/ltl/print.h"
#include "verify/lasso_semantics.h"
#include "verify/random_word.h"
#include "verify/word_acceptance.h"

namespace vrpc::verify {
namespace {

using ltl::Formula;

TEST(HoaSemantics, SpotFilesAcceptTheirFormulas) {
  const Formula a = Formula::ap("a"), b = Formula::ap("b");
  const std::vector<std::pair<std::string, Formula>> files = {
      {"spot_gfa_sba.hoa", Formula::G(Formula::F(a))},
      {"spot_gfa_tgba.hoa", Formula::G(Formula::F(a))},
      {"spot_aub.hoa", Formula::U(a, b)},
      {"spot_fgb_tgba.hoa", Formula::F(Formula::G(b))},
      {"spot_gf_implies_tgba.hoa", Formula::G(Formula::Implies(a, Formula::F(b)))},
      {"multi_start_alias.hoa", Formula::Or(Formula::G(a), Formula::G(Formula::F(b)))},
  };
  std::mt19937_64 rng(99);
  for (const auto& [name, f] : files) {
    auto file = SourceFile::read(std::string(VRPC_SOURCE_DIR) + "/tests/automata/data/" + name);
    automata::HoaParse p = automata::parse_hoa(file);
    ASSERT_TRUE(p.nba) << name << "\n" << render_to_string(p.diags);
    int yes = 0;
    for (int k = 0; k < 500; ++k) {
      automata::LassoWord w = random_word(rng, {a, b});
      bool expected = holds(f, w);
      yes += expected;
      ASSERT_EQ(accepts(*p.nba, w), expected)
          << name << " (" << ltl::to_string(f) << ") on " << automata::to_string(w) << "\n"
          << automata::to_text(*p.nba);
    }
    EXPECT_GT(yes, 10) << name;
    EXPECT_LT(yes, 490) << name;
  }
}

}  // namespace
}  // namespace vrpc::verify
