// Generated worlds: written next to their map they load through the
// scenario loader with no diagnostic, the priors the generator reports wrong
// are really wrong in the loaded scenario, everything stands in free space
// the robot can reach, and the text is deterministic per seed.
#include "tests/support/world_generator.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "compiler/world/world.h"
#include "runtime/backends/scenario.h"
#include "runtime/backends/scenario_loader.h"
#include "tests/support/generated_files.h"

namespace vrpc::gen {
namespace {

constexpr int kSeeds = 30;

std::string temp_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("vrpc_gen_test_" + std::to_string(::getpid())) /
          name)
      .string();
}

/// Some footprint position within `radius` of c is free (a polar grid, as the
/// map loader's object-unreachable check).
bool approachable(const world::World& w, world::Point c, double radius) {
  for (int i = 1; i <= 8; ++i)
    for (int k = 0; k < 32; ++k) {
      double r = radius * i / 8, a = 2 * M_PI * k / 32;
      if (w.is_free({c.x + r * std::cos(a), c.y + r * std::sin(a)})) return true;
    }
  return false;
}

TEST(WorldGenerator, LoadsNextToItsMapAndTheWrongPriorsAreWrong) {
  int moved_room = 0, moved_within = 0, absent = 0, extras = 0, hidden = 0, walkers = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    GeneratedMap m = generate_map(seed);
    GeneratedWorld g = generate_world(m, 1000 + seed);
    GeneratedFiles f = write_generated(temp_dir(std::to_string(seed)), m, &g);
    backends::ScenarioParse sp = backends::load_scenario_file(f.world);
    ASSERT_TRUE(sp.scenario.has_value()) << render_to_string(sp.diags) << g.yaml;
    EXPECT_TRUE(sp.diags.empty()) << render_to_string(sp.diags);
    const backends::Scenario& sc = *sp.scenario;
    const WorldSummary& ws = g.summary;
    const MapSummary& ms = m.summary;
    EXPECT_EQ(sc.seed, 1000 + seed);
    ASSERT_EQ(ws.priors.size(), ms.instances.size());
    ASSERT_EQ(sc.instances.size(), ws.priors.size() + ws.extras.size());
    if (!ws.priors.empty()) {
      EXPECT_LT(ws.count(WorldSummary::Fate::kKept), static_cast<int>(ws.priors.size()));
    }
    const world::World w(sc.map);
    for (std::size_t k = 0; k < ws.priors.size(); ++k) {
      const WorldSummary::Prior& p = ws.priors[k];
      const backends::SimInstance* si = sc.find(p.id);
      ASSERT_NE(si, nullptr) << p.id;
      EXPECT_TRUE(si->from_map);
      EXPECT_EQ(si->absent, p.fate == WorldSummary::Fate::kAbsent) << p.id;
      switch (p.fate) {
        case WorldSummary::Fate::kKept:
          EXPECT_EQ(si->position, ms.instances[k].position) << p.id;
          break;
        case WorldSummary::Fate::kMovedRoom:
          ++moved_room;
          EXPECT_EQ(si->position, p.true_position) << p.id;
          EXPECT_FALSE(ms.rooms[p.map_room].box.contains(si->position)) << p.id;
          EXPECT_TRUE(ms.rooms[p.true_room].box.contains(si->position)) << p.id;
          break;
        case WorldSummary::Fate::kMovedWithin:
          ++moved_within;
          EXPECT_EQ(si->position, p.true_position) << p.id;
          EXPECT_TRUE(ms.rooms[p.map_room].box.contains(si->position)) << p.id;
          EXPECT_GT(world::distance(si->position, ms.instances[k].position), ms.instances[k].radius)
              << p.id;
          break;
        case WorldSummary::Fate::kAbsent:
          ++absent;
          break;
      }
    }
    std::set<std::string> present;
    for (const backends::SimInstance& si : sc.instances) {
      if (si.absent) continue;
      present.insert(si.object_class);
      // Standing clear of every solid, with a free footprint position within
      // reach (the interaction radius of the class in the map; 1 m for people
      // and 0.6 m for other classes the map has no instance of).
      double radius = backends::is_person_class(si.object_class) ? 1.0 : 0.6;
      for (const world::ObjectInstance& o : sc.map.objects)
        if (o.object_class == si.object_class) radius = o.radius;
      EXPECT_FALSE(w.collision().disk_collides(si.position, si.shape.bounding_radius())) << si.id;
      EXPECT_TRUE(approachable(w, si.position, radius)) << si.id;
    }
    for (const WorldSummary::Extra& e : ws.extras) {
      const backends::SimInstance* si = sc.find(e.id);
      ASSERT_NE(si, nullptr) << e.id;
      EXPECT_FALSE(si->from_map);
      EXPECT_EQ(si->position, e.position);
      EXPECT_EQ(si->route.has_value(), e.walker);
      walkers += e.walker;
      extras += !e.walker;
      hidden += e.hidden && !e.walker;
      if (e.hidden) {
        // Hidden: the sight line from just inside each door of its room to
        // it crosses an obstacle of the loaded map.
        for (const MapSummary::Door& d : ms.doors) {
          if (d.room_a != e.room && d.room_b != e.room) continue;
          world::Point c = d.centre, in = c;
          const world::Box2& rb = ms.rooms[e.room].box;
          if (d.vertical_wall)
            in.x += rb.min.x < c.x - 1e-9 ? -0.3 : 0.3;
          else
            in.y += rb.min.y < c.y - 1e-9 ? -0.3 : 0.3;
          bool crossed = false;
          for (const world::Obstacle& o : w.map().obstacles)
            crossed =
                crossed || !world::segment_polygon_crossings(in, e.position, o.polygon).empty();
          EXPECT_TRUE(crossed) << e.id << " is seen from the door at (" << c.x << ", " << c.y
                               << ")";
        }
      }
    }
    // Every class of the map, declared ones included, is in the world.
    for (const world::ObjectInstance& o : sc.map.objects)
      EXPECT_TRUE(present.count(o.object_class)) << o.object_class;
    for (const std::string& c : sc.map.declared_classes) EXPECT_TRUE(present.count(c)) << c;
  }
  EXPECT_GT(moved_room, 5);
  EXPECT_GT(moved_within, 3);
  EXPECT_GT(absent, 3);
  EXPECT_GT(extras, kSeeds);
  EXPECT_GT(hidden, 5);
  EXPECT_GT(walkers, 5);
  std::filesystem::remove_all(temp_dir(""));
}

TEST(WorldGenerator, SameSeedSameTextOtherSeedsOtherText) {
  GeneratedMap m = generate_map(7);
  std::set<std::string> texts;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GeneratedWorld a = generate_world(m, seed), b = generate_world(m, seed);
    EXPECT_EQ(a.yaml, b.yaml) << "seed " << seed;
    texts.insert(a.yaml);
  }
  EXPECT_EQ(texts.size(), 10u);
}

TEST(WorldGenerator, OptionsAreHonoured) {
  GeneratedMap m = generate_map(3);
  WorldOptions o;
  o.absent_probability = 1;  // every prior is absent...
  o.keep_every_class = false;
  o.extra_probability = 0;  // ...and nothing replaces them
  o.declared_present_probability = 0;
  o.max_walkers = 0;
  o.map_path = "../maps/m.yaml";
  GeneratedWorld g = generate_world(m, 1, o);
  EXPECT_EQ(g.summary.count(WorldSummary::Fate::kAbsent),
            static_cast<int>(m.summary.instances.size()));
  EXPECT_TRUE(g.summary.extras.empty());
  EXPECT_NE(g.yaml.find("\nmap: ../maps/m.yaml\n"), std::string::npos);
  // write_generated insists on map.yaml, since it writes the map there.
  EXPECT_THROW(write_generated(temp_dir("bad"), m, &g), std::invalid_argument);
}

}  // namespace
}  // namespace vrpc::gen
