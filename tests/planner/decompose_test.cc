#include "compiler/planner/decompose.h"

#include <gtest/gtest.h>

#include "compiler/automata/translate.h"
#include "compiler/planner/tl_rrt_star.h"
#include "rect_workspace.h"

namespace vrpc::planner {
namespace {

using ltl::Formula;
using testing::Rect;
using testing::RectWorkspace;

struct Fixture {
  Formula a = Formula::ap("a"), b = Formula::ap("b"), c = Formula::ap("c");
  RectWorkspace ws{Box{{0, 0}, {10, 10}},
                   {{a, Rect{1, 1, 2, 2}}, {b, Rect{8, 8, 9, 9}}, {c, Rect{8, 1, 9, 2}}},
                   {Rect{4, 0, 5, 7}},
                   0.2};
  Lasso plan(Formula f, automata::Nba& nba) {
    nba = automata::translate(f);
    TlRrtStar p(nba, ws, Point{0.5, 0.5});
    EXPECT_EQ(p.solve(Termination{6000}), PlanStatus::kExact) << p.explain();
    return p.best();
  }
};

TEST(Decompose, SequencingGivesOneSubgoalPerVisitInOrder) {
  Fixture fx;
  automata::Nba nba;
  Formula f = Formula::F(Formula::And(fx.a, Formula::F(Formula::And(fx.b, Formula::F(fx.c)))));
  Lasso l = fx.plan(f, nba);
  NbaView view(nba, fx.ws);
  std::vector<Subgoal> gs = decompose(l, view, fx.ws);
  // Prefix: reach a, then b, then c (bits 0, 1, 2 of the workspace's props).
  std::vector<automata::Letter> needed;
  for (const Subgoal& g : gs) {
    if (g.phase != Phase::kPrefix) continue;
    EXPECT_TRUE(g.guard.holds(g.label));
    EXPECT_NE(g.from, g.to);
    EXPECT_EQ(g.path.front().x, g.start.x);
    if (g.guard.pos) needed.push_back(g.guard.pos);
  }
  ASSERT_EQ(needed.size(), 3u);
  EXPECT_EQ(needed[0], 1u);
  EXPECT_EQ(needed[1], 2u);
  EXPECT_EQ(needed[2], 4u);
  // After c the task is done: the suffix holds the accepting state.
  ASSERT_EQ(gs.back().phase, Phase::kSuffix);
  EXPECT_EQ(gs.back().from, gs.back().to);
  EXPECT_TRUE(view.accepting(gs.back().to));
  // Subgoals chain: each starts where the previous one located its target.
  for (std::size_t i = 1; i < gs.size(); ++i) {
    EXPECT_EQ(gs[i].from, gs[i - 1].to);
    EXPECT_EQ(gs[i].start.x, gs[i - 1].locate.x);
  }
}

TEST(Decompose, AvoidSetComesFromTheSelfLoop) {
  Fixture fx;
  automata::Nba nba;
  // !c U a: on the way to a, c is forbidden.
  Formula f = Formula::And(Formula::U(Formula::Not(fx.c), fx.a), Formula::G(Formula::F(fx.b)));
  Lasso l = fx.plan(f, nba);
  NbaView view(nba, fx.ws);
  std::vector<Subgoal> gs = decompose(l, view, fx.ws);
  ASSERT_FALSE(gs.empty());
  EXPECT_EQ(gs[0].phase, Phase::kPrefix);
  EXPECT_TRUE(gs[0].avoid & 4u) << "c must be avoided before a";
  // The suffix repeats: its subgoals come back to the state it started in.
  std::vector<const Subgoal*> suffix;
  for (const Subgoal& g : gs)
    if (g.phase == Phase::kSuffix) suffix.push_back(&g);
  ASSERT_FALSE(suffix.empty());
  EXPECT_EQ(suffix.front()->from, suffix.back()->to);
}

TEST(Decompose, ReplayRejectsAWrongPlan) {
  Fixture fx;
  automata::Nba nba;
  Lasso l = fx.plan(Formula::F(fx.c), nba);
  NbaView view(nba, fx.ws);
  Lasso bad = l;
  bad.prefix.resize(1);  // claims the accepting state at the start
  bad.prefix[0].q = l.prefix.back().q;
  bad.suffix = {bad.prefix[0]};
  EXPECT_THROW(replay(bad, view, fx.ws), std::logic_error);
}

}  // namespace
}  // namespace vrpc::planner
