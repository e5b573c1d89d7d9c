// Statistical tests of `vrpc compile` over fixed seeds: on the paper's maps
#include <fstream>
// and tasks, every returned lasso is collision-free (loop closure included)
// and its word, recomputed here from the map, satisfies the task by LTL
// semantics and is accepted by the bundle's NBA.
#include "compiler/pipeline/compile.h"

#include <gtest/gtest.h>

#include "compiler/automata/hoa.h"
#include "compiler/spec/parse.h"
#include "compiler/world/labeling.h"
#include "compiler/world/map_loader.h"
#include "compiler/world/world.h"
#include "verify/bundle_check.h"
#include "verify/lasso_semantics.h"
#include "verify/word_acceptance.h"

namespace vrpc::pipeline {
namespace {

std::string src(const std::string& rel) { return std::string(VRPC_SOURCE_DIR) + "/" + rel; }

/// The word of a path by the documented definition (docs/BUNDLE.md): L(x0),
/// then per segment the labels of its pieces (the first skipped when equal
/// to the label at its start, the last when equal to the label at its end)
/// and the label at its end.
void append_segment(const world::Labeling& lab, world::Point a, world::Point b,
                    std::vector<automata::Letter>& out) {
  world::Label la = lab.label_at(a), lb = lab.label_at(b);
  if (!(a == b)) {
    std::vector<world::LabelChange> ch = lab.label_changes(a, b);
    for (std::size_t j = 0; j < ch.size(); ++j) {
      if (j == 0 && ch[j].label == la) continue;
      if (j + 1 == ch.size() && ch[j].label == lb) continue;
      out.push_back(ch[j].label);
    }
  }
  out.push_back(lb);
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
    world::Labeling lab(w, hp.nba->aps);

    auto pt = [](const bundle::Step& s) { return world::Point{s.at.x, s.at.y}; };
    ASSERT_FALSE(b.lasso.prefix.empty());
    ASSERT_FALSE(b.lasso.suffix.empty());
    automata::LassoWord word;
    word.aps = hp.nba->aps;
    word.prefix.push_back(lab.label_at(pt(b.lasso.prefix[0])));
    EXPECT_TRUE(w.is_free(pt(b.lasso.prefix[0])));
    for (std::size_t i = 0; i + 1 < b.lasso.prefix.size(); ++i) {
      EXPECT_TRUE(w.is_motion_free(pt(b.lasso.prefix[i]), pt(b.lasso.prefix[i + 1])))
          << "prefix segment " << i;
      append_segment(lab, pt(b.lasso.prefix[i]), pt(b.lasso.prefix[i + 1]), word.prefix);
    }
    const std::size_t n = b.lasso.suffix.size();
    for (std::size_t i = 0; i < n; ++i) {
      world::Point a = pt(b.lasso.suffix[i]), d = pt(b.lasso.suffix[(i + 1) % n]);
      EXPECT_TRUE(w.is_motion_free(a, d)) << "suffix segment " << i << (i + 1 == n ? " (loop closure)" : "");
      append_segment(lab, a, d, word.cycle);
    }
    spec::MissionParse m = spec::parse_mission(SourceFile::read(src(c.spec)));
    ASSERT_TRUE(m.mission);
    EXPECT_TRUE(verify::holds(m.mission->task, word)) << "seed " << seed;
    EXPECT_TRUE(verify::accepts(*hp.nba, word)) << "seed " << seed;
    EXPECT_FALSE(b.subgoals.empty());
    EXPECT_GT(b.lasso.cost, 0);
    // And the independent verifier accepts the bundle.
    std::string path = std::string(VRPC_BINARY_DIR) + "/compile_test_bundle.json";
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
  std::string path = std::string(VRPC_BINARY_DIR) + "/bad_names.mission";
  {
    std::ofstream f(path);
    f << "map \"" << src("maps/hospital.yaml") << "\"\ntask G F dotor & F nurse^{Q}\n";
  }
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
  std::string path = std::string(VRPC_BINARY_DIR) + "/unsat.mission";
  {
    std::ofstream f(path);
    f << "map \"" << src("maps/hospital.yaml") << "\"\ntask G !A & F A\n";
  }
  CompileOptions o;
  o.spec_path = path;
  CompileResult r = compile(o);
  EXPECT_EQ(r.outcome, Outcome::kNoPlan);
  EXPECT_EQ(r.status, planner::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("unsatisfiable"), std::string::npos);
}

}  // namespace
}  // namespace vrpc::pipeline
