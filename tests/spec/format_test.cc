// format_mission / format_expr: the canonical spelling, spacing and parentheses.
#include "compiler/spec/format.h"

#include <gtest/gtest.h>

#include "compiler/spec/parse.h"

namespace vrpc::spec {
namespace {

std::string fmt(const std::string& text) {
  MissionParse r = parse_mission(std::make_shared<const SourceFile>("f.mission", text));
  EXPECT_TRUE(r.mission) << text << "\n" << render_to_string(r.diags);
  return r.mission ? format_mission(*r.mission) : "";
}

std::string task(const std::string& formula) {
  std::string out = fmt("task " + formula + "\n");
  EXPECT_EQ(out.rfind("task ", 0), 0u) << out;
  return out.substr(5, out.size() - 6);
}

TEST(Format, AsciiSpelling) {
  EXPECT_EQ(task("[]<> a && (b V c) || ~d"), "G F a & b R c | !d");
  EXPECT_EQ(task("a => b <=> c"), "a -> (b <-> c)");
  EXPECT_EQ(task("GFa & Xray & \"Fa\" & FA"), "G F a & X ray & \"Fa\" & FA");
  EXPECT_EQ(task("X (a U b) & F(c)"), "X(a U b) & F c");
  EXPECT_EQ(task("1 & 0 | true"), "true & false | true");
  EXPECT_EQ(task("doctor^{ room_b || room_c } & nurse ^ A"), "doctor^{room_b|room_c} & nurse^{A}");
  EXPECT_EQ(task("h^{a xor b}"), "h^{a xor b}");
  EXPECT_EQ(task("\"task\" & \"map\" & \"a b\""), "\"task\" & \"map\" & \"a b\"");
}

TEST(Format, UnicodeWhenTheFileUsesIt) {
  EXPECT_EQ(task("□◇a && (b V c)"), "□◇a ∧ b ℛ c");
  EXPECT_EQ(task("◇(water ∧ X F bag) | true"), "◇(water ∧ ○◇bag) ∨ ⊤");
  EXPECT_EQ(task("human^{B | A} ∧ x"), "human^{B∨A} ∧ x");
}

TEST(Format, MinimalParenthesesKeepTheMeaning) {
  EXPECT_EQ(task("((a & b)) & (c | (d))"), "a & b & (c | d)");
  EXPECT_EQ(task("(a | b) & c"), "(a | b) & c");
  EXPECT_EQ(task("a | (b & c)"), "a | b & c");
  EXPECT_EQ(task("(a xor b) xor c"), "a xor b xor c");
  EXPECT_EQ(task("a xor (b xor c)"), "a xor (b xor c)");
  EXPECT_EQ(task("a U b U c"), "a U (b U c)");
  EXPECT_EQ(task("(a U b) U c"), "(a U b) U c");
  EXPECT_EQ(task("(!a) U (G b)"), "!a U G b");
  EXPECT_EQ(task("!(a U b)"), "!(a U b)");
  EXPECT_EQ(task("a -> b -> c"), "a -> (b -> c)");
  EXPECT_EQ(task("(a -> b) -> c"), "(a -> b) -> c");
  EXPECT_EQ(task("(a & b) U (c | d)"), "(a & b) U (c | d)");
}

TEST(Format, ItemsCommentsAndOrder) {
  EXPECT_EQ(fmt("task $p   # go\n\n\n# the patrol\nlet p = G F a\n// map\nmap \"m.yaml\"\n"
                "mission   m\n# end\n"),
            "mission m\n"
            "// map\n"
            "map \"m.yaml\"\n"
            "\n"
            "# the patrol\n"
            "let p = G F a\n"
            "task $p  # go\n"
            "# end\n");
}

}  // namespace
}  // namespace vrpc::spec
