// Statistical tests of `vrpc compile` over fixed seeds: on the paper's maps
// and tasks, every returned lasso is collision-free (loop closure included)
// and its word, recomputed here from the map, satisfies the task by LTL
// semantics and is accepted by the bundle's NBA.
#include "compiler/pipeline/compile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compiler/automata/hoa.h"
#include "compiler/spec/parse.h"
#include "compiler/world/task_labeling.h"
#include "compiler/world/map_loader.h"
#include "compiler/world/world.h"
#include "verify/bundle_check.h"
#include "verify/lasso_semantics.h"
#include "verify/lasso_word.h"
#include "verify/word_acceptance.h"

namespace vrpc::pipeline {
namespace {

std::string src(const std::string& rel) { return std::string(VRPC_SOURCE_DIR) + "/" + rel; }

/// Writes a mission file into the build tree and returns its path.
std::string write_mission(const std::string& name, const std::string& body) {
  std::string path = std::string(VRPC_BINARY_DIR) + "/" + name;
  std::ofstream(path) << "map \"" << src("maps/hospital.yaml") << "\"\n" << body;
  return path;
}

struct Case {
  const char* spec;
  const char* map;
};

class CompileOnMaps : public ::testing::TestWithParam<Case> {};

TEST_P(CompileOnMaps, LassosAreCollisionFreeAndSatisfyTheTask) {
  const Case c = GetParam();
  for (int seed = 1; seed <= 5; ++seed) {
    CompileOptions o;
    o.spec_path = src(c.spec);
    o.map_path = src(c.map);
    o.params.seed = seed;
    o.termination = {12000, 60};
    CompileResult r = compile(o);
    ASSERT_EQ(r.outcome, Outcome::kBundle) << c.spec << " on " << c.map << " seed " << seed
                                           << ": " << render_to_string(r.diags) << r.explanation;
    const bundle::Bundle& b = *r.bundle;

    world::MapParse mp = world::load_map(SourceFile::read(src(c.map)));
    ASSERT_TRUE(mp.map);
    world::World w(std::move(*mp.map));
    automata::HoaParse hp = automata::parse_hoa(std::make_shared<const SourceFile>("nba", b.nba_hoa));
    ASSERT_TRUE(hp.nba) << render_to_string(hp.diags);
    world::TaskLabeling lab(w, hp.nba->aps);

    auto pt = [](const bundle::Step& s) { return world::Point{s.at.x, s.at.y}; };
    ASSERT_FALSE(b.lasso.prefix.empty());
    ASSERT_FALSE(b.lasso.suffix.empty());
    EXPECT_TRUE(w.is_free(pt(b.lasso.prefix[0])));
    for (std::size_t i = 0; i + 1 < b.lasso.prefix.size(); ++i)
      EXPECT_TRUE(w.is_motion_free(pt(b.lasso.prefix[i]), pt(b.lasso.prefix[i + 1])))
          << "prefix segment " << i;
    const std::size_t n = b.lasso.suffix.size();
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_TRUE(w.is_motion_free(pt(b.lasso.suffix[i]), pt(b.lasso.suffix[(i + 1) % n])))
          << "suffix segment " << i << (i + 1 == n ? " (loop closure)" : "");
    // The word recomputed from the map (verify's definition, not the planner's).
    const automata::LassoWord word = verify::lasso_word(b.lasso, lab).word;
    spec::MissionParse m = spec::parse_mission(SourceFile::read(src(c.spec)));
    ASSERT_TRUE(m.mission);
    EXPECT_TRUE(verify::holds(m.mission->task, word)) << "seed " << seed;
    EXPECT_TRUE(verify::accepts(*hp.nba, word)) << "seed " << seed;
    EXPECT_FALSE(b.subgoals.empty());
    EXPECT_GT(b.lasso.cost, 0);
    // And the independent verifier accepts the bundle.
    // One file per case: ctest runs the three cases in parallel processes, and
    // a shared path let one case verify another's bundle against its own map.
    std::string path = std::string(VRPC_BINARY_DIR) + "/compile_test_bundle_" +
                       std::filesystem::path(c.spec).stem().string() + "_" +
                       std::filesystem::path(c.map).stem().string() + ".json";
    bundle::write_bundle(path, b);
    verify::BundleCheck vc = verify::verify_bundle_file(path, src(c.spec), src(c.map));
    ASSERT_TRUE(vc.verdict) << render_to_string(vc.diags);
    std::string bad;
    for (const std::string& x : vc.verdict->violations) bad += x + "\n";
    EXPECT_TRUE(vc.verdict->ok()) << bad;
  }
}

INSTANTIATE_TEST_SUITE_P(PaperMissions, CompileOnMaps,
                         ::testing::Values(Case{"specs/hospital.mission", "maps/hospital.yaml"},
                                           Case{"specs/hospital.mission", "maps/hospital_large.yaml"},
                                           Case{"specs/lab.mission", "maps/lab.yaml"}));

TEST(Compile, UnknownNamesAreLocatedErrorsWithTheKnownNames) {
  std::string path = write_mission("bad_names.mission", "task G F dotor & F nurse^{Q}\n");
  CompileOptions o;
  o.spec_path = path;
  CompileResult r = compile(o);
  EXPECT_EQ(r.outcome, Outcome::kError);
  std::string text = render_to_string(r.diags);
  EXPECT_NE(text.find("unknown name 'dotor'; regions are A, B, C, D"), std::string::npos) << text;
  EXPECT_NE(text.find("did you mean 'doctor'?"), std::string::npos) << text;
  EXPECT_NE(text.find("no region named 'Q'"), std::string::npos) << text;
}

TEST(Compile, UnsatisfiableTaskIsANegativeAnswer) {
  std::string path = write_mission("unsat.mission", "task G !A & F A\n");
  CompileOptions o;
  o.spec_path = path;
  CompileResult r = compile(o);
  EXPECT_EQ(r.outcome, Outcome::kNoPlan);
  EXPECT_EQ(r.status, planner::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("unsatisfiable"), std::string::npos);
}

}  // namespace
}  // namespace vrpc::pipeline
