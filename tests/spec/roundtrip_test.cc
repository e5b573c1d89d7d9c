// Round trips over random formulas (fixed seeds): every printer's output
// (Spot, Unicode, and a Promela printer here) parses back to the same
// formula, and format_mission is idempotent and keeps the meaning.
#include <gtest/gtest.h>

#include <random>

#include "compiler/ltl/print.h"
#include "compiler/spec/parse.h"

namespace vrpc::spec {
namespace {

using ltl::Formula;
using ltl::Op;

/// Names that stress the lexer: keywords, glued-operator look-alikes, quotes.
const std::vector<std::string> kNames = {
    "a",   "b",   "p0",   "FA",      "XRay", "Fa",  "GF",  "X",       "true", "xor",
    "U",   "V",   "task", "map",     "a b",  "_x",  "é",   "q\"uote", "b\\s", "room_a",
    "Xp4", "GFa", "F_",   "mission", "let",  "x.y", "aUb", "F1"};
const std::vector<std::string> kClasses = {"nurse", "doctor", "FA", "can"};
const std::vector<std::string> kRegions = {"A", "B", "room_b", "Fa", "C"};

class Gen {
 public:
  explicit Gen(unsigned seed) : rng_(seed) {}
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  Formula boolean(int depth) {
    if (depth <= 0 || pick(3) == 0) return Formula::ap(kRegions[pick(kRegions.size())]);
    switch (pick(3)) {
      case 0:
        return Formula::Not(boolean(depth - 1));
      case 1:
        return Formula::And(boolean(depth - 1), boolean(depth - 1));
      default:
        return Formula::Or(boolean(depth - 1), boolean(depth - 1));
    }
  }

  Formula formula(int depth, bool promela = false) {
    if (depth <= 0 || pick(4) == 0) {
      int k = pick(10);
      if (k == 0) return pick(2) ? Formula::tt() : Formula::ff();
      if (k <= 2) return Formula::object(kClasses[pick(kClasses.size())], boolean(2));
      return Formula::ap(kNames[pick(kNames.size())]);
    }
    std::vector<Op> ops = {Op::kNot, Op::kX, Op::kF, Op::kG,       Op::kAnd,
                           Op::kOr,  Op::kU, Op::kR, Op::kImplies, Op::kEquiv};
    if (!promela) ops.insert(ops.end(), {Op::kXor, Op::kW, Op::kM});
    Op op = ops[pick(ops.size())];
    switch (op) {
      case Op::kNot:
      case Op::kX:
      case Op::kF:
      case Op::kG:
        return Formula::make(op, {formula(depth - 1, promela)});
      case Op::kAnd:
      case Op::kOr: {
        std::vector<Formula> kids;
        int n = 2 + pick(3);
        for (int i = 0; i < n; ++i) kids.push_back(formula(depth - 1, promela));
        return Formula::make(op, kids);
      }
      default:
        return Formula::make(op, {formula(depth - 1, promela), formula(depth - 1, promela)});
    }
  }

 private:
  std::mt19937 rng_;
};

/// LTL2BA / Promela spelling, fully parenthesized.
std::string promela(Formula f) {
  switch (f.kind()) {
    case Op::kTrue:
      return "true";
    case Op::kFalse:
      return "false";
    case Op::kAp:
      return ltl::ap_to_string(f.prop());
    case Op::kNot:
      return "!(" + promela(f[0]) + ")";
    case Op::kX:
      return "X (" + promela(f[0]) + ")";
    case Op::kF:
      return "<>(" + promela(f[0]) + ")";
    case Op::kG:
      return "[](" + promela(f[0]) + ")";
    case Op::kAnd:
    case Op::kOr: {
      std::string out;
      for (std::size_t i = 0; i < f.size(); ++i)
        out += (i ? (f.kind() == Op::kAnd ? " && " : " || ") : "") + ("(" + promela(f[i]) + ")");
      return out;
    }
    default: {
      const char* op = f.kind() == Op::kU         ? " U "
                       : f.kind() == Op::kR       ? " V "
                       : f.kind() == Op::kImplies ? " -> "
                                                  : " <-> ";
      return "(" + promela(f[0]) + ")" + op + "(" + promela(f[1]) + ")";
    }
  }
}

Formula reparse(const std::string& text) {
  FormulaParse r = parse_formula(text);
  EXPECT_TRUE(r.formula) << text << "\n" << render_to_string(r.diags);
  return r.formula;
}

TEST(RoundTrip, SpotAndUnicodePrintersReparse) {
  Gen gen(20261212);
  for (int i = 0; i < 3000; ++i) {
    Formula f = gen.formula(1 + i % 6);
    std::string spot = ltl::to_string(f, ltl::Syntax::kSpot);
    EXPECT_EQ(reparse(spot), f) << spot;
    std::string uni = ltl::to_string(f, ltl::Syntax::kUnicode);
    EXPECT_EQ(reparse(uni), f) << uni;
  }
}

TEST(RoundTrip, PromelaSpellingReparses) {
  Gen gen(7);
  for (int i = 0; i < 2000; ++i) {
    Formula f = gen.formula(1 + i % 5, /*promela=*/true);
    std::string text = promela(f);
    EXPECT_EQ(reparse(text), f) << text;
  }
}

TEST(RoundTrip, BareNamesMatchTheLexer) {
  // is_bare_ap_name (the printer) and the lexer agree on every name here.
  for (const char* n : {"a",     "FA", "Fa",  "GF", "GFa", "GFA", "XRay", "Xray", "F",
                        "G",     "X",  "FGX", "F_", "_F",  "U",   "aUb",  "xor",  "true",
                        "false", "p0", "F0",  "X1", "V",   "W",   "M",    "R",    "Ftrue"}) {
    Formula ap = Formula::ap(n);
    std::string text = ltl::to_string(ap);
    EXPECT_EQ(reparse(text), ap) << n << " printed as " << text;
    EXPECT_EQ(reparse("G " + text), Formula::G(ap)) << n;
    EXPECT_EQ(reparse(ltl::to_string(Formula::G(ap))), Formula::G(ap)) << n;
  }
}

/// Random formula *text* in a random mix of spellings, spacing and
/// redundant parentheses (not necessarily a valid mission).
class TextGen {
 public:
  explicit TextGen(unsigned seed) : rng_(seed) {}
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::string one(const std::vector<std::string>& v) { return v[pick(v.size())]; }

  std::string sp() { return one({" ", "", "  ", " "}); }

  std::string region(int d) {
    if (d <= 0 || pick(2)) return one({"A", "B", "room_b", "C"});
    return one({"!", "¬"}) + region(d - 1) + sp() + one({"&", "|", "∧", "∨", "->", "xor"}) + sp() +
           region(d - 1);
  }

  std::string formula(int d) {
    if (d <= 0 || pick(5) == 0) {
      switch (pick(8)) {
        case 0:
          return one({"true", "false", "1", "0", "⊤", "⊥"});
        case 1:
          return one({"nurse", "doctor", "can"}) + "^{" + region(2) + "}";
        case 2:
          return one({"nurse", "human"}) + "^" + one({"A", "B"});
        case 3:
          return "\"" + one({"Fa", "a b", "task", "x"}) + "\"";
        case 4:
          return one({"GFa", "Fp0", "Xp4", "FA", "XRay"});
        case 5:
          return "$d" + std::to_string(pick(3));
        default:
          return one({"a", "b", "c", "p1", "water", "bag"});
      }
    }
    switch (pick(4)) {
      case 0:
        return one({"!", "~", "¬", "X ", "○", "F ", "<>", "◇", "G ", "[]", "□"}) + sp() +
               formula(d - 1);
      case 1:
        return "(" + sp() + formula(d - 1) + sp() + ")";
      default:
        return formula(d - 1) + sp() +
               one({"&", "&&", "∧", "|", "||", "∨", "xor", "⊕", "->", "=>", "→",   "<->",
                    "↔", "U",  "𝒰", "R", "V",  "ℛ", "W",   "𝒲", "M",  "ℳ",  "/\\", "\\/"}) +
               " " + formula(d - 1);
    }
  }

 private:
  std::mt19937 rng_;
};

TEST(RoundTrip, FormatIsIdempotentAndKeepsMeaning) {
  TextGen gen(42);
  int parsed = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = "# case " + std::to_string(i) + "\n";
    if (i % 2) text += "mission m" + std::to_string(i) + "\n";
    for (int d = 0; d < 3; ++d)
      text += "let d" + std::to_string(d) + " = " + gen.formula(2) + "  # def\n";
    text += (i % 3 ? "\n" : "") + std::string("task ") + gen.formula(1 + i % 5) + "\n";
    MissionParse r = parse_mission(std::make_shared<const SourceFile>("r.mission", text));
    if (!r.mission) continue;  // e.g. a definition used before it is defined
    ++parsed;
    std::string f1 = format_mission(*r.mission);
    MissionParse r2 = parse_mission(std::make_shared<const SourceFile>("r.mission", f1));
    ASSERT_TRUE(r2.mission) << text << "\n--- formatted:\n" << f1 << render_to_string(r2.diags);
    EXPECT_EQ(r2.mission->task, r.mission->task) << text << "\n--- formatted:\n" << f1;
    ASSERT_EQ(r2.mission->definitions.size(), r.mission->definitions.size());
    for (std::size_t k = 0; k < r.mission->definitions.size(); ++k)
      EXPECT_EQ(r2.mission->definitions[k].formula, r.mission->definitions[k].formula);
    EXPECT_EQ(format_mission(*r2.mission), f1) << text;
  }
  EXPECT_GT(parsed, 1000);
}

}  // namespace
}  // namespace vrpc::spec
