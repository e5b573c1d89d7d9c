// Randomized scenario variations: deterministic, in free space, in the same
// regions, with the configured rates.
#include "runtime/backends/scenario_variation.h"

#include <gtest/gtest.h>

#include "compiler/world/world.h"
#include "runtime/backends/scenario_loader.h"
#include "tests/backends/backends_test_util.h"

namespace vrpc::backends {
namespace {

Scenario hospital() {
  return load_scenario_or_throw(testing::source_path("examples/scenarios/hospital_paper.yaml"));
}

std::vector<std::string> regions_of(const world::World& w, world::Point p) {
  std::vector<std::string> out;
  for (const world::Region* r : w.regions_at(p)) out.push_back(r->name);
  return out;
}

TEST(ScenarioVariation, SameSeedSameScenario) {
  Scenario base = hospital();
  for (std::uint64_t seed : {1u, 2u, 77u}) {
    Scenario a = vary_scenario(base, seed), b = vary_scenario(base, seed);
    EXPECT_EQ(a.seed, seed);
    ASSERT_EQ(a.instances.size(), b.instances.size());
    for (std::size_t i = 0; i < a.instances.size(); ++i) {
      EXPECT_EQ(a.instances[i].id, b.instances[i].id);
      EXPECT_EQ(a.instances[i].position, b.instances[i].position);
      EXPECT_EQ(a.instances[i].absent, b.instances[i].absent);
    }
    EXPECT_EQ(a.detector.miss_rate, b.detector.miss_rate);
  }
  EXPECT_NE(vary_scenario(base, 1).instances[0].position,
            vary_scenario(base, 2).instances[0].position);
}

TEST(ScenarioVariation, PlacementsAreFreeAndKeepTheirRegions) {
  Scenario base = hospital();
  world::World w(base.map);
  int walkers = 0, extras = 0, moved = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Scenario s = vary_scenario(base, seed);
    EXPECT_LE(s.detector.miss_rate, 0.15);
    EXPECT_LE(s.detector.false_positive_rate, 0.05);
    EXPECT_LE(s.detector.box_jitter, 3.0);
    for (const SimInstance& si : s.instances) {
      if (si.absent) continue;
      const SimInstance* orig = base.find(si.id);
      if (si.route && !orig) {
        ++walkers;
        std::vector<world::Point> pts{si.position};
        for (const Waypoint& wp : si.route->waypoints) pts.push_back(wp.position);
        for (std::size_t k = 0; k < pts.size(); ++k)
          EXPECT_FALSE(
              w.collision().capsule_collides(pts[k], pts[(k + 1) % pts.size()], si.shape.radius))
              << si.id << " seed " << seed;
        continue;
      }
      EXPECT_FALSE(w.collision().disk_collides(si.position, si.shape.bounding_radius()))
          << si.id << " seed " << seed;
      EXPECT_GE(world::distance(si.position, base.start.position()), 1.0);
      if (!orig) {
        ++extras;
        continue;
      }
      if (!(si.position == orig->position)) ++moved;
      EXPECT_EQ(regions_of(w, si.position), regions_of(w, orig->position))
          << si.id << " seed " << seed;
    }
  }
  EXPECT_GT(walkers, 50);  // 0, 1 or 2 per run: about 100 in 100 runs
  EXPECT_GT(extras, 40);   // 3 classes × 0.3: about 90
  EXPECT_GT(moved, 250);   // 4 instances, most of them displaced
}

TEST(ScenarioVariation, RatesCanBeForced) {
  Scenario base = hospital();
  VariationOptions o;
  o.missing_probability = 1;
  o.extra_probability = 0;
  o.max_walkers = 0;
  Scenario s = vary_scenario(base, 3, o);
  ASSERT_EQ(s.instances.size(), base.instances.size());
  for (const SimInstance& si : s.instances)
    EXPECT_EQ(si.absent, si.from_map && !is_person_class(si.object_class)) << si.id;
  o.missing_probability = 0;
  o.extra_probability = 1;
  s = vary_scenario(base, 3, o);
  EXPECT_EQ(s.instances.size(), base.instances.size() + base.classes().size());
  EXPECT_TRUE(s.find("doctor_extra"));
}

}  // namespace
}  // namespace vrpc::backends
