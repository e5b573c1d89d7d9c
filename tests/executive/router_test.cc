#include "runtime/executive/router.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace vrpc::executive {
namespace {

using testing::model_of;

TEST(MissionModel, LoadsPropositionsGuardsAndBindings) {
  MissionModel m = model_of("hospital");
  ASSERT_EQ(m.props().size(), 3u);
  int doctor = m.prop_index("doctor^{B | C}");
  ASSERT_GE(doctor, 0);
  EXPECT_FALSE(m.props()[doctor].is_region);
  EXPECT_EQ(m.props()[doctor].object_class, "doctor");
  ASSERT_TRUE(m.props()[doctor].binding);
  EXPECT_TRUE(m.world().region_formula_holds(m.props()[doctor].binding, {15, 6}));  // C
  EXPECT_FALSE(m.world().region_formula_holds(m.props()[doctor].binding, {3, 6}));  // A
  // Some edge out of the initial state reads the nurse.
  bool reads_nurse = false;
  int nurse = m.prop_index("nurse^{A}");
  for (const Edge& e : m.out(m.initial()))
    if (e.dst != m.initial() && e.guard.holds(Letter{1} << nurse)) reads_nurse = true;
  EXPECT_TRUE(reads_nurse);
}

TEST(MissionModel, RefusesAnotherMap) {
  Diagnostics d;
  auto m = MissionModel::load(testing::bundle_of("hospital"), testing::map_of("lab"), d);
  EXPECT_FALSE(m.has_value());
  std::string text = render_to_string(d);
  EXPECT_NE(text.find("is not the map the bundle"), std::string::npos) << text;
}

TEST(NavGrid, PathsGoThroughDoorsAndStayFree) {
  MissionModel m = model_of("hospital");
  NavGrid g(m.world());
  auto p = g.path({1.0, 1.5}, {15.0, 6.0});  // corridor to room C
  ASSERT_TRUE(p.has_value());
  double len = 0;
  for (std::size_t i = 1; i < p->size(); ++i) {
    EXPECT_TRUE(m.world().is_motion_free((*p)[i - 1], (*p)[i]))
        << (*p)[i - 1].x << "," << (*p)[i - 1].y << " -> " << (*p)[i].x << "," << (*p)[i].y;
    len += world::distance((*p)[i - 1], (*p)[i]);
  }
  EXPECT_GT(len, world::distance({1.0, 1.5}, {15.0, 6.0}));  // the wall forces a detour
  std::vector<double> f = g.distance_field({1.0, 1.5});
  EXPECT_NEAR(g.distance_in(f, {15.0, 6.0}), len, 0.06 * len);  // 8-connected: within 8%
  // A disc across the corridor blocks it.
  std::vector<DiscObstacle> wall_of_people{{{7.0, 1.5}, 1.6}};
  EXPECT_FALSE(g.path({1.0, 1.5}, {15.0, 1.5}, wall_of_people).has_value());
}

TEST(Router, HospitalCycleVisitsNurseDoctorCanInOrder) {
  MissionModel m = model_of("hospital");
  NavGrid g(m.world());
  Knowledge k(m);
  auto places = places_from(m, k, g, true);
  auto r = route_to_acceptance(m, g, m.initial(), {1.0, 1.5}, places, 0);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(m.accepting(r->steps.back().to));
  std::vector<std::string> ids;
  for (const PlanStep& s : r->steps) ids.push_back(s.target.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"nurse_1", "doctor_1", "b"}));
  // Chained through NBA edges.
  State q = m.initial();
  for (const PlanStep& s : r->steps) {
    EXPECT_EQ(s.from, q);
    for (auto [a, b] : s.edges) {
      EXPECT_EQ(a, q);
      EXPECT_NE(m.guard(a, b), nullptr);
      q = b;
    }
  }
}

TEST(Router, LabChoosesTheCheaperOrder) {
  MissionModel m = model_of("lab");
  NavGrid g(m.world());
  Knowledge k(m);
  // The bag right next to the robot, the water far: bag first.
  k.find("bag_1")->position = {2.0, 1.0};
  k.find("water_1")->position = {8.0, 6.0};
  auto r1 = route_to_acceptance(m, g, m.initial(), {1.0, 1.0}, places_from(m, k, g, false), 0);
  ASSERT_TRUE(r1.has_value());
  ASSERT_GE(r1->steps.size(), 3u);
  EXPECT_EQ(r1->steps[0].target.id, "bag_1");
  EXPECT_EQ(r1->steps[1].target.id, "water_1");
  EXPECT_EQ(r1->steps[2].target.id, "human_1");
  // Swapped: water first.
  k.find("bag_1")->position = {8.0, 6.0};
  k.find("water_1")->position = {2.0, 1.0};
  auto r2 = route_to_acceptance(m, g, m.initial(), {1.0, 1.0}, places_from(m, k, g, false), 0);
  ASSERT_TRUE(r2.has_value());
  EXPECT_EQ(r2->steps[0].target.id, "water_1");
  EXPECT_EQ(r2->steps[1].target.id, "bag_1");
  EXPECT_NEAR(r1->cost, r2->cost, 0.3);
}

TEST(Router, ExplorationPlacesWhenNothingValidIsKnown) {
  MissionModel m = model_of("lab");
  NavGrid g(m.world());
  Knowledge k(m);
  k.find("water_1")->missing = true;
  auto without = route_to_acceptance(m, g, m.initial(), {1.0, 1.0}, places_from(m, k, g, false), 0);
  EXPECT_FALSE(without.has_value());  // no water anywhere known
  auto with = route_to_acceptance(m, g, m.initial(), {1.0, 1.0}, places_from(m, k, g, true), 0);
  ASSERT_TRUE(with.has_value());
  bool explores = false;
  for (const PlanStep& s : with->steps) explores |= s.target.kind == StepTarget::Kind::kExplore;
  EXPECT_TRUE(explores);
}

TEST(Knowledge, ObservedLabelNeedsAFreshSightingWithinTheRadius) {
  MissionModel m = model_of("hospital");
  Knowledge k(m);
  int nurse = m.prop_index("nurse^{A}");
  world::Point near{3.0, 5.5};
  EXPECT_EQ(k.observed_label(near, 10.0) >> nurse & 1, 0u);  // never seen
  EXPECT_EQ(k.expected_label(near) >> nurse & 1, 1u);        // but expected
  k.find("nurse_1")->last_seen = 9.8;
  EXPECT_EQ(k.observed_label(near, 10.0) >> nurse & 1, 1u);
  EXPECT_EQ(k.observed_label(near, 12.0) >> nurse & 1, 0u);        // stale
  EXPECT_EQ(k.observed_label({3.0, 4.5}, 10.0) >> nurse & 1, 0u);  // 1.5 m: outside radius 1
  k.find("nurse_1")->missing = true;
  EXPECT_EQ(k.observed_label(near, 10.0) >> nurse & 1, 0u);
  // A bin stays observed for 3 s (the low camera loses it under its nose), a nurse for 0.6 s.
  const int can = m.prop_index("can");
  const world::Point at_bin{12.0, 1.5};
  k.find("b")->last_seen = 7.5;
  EXPECT_EQ(k.observed_label(at_bin, 10.0) >> can & 1, 1u);
  EXPECT_EQ(k.observed_label(at_bin, 10.6) >> can & 1, 0u);
  k.find("b")->missing = true;
  EXPECT_EQ(k.observed_label(at_bin, 10.0) >> can & 1, 0u);
  // The doctor counts for doctor^{B | C} in B, and would not in A.
  KnownInstance& d = k.add("doctor#2", "doctor", {3.0, 6.0});
  EXPECT_FALSE(k.valid_for(m.prop_index("doctor^{B | C}"), d));
  EXPECT_TRUE(k.valid_for(m.prop_index("doctor^{B | C}"), *k.find("doctor_1")));
}

}  // namespace
}  // namespace vrpc::executive
