// parse_mission: the paper's two specs, the Mission fields, recovery.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "compiler/ltl/print.h"
#include "compiler/spec/parse.h"

namespace vrpc::spec {
namespace {

using ltl::Formula;

Formula ap(const char* n) {
  return Formula::ap(n);
}

MissionParse parse_text(const std::string& text, const std::string& path = "t.mission") {
  return parse_mission(std::make_shared<const SourceFile>(path, text));
}

std::string spelled(const Mission& m, Span s) {
  return m.source->text().substr(s.begin, s.end - s.begin);
}

TEST(Mission, HospitalAsInThePaper) {
  MissionParse r =
      parse_mission(SourceFile::read(std::string(VRPC_SOURCE_DIR) + "/specs/hospital.mission"));
  ASSERT_TRUE(r.mission) << render_to_string(r.diags);
  EXPECT_TRUE(r.diags.empty());
  const Mission& m = *r.mission;
  EXPECT_EQ(m.name, "hospital");
  EXPECT_EQ(m.map, "../maps/hospital.yaml");
  EXPECT_EQ(spelled(m, m.map_span), "\"../maps/hospital.yaml\"");
  Formula nurse = Formula::G(Formula::F(Formula::object("nurse", ap("A"))));
  Formula doctor = Formula::G(Formula::F(Formula::object("doctor", Formula::Or(ap("B"), ap("C")))));
  Formula can = Formula::G(Formula::F(ap("can")));
  EXPECT_EQ(m.task, Formula::And({nurse, doctor, can}));
  ASSERT_EQ(m.conjuncts.size(), 4u);  // duplicates kept, in source order
  EXPECT_EQ(m.conjuncts[0].formula, nurse);
  EXPECT_EQ(m.conjuncts[1].formula, doctor);
  EXPECT_EQ(m.conjuncts[2].formula, can);
  EXPECT_EQ(m.conjuncts[3].formula, nurse);
  EXPECT_EQ(spelled(m, m.conjuncts[1].span), "□◇doctor^{B∨C}");
  EXPECT_EQ(spelled(m, m.task_span), "□◇nurse^{A} ∧ □◇doctor^{B∨C} ∧ □◇can ∧ □◇nurse^{A}");
  // The file is already canonical.
  EXPECT_EQ(format_mission(m), m.source->text());
}

TEST(Mission, LabAsInThePaper) {
  MissionParse r =
      parse_mission(SourceFile::read(std::string(VRPC_SOURCE_DIR) + "/specs/lab.mission"));
  ASSERT_TRUE(r.mission) << render_to_string(r.diags);
  const Mission& m = *r.mission;
  EXPECT_EQ(m.name, "lab");
  EXPECT_EQ(m.map, "../maps/lab.yaml");
  Formula human = Formula::object("human", Formula::Or(ap("B"), ap("A")));
  auto then = [&](Formula a, Formula rest) {
    return Formula::F(Formula::And(a, Formula::X(rest)));
  };
  Formula water_first = then(ap("water"), then(ap("bag"), Formula::F(human)));
  Formula bag_first = then(ap("bag"), then(ap("water"), Formula::F(human)));
  EXPECT_EQ(m.task, Formula::Or(water_first, bag_first));
  ASSERT_EQ(m.conjuncts.size(), 1u);
  EXPECT_EQ(m.conjuncts[0].formula, m.task);
  EXPECT_EQ(format_mission(m), m.source->text());
}

TEST(Mission, NameDefaultsToTheFileStem) {
  MissionParse r = parse_text("task F a\n", "some/dir/delivery.mission");
  ASSERT_TRUE(r.mission);
  EXPECT_EQ(r.mission->name, "delivery");
  EXPECT_FALSE(r.mission->map);
}

TEST(Mission, DefinitionsExpandAndCountUses) {
  MissionParse r = parse_text(
      "let near = B | A\nlet fetch = F water\nlet both = $fetch & F human^{$near}\n"
      "task $both & $fetch\n");
  ASSERT_TRUE(r.mission) << render_to_string(r.diags);
  const Mission& m = *r.mission;
  ASSERT_EQ(m.definitions.size(), 3u);
  EXPECT_EQ(m.definitions[0].name, "near");
  EXPECT_EQ(m.definitions[1].uses, 2u);
  EXPECT_EQ(spelled(m, m.definitions[2].name_span), "both");
  Formula human = Formula::F(Formula::object("human", Formula::Or(ap("A"), ap("B"))));
  EXPECT_EQ(m.task, Formula::And(Formula::F(ap("water")), human));
  ASSERT_EQ(m.conjuncts.size(), 2u);  // a use of a definition is one conjunct
  EXPECT_EQ(spelled(m, m.conjuncts[0].span), "$both");
}

TEST(Mission, ConjunctsFlattenThroughParentheses) {
  MissionParse r = parse_text("task (F a & (G b)) & (c | d) & F a\n");
  ASSERT_TRUE(r.mission);
  std::vector<std::string> spans;
  for (const Conjunct& c : r.mission->conjuncts) spans.push_back(spelled(*r.mission, c.span));
  EXPECT_EQ(spans, (std::vector<std::string>{"F a", "(G b)", "(c | d)", "F a"}));
}

TEST(Mission, WarningsDoNotBlock) {
  MissionParse r = parse_text("let unused = F b\ntask F a\n");
  ASSERT_TRUE(r.mission);
  ASSERT_EQ(r.diags.list().size(), 1u);
  EXPECT_EQ(r.diags.list()[0].name, "unused-definition");
  RenderOptions quiet;
  quiet.disabled = {"unused-definition"};
  EXPECT_EQ(render_to_string(r.diags, quiet), "");
}

TEST(Mission, SeveralErrorsPerRun) {
  MissionParse r = parse_text(
      "mission m\n"
      "let a = F (x &\n"
      "tsak G a\n"
      "let b = G y z\n"
      "map hospital\n"
      "task $a & $c\n");
  EXPECT_FALSE(r.mission);
  std::vector<std::string> msgs;
  for (const Diagnostic& d : r.diags) msgs.push_back(d.message);
  EXPECT_EQ(msgs, (std::vector<std::string>{
                      // `tsak` continues the formula left open by `&`.
                      "expected ')' to close '(' at 2:11, found 'G'",
                      "expected a binary operator or end of line, found name 'z'",
                      "expected a quoted map path after 'map' (map \"../maps/x.yaml\"), found "
                      "name 'hospital'",
                      "unknown definition '$c'",
                  }));
}

TEST(Mission, NeverCrashesOnGarbage) {
  std::mt19937 rng(1);
  const std::string alphabet = "ab FGXU()^{}$\"\\&|!-><=#\n\t\xff\xc3\xa9□◇letaskmp0";
  for (int i = 0; i < 2000; ++i) {
    std::string text;
    int n = static_cast<int>(rng() % 80);
    for (int k = 0; k < n; ++k) text += alphabet[rng() % alphabet.size()];
    MissionParse r = parse_text(text);
    if (r.mission) {
      EXPECT_FALSE(r.diags.has_errors());
      std::string f = format_mission(*r.mission);
      MissionParse again = parse_text(f);
      ASSERT_TRUE(again.mission) << text << "\n---\n" << f;
      EXPECT_EQ(again.mission->task, r.mission->task);
    } else {
      EXPECT_TRUE(r.diags.has_errors()) << text;
    }
    (void)render_to_string(r.diags);
    (void)parse_formula(text);
  }
}

}  // namespace
}  // namespace vrpc::spec

namespace vrpc::spec {
namespace {

TEST(Mission, ExamplesParseCleanly) {
  int n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(VRPC_SOURCE_DIR) + "/examples")) {
    if (e.path().extension() != ".mission") continue;
    ++n;
    MissionParse r = parse_mission(SourceFile::read(e.path().string()));
    ASSERT_TRUE(r.mission) << e.path() << "\n" << render_to_string(r.diags);
    EXPECT_TRUE(r.diags.empty()) << render_to_string(r.diags);
    // (fetch_then_deliver is in Promela spelling on purpose, so not canonical.)
    std::string once = format_mission(*r.mission);
    MissionParse again = parse_mission(std::make_shared<const SourceFile>("x.mission", once));
    ASSERT_TRUE(again.mission);
    EXPECT_EQ(format_mission(*again.mission), once);
    EXPECT_EQ(again.mission->task, r.mission->task);
  }
  EXPECT_GE(n, 3);
}

}  // namespace
}  // namespace vrpc::spec
