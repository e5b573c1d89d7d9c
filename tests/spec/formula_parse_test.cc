// parse_formula: notations, precedence, glued operators, bindings, errors.
#include <gtest/gtest.h>

#include "compiler/ltl/print.h"
#include "compiler/spec/parse.h"

namespace vrpc::spec {
namespace {

using ltl::Formula;

Formula parse(std::string_view text) {
  FormulaParse r = parse_formula(text);
  EXPECT_TRUE(r.formula) << text << "\n" << render_to_string(r.diags);
  EXPECT_TRUE(r.diags.empty()) << render_to_string(r.diags);
  return r.formula;
}

std::string error_of(std::string_view text) {
  FormulaParse r = parse_formula(text);
  EXPECT_FALSE(r.formula) << text;
  EXPECT_FALSE(r.diags.empty()) << text;
  return r.diags.empty() ? "" : r.diags.list()[0].message;
}

Formula ap(const char* n) {
  return Formula::ap(n);
}

TEST(FormulaParse, SpotPrecedence) {
  Formula a = ap("a"), b = ap("b"), c = ap("c");
  EXPECT_EQ(parse("a <-> b -> c"), Formula::Equiv(a, Formula::Implies(b, c)));
  EXPECT_EQ(parse("a -> b <-> c"), Formula::Implies(a, Formula::Equiv(b, c)));
  EXPECT_EQ(parse("a -> b -> c"), Formula::Implies(a, Formula::Implies(b, c)));
  EXPECT_EQ(parse("a | b xor c"), Formula::Or(a, Formula::Xor(b, c)));
  EXPECT_EQ(parse("a xor b & c"), Formula::Xor(a, Formula::And(b, c)));
  EXPECT_EQ(parse("a xor b xor c"), Formula::Xor(Formula::Xor(a, b), c));
  EXPECT_EQ(parse("a U b U c"), Formula::U(a, Formula::U(b, c)));
  EXPECT_EQ(parse("a U b R c"), Formula::U(a, Formula::R(b, c)));
  EXPECT_EQ(parse("a & b U c"), Formula::And(a, Formula::U(b, c)));
  EXPECT_EQ(parse("!a U b"), Formula::U(Formula::Not(a), b));
  EXPECT_EQ(parse("G a U b"), Formula::U(Formula::G(a), b));
  EXPECT_EQ(parse("X F G a"), Formula::X(Formula::F(Formula::G(a))));
  EXPECT_EQ(parse("a | b -> c & d"), Formula::Implies(Formula::Or(a, b), Formula::And(c, ap("d"))));
  EXPECT_EQ(parse("(a -> b) -> c"), Formula::Implies(Formula::Implies(a, b), c));
}

TEST(FormulaParse, EverySpellingOfEveryOperator) {
  Formula a = ap("a"), b = ap("b");
  struct Case {
    std::vector<const char*> spellings;
    Formula expected;
  };
  std::vector<Case> cases = {
      {{"!a", "~a", "¬a"}, Formula::Not(a)},
      {{"X a", "○a", "◯a", "Xa"}, Formula::X(a)},
      {{"F a", "<>a", "◇a", "◊a", "Fa"}, Formula::F(a)},
      {{"G a", "[]a", "□a", "Ga"}, Formula::G(a)},
      {{"a & b", "a && b", "a /\\ b", "a ∧ b"}, Formula::And(a, b)},
      {{"a | b", "a || b", "a \\/ b", "a ∨ b"}, Formula::Or(a, b)},
      {{"a xor b", "a ⊕ b"}, Formula::Xor(a, b)},
      {{"a -> b", "a --> b", "a => b", "a → b", "a ⟶ b", "a ⇒ b"}, Formula::Implies(a, b)},
      {{"a <-> b", "a <--> b", "a <=> b", "a ↔ b", "a ⟷ b", "a ⇔ b"}, Formula::Equiv(a, b)},
      {{"a U b", "a 𝒰 b"}, Formula::U(a, b)},
      {{"a R b", "a V b", "a ℛ b"}, Formula::R(a, b)},
      {{"a W b", "a 𝒲 b"}, Formula::W(a, b)},
      {{"a M b", "a ℳ b"}, Formula::M(a, b)},
      {{"true", "1", "⊤"}, Formula::tt()},
      {{"false", "0", "⊥"}, Formula::ff()},
  };
  for (const Case& c : cases)
    for (const char* s : c.spellings) EXPECT_EQ(parse(s), c.expected) << s;
}

TEST(FormulaParse, GluedOperators) {
  EXPECT_EQ(parse("GFa"), Formula::G(Formula::F(ap("a"))));
  EXPECT_EQ(parse("GF a"), Formula::G(Formula::F(ap("a"))));
  EXPECT_EQ(parse("Fp0"), Formula::F(ap("p0")));
  EXPECT_EQ(parse("Xp4"), Formula::X(ap("p4")));
  EXPECT_EQ(parse("Xray"), Formula::X(ap("ray")));
  EXPECT_EQ(parse("F_a"), Formula::F(ap("_a")));
  EXPECT_EQ(parse("XFtrue"), Formula::X(Formula::F(Formula::tt())));
  EXPECT_EQ(parse("FA"), ap("FA"));
  EXPECT_EQ(parse("GFAb"), ap("GFAb"));
  EXPECT_EQ(parse("XRay"), ap("XRay"));
  EXPECT_EQ(parse("\"Fa\""), ap("Fa"));
  EXPECT_EQ(parse("\"GF\""), ap("GF"));
  EXPECT_EQ(parse("G\"a b\""), Formula::G(ap("a b")));
  EXPECT_EQ(parse("GFnurse^{A}"), Formula::G(Formula::F(Formula::object("nurse", ap("A")))));
  EXPECT_EQ(parse("aUb"), ap("aUb"));
  // Item keywords are plain names in a bare formula.
  EXPECT_EQ(parse("task & map & let & mission"),
            Formula::And({ap("task"), ap("map"), ap("let"), ap("mission")}));
}

TEST(FormulaParse, Bindings) {
  Formula bc = Formula::Or(ap("room_b"), ap("room_c"));
  EXPECT_EQ(parse("doctor^{room_b | room_c}"), Formula::object("doctor", bc));
  EXPECT_EQ(parse("doctor^{room_c ∨ room_b}"), Formula::object("doctor", bc));
  EXPECT_EQ(parse("nurse^A"), Formula::object("nurse", ap("A")));
  EXPECT_EQ(parse("nurse^{A}"), parse("nurse^A"));
  EXPECT_EQ(parse("nurse ^ { A }"), parse("nurse^A"));
  EXPECT_EQ(parse("human^{B ∨ A}"), Formula::object("human", Formula::Or(ap("B"), ap("A"))));
  EXPECT_EQ(parse("doctor^{true}"), ap("doctor"));
  EXPECT_NE(parse("nurse^{A}"), parse("nurse^{B}"));
  EXPECT_NE(parse("nurse^{A}"), parse("nurse"));
  // The same pair twice is one proposition.
  EXPECT_EQ(parse("F nurse^{A} & G nurse^{A}"),
            Formula::And(Formula::F(parse("nurse^A")), Formula::G(parse("nurse^A"))));
  EXPECT_EQ(ltl::atomic_propositions(parse("F nurse^{A} & G nurse^{A} & F A")).size(), 2u);
}

TEST(FormulaParse, CommentsAndNewlines) {
  EXPECT_EQ(parse("G F a # always eventually\n& b // and b"),
            Formula::And(Formula::G(Formula::F(ap("a"))), ap("b")));
}

TEST(FormulaParse, Errors) {
  EXPECT_EQ(error_of(""), "expected a formula, found end of input");
  EXPECT_EQ(error_of("GF"), "expected a formula after 'F', found end of input");
  EXPECT_EQ(error_of("F(a"), "expected ')' to close '(' at 1:2, found end of input");
  EXPECT_EQ(error_of("a b"), "expected a binary operator or end of input, found name 'b'");
  EXPECT_EQ(error_of("a )"), "expected a binary operator or end of input, found ')'");
  EXPECT_EQ(error_of("a & 2"), "expected a formula after '&', found number '2'");
  EXPECT_EQ(parse("a ^ b"), Formula::object("a", ap("b")));
  EXPECT_EQ(error_of("true ^ b"), "a binding '^' must follow a plain object name, not 'true'");
  EXPECT_EQ(error_of("nurse^{F A}"),
            "temporal operator 'F' inside the binding of 'nurse'; a binding is a Boolean "
            "formula over regions");
  EXPECT_EQ(error_of("nurse^{A}^{B}"),
            "a binding '^' must follow a plain object name, not 'nurse^{A}'");
  EXPECT_EQ(error_of("$x"), "'$x' refers to a definition, but a bare formula has no definitions");
  EXPECT_EQ(error_of("a é"), "unexpected character 'é' (U+00E9)");
  EXPECT_EQ(error_of(std::string("a\0b", 3)), "unexpected character U+0000");
  EXPECT_EQ(error_of("a \x80"), "invalid UTF-8 byte 0x80");
  EXPECT_EQ(error_of("a \xED\xA0\x80"), "invalid UTF-8 byte 0xED");  // a surrogate
  EXPECT_EQ(error_of("a \xC0\xAF"), "invalid UTF-8 byte 0xC0");      // overlong
  EXPECT_EQ(error_of("\"a"), "unterminated quoted name; expected '\"' before end of line");
}

TEST(FormulaParse, ErrorsAreLocatedAndRendered) {
  FormulaParse r = parse_formula("G (a & ◇b");
  EXPECT_EQ(render_to_string(r.diags),
            "vrpc: <formula>:1:10: error: expected ')' to close '(' at 1:3, found end of input\n"
            "  G (a & ◇b\n"
            "           ^\n");
  r = parse_formula("□◇a ∧ \"Fa\"^{A}");
  EXPECT_EQ(render_to_string(r.diags),
            "vrpc: <formula>:1:11: error: a binding '^' must follow a plain object name, not "
            "'\"Fa\"'\n"
            "  □◇a ∧ \"Fa\"^{A}\n"
            "            ^\n");
}

TEST(FormulaParse, NestingLimitNeverCrashes) {
  auto nested = [](int n) { return std::string(n, '(') + "a" + std::string(n, ')'); };
  EXPECT_TRUE(parse_formula(nested(500)).formula);
  std::string msg = "formula nested too deeply (more than 512 levels)";
  EXPECT_EQ(error_of(nested(1000)), msg);
  EXPECT_EQ(error_of(nested(100000)), msg);
  EXPECT_EQ(error_of(std::string(100000, '!') + "a"), msg);
  EXPECT_EQ(error_of(std::string(100000, 'X') + " a"), msg);
  std::string until;
  for (int i = 0; i < 100000; ++i) until += "a U ";
  EXPECT_EQ(error_of(until + "b"), msg);
  std::string x = "a";
  for (int i = 0; i < 100000; ++i) x += " xor a";
  EXPECT_EQ(error_of(x), msg);
  // Long flat conjunctions are not deep.
  std::string conj = "p0";
  for (int i = 1; i < 20000; ++i) conj += " & p" + std::to_string(i);
  Formula f = parse(conj);
  EXPECT_EQ(f.size(), 20000u);
}

}  // namespace
}  // namespace vrpc::spec
