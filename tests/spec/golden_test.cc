// Golden cases: tests/spec/golden/<case>/input.mission with
//   expected.txt      the rendered diagnostics, then (when it parses) the
//                     lowered mission: name, map, definitions, task and
//                     conjuncts printed in Spot syntax (n-ary operands
//                     sorted by text, for a stable order);
//   formatted.mission the canonical text (good cases only).
// Cases named good_* must parse, bad_* must not. Regenerate after a
// deliberate change with VRPC_UPDATE_GOLDEN=1 and review the diff.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/ltl/print.h"
#include "compiler/spec/parse.h"

namespace vrpc::spec {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spill(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

/// Spot syntax with the children of `&` and `|` sorted by their text, so
/// the output does not depend on the order formulas were created in this
/// process (ltl::to_string orders them by creation id).
std::string stable(ltl::Formula f, int ctx = 0) {
  using ltl::Op;
  auto level = [](Op op) {
    switch (op) {
      case Op::kImplies:
      case Op::kEquiv:
        return 1;
      case Op::kOr:
        return 2;
      case Op::kXor:
        return 3;
      case Op::kAnd:
        return 4;
      case Op::kU:
      case Op::kR:
      case Op::kW:
      case Op::kM:
        return 5;
      case Op::kNot:
      case Op::kX:
      case Op::kF:
      case Op::kG:
        return 6;
      default:
        return 7;
    }
  };
  Op op = f.kind();
  std::string out;
  switch (op) {
    case Op::kTrue:
      out = "1";
      break;
    case Op::kFalse:
      out = "0";
      break;
    case Op::kAp:
      out = f.prop().is_bound_object()
                ? f.prop().object_class + "^{" + stable(f.prop().binding) + "}"
                : ltl::ap_to_string(f.prop());
      break;
    case Op::kNot:
    case Op::kX:
    case Op::kF:
    case Op::kG:
      out = std::string(ltl::op_name(op)) + " " + stable(f[0], 6);
      break;
    case Op::kAnd:
    case Op::kOr: {
      std::vector<std::string> kids;
      for (ltl::Formula k : f.children()) kids.push_back(stable(k, level(op) + 1));
      std::sort(kids.begin(), kids.end());
      for (std::size_t i = 0; i < kids.size(); ++i)
        out += (i ? std::string(" ") + ltl::op_name(op) + " " : "") + kids[i];
      break;
    }
    default:
      out =
          stable(f[0], level(op) + 1) + " " + ltl::op_name(op) + " " + stable(f[1], level(op) + 1);
  }
  return level(op) < ctx ? "(" + out + ")" : out;
}

std::string describe(const Mission& m) {
  std::ostringstream out;
  out << "name: " << m.name << "\n";
  out << "map: " << (m.map ? *m.map : "(none)") << "\n";
  for (const Definition& d : m.definitions)
    out << "let " << d.name << " = " << stable(d.formula) << "  (uses: " << d.uses << ")\n";
  out << "task: " << stable(m.task) << "\n";
  for (const Conjunct& c : m.conjuncts) {
    LineCol lc = m.source->line_col(c.span.begin);
    out << "conjunct " << lc.line << ":" << lc.col << ": " << stable(c.formula) << "\n";
  }
  return out.str();
}

std::vector<fs::path> cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(VRPC_SOURCE_DIR) / "tests/spec/golden"))
    if (e.is_directory()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Golden, EnoughCases) {
  int good = 0, bad = 0;
  for (const fs::path& c : cases()) {
    std::string n = c.filename().string();
    if (n.rfind("good_", 0) == 0)
      ++good;
    else if (n.rfind("bad_", 0) == 0)
      ++bad;
    else
      ADD_FAILURE() << "case name must start with good_ or bad_: " << n;
  }
  EXPECT_GE(good, 8);
  EXPECT_GE(bad, 15);
}

TEST(Golden, Cases) {
  bool update = std::getenv("VRPC_UPDATE_GOLDEN") != nullptr;
  for (const fs::path& dir : cases()) {
    std::string name = dir.filename().string();
    SCOPED_TRACE(name);
    auto src = std::make_shared<const SourceFile>("input.mission", slurp(dir / "input.mission"));
    MissionParse r = parse_mission(src);
    std::string actual = render_to_string(r.diags);
    if (r.mission) actual += describe(*r.mission);
    bool good = name.rfind("good_", 0) == 0;
    EXPECT_EQ(static_cast<bool>(r.mission), good) << actual;
    if (update) spill(dir / "expected.txt", actual);
    EXPECT_EQ(actual, slurp(dir / "expected.txt"));
    if (!r.mission) continue;

    std::string formatted = format_mission(*r.mission);
    if (update) spill(dir / "formatted.mission", formatted);
    EXPECT_EQ(formatted, slurp(dir / "formatted.mission"));
    // Formatting is idempotent and keeps the meaning.
    MissionParse again =
        parse_mission(std::make_shared<const SourceFile>("input.mission", formatted));
    ASSERT_TRUE(again.mission) << render_to_string(again.diags);
    EXPECT_EQ(format_mission(*again.mission), formatted);
    EXPECT_EQ(again.mission->task, r.mission->task);
    EXPECT_EQ(again.mission->conjuncts.size(), r.mission->conjuncts.size());
    EXPECT_EQ(again.mission->name, r.mission->name);
    EXPECT_EQ(again.mission->map, r.mission->map);
  }
}

}  // namespace
}  // namespace vrpc::spec
