// Generated maps: they load through the map loader with no diagnostic (the
// connectivity check on), their doors let the footprint through, their
// priors and regions are reachable, they are deterministic per seed, and
// they vary what the options say they vary.
#include "tests/support/map_generator.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <stdexcept>

#include "compiler/world/map_loader.h"
#include "compiler/world/svg.h"
#include "compiler/world/world.h"
#include "runtime/backends/scenario.h"
#include "tests/support/placement.h"

namespace vrpc::gen {
namespace {

constexpr int kSeeds = 30;

world::MapParse load(const GeneratedMap& m) {
  return world::load_map(
      std::make_shared<SourceFile>("gen_" + std::to_string(m.summary.seed) + ".yaml", m.yaml));
}

TEST(MapGenerator, LoadsWithNoDiagnosticAndEverythingIsReachable) {
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    GeneratedMap g = generate_map(seed);
    world::MapParse mp = load(g);
    ASSERT_TRUE(mp.map.has_value()) << render_to_string(mp.diags) << g.yaml;
    // No error and no warning: in particular no `unreachable-from-start` for
    // a region or an instance and no `object-unreachable`.
    EXPECT_TRUE(mp.diags.empty()) << render_to_string(mp.diags);
    const MapSummary& s = g.summary;
    const world::World w(*mp.map);
    ASSERT_EQ(w.map().regions.size(), s.regions.size());
    ASSERT_EQ(w.map().objects.size(), s.instances.size());
    EXPECT_EQ(w.map().declared_classes, s.declared_classes);
    for (std::size_t k = 0; k < s.instances.size(); ++k) {
      const world::ObjectInstance& o = w.map().objects[k];
      EXPECT_EQ(o.id, s.instances[k].id);
      EXPECT_EQ(o.position, s.instances[k].position);
      // The object itself stands clear of every solid, in its room.
      double shape_r = backends::default_shape(o.object_class).bounding_radius();
      EXPECT_FALSE(w.collision().disk_collides(o.position, shape_r)) << o.id;
      EXPECT_EQ(s.room_at(o.position), s.instances[k].room) << o.id;
    }
    // Every door lets the footprint through: the swept disc from 0.6 m on
    // one side to 0.6 m on the other touches nothing.
    for (const MapSummary::Door& d : s.doors) {
      world::Point c = d.centre;
      world::Point a =
          d.vertical_wall ? world::Point{c.x - 0.6, c.y} : world::Point{c.x, c.y - 0.6};
      world::Point b =
          d.vertical_wall ? world::Point{c.x + 0.6, c.y} : world::Point{c.x, c.y + 0.6};
      EXPECT_TRUE(w.is_motion_free(a, b)) << "door at (" << c.x << ", " << c.y << ")";
      EXPECT_GE(d.clear_width, 0.95 - 1e-9);
      EXPECT_LE(d.clear_width, 1.6 + 1e-9);
    }
    EXPECT_TRUE(w.is_free(w.start()));
    EXPECT_EQ(s.room_at(w.start()), s.start_room);
  }
}

TEST(MapGenerator, SameSeedSameTextOtherSeedsOtherText) {
  std::set<std::string> texts;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    GeneratedMap a = generate_map(seed), b = generate_map(seed);
    EXPECT_EQ(a.yaml, b.yaml) << "seed " << seed;
    texts.insert(a.yaml);
  }
  EXPECT_EQ(texts.size(), static_cast<std::size_t>(kSeeds));
}

TEST(MapGenerator, VariesWhatItSaysItVaries) {
  int split = 0, corridor = 0, narrow = 0, loops = 0, furnished = 0, doorway = 0, suite = 0;
  int several = 0, rotated_or_l = 0;
  std::set<int> room_counts;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const MapSummary s = generate_map(seed).summary;
    SCOPED_TRACE("seed " + std::to_string(seed));
    (s.topology == Topology::kSplit ? split : corridor)++;
    room_counts.insert(static_cast<int>(s.rooms.size()));
    EXPECT_GE(s.bounds.width(), 10);
    EXPECT_LE(s.bounds.width(), 30);
    EXPECT_GE(s.bounds.height(), 10);
    EXPECT_LE(s.bounds.height(), 30);
    EXPECT_LE(s.rooms.size(), 9u);
    for (const MapSummary::Room& r : s.rooms) {
      EXPECT_GE(std::min(r.box.width(), r.box.height()), (r.corridor ? 1.8 : 3.0) - 1e-9) << r.name;
    }
    // Joined by at least a spanning tree of doors.
    EXPECT_GE(s.doors.size() + 1, s.rooms.size());
    if (s.doors.size() + 1 > s.rooms.size()) ++loops;
    for (const MapSummary::Door& d : s.doors) narrow += d.narrow;
    if (!s.furniture.empty()) ++furnished;
    for (const MapSummary::Furniture& f : s.furniture)
      if (f.polygon.size() != 4 ||
          (f.polygon[0].x != f.polygon[1].x && f.polygon[0].y != f.polygon[1].y))
        ++rotated_or_l;
    for (const MapSummary::Region& r : s.regions) {
      doorway += r.kind == "doorway";
      suite += r.kind == "suite";
    }
    // At least one class is declared without an instance (min_declared_only).
    EXPECT_GE(s.declared_classes.size(), 1u);
    std::map<std::string, int> per_class;
    for (const MapSummary::Instance& i : s.instances) ++per_class[i.object_class];
    for (const auto& [c, n] : per_class) several += n >= 2;
  }
  EXPECT_GT(split, 5);
  EXPECT_GT(corridor, 5);
  EXPECT_GE(room_counts.size(), 4u);
  EXPECT_GT(narrow, 3);
  EXPECT_GT(loops, 3);
  EXPECT_GT(furnished, kSeeds / 2);
  EXPECT_GT(rotated_or_l, 3);
  EXPECT_GT(doorway, 5);
  EXPECT_GT(suite, 5);
  EXPECT_GT(several, 5);
}

TEST(MapGenerator, OptionsAreHonoured) {
  MapOptions o;
  o.topology = Topology::kCorridor;
  o.min_side = o.max_side = 16;
  o.min_rooms = o.max_rooms = 5;
  o.narrow_door_probability = 1;
  o.furniture_density = 0;
  o.classes = {{"nurse", 2, 2, 1.0, true}, {"visitor", 0, 0, 1.0, true}};
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    GeneratedMap g = generate_map(seed, o);
    const MapSummary& s = g.summary;
    EXPECT_EQ(s.topology, Topology::kCorridor);
    EXPECT_EQ(s.bounds.width(), 16);
    EXPECT_EQ(s.bounds.height(), 16);
    EXPECT_EQ(s.rooms.size(), 5u);
    EXPECT_TRUE(s.furniture.empty());
    EXPECT_EQ(
        std::count_if(s.rooms.begin(), s.rooms.end(), [](const auto& r) { return r.corridor; }), 1);
    for (const MapSummary::Door& d : s.doors) {
      EXPECT_TRUE(d.narrow);
      EXPECT_LT(d.clear_width, 1.05);
    }
    EXPECT_EQ(s.instances.size(), 2u);
    EXPECT_EQ(s.declared_classes, std::vector<std::string>{"visitor"});
    world::MapParse mp = load(g);
    EXPECT_TRUE(mp.diags.empty()) << render_to_string(mp.diags);
  }
}

TEST(MapGenerator, CrowdedSmallBuildingsStayConnected) {
  // Three times the furniture, many priors, small buildings with many rooms
  // and narrow doors: the placement rules (and the pocket repair) must still
  // leave every room and instance reachable.
  MapOptions o;
  o.min_side = 10;
  o.max_side = 14;
  o.min_rooms = 6;
  o.max_rooms = 9;
  o.furniture_density = 3;
  o.max_furniture_per_room = 8;
  o.narrow_door_probability = 0.6;
  for (ClassSpec& c : o.classes) c.max_count = 4;
  int pieces = 0;
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    GeneratedMap g = generate_map(seed, o);
    world::MapParse mp = load(g);
    EXPECT_TRUE(mp.diags.empty()) << "seed " << seed << "\n" << render_to_string(mp.diags);
    pieces += static_cast<int>(g.summary.furniture.size());
  }
  EXPECT_GT(pieces, 15 * 6);
}

TEST(MapGenerator, RejectsOptionsItCannotHonour) {
  MapOptions o;
  o.narrow_door_width = 0.8;  // leaves the 0.7 m footprint 5 cm either side
  EXPECT_THROW(generate_map(1, o), std::invalid_argument);
  o = {};
  o.classes = {{"bottle", 1, 1, 0.3, false}};  // the robot cannot come within 0.3 m
  EXPECT_THROW(generate_map(1, o), std::invalid_argument);
  o = {};
  o.min_rooms = 4;
  o.max_rooms = 2;
  EXPECT_THROW(generate_map(1, o), std::invalid_argument);
}

TEST(MapGenerator, DrawsAsSvg) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    world::MapParse mp = load(generate_map(seed));
    ASSERT_TRUE(mp.map);
    std::string svg = world::map_to_svg(*mp.map);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find(">R1<"), std::string::npos);
  }
}

}  // namespace
}  // namespace vrpc::gen
