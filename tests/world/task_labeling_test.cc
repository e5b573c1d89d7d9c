// world::TaskLabeling (the one definition of where a proposition planned
// by exploration holds) and world::map_letters (the letters a map can
// produce from its start) on the shipped hospital map.
#include "compiler/world/task_labeling.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "compiler/world/map_letters.h"
#include "world_test_util.h"

namespace vrpc::world {
namespace {

using ltl::Formula;

TEST(TaskLabeling, ExploringPropositionHoldsWhereItsBindingHolds) {
  World w(testing::shipped_map("hospital"));
  Formula B = Formula::ap("B");
  // The only doctor (9, 6.5) is in room B: doctor^{!B} has no qualifying
  // instance, doctor^{B} has one.
  Formula outside = Formula::object("doctor", Formula::Not(B));
  Formula inside = Formula::object("doctor", B);
  EXPECT_TRUE(planned_by_exploration(w, outside));
  EXPECT_FALSE(planned_by_exploration(w, inside));
  EXPECT_FALSE(planned_by_exploration(w, Formula::ap("A")));
  TaskLabeling lab(w, {outside, inside});
  EXPECT_TRUE(lab.exploring(0));
  EXPECT_FALSE(lab.exploring(1));
  EXPECT_EQ(lab.exploring_mask(), 1u);
  // Anywhere outside B, even far from any doctor: the binding holds.
  EXPECT_EQ(lab.label_at({1.0, 1.5}), 1u);
  EXPECT_EQ(lab.label_at({15.0, 6.0}), 1u);
  // In B: only the prior instance's disc makes doctor^{B} true.
  EXPECT_EQ(lab.label_at({9.0, 6.5}), 2u);
  EXPECT_EQ(lab.label_at({7.0, 8.0}), 0u);
  // The priors alone know no doctor outside B.
  EXPECT_EQ(lab.priors().label_at({1.0, 1.5}), 0u);
  // Without exploration it holds nowhere.
  TaskLabeling off(w, {outside, inside}, false);
  EXPECT_FALSE(off.exploring(0));
  EXPECT_EQ(off.label_at({1.0, 1.5}), 0u);
  // Along a segment from the corridor into B the exploring proposition
  // stops holding at the door (y = 3), and the change points are exact.
  std::vector<LabelChange> ch = lab.label_changes({9.0, 2.0}, {9.0, 4.0});
  ASSERT_EQ(ch.size(), 2u);
  EXPECT_EQ(ch[0].label, 1u);
  EXPECT_NEAR(ch[1].t, 0.5, 1e-12);
  EXPECT_EQ(ch[1].label, 0u);
  // Sampling where it holds stays out of B.
  std::mt19937_64 rng(3);
  for (int k = 0; k < 20; ++k) {
    std::optional<Point> p = lab.sample_where(0, rng);
    ASSERT_TRUE(p);
    EXPECT_TRUE(w.is_free(*p));
    EXPECT_FALSE(w.region_formula_holds(B, *p));
  }
}

TEST(TaskLabeling, BindingHoldsOnALetter) {
  std::vector<Formula> props{Formula::ap("A"), Formula::ap("B")};
  Formula f = Formula::And(Formula::ap("A"), Formula::Not(Formula::ap("B")));
  EXPECT_TRUE(binding_holds(f, props, 1));
  EXPECT_FALSE(binding_holds(f, props, 3));
  EXPECT_FALSE(binding_holds(Formula::ap("C"), props, 3));  // not among props: false
  EXPECT_TRUE(binding_holds(Formula::tt(), props, 0));
}

TEST(MapLetters, HospitalRoomsNeverOverlapAndTheStartIsInTheCorridor) {
  World w(testing::shipped_map("hospital"));
  std::vector<Formula> props{Formula::ap("A"), Formula::ap("B"), Formula::ap("C"),
                             Formula::ap("D"), Formula::ap("nurse")};
  TaskLabeling lab(w, props);
  MapLetters ml = map_letters(lab);
  EXPECT_EQ(ml.start, 8u);  // {D}
  EXPECT_TRUE(std::is_sorted(ml.letters.begin(), ml.letters.end()));
  EXPECT_TRUE(std::binary_search(ml.letters.begin(), ml.letters.end(), ml.start));
  // Each room alone, the nurse only in A; never two rooms at once.
  for (Label l : {Label{1}, Label{2}, Label{4}, Label{8}, Label{1 | 16}})
    EXPECT_TRUE(std::binary_search(ml.letters.begin(), ml.letters.end(), l)) << l;
  for (Label l : ml.letters) {
    EXPECT_LE(__builtin_popcountll(l & 15), 1) << l;
    if (l & 16) {
      EXPECT_EQ(l & 15, 1u) << l;
    }
  }
}

}  // namespace
}  // namespace vrpc::world
