// Issue 17, "one semantics from compile to run": compile, verify and lint
// give one answer. Each case was a reproduction on the code before the fix
// (a bundle verify rejected, a plan on a proposition verify could not see,
// a start the tools ignored); every mission shipped under specs/ and
// examples/ compiles and verifies.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compiler/pipeline/compile.h"
#include "verify/bundle_check.h"
#include "verify/lint.h"

namespace vrpc::pipeline {
namespace {

std::string src(const std::string& rel) { return std::string(VRPC_SOURCE_DIR) + "/" + rel; }

/// Writes `mission m / map "<maps/map>" / task <task>` into the build tree.
std::string mission(const std::string& name, const std::string& map, const std::string& task) {
  std::string path = std::string(VRPC_BINARY_DIR) + "/one_semantics_" + name + ".mission";
  std::ofstream(path) << "mission m\nmap \"" << src("maps/" + map) << "\"\ntask " << task << "\n";
  return path;
}

CompileResult compile_seeded(const std::string& spec, int seed, std::uint64_t iterations = 5000) {
  CompileOptions o;
  o.spec_path = spec;
  o.params.seed = seed;
  o.termination = {iterations, 60};
  return compile(o);
}

/// Writes the bundle next to the spec and verifies it; the verdict's lines.
verify::BundleVerdict verified(const CompileResult& r, const std::string& spec) {
  std::string path = spec + ".bundle.json";
  bundle::write_bundle(path, *r.bundle);
  verify::BundleCheck c = verify::verify_bundle_file(path);
  EXPECT_TRUE(c.verdict) << render_to_string(c.diags);
  return c.verdict.value_or(verify::BundleVerdict{});
}

std::string lines(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += x + "\n";
  return s;
}

/// Compiles on seeds 1..3 and expects every bundle to verify.
void compiles_and_verifies(const std::string& spec) {
  for (int seed = 1; seed <= 3; ++seed) {
    CompileResult r = compile_seeded(spec, seed);
    ASSERT_EQ(r.outcome, Outcome::kBundle) << spec << " seed " << seed << ": "
                                           << render_to_string(r.diags) << r.explanation;
    verify::BundleVerdict v = verified(r, spec);
    EXPECT_TRUE(v.ok()) << spec << " seed " << seed << ":\n" << lines(v.violations);
  }
}

TEST(OneSemantics, SubgoalGuardIsOneCubeTrueWhereItFires) {
  // The doctor is in B: its edge's guard `doctor & !(B & C)` is satisfied
  // there by the cube `doctor & !C`; the old guard joined literals of both
  // cubes and of a folded step into `doctor & !B & !C`, false at the doctor.
  std::string spec = mission("guard", "hospital.yaml", "G F doctor & G !(B & C)");
  compiles_and_verifies(spec);
  CompileResult r = compile_seeded(spec, 1);
  ASSERT_EQ(r.outcome, Outcome::kBundle);
  for (const bundle::Subgoal& g : r.bundle->subgoals) {
    EXPECT_NE(g.guard, "doctor & !B & !C");
    EXPECT_EQ(g.fired.size(), g.edges.size());
  }
}

TEST(OneSemantics, TheStartOfASubgoalIsNotHeldToTheAvoidSetItLeavesInto) {
  // Subgoal 1 starts in B, where subgoal 0 fired; its first piece is the
  // letter already read there, not a new one.
  compiles_and_verifies(mission("avoid", "hospital.yaml", "G F A & G F B & G (B -> X !C)"));
}

void explores_with_one_answer(const std::string& spec, const std::string& prop) {
  for (int seed = 1; seed <= 3; ++seed) {
    CompileResult r = compile_seeded(spec, seed);
    ASSERT_EQ(r.outcome, Outcome::kBundle) << r.explanation;
    EXPECT_EQ(r.explored, std::vector<std::string>{prop});
    bool relies = false;
    for (const bundle::Subgoal& g : r.bundle->subgoals) relies = relies || g.relies_on_exploration;
    EXPECT_TRUE(relies);
    verify::BundleVerdict v = verified(r, spec);
    EXPECT_TRUE(v.ok()) << lines(v.violations);
    EXPECT_NE(lines(v.notes).find("planned by exploration: " + prop), std::string::npos)
        << lines(v.notes);
  }
  Diagnostics d = verify::lint_mission(spec);
  EXPECT_FALSE(d.has_errors()) << render_to_string(d);
  EXPECT_NE(render_to_string(d).find("[-Wno-qualifying-instance]"), std::string::npos)
      << render_to_string(d);
}

TEST(OneSemantics, APropositionPlannedByExplorationHasOneDefinition) {
  // The only doctor is in B; no water is in A.
  explores_with_one_answer(mission("explore_doctor", "hospital.yaml", "F doctor^{!B}"),
                           "doctor^{!B}");
  explores_with_one_answer(mission("explore_water", "lab.yaml", "F (water^{A} & X F B)"),
                           "water^{A}");
}

TEST(OneSemantics, AStartTheTaskForbidsIsInfeasibleForEveryTool) {
  // The original examples: the robot starts in the corridor D.
  for (const char* f : {"tests/pipeline/data/patrol_start_in_d.mission",
                        "tests/pipeline/data/fetch_then_deliver_start_in_d.mission"}) {
    CompileResult r = compile_seeded(src(f), 1);
    EXPECT_EQ(r.outcome, Outcome::kNoPlan) << f;
    EXPECT_EQ(r.status, planner::PlanStatus::kInfeasible) << f;
    EXPECT_NE(r.explanation.find("the start's label {D} is refused by the automaton's initial state"),
              std::string::npos)
        << r.explanation;
    std::string lint = render_to_string(verify::lint_mission(src(f)));
    EXPECT_NE(lint.find("error: the task cannot hold from the robot's start: the start's label {D} "
                        "is refused"),
              std::string::npos)
        << lint;
  }
}

TEST(OneSemantics, EveryShippedMissionCompilesAndVerifies) {
  int n = 0;
  for (const char* dir : {"specs", "examples"})
    for (const auto& e : std::filesystem::directory_iterator(src(dir))) {
      if (e.path().extension() != ".mission") continue;
      ++n;
      const std::string spec = e.path().string();
      CompileResult r = compile_seeded(spec, 1, 12000);
      ASSERT_EQ(r.outcome, Outcome::kBundle)
          << spec << ": " << render_to_string(r.diags) << r.explanation;
      verify::BundleVerdict v = verified(r, std::string(VRPC_BINARY_DIR) + "/shipped_" +
                                                e.path().stem().string());
      EXPECT_TRUE(v.ok()) << spec << ":\n" << lines(v.violations);
      Diagnostics d = verify::lint_mission(spec);
      EXPECT_FALSE(d.has_errors()) << render_to_string(d);
    }
  EXPECT_GE(n, 6);
}

}  // namespace
}  // namespace vrpc::pipeline
