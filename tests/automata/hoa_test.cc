#include "compiler/automata/hoa.h"

#include <gtest/gtest.h>

#include <random>

#include "compiler/automata/bdd_dict.h"
#include "tests/verify/random_nba.h"

namespace vrpc::automata {
namespace {

const ltl::Formula a = ltl::Formula::ap("a"), b = ltl::Formula::ap("b"), c = ltl::Formula::ap("c");

std::shared_ptr<const SourceFile> data(const std::string& name) {
  return SourceFile::read(std::string(VRPC_SOURCE_DIR) + "/tests/automata/data/" + name);
}
std::shared_ptr<const SourceFile> text(std::string s) {
  return std::make_shared<SourceFile>("<test>", std::move(s));
}

/// The first error as "line:col: message".
std::string first_error(const HoaParse& p) {
  if (p.diags.empty()) return "(no error)";
  const Diagnostic& d = *p.diags.begin();
  LineCol lc = d.file->line_col(d.span.begin);
  return std::to_string(lc.line) + ":" + std::to_string(lc.col) + ": " + d.message;
}

Nba small() {
  ensure_bdd_init();
  Nba n;
  n.aps = {a, b};
  n.add_state(false);
  n.add_state(true);
  bdd x = bdd_of_ap(a), y = bdd_of_ap(b);
  n.add_edge(0, 0, x & !y);
  n.add_edge(0, 1, y | !(x | y));
  n.add_edge(1, 1, bddtrue);
  n.names = {"a U b", "t"};
  return n;
}

TEST(Hoa, WritesHoaV1) {
  EXPECT_EQ(to_hoa(small(), "a U b"),
            "HOA: v1\n"
            "name: \"a U b\"\n"
            "States: 2\n"
            "Start: 0\n"
            "AP: 2 \"a\" \"b\"\n"
            "acc-name: Buchi\n"
            "Acceptance: 1 Inf(0)\n"
            "properties: trans-labels explicit-labels state-acc\n"
            "--BODY--\n"
            "State: 0 \"a U b\"\n"
            "[0&!1] 0\n"
            "[!0 | 1] 1\n"
            "State: 1 \"t\" {0}\n"
            "[t] 1\n"
            "--END--\n");
}

TEST(Hoa, EscapesNamesAndOmitsEmptyOnes) {
  ensure_bdd_init();
  Nba n;
  n.aps = {ltl::Formula::ap("say \"hi\"\\")};
  n.add_state(true);
  n.add_edge(0, 0, !bdd_of_ap(n.aps[0]));
  std::string h = to_hoa(n);
  EXPECT_EQ(h.find("\nname:"), std::string::npos);
  EXPECT_NE(h.find("AP: 1 \"say \\\"hi\\\"\\\\\"\n"), std::string::npos) << h;
  EXPECT_NE(h.find("State: 0 {0}\n[!0] 0\n"), std::string::npos) << h;
  HoaParse p = parse_hoa(text(h));
  ASSERT_TRUE(p.nba) << first_error(p);
  EXPECT_EQ(p.nba->aps, n.aps);
}

TEST(Hoa, BoundObjectPropositionsReadBack) {
  ensure_bdd_init();
  ltl::Formula doc = ltl::Formula::object("doctor", ltl::Formula::Or(a, b));
  Nba n;
  n.aps = {doc, c};
  n.add_state(true);
  n.add_edge(0, 0, bdd_of_ap(doc) & !bdd_of_ap(c));
  HoaParse p = parse_hoa(text(to_hoa(n)));
  ASSERT_TRUE(p.nba) << first_error(p);
  EXPECT_EQ(p.nba->aps, n.aps);
  EXPECT_TRUE(p.nba->out[0][0].guard == n.out[0][0].guard);
}

TEST(Hoa, GuardOnForeignPropositionThrows) {
  ensure_bdd_init();
  Nba n;
  n.aps = {a};
  n.add_state(true);
  n.add_edge(0, 0, bdd_of_ap(c));
  EXPECT_THROW(to_hoa(n), std::invalid_argument);
}

TEST(Hoa, RoundTripIsStable) {
  std::vector<Nba> autos = {small()};
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200; ++i) autos.push_back(verify::testing::random_nba(rng, {a, b, c}, 6));
  for (const Nba& n : autos) {
    std::string h1 = to_hoa(n, "x");
    HoaParse p = parse_hoa(text(h1));
    ASSERT_TRUE(p.nba) << first_error(p) << "\n" << h1;
    EXPECT_EQ(p.nba->num_states(), n.num_states());
    EXPECT_EQ(p.nba->initial, n.initial);
    EXPECT_EQ(p.nba->accepting, n.accepting);
    for (StateId q = 0; q < n.num_states(); ++q) {
      ASSERT_EQ(p.nba->out[q].size(), n.out[q].size());
      for (std::size_t e = 0; e < n.out[q].size(); ++e) {
        EXPECT_EQ(p.nba->out[q][e].dst, n.out[q][e].dst);
        EXPECT_TRUE(p.nba->out[q][e].guard == n.out[q][e].guard);
      }
    }
    EXPECT_EQ(to_hoa(*p.nba, "x"), h1);
  }
}

TEST(Hoa, ReadsSpotStateBasedBuchi) {
  HoaParse p = parse_hoa(data("spot_gfa_sba.hoa"));
  ASSERT_TRUE(p.nba) << first_error(p);
  const Nba& n = *p.nba;
  EXPECT_EQ(n.num_states(), 2U);
  EXPECT_EQ(n.initial, 0U);
  EXPECT_EQ(n.accepting, (std::vector<bool>{true, false}));
  EXPECT_EQ(n.aps, (std::vector<ltl::Formula>{a}));
  ASSERT_EQ(n.out[0].size(), 2U);
  EXPECT_TRUE(n.out[0][0].guard == bdd_of_ap(a));
  EXPECT_TRUE(n.out[0][1].guard == !bdd_of_ap(a));

  HoaParse q = parse_hoa(data("spot_aub.hoa"));
  ASSERT_TRUE(q.nba) << first_error(q);
  EXPECT_EQ(q.nba->initial, 1U);
  EXPECT_TRUE(q.nba->out[1][1].guard == (bdd_of_ap(a) & !bdd_of_ap(b)));
  EXPECT_TRUE(q.nba->out[0][0].guard == bddtrue);
}

TEST(Hoa, ReadsTransitionBasedBuchiAsTwoCopies) {
  HoaParse p = parse_hoa(data("spot_gfa_tgba.hoa"));
  ASSERT_TRUE(p.nba) << first_error(p);
  const Nba& n = *p.nba;
  // (0, plain) and (0, entered by an accepting edge).
  ASSERT_EQ(n.num_states(), 2U);
  EXPECT_EQ(n.initial, 0U);
  EXPECT_EQ(n.accepting, (std::vector<bool>{false, true}));
  for (StateId q = 0; q < 2; ++q) {
    ASSERT_EQ(n.out[q].size(), 2U);
    EXPECT_TRUE(n.out[q][0].guard == !bdd_of_ap(a));
    EXPECT_TRUE(n.out[q][1].guard == bdd_of_ap(a));
  }
  HoaParse f = parse_hoa(data("spot_fgb_tgba.hoa"));
  ASSERT_TRUE(f.nba) << first_error(f);
  // (0,0) initial, (1,0) entered by the plain edge 0 -b-> 1, (1,1) by the
  // accepting loop; (0,1) is never entered, so pruned.
  EXPECT_EQ(f.nba->num_states(), 3U);
  EXPECT_EQ(f.nba->accepting, (std::vector<bool>{false, false, true}));
}

TEST(Hoa, ReadsSeveralStartsAliasesAndComments) {
  HoaParse p = parse_hoa(data("multi_start_alias.hoa"));
  ASSERT_TRUE(p.nba) << first_error(p);
  const Nba& n = *p.nba;
  EXPECT_EQ(n.num_states(), 4U);  // three states and the fresh initial one
  EXPECT_EQ(n.initial, 3U);
  EXPECT_FALSE(n.accepting[3]);
  EXPECT_EQ(n.out[3].size(), 3U);  // to 0 (a), 1 (!b), 2 (b)
  ASSERT_EQ(n.names.size(), 4U);
  EXPECT_EQ(n.names[0], "G a");
  EXPECT_TRUE(n.out[1][0].guard == !bdd_of_ap(b));
}

TEST(Hoa, AcceptanceTrueAndFalse) {
  const char* all =
      "HOA: v1 States: 1 Start: 0 AP: 0 Acceptance: 0 t --BODY-- State: 0 [t] 0 --END--";
  HoaParse p = parse_hoa(text(all));
  ASSERT_TRUE(p.nba) << first_error(p);
  EXPECT_TRUE(p.nba->accepting[0]);
  const char* none =
      "HOA: v1 States: 1 Start: 0 AP: 0 Acceptance: 0 f --BODY-- State: 0 [t] 0 --END--";
  p = parse_hoa(text(none));
  ASSERT_TRUE(p.nba) << first_error(p);
  EXPECT_FALSE(p.nba->accepting[0]);
}

TEST(Hoa, ReadsVersionOnePointOne) {
  const char* s =
      "HOA: v1.1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n"
      "properties: !complete\n--BODY--\nState: 0 {0}\n[0] 0\n--END--\n";
  HoaParse p = parse_hoa(text(s));
  ASSERT_TRUE(p.nba) << first_error(p);
  EXPECT_EQ(p.nba->num_states(), 1U);
}

TEST(Hoa, StateLabelsApplyToEveryEdge) {
  const char* s =
      "HOA: v1\nStates: 2\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\n"
      "State: [0] 0 {0}\n1\n0\nState: [!0] 1\n0\n--END--\n";
  HoaParse p = parse_hoa(text(s));
  ASSERT_TRUE(p.nba) << first_error(p);
  EXPECT_EQ(p.nba->out[0].size(), 2U);
  EXPECT_TRUE(p.nba->out[0][0].guard == bdd_of_ap(a));
  EXPECT_TRUE(p.nba->out[1][0].guard == !bdd_of_ap(a));
}

TEST(Hoa, RejectsOtherAcceptanceWithLocatedErrors) {
  HoaParse g = parse_hoa(data("generalized.hoa"));
  EXPECT_FALSE(g.nba);
  EXPECT_EQ(first_error(g),
            "7:15: unsupported acceptance condition 'Acceptance: 2 Inf(0)&Inf(1)' (generalized "
            "Büchi); vrpc reads Büchi automata: 'Acceptance: 1 Inf(0)' with marks on states or "
            "transitions, or 'Acceptance: 0 t' / '0 f'");
  HoaParse c = parse_hoa(data("cobuchi.hoa"));
  EXPECT_FALSE(c.nba);
  EXPECT_NE(first_error(c).find("7:15: unsupported acceptance condition 'Acceptance: 1 Fin(0)' "
                                "(co-Büchi)"),
            std::string::npos)
      << first_error(c);
  HoaParse r = parse_hoa(data("parity.hoa"));
  EXPECT_FALSE(r.nba);
  EXPECT_NE(first_error(r).find("'Acceptance: 2 Fin(1) & Inf(0)' (Rabin, Streett or parity)"),
            std::string::npos)
      << first_error(r);
}

TEST(Hoa, SyntaxAndRangeErrors) {
  struct Bad {
    std::string text;
    std::string error;
  };
  const std::string head = "HOA: v1\nStates: 2\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n";
  const std::vector<Bad> bad = {
      {"HOA: v2\n",
       "1:6: unsupported HOA version 'v2'; vrpc reads 'HOA: v1' (and the v1.1 automata that are "
       "also v1)"},
      {"States: 1\n",
       "1:1: expected 'HOA: v1' at the start of the automaton, found header "
       "'States:'"},
      {head + "--BODY--\nState: 0\n[1] 0\n--END--\n",
       "8:2: proposition index 1 is out of range: 'AP: 1' allows 0 to 0"},
      {head + "--BODY--\nState: 0\n[0] 2\n--END--\n",
       "8:5: state 2 is out of range: 'States: 2' allows 0 to 1"},
      {head + "--BODY--\nState: 0\n1\n--END--\n",
       "8:1: implicit edge labels are not supported; label every edge ([0&!1] 2)"},
      {head + "--BODY--\nState: 0\n[0] 0&1\n--END--\n",
       "8:6: alternating automata are not supported (conjunction of states as a destination); "
       "vrpc reads Büchi automata: 'Acceptance: 1 Inf(0)' with marks on states or transitions, "
       "or 'Acceptance: 0 t' / '0 f'"},
      {head + "--BODY--\nState: 0\n[0 & ] 0\n--END--\n",
       "8:6: expected a label ('t', 'f', a proposition index, '!', '(' or an alias), found ']'"},
      {head + "--BODY--\nState: 0\n[(0] 0\n--END--\n",
       "8:4: expected ')' to close the parenthesis, found ']'"},
      {head + "--BODY--\nState: 0\n[@x] 0\n--END--\n", "8:2: undefined alias '@x'"},
      {head + "--BODY--\nState: 0\n[0] 0\n",
       "8:7: expected 'State:' or '--END--', found end "
       "of input"},
      {head + "--BODY--\nState: 0\n[0] 0\nState: 0\n--END--\n", "9:1: state 0 is defined twice"},
      {"HOA: v1\nAP: 2 \"a\"\n", "2:5: 'AP: 2' announces 2 propositions but 1 names follow"},
      {"HOA: v1\nStates: 1\n--BODY--\n--END--\n", "3:1: missing 'Acceptance:' header"},
      {head + "--BODY--\nState: 0\n[0] 0 $\n--END--\n",
       "8:7: unexpected character '$' in HOA "
       "input"},
  };
  for (const Bad& k : bad) {
    HoaParse p = parse_hoa(text(k.text));
    EXPECT_FALSE(p.nba) << k.text;
    EXPECT_EQ(first_error(p), k.error) << k.text;
  }
}

TEST(Hoa, LimitsAgainstCorruptInput) {
  HoaParse p = parse_hoa(text("HOA: v1\nStates: 999999999\n"));
  EXPECT_EQ(first_error(p),
            "2:9: 'States: 999999999' is too many (vrpc reads at most 1048576 states)");
  p = parse_hoa(text("HOA: v1\nStart: 99999999999\n"));
  EXPECT_EQ(first_error(p),
            "2:8: state number 99999999999 is too large (vrpc reads at most 1048576 states)");
  std::string deep = "HOA: v1\nAP: 1 \"a\"\nAcceptance: 0 t\n--BODY--\nState: 0\n[" +
                     std::string(5000, '(') + "0" + std::string(5000, ')') + "] 0\n--END--\n";
  p = parse_hoa(text(deep));
  EXPECT_NE(first_error(p).find("label nested too deeply"), std::string::npos) << first_error(p);
}

// Random byte edits of the Spot files never crash the reader: each gives an
// automaton or at least one error.
TEST(Hoa, MutatedInputsGiveAnAutomatonOrAnError) {
  std::mt19937_64 rng(123);
  const char* files[] = {"spot_gfa_sba.hoa", "spot_aub.hoa", "spot_gf_implies_tgba.hoa",
                         "multi_start_alias.hoa", "generalized.hoa"};
  const std::string alphabet = "0123456789 []{}()!&|@\"tf:-\n/*";
  int ok = 0, errors = 0;
  for (const char* f : files) {
    std::string base = data(f)->text();
    for (int i = 0; i < 400; ++i) {
      std::string m = base;
      int edits = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < edits; ++k) {
        std::size_t at = rng() % m.size();
        switch (rng() % 3) {
          case 0:
            m[at] = alphabet[rng() % alphabet.size()];
            break;
          case 1:
            m.erase(at, 1 + rng() % 3);
            break;
          default:
            m.insert(at, 1, alphabet[rng() % alphabet.size()]);
        }
        if (m.empty()) m = "x";
      }
      HoaParse p = parse_hoa(text(m));
      if (p.nba) {
        ++ok;
        EXPECT_FALSE(p.diags.has_errors());
        EXPECT_EQ(p.nba->accepting.size(), p.nba->num_states());
        for (const auto& es : p.nba->out)
          for (const NbaEdge& e : es) EXPECT_LT(e.dst, p.nba->num_states());
      } else {
        ++errors;
        EXPECT_TRUE(p.diags.has_errors()) << m;
      }
    }
  }
  EXPECT_GT(ok, 50);
  EXPECT_GT(errors, 500);
}

TEST(Hoa, NoStartIsTheEmptyAutomaton) {
  HoaParse p = parse_hoa(text("HOA: v1\nStates: 0\nAcceptance: 1 Inf(0)\n--BODY--\n--END--\n"));
  ASSERT_TRUE(p.nba) << first_error(p);
  EXPECT_EQ(p.nba->num_states(), 0U);
  EXPECT_EQ(to_hoa(*p.nba),
            "HOA: v1\nStates: 0\nAP: 0\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n"
            "properties: trans-labels explicit-labels state-acc\n--BODY--\n--END--\n");
}

}  // namespace
}  // namespace vrpc::automata
