// vrpc verify on bundles: the planner's bundles pass; hand-made bad ones (a
// segment through a wall, a tampered lasso that violates the task, a stale
// hash, a wrong binding) are each caught with their message.
#include "verify/bundle_check.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "compiler/bundle/bundle.h"
#include "compiler/pipeline/compile.h"

namespace vrpc::verify {
namespace {

using nlohmann::json;

std::string src(const std::string& rel) { return std::string(VRPC_SOURCE_DIR) + "/" + rel; }
std::string tmp(const std::string& name) { return std::string(VRPC_BINARY_DIR) + "/" + name; }

/// Compiles `spec` on `map` (seeded) and returns the bundle as JSON.
json compiled(const char* spec, const char* map, int seed) {
  pipeline::CompileOptions o;
  o.spec_path = src(spec);
  o.map_path = src(map);
  o.params.seed = seed;
  o.termination = {6000, 60};
  pipeline::CompileResult r = pipeline::compile(o);
  EXPECT_EQ(r.outcome, pipeline::Outcome::kBundle) << r.explanation;
  return json::parse(bundle::to_json(*r.bundle));
}

BundleVerdict check(const json& b, const std::string& name) {
  std::string path = tmp(name);
  std::ofstream(path) << b.dump(2);
  BundleCheck c = verify_bundle_file(path);
  EXPECT_TRUE(c.verdict) << render_to_string(c.diags);
  return c.verdict.value_or(BundleVerdict{});
}

std::string all(const BundleVerdict& v) {
  std::string s;
  for (const std::string& x : v.violations) s += x + "\n";
  return s;
}

TEST(VerifyBundle, PlannerBundlesPass) {
  for (int seed = 1; seed <= 3; ++seed) {
    for (auto [spec, map] : {std::pair{"specs/hospital.mission", "maps/hospital.yaml"},
                             std::pair{"specs/hospital.mission", "maps/hospital_large.yaml"},
                             std::pair{"specs/lab.mission", "maps/lab.yaml"}}) {
      BundleVerdict v = check(compiled(spec, map, seed), "ok.json");
      EXPECT_TRUE(v.ok()) << spec << " on " << map << " seed " << seed << ":\n" << all(v);
      EXPECT_GE(v.passed.size(), 5u);
    }
  }
}

TEST(VerifyBundle, SegmentThroughAWall) {
  json b = compiled("specs/hospital.mission", "maps/hospital.yaml", 1);
  // Between rooms A and B runs a wall at x = 6; put a waypoint in it.
  b["lasso"]["prefix"][1]["x"] = 6.0;
  b["lasso"]["prefix"][1]["y"] = 6.0;
  std::string v = all(check(b, "wall.json"));
  EXPECT_NE(v.find("collision: prefix segment 0 from"), std::string::npos) << v;
  EXPECT_NE(v.find("hits an obstacle or wall near"), std::string::npos) << v;
}

TEST(VerifyBundle, TamperedLassoViolatesTheTask) {
  json b = compiled("specs/hospital.mission", "maps/hospital.yaml", 1);
  // Stay at the accepting point forever: the nurse is never visited again.
  b["lasso"]["suffix"] = json::array({b["lasso"]["suffix"][0]});
  std::string v = all(check(b, "tampered.json"));
  EXPECT_NE(v.find("the lasso's word violates 'GFnurse^{A}': 'nurse^{A}' never holds on the "
                   "suffix cycle"),
            std::string::npos)
      << v;
}

TEST(VerifyBundle, StaleHash) {
  json b = compiled("specs/hospital.mission", "maps/hospital.yaml", 1);
  b["map"]["sha256"] = std::string(64, '0');
  std::string v = all(check(b, "stale.json"));
  EXPECT_NE(v.find("stale: the map"), std::string::npos) << v;
  EXPECT_NE(v.find("changed since the bundle was compiled"), std::string::npos) << v;
}

TEST(VerifyBundle, WrongBinding) {
  json b = compiled("specs/hospital.mission", "maps/hospital_large.yaml", 1);
  // doctor^{B | C}: doctor_1 is in C; doctor_2 stands in hall H upstairs.
  bool changed = false;
  for (json& g : b["subgoals"])
    for (json& t : g["targets"])
      if (t["name"] == "doctor_1") t["name"] = "doctor_2", changed = true;
  ASSERT_TRUE(changed);
  std::string v = all(check(b, "binding.json"));
  EXPECT_NE(v.find("wrong binding:"), std::string::npos) << v;
  EXPECT_NE(v.find("targets 'doctor_2' at (24.000, 13.000) for 'doctor^{B | C}', but it is not "
                   "in B | C"),
            std::string::npos)
      << v;
}

TEST(VerifyBundle, BrokenChainAndMalformedBundle) {
  json b = compiled("specs/hospital.mission", "maps/hospital.yaml", 1);
  b["subgoals"][1]["from"] = 7;
  std::string v = all(check(b, "chain.json"));
  EXPECT_NE(v.find("subgoal 1 starts in NBA state 7"), std::string::npos) << v;
  // A subgoal claiming to fire where its guard does not hold (the start, in D).
  json moved = compiled("specs/hospital.mission", "maps/hospital.yaml", 1);
  moved["subgoals"][0]["locate"] = moved["subgoals"][0]["start"];
  moved["subgoals"][0]["path"] = json::array({moved["subgoals"][0]["start"]});
  std::string u = all(check(moved, "locate.json"));
  EXPECT_NE(u.find("subgoal 0 fires at (1.000, 1.500) where the lasso's word reads {}, which does "
                   "not satisfy"),
            std::string::npos)
      << u;
  std::ofstream(tmp("bad.json")) << "{\"format\": \"vrpc-bundle\", \"version\": 3}";
  BundleCheck c = verify_bundle_file(tmp("bad.json"));
  EXPECT_FALSE(c.verdict);
  EXPECT_NE(render_to_string(c.diags).find("this vrpc reads version 1"), std::string::npos);
}

/// Compiles a task given inline on the hospital map.
json compiled_task(const std::string& name, const std::string& task, int seed) {
  std::string path = tmp(name + ".mission");
  std::ofstream(path) << "mission m\nmap \"" << src("maps/hospital.yaml") << "\"\ntask " << task << "\n";
  pipeline::CompileOptions o;
  o.spec_path = path;
  o.params.seed = seed;
  o.termination = {5000, 60};
  pipeline::CompileResult r = pipeline::compile(o);
  EXPECT_EQ(r.outcome, pipeline::Outcome::kBundle) << r.explanation;
  return json::parse(bundle::to_json(*r.bundle));
}

TEST(VerifyBundle, SubgoalsAreReadLetterByLetterOnTheWord) {
  // Subgoal 0 goes from the corridor D into room B; subgoal 1 leaves B for A.
  json b = compiled_task("run", "G F A & G F B & G (B -> X !C)", 1);
  ASSERT_TRUE(check(b, "run_ok.json").ok()) << all(check(b, "run_ok.json"));
  ASSERT_GE(b["subgoals"].size(), 2u);
  ASSERT_EQ(b["subgoals"][0]["guard"], "B");
  // The start's letter {D} is read while subgoal 0 of `D U B` waits in the
  // initial state (and so are the corridor's): D may not be avoided.
  json avoid = compiled_task("run_until", "D U B", 1);
  ASSERT_TRUE(check(avoid, "run_until.json").ok()) << all(check(avoid, "run_until.json"));
  avoid["subgoals"][0]["avoid"] = json::array({"D"});
  std::string v = all(check(avoid, "run_avoid.json"));
  EXPECT_NE(v.find("subgoal 0 passes through 'D' near (1.000, 1.500), which NBA state 0 forbids"),
            std::string::npos)
      << v;
  // A cube that is not the edge's.
  json cube = b;
  cube["subgoals"][0]["fired"][0]["guard"] = "!B";
  v = all(check(cube, "run_cube.json"));
  EXPECT_NE(v.find("subgoal 0 lists '!B' for NBA edge"), std::string::npos) << v;
  EXPECT_NE(v.find("which is not a cube of that edge's guard"), std::string::npos) << v;
  // A guard that does not hold where the subgoal fires.
  json guard = b;
  guard["subgoals"][0]["guard"] = "A";
  v = all(check(guard, "run_guard.json"));
  EXPECT_NE(v.find("subgoal 0 fires at"), std::string::npos) << v;
  EXPECT_NE(v.find("which does not satisfy 'A'"), std::string::npos) << v;
  // A letter index one too early: that letter is read elsewhere and does not fire.
  json early = b;
  early["subgoals"][0]["fired"][0]["letter"] = early["subgoals"][0]["fired"][0]["letter"].get<int>() - 1;
  v = all(check(early, "run_early.json"));
  EXPECT_NE(v.find("subgoal 0 says letter"), std::string::npos) << v;
  // Bundles from before `fired`: the chain is still checked, and a note says
  // what was not.
  json old = b;
  for (json& g : old["subgoals"]) g.erase("fired");
  BundleVerdict ov = check(old, "run_old.json");
  EXPECT_TRUE(ov.ok()) << all(ov);
  ASSERT_EQ(ov.notes.size(), 1u);
  EXPECT_NE(ov.notes[0].find("a bundle from an older vrpc"), std::string::npos) << ov.notes[0];
}

}  // namespace
}  // namespace vrpc::verify
