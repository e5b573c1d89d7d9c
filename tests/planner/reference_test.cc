#include "compiler/planner/reference.h"

#include <gtest/gtest.h>

#include "compiler/automata/translate.h"
#include "compiler/planner/tl_rrt_star.h"
#include "rect_workspace.h"

namespace vrpc::planner {
namespace {

using ltl::Formula;
using testing::Rect;
using testing::RectWorkspace;

TEST(Reference, MatchesTheHandComputedOptimumAndBoundsTlRrtStar) {
  Formula a = Formula::ap("a"), b = Formula::ap("b");
  RectWorkspace ws{Box{{0, 0}, {10, 10}}, {{a, Rect{1, 1, 2, 2}}, {b, Rect{8, 8, 9, 9}}},
                   {Rect{4, 0, 5, 7}}, 0.2};
  automata::Nba nba = automata::translate(Formula::And(Formula::G(Formula::F(a)), Formula::G(Formula::F(b))));
  ReferenceResult ref = reference_optimum(nba, ws, Point{0.5, 0.5}, 1.0);
  ASSERT_TRUE(ref.found);
  // start -> b -> a, then a -> b -> a, every leg over the wall's corners.
  double around = distance({2, 2}, {3.8, 7.2}) + 1.4 + distance({5.2, 7.2}, {8, 8});
  double optimum = distance({0.5, 0.5}, {3.8, 7.2}) + 1.4 + distance({5.2, 7.2}, {8, 8}) + 3 * around;
  EXPECT_GE(ref.cost, optimum - 1e-6);
  EXPECT_LE(ref.cost, 1.08 * optimum);  // 16-connected grid of 0.2 m: corners are cut coarsely
  EXPECT_NEAR(ref.suffix_cost, 2 * around, 0.16 * around);

  TlRrtStar planner(nba, ws, Point{0.5, 0.5});
  ASSERT_EQ(planner.solve(Termination{20000}), PlanStatus::kExact);
  EXPECT_GE(planner.best().cost, optimum - 1e-6);
  EXPECT_LE(planner.best().cost, 1.15 * ref.cost);
}

TEST(Reference, NoLassoWhenTheTaskNeedsAnUnreachableRegion) {
  Formula a = Formula::ap("a");
  RectWorkspace ws{Box{{0, 0}, {10, 10}}, {{a, Rect{6, 6, 7, 7}}}, {Rect{5, 5, 8, 8}}, 0.2};
  automata::Nba nba = automata::translate(Formula::F(a));
  EXPECT_FALSE(reference_optimum(nba, ws, Point{0.5, 0.5}, 1.0).found);
}

}  // namespace
}  // namespace vrpc::planner
