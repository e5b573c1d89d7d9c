#include "compiler/bundle/bundle.h"

#include <gtest/gtest.h>

namespace vrpc::bundle {
namespace {

Bundle sample() {
  Bundle b;
  b.generator = "vrpc test";
  b.spec = {"specs/x.mission", std::string(64, 'a')};
  b.spec_text = "task G F a\n";
  b.map = {"maps/x.yaml", std::string(64, 'b')};
  b.task = "GFa";
  b.propositions = {{"a", "region", "", ""}, {"doctor^{B | C}", "object", "doctor", "B | C"}};
  b.nba_hoa = "HOA: v1\n--BODY--\n--END--\n";
  b.lasso.prefix = {{{0, 0}, 1}, {{1, 2}, 0}};
  b.lasso.suffix = {{{1, 2}, 0}, {{2, 2}, 1}};
  b.lasso.prefix_cost = 2.236;
  b.lasso.suffix_cost = 2;
  b.lasso.cost = 4.236;
  Subgoal g;
  g.index = 0;
  g.phase = "prefix";
  g.from = 1;
  g.to = 0;
  g.edges = {{1, 0}};
  g.guard = "a";
  g.fired = {{1, 0, "a", 2, {1, 2}}};
  g.targets = {{"region", "a", "", {1, 2}}};
  g.avoid = {"c"};
  g.start = {0, 0};
  g.locate = {1, 2};
  g.path = {{0, 0}, {1, 2}};
  b.subgoals = {g};
  b.planner.status = "exact";
  b.planner.params = {{"beta", 1}, {"seed", 3}};
  b.planner.stats = {{"iterations", 100}};
  b.planner.history = {{10, 0.01, 5}, {50, 0.02, 4.236}};
  return b;
}

BundleRead read(const std::string& text) {
  return parse_bundle(std::make_shared<const SourceFile>("b.json", text));
}

TEST(Bundle, RoundTripsThroughJson) {
  Bundle b = sample();
  std::string j = to_json(b);
  BundleRead r = read(j);
  ASSERT_TRUE(r.bundle) << render_to_string(r.diags);
  EXPECT_EQ(to_json(*r.bundle), j);
  EXPECT_EQ(r.bundle->subgoals[0].targets[0].name, "a");
  EXPECT_EQ(r.bundle->propositions[1].binding, "B | C");
  ASSERT_EQ(r.bundle->subgoals[0].fired.size(), 1u);
  EXPECT_EQ(r.bundle->subgoals[0].fired[0].letter, 2);
  EXPECT_EQ(r.bundle->subgoals[0].fired[0].guard, "a");
}

TEST(Bundle, ReadsBundlesWrittenBeforeFiredEdgesWereRecorded) {
  // `subgoals[].fired` is optional: older bundles (same version) lack it.
  std::string j = to_json(sample());
  std::size_t a = j.find("\"fired\"");
  std::size_t b = j.find("\"targets\"");
  ASSERT_NE(a, std::string::npos);
  j.erase(a, b - a);
  BundleRead r = read(j);
  ASSERT_TRUE(r.bundle) << render_to_string(r.diags);
  EXPECT_TRUE(r.bundle->subgoals[0].fired.empty());
  EXPECT_EQ(r.bundle->subgoals[0].edges.size(), 1u);
  // A present but malformed list is an error naming the field.
  std::string bad = to_json(sample());
  bad.replace(bad.find("\"letter\": 2"), 11, "\"letter\": \"x\"");
  EXPECT_NE(render_to_string(read(bad).diags).find("subgoals[0].fired[0].letter"), std::string::npos);
}

TEST(Bundle, RejectsOtherFormatsVersionsAndBadFields) {
  std::string j = to_json(sample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = j;
    s.replace(s.find(from), from.size(), to);
    return render_to_string(read(s).diags);
  };
  EXPECT_NE(with("\"vrpc-bundle\"", "\"other\"").find("'format' is 'other', expected 'vrpc-bundle'"),
            std::string::npos);
  EXPECT_NE(with("\"version\": 1", "\"version\": 7").find("this vrpc reads version 1"),
            std::string::npos);
  EXPECT_NE(with("\"task\": \"GFa\"", "\"task\": 3").find("'task' must be a string"),
            std::string::npos);
  EXPECT_NE(with("\"locate\": [", "\"locat\": [").find("'subgoals[0].locate' is missing"),
            std::string::npos);
  EXPECT_NE(with("\"seed\": 3.0", "\"seed\": \"three\"").find("planner.params.seed"),
            std::string::npos);
  EXPECT_NE(with("\"iterations\": 100.0", "\"iterations\": []").find("planner.stats.iterations"),
            std::string::npos);
  std::string broken = render_to_string(read("{\n  \"format\": \n").diags);
  EXPECT_NE(broken.find("b.json:"), std::string::npos);
  EXPECT_NE(broken.find("not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace vrpc::bundle

#include <fstream>
#include <nlohmann/json.hpp>

namespace vrpc::bundle {
namespace {

/// Every `required` list of the committed JSON Schema is satisfied by what
/// the writer emits (object by object), and enums hold: schema and writer
/// cannot drift apart silently.
void check_required(const nlohmann::json& schema, const nlohmann::json& value,
                    const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* s = &schema;
  if (s->contains("$ref")) {
    std::string ref = (*s)["$ref"].get<std::string>();  // "#/$defs/name"
    s = &root["$defs"][ref.substr(ref.rfind('/') + 1)];
  }
  if (s->contains("const")) {
    EXPECT_EQ(value, (*s)["const"]) << path;
  }
  if (s->contains("enum")) {
    bool found = false;
    for (const auto& e : (*s)["enum"]) found = found || e == value;
    EXPECT_TRUE(found) << path << " = " << value;
  }
  if (s->contains("required")) {
    for (const auto& k : (*s)["required"]) {
      EXPECT_TRUE(value.contains(k.get<std::string>())) << path << "." << k;
    }
  }
  if (s->contains("properties") && value.is_object())
    for (auto it = (*s)["properties"].begin(); it != (*s)["properties"].end(); ++it)
      if (value.contains(it.key())) check_required(*it, value[it.key()], root, path + "." + it.key());
  if (s->contains("items") && value.is_array() && (*s)["items"].is_object())
    for (std::size_t i = 0; i < value.size(); ++i)
      check_required((*s)["items"], value[i], root, path + "[" + std::to_string(i) + "]");
}

TEST(Bundle, WriterFollowsTheCommittedSchema) {
  std::ifstream in(std::string(VRPC_SOURCE_DIR) + "/docs/bundle.schema.json");
  ASSERT_TRUE(in) << "docs/bundle.schema.json";
  nlohmann::json schema = nlohmann::json::parse(in);
  nlohmann::json written = nlohmann::json::parse(to_json(sample()));
  check_required(schema, written, schema, "bundle");
}

}  // namespace
}  // namespace vrpc::bundle
