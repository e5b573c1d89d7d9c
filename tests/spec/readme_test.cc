// Keeps grammar/README.md honest: every example there parses (or fails)
// exactly as the page says.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "compiler/spec/parse.h"

namespace vrpc::spec {
namespace {

struct Example {
  std::string kind;  // "mission good", "mission bad", "mission warn", "formula good", "formula bad"
  std::string text;
  std::vector<std::string> expected;  // "error: ...", "note: ...", "warning: ... [-Wname]"
  int line = 0;                       // line of the fence in README.md
};

std::vector<Example> examples() {
  std::ifstream in(std::string(VRPC_SOURCE_DIR) + "/grammar/README.md");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<Example> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("```mission ", 0) != 0 && l.rfind("```formula ", 0) != 0) continue;
    Example ex;
    ex.kind = l.substr(3);
    ex.line = static_cast<int>(i + 1);
    for (++i; i < lines.size() && lines[i] != "```"; ++i) ex.text += lines[i] + "\n";
    for (std::size_t j = i + 1; j < lines.size() && lines[j].rfind("→ `", 0) == 0; ++j) {
      std::string e = lines[j].substr(std::string("→ `").size());
      ex.expected.push_back(e.substr(0, e.rfind('`')));
    }
    // The page writes bytes that are not UTF-8 as ⟨0xNN⟩.
    for (std::size_t p; (p = ex.text.find("⟨0x")) != std::string::npos;) {
      std::size_t q = ex.text.find("⟩", p);
      int byte = std::stoi(ex.text.substr(p + std::string("⟨0x").size(), 2), nullptr, 16);
      ex.text.replace(p, q + std::string("⟩").size() - p, 1, static_cast<char>(byte));
    }
    out.push_back(ex);
  }
  return out;
}

std::vector<std::string> flatten(const Diagnostics& ds) {
  std::vector<std::string> out;
  auto word = [](Severity s) {
    return s == Severity::kError ? "error: " : s == Severity::kWarning ? "warning: " : "note: ";
  };
  for (const Diagnostic& d : ds) {
    out.push_back(word(d.severity) + d.message + (d.name.empty() ? "" : " [-W" + d.name + "]"));
    for (const Diagnostic& n : d.notes) out.push_back(word(n.severity) + n.message);
  }
  return out;
}

TEST(Readme, HasExamplesOfEveryKind) {
  std::vector<Example> ex = examples();
  int good = 0, bad = 0;
  for (const Example& e : ex) (e.kind.find("good") != std::string::npos ? good : bad)++;
  EXPECT_GE(good, 8);
  EXPECT_GE(bad, 30);
}

TEST(Readme, EveryExampleBehavesAsDocumented) {
  for (const Example& e : examples()) {
    SCOPED_TRACE("grammar/README.md:" + std::to_string(e.line) + "\n" + e.text);
    if (e.kind.rfind("formula", 0) == 0) {
      std::string text = e.text;
      while (!text.empty() && text.back() == '\n') text.pop_back();
      FormulaParse r = parse_formula(text);
      if (e.kind == "formula good") {
        EXPECT_TRUE(r.formula) << render_to_string(r.diags);
        EXPECT_TRUE(r.diags.empty());
      } else {
        EXPECT_FALSE(r.formula);
        EXPECT_EQ(flatten(r.diags), e.expected) << render_to_string(r.diags);
      }
      continue;
    }
    MissionParse r = parse_mission(std::make_shared<const SourceFile>("example.mission", e.text));
    if (e.kind == "mission good") {
      EXPECT_TRUE(r.mission) << render_to_string(r.diags);
      EXPECT_TRUE(r.diags.empty()) << render_to_string(r.diags);
    } else if (e.kind == "mission warn") {
      EXPECT_TRUE(r.mission) << render_to_string(r.diags);
      EXPECT_EQ(flatten(r.diags), e.expected) << render_to_string(r.diags);
    } else {
      ASSERT_EQ(e.kind, "mission bad");
      EXPECT_FALSE(r.mission);
      EXPECT_FALSE(e.expected.empty()) << "a bad example needs its expected diagnostics";
      EXPECT_EQ(flatten(r.diags), e.expected) << render_to_string(r.diags);
    }
  }
}

}  // namespace
}  // namespace vrpc::spec
