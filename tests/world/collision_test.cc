// Collision of the footprint (disc) and of swept segments (capsules) against
// walls, obstacles and occupancy cells; validity checker, sampler, geometry.
#include "compiler/world/collision.h"

#include <gtest/gtest.h>

#include <random>

#include "compiler/world/sampler.h"
#include "compiler/world/validity.h"
#include "tests/world/world_test_util.h"

namespace vrpc::world {
namespace {

using testing::map_from_text;
using testing::shipped_map;

/// Exact distance between segment ab and a convex counterclockwise polygon.
double segment_polygon_distance(Point a, Point b, const Polygon& poly) {
  if (contains(poly, a) || contains(poly, b)) return 0;
  if (!segment_polygon_crossings(a, b, poly).empty()) return 0;
  double d = 1e300;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    Point p = poly[i], q = poly[(i + 1) % n];
    d = std::min({d, point_segment_distance(p, a, b), point_segment_distance(a, p, q),
                  point_segment_distance(b, p, q)});
  }
  return d;
}

TEST(Collision, HospitalWallsAndDoors) {
  World w(shipped_map("hospital"));
  // Room A to room B straight through the dividing wall at x = 6: rejected.
  EXPECT_FALSE(w.is_motion_free({3.0, 6.0}, {9.0, 6.0}));
  // Corridor into A through its door (x 2.4..3.6): accepted, both ways.
  EXPECT_TRUE(w.is_motion_free({3.0, 1.5}, {3.0, 4.5}));
  EXPECT_TRUE(w.is_motion_free({9.0, 4.5}, {9.0, 1.5}));
  // Beside the door, through the wall: rejected.
  EXPECT_FALSE(w.is_motion_free({2.0, 1.5}, {2.0, 4.5}));
  // Through the door but too close to its jamb for the 0.35 m footprint.
  EXPECT_FALSE(w.is_motion_free({2.7, 1.5}, {2.7, 4.5}));
  // B to C through their door at y 5.4..6.6.
  EXPECT_TRUE(w.is_motion_free({10.0, 6.0}, {14.0, 6.0}));
  // Standing in the door's middle is fine; 0.25 m off-centre is not.
  EXPECT_TRUE(w.is_free({3.0, 3.0}));
  EXPECT_FALSE(w.is_free({2.75, 3.0}));
}

TEST(Collision, FootprintNearAWall) {
  World w(shipped_map("hospital"));
  // The south wall's inner face is at y = 0.075 (thickness 0.15).
  EXPECT_NEAR(w.collision().clearance({3.0, 0.5}), 0.425, 1e-12);
  EXPECT_TRUE(w.is_free({3.0, 0.5}));
  EXPECT_FALSE(w.is_free({3.0, 0.4}));
  EXPECT_TRUE(w.collision().disk_collides({3.0, 0.4}, 0.35));
  EXPECT_FALSE(w.collision().disk_collides({3.0, 0.4}, 0.3));
  // Inside the wall itself, even a point collides.
  EXPECT_TRUE(w.collision().disk_collides({6.0, 5.0}, 0.0));
  EXPECT_EQ(w.collision().clearance({6.0, 5.0}), 0.0);
  // A motion parallel to the wall at 0.45 m: fine; at 0.40 m: not.
  EXPECT_TRUE(w.is_motion_free({1.0, 0.45}, {4.0, 0.45}));
  EXPECT_FALSE(w.is_motion_free({1.0, 0.40}, {4.0, 0.40}));
  // The footprint may not leave the bounds.
  ValidityChecker vc(w);
  EXPECT_FALSE(vc.is_valid({0.2, 1.5}));
  EXPECT_TRUE(vc.is_valid({1.0, 1.5}));
  EXPECT_NEAR(vc.clearance({1.0, 1.5}), 0.925 - 0.35, 1e-12);
  EXPECT_EQ(vc.state_checks(), 2u);
}

TEST(Collision, ConcaveObstacleIsSplitIntoConvexPieces) {
  World w(map_from_text(R"(format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 10]}
obstacles:
  - name: U
    polygon: [[2, 2], [8, 2], [8, 8], [6, 8], [6, 4], [4, 4], [4, 8], [2, 8]]
start: {x: 1, y: 1}
)"));
  EXPECT_GE(w.collision().pieces().size(), 2u);
  // Inside the U's notch (x 4..6, y 4..8): free for a small disc.
  EXPECT_FALSE(w.collision().disk_collides({5.0, 6.0}, 0.5));
  EXPECT_TRUE(w.collision().disk_collides({5.0, 6.0}, 1.01));
  // Deep inside an arm: collides (solid, not just its boundary).
  EXPECT_TRUE(w.collision().disk_collides({3.0, 5.0}, 0.1));
  EXPECT_TRUE(w.collision().capsule_collides({3.0, 3.0}, {3.0, 7.0}, 0.1));
  // A segment down the notch stops before the bottom bar.
  EXPECT_FALSE(w.collision().capsule_collides({5.0, 9.5}, {5.0, 4.6}, 0.5));
  EXPECT_TRUE(w.collision().capsule_collides({5.0, 9.5}, {5.0, 4.4}, 0.5));
}

TEST(Collision, FclAgreesWithExactGeometryOnRandomQueries) {
  for (const char* name : {"hospital", "hospital_large", "lab"}) {
    World w(shipped_map(name));
    const CollisionChecker& cc = w.collision();
    const Box2& b = w.map().bounds;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(b.min.x, b.max.x), uy(b.min.y, b.max.y),
        ur(0.05, 0.8), step(-3, 3);
    int hits = 0, checked = 0;
    for (int i = 0; i < 3000; ++i) {
      Point p{ux(rng), uy(rng)};
      double r = ur(rng);
      double c = cc.clearance(p);
      if (std::abs(c - r) < 1e-6) continue;
      ASSERT_EQ(cc.disk_collides(p, r), c <= r)
          << name << " at (" << p.x << ", " << p.y << ") r=" << r << " clearance " << c;
      Point q{p.x + step(rng), p.y + step(rng)};
      double d = 1e300;
      for (const Polygon& poly : cc.pieces()) d = std::min(d, segment_polygon_distance(p, q, poly));
      if (std::abs(d - r) < 1e-6) continue;
      ASSERT_EQ(cc.capsule_collides(p, q, r), d <= r)
          << name << " segment (" << p.x << ", " << p.y << ") -> (" << q.x << ", " << q.y
          << ") r=" << r << " distance " << d;
      hits += d <= r;
      ++checked;
    }
    EXPECT_GT(hits, checked / 10) << name;
    EXPECT_LT(hits, checked) << name;
  }
}

TEST(Collision, LabOccupancyImage) {
  World w(shipped_map("lab"));
  EXPECT_GT(w.collision().object_count(), 5u);
  EXPECT_TRUE(w.is_free(w.start()));
  EXPECT_FALSE(w.is_free({5.0, 1.0}));                       // the partition
  EXPECT_FALSE(w.is_motion_free({2.0, 1.0}, {8.0, 1.0}));    // through it
  EXPECT_TRUE(w.is_motion_free({2.0, 3.3}, {8.0, 3.3}));     // above it
  EXPECT_FALSE(w.is_motion_free({2.0, 2.45}, {4.0, 2.45}));  // between the chair legs
  EXPECT_FALSE(w.is_free({9.5, 1.3}));                       // the cabinet
}

TEST(World, RegionsTerrainAndLevels) {
  World w(shipped_map("hospital_large"));
  std::vector<const Region*> at = w.regions_at({3.0, 3.0});
  ASSERT_EQ(at.size(), 2u);  // on the A / D boundary
  EXPECT_EQ(at[0]->name, "A");
  EXPECT_EQ(at[1]->name, "D");
  const TerrainArea* t = w.terrain_at({21.5, 6.0});
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->name, "stairs_1");
  EXPECT_EQ(w.terrain_at({3.0, 1.0}), nullptr);
  // Up the stairs from the corridor to the hall: free.
  EXPECT_TRUE(w.is_motion_free({21.5, 1.5}, {21.5, 10.5}));
  // Ward E on level 1 is reached through the hall door, not through the wall.
  EXPECT_TRUE(w.is_motion_free({21.5, 13.0}, {15.0, 13.0}));
  EXPECT_FALSE(w.is_motion_free({15.0, 6.5}, {15.0, 12.0}));
  EXPECT_EQ(w.instances("patient").size(), 2u);
  EXPECT_EQ(w.instances("patient", ltl::Formula::ap("E")).size(), 1u);
  EXPECT_EQ(
      w.instances("doctor", ltl::Formula::Or(ltl::Formula::ap("C"), ltl::Formula::ap("H"))).size(),
      2u);
}

TEST(Sampler, FreeSamplesWithFixedSeed) {
  World w(shipped_map("hospital"));
  FreeSpaceSampler s(w, 42);
  for (int i = 0; i < 300; ++i) {
    std::optional<Point> p = s.sample();
    ASSERT_TRUE(p);
    EXPECT_TRUE(w.is_free(*p));
  }
  const Region* a = w.map().find_region("A");
  for (int i = 0; i < 100; ++i) {
    std::optional<Point> p = s.sample_in(a->polygon);
    ASSERT_TRUE(p);
    EXPECT_TRUE(w.in_region(*a, *p));
    EXPECT_TRUE(w.is_free(*p));
  }
  const ObjectInstance* nurse = w.map().find_object("nurse_1");
  for (int i = 0; i < 100; ++i) {
    std::optional<Point> p = s.sample_near(nurse->position, nurse->radius);
    ASSERT_TRUE(p);
    EXPECT_LE(distance(*p, nurse->position), nurse->radius);
  }
  // Deterministic.
  FreeSpaceSampler s1(w, 9), s2(w, 9);
  EXPECT_EQ(*s1.sample(), *s2.sample());
  // Inside a wall there is nothing to find.
  EXPECT_FALSE(s.sample_near({6.0, 5.0}, 0.05, 50));
}

TEST(Geometry, PolygonPredicates) {
  Polygon sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(is_simple(sq));
  EXPECT_DOUBLE_EQ(signed_area(sq), 4.0);
  EXPECT_TRUE(contains(sq, {1, 1}));
  EXPECT_TRUE(contains(sq, {2, 1}));  // boundary
  EXPECT_FALSE(contains(sq, {3, 1}));
  Polygon bow{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_FALSE(is_simple(bow));
  SelfIntersection si = find_self_intersection(bow);
  EXPECT_EQ(si.edge_a, 0);
  EXPECT_EQ(si.edge_b, 2);
  EXPECT_EQ(find_self_intersection(sq).edge_a, -1);
  std::vector<double> ts = segment_polygon_crossings({-1, 1}, {3, 1}, sq);
  ASSERT_EQ(ts.size(), 2u);
  EXPECT_DOUBLE_EQ(ts[0], 0.25);
  EXPECT_DOUBLE_EQ(ts[1], 0.75);
  std::vector<double> tc = segment_circle_crossings({-2, 0}, {2, 0}, {0, 0}, 1);
  ASSERT_EQ(tc.size(), 2u);
  EXPECT_DOUBLE_EQ(tc[0], 0.25);
  EXPECT_DOUBLE_EQ(tc[1], 0.75);
  EXPECT_TRUE(segment_circle_crossings({-2, 5}, {2, 5}, {0, 0}, 1).empty());
}

}  // namespace
}  // namespace vrpc::world
