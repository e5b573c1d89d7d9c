#include "compiler/planner/tl_rrt_star.h"

#include <gtest/gtest.h>

#include "compiler/automata/translate.h"
#include "compiler/ltl/print.h"
#include "compiler/planner/params.h"
#include "rect_workspace.h"
#include "verify/lasso_semantics.h"

namespace vrpc::planner {
namespace {

using ltl::Formula;
using testing::Rect;
using testing::RectWorkspace;

/// The word of a lasso by the one definition (segment_letters), over ws.props().
automata::LassoWord word_of(const Lasso& l, const Workspace& ws) {
  automata::LassoWord w;
  w.aps = ws.props();
  w.prefix.push_back(ws.label(l.prefix[0].x));
  for (std::size_t i = 0; i + 1 < l.prefix.size(); ++i)
    for (automata::Letter c : segment_letters(ws, l.prefix[i].x, l.prefix[i + 1].x))
      w.prefix.push_back(c);
  for (std::size_t i = 0; i < l.suffix.size(); ++i) {
    Point a = l.suffix[i].x, b = l.suffix[(i + 1) % l.suffix.size()].x;
    for (automata::Letter c : segment_letters(ws, a, b)) w.cycle.push_back(c);
  }
  return w;
}

/// Every segment (closing one included) valid, word satisfies the formula.
void expect_valid_lasso(const Lasso& l, const Workspace& ws, Formula f) {
  ASSERT_FALSE(l.empty());
  ASSERT_FALSE(l.suffix.empty());
  EXPECT_EQ(distance(l.prefix.back().x, l.suffix.front().x), 0.0);
  for (std::size_t i = 0; i + 1 < l.prefix.size(); ++i)
    EXPECT_TRUE(ws.valid(l.prefix[i].x, l.prefix[i + 1].x)) << "prefix segment " << i;
  for (std::size_t i = 0; i < l.suffix.size(); ++i)
    EXPECT_TRUE(ws.valid(l.suffix[i].x, l.suffix[(i + 1) % l.suffix.size()].x))
        << "suffix segment " << i;
  EXPECT_TRUE(verify::holds(f, word_of(l, ws))) << ltl::to_string(f);
}

struct World {
  Formula a = Formula::ap("a"), b = Formula::ap("b"), c = Formula::ap("c"),
          d = Formula::ap("d");
  // 10 m square; a bottom left, b top right, c bottom right; a wall x in
  // [4,5] from y=0 to 7 (pass above it); region d buried in an obstacle.
  RectWorkspace ws{Box{{0, 0}, {10, 10}},
                   {{a, Rect{1, 1, 2, 2}}, {b, Rect{8, 8, 9, 9}}, {c, Rect{8, 1, 9, 2}},
                    {d, Rect{6.2, 6.2, 6.4, 6.4}}},
                   {Rect{4, 0, 5, 7}, Rect{6, 6, 6.6, 6.6}},
                   0.2};
};

TEST(TlRrtStar, FindsValidLassosForRecurrenceAndSequencing) {
  World w;
  std::vector<Formula> tasks = {
      Formula::And(Formula::G(Formula::F(w.a)), Formula::G(Formula::F(w.b))),
      Formula::F(Formula::And(w.a, Formula::F(Formula::And(w.b, Formula::F(w.c))))),
      Formula::And({Formula::G(Formula::Not(w.c)), Formula::G(Formula::F(w.a)),
                    Formula::G(Formula::F(w.b))}),
      Formula::And(Formula::U(Formula::Not(w.b), w.c), Formula::F(w.b)),
  };
  for (Formula f : tasks) {
    automata::Nba nba = automata::translate(f);
    for (double seed : {1.0, 2.0, 3.0}) {
      PlannerParams p;
      p.seed = seed;
      TlRrtStar planner(nba, w.ws, Point{0.5, 0.5}, p);
      PlanStatus s = planner.solve(Termination{6000});
      ASSERT_EQ(s, PlanStatus::kExact) << ltl::to_string(f) << " seed " << seed << ": "
                                       << planner.explain();
      expect_valid_lasso(planner.best(), w.ws, f);
    }
  }
}

TEST(TlRrtStar, DeterministicForASeedAndAnytime) {
  World w;
  Formula f = Formula::And(Formula::G(Formula::F(w.a)), Formula::G(Formula::F(w.b)));
  automata::Nba nba = automata::translate(f);
  PlannerParams p;
  p.seed = 7;
  TlRrtStar p1(nba, w.ws, Point{0.5, 0.5}, p), p2(nba, w.ws, Point{0.5, 0.5}, p);
  ASSERT_EQ(p1.solve(Termination{4000}), PlanStatus::kExact);
  ASSERT_EQ(p2.solve(Termination{4000}), PlanStatus::kExact);
  EXPECT_EQ(p1.best().cost, p2.best().cost);
  ASSERT_EQ(p1.best().prefix.size(), p2.best().prefix.size());
  double early = p1.best().cost;
  p1.solve(Termination{8000});  // resumes
  EXPECT_LE(p1.best().cost, early);
  expect_valid_lasso(p1.best(), w.ws, f);
  // The optimum, by hand: the first accepting visit needs b then a, so
  // start -> b -> a, then the cycle a -> b -> a; every leg goes over the
  // inflated wall's top corners (3.8, 7.2) and (5.2, 7.2).
  double around = distance({2, 2}, {3.8, 7.2}) + 1.4 + distance({5.2, 7.2}, {8, 8});
  double start_to_b = distance({0.5, 0.5}, {3.8, 7.2}) + 1.4 + distance({5.2, 7.2}, {8, 8});
  double optimum = start_to_b + around + 2 * around;
  EXPECT_GE(p1.best().cost, optimum - 1e-6);
  EXPECT_LT(p1.best().cost, 1.25 * optimum);
}

TEST(TlRrtStar, InfeasibleWhenAPropositionHoldsNowhere) {
  World w;
  Formula f = Formula::F(w.d);
  TlRrtStar planner(automata::translate(f), w.ws, Point{0.5, 0.5});
  EXPECT_EQ(planner.solve(Termination{100}), PlanStatus::kInfeasible);
  EXPECT_NE(planner.explain().find("d"), std::string::npos) << planner.explain();
  // Unsatisfiable formula: no accepting cycle at all.
  TlRrtStar p2(automata::translate(Formula::And(Formula::G(w.a), Formula::F(Formula::Not(w.a)))),
               w.ws, Point{1.5, 1.5});
  EXPECT_EQ(p2.solve(Termination{100}), PlanStatus::kInfeasible);
}

TEST(TlRrtStar, StayingPutIsALegalSuffix) {
  World w;
  Formula f = Formula::F(Formula::G(w.a));
  automata::Nba nba = automata::translate(f);
  TlRrtStar planner(nba, w.ws, Point{0.5, 0.5});
  ASSERT_EQ(planner.solve(Termination{3000}), PlanStatus::kExact);
  expect_valid_lasso(planner.best(), w.ws, f);
  EXPECT_LT(planner.best().suffix_cost, 1.0);
}

TEST(PlannerParams, DeclaredOnceWithRanges) {
  PlannerParams p;
  set_param(p, "step_size=0.5");
  EXPECT_EQ(p.step_size, 0.5);
  EXPECT_THROW(set_param(p, "step_size=-1"), std::invalid_argument);
  EXPECT_THROW(set_param(p, "seed=1.5"), std::invalid_argument);
  try {
    set_param(p, "stepsize=1");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameters are step_size"), std::string::npos);
  }
  EXPECT_THROW(set_param(p, "beta"), std::invalid_argument);
  EXPECT_THROW(set_param(p, "beta=abc"), std::invalid_argument);
}

}  // namespace
}  // namespace vrpc::planner

namespace vrpc::planner {
namespace {

TEST(TlRrtStar, AcceptingCandidatesThatCanNeverCloseDoNotTakeTheSuffixTrees) {
  // `F a & G F c` translates to an automaton whose accepting state is
  // entered on `a` but returned to only on `c`: a cycle back to a candidate
  // in a can never close. Before such candidates were skipped they were the
  // cheapest, took every suffix tree, and the planner timed out.
  // A large region a next to the start (room for many candidates), c far.
  Formula a = Formula::ap("a"), c = Formula::ap("c");
  RectWorkspace ws{Box{{0, 0}, {10, 10}}, {{a, Rect{0, 2, 5, 10}}, {c, Rect{8, 1, 9, 2}}}, {}, 0.2};
  Formula f = Formula::And(Formula::F(a), Formula::G(Formula::F(c)));
  automata::Nba nba = automata::translate(f);
  for (int seed = 1; seed <= 3; ++seed) {
    PlannerParams p;
    p.seed = seed;
    TlRrtStar t(nba, ws, Point{0.5, 0.5}, p);
    ASSERT_EQ(t.solve(Termination{8000}), PlanStatus::kExact) << "seed " << seed << ": " << t.explain();
    expect_valid_lasso(t.best(), ws, f);
  }
}

}  // namespace
}  // namespace vrpc::planner
