// Region search coverage: the visibility model behind furniture, frames of
// the simulated camera marking what they show (and nothing behind walls or
// unknown objects), the greedy viewpoint loop on every region of the shipped
// maps (also with a room forbidden), an object hidden behind a table found
// by it where one look-around from the region's middle misses it, and a
// narrow pocket behind a desk that only a higher target looks into.
#include "runtime/executive/search_coverage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>

#include "compiler/common/source.h"
#include "compiler/world/map_loader.h"
#include "runtime/backends/prism_scene.h"
#include "runtime/backends/sim_camera.h"
#include "runtime/backends/sim_detector.h"
#include "runtime/executive/nav_grid.h"

namespace vrpc::executive {
namespace {

using world::Point;

world::World world_of_text(const std::string& text) {
  world::MapParse p = world::load_map(std::make_shared<SourceFile>("<test>", text));
  EXPECT_TRUE(p.map.has_value()) << render_to_string(p.diags);
  return world::World(std::move(*p.map));
}

world::World world_of(const std::string& name) {
  world::MapParse p =
      world::load_map_file(std::string(VRPC_SOURCE_DIR) + "/maps/" + name + ".yaml");
  EXPECT_TRUE(p.map.has_value()) << render_to_string(p.diags);
  return world::World(std::move(*p.map));
}

/// A hall H (x < 4) and a room K (x > 4) joined by a door at y 2.4..3.6; a
/// table 1 × 2 m in the room.
const char* kTableRoom = R"(format: vrpc-map
version: 1
name: table_room
bounds: {min: [0, 0], max: [10, 6]}
walls:
  - line: [[0, 0], [10, 0], [10, 6], [0, 6], [0, 0]]
  - line: [[4, 0], [4, 2.4]]
  - line: [[4, 3.6], [4, 6]]
obstacles:
  - {name: table, polygon: [[6.5, 2], [7.5, 2], [7.5, 4], [6.5, 4]]}
regions:
  - {name: H, polygon: [[0, 0], [4, 0], [4, 6], [0, 6]]}
  - {name: K, polygon: [[4, 0], [10, 0], [10, 6], [4, 6]]}
start: {x: 1, y: 3}
)";

/// A greedy search of `region` from `start`: next_viewpoint, travel there,
/// `look` (a full turn), mark it visited; until nothing is proposed.
struct SearchRun {
  int viewpoints = 0;
  double path = 0;
  std::vector<Point> at;
};
SearchRun greedy_search(SearchCoverage& cov, const NavGrid& grid, const std::string& region,
                        Point start, const std::function<void(Point)>& look,
                        int max_viewpoints = 60) {
  SearchRun run;
  Point pos = start;
  while (run.viewpoints < max_viewpoints) {
    std::optional<Viewpoint> vp = cov.next_viewpoint(region, grid.distance_field(pos));
    if (!vp) break;
    EXPECT_NEAR(cov.new_area(region, vp->cell), vp->new_area, 1e-9);
    run.path += vp->travel;
    pos = vp->point;
    run.at.push_back(pos);
    look(pos);
    EXPECT_LT(cov.new_area(region, vp->cell), 0.5 * vp->new_area);
    cov.mark_visited(region, vp->cell);
    ++run.viewpoints;
  }
  return run;
}

TEST(SearchCoverage, DetectionRangeOfTheDefaultCamera) {
  // f = 160 / tan 30° = 277 px; a bottle 0.08 × 0.25 m; 16 px, 5 px wide.
  const double f = 160 / std::tan(M_PI / 6);
  EXPECT_NEAR(detection_range(f, 0.08, 0.25, 16, 5), f * 0.08 / 5, 1e-12);
  EXPECT_NEAR(detection_range(f, 0.08, 0.25, 16, 5), 4.43, 0.01);
  // A person is limited by its pixel count only far beyond the depth range.
  EXPECT_GT(detection_range(f, 0.44, 1.7, 16, 5), 20);
  EXPECT_NEAR(CoverageParams{}.range, detection_range(f, 0.08, 0.25, 16, 5), 0.1);
}

TEST(SearchCoverage, FloorBehindTheTableIsHiddenFromTheDoorSide) {
  world::World w = world_of_text(kTableRoom);
  NavGrid grid(w);
  SearchCoverage cov(w, grid);
  const int behind = grid.cell_of({8.0, 3.0});  // east of the table
  const int front = grid.cell_of({6.0, 3.0});   // west of it, in view
  const int in_table = grid.cell_of({7.0, 3.0});
  const int in_wall = grid.cell_of({4.0, 1.0});
  EXPECT_TRUE(cov.floor(behind));
  EXPECT_FALSE(cov.floor(in_table));
  EXPECT_FALSE(cov.floor(in_wall));
  // From the door side the table hides it; from the north and the east it shows.
  const Point door_side{4.8, 3.0}, north{8.0, 5.2}, east{9.3, 3.0};
  EXPECT_FALSE(cov.visible(door_side, behind));
  EXPECT_TRUE(cov.visible(door_side, front));
  EXPECT_TRUE(cov.visible(north, behind));
  EXPECT_TRUE(cov.visible(east, behind));
  // Nothing through the wall; through the door, yes.
  EXPECT_FALSE(cov.visible({2.0, 1.0}, grid.cell_of({5.0, 1.0})));
  EXPECT_TRUE(cov.visible({2.0, 3.0}, grid.cell_of({5.0, 3.0})));
  // Within `near` of the viewpoint nothing is seen; beyond the range neither.
  EXPECT_FALSE(cov.visible({6.0, 1.0}, grid.cell_of({6.3, 1.0})));
  EXPECT_TRUE(cov.visible({6.0, 1.0}, grid.cell_of({6.9, 1.0})));
  EXPECT_FALSE(cov.visible({4.5, 0.8}, grid.cell_of({9.5, 0.8})));

  // A turn at the door side marks the front, not what is behind.
  cov.observe_turn(door_side);
  EXPECT_TRUE(cov.seen(front));
  EXPECT_FALSE(cov.seen(behind));
  double after_one = cov.fraction_seen("K");
  EXPECT_GT(after_one, 0.3);
  EXPECT_LT(after_one, 0.95);
  cov.observe_turn(north);
  EXPECT_TRUE(cov.seen(behind));
  EXPECT_GT(cov.fraction_seen("K"), after_one);

  // A known solid object blocks the view too; its own cells are not observable.
  cov.reset_all();
  cov.set_standing({{}, {{{8.0, 4.5}, 0.3}}});
  EXPECT_FALSE(cov.visible(north, grid.cell_of({8.0, 4.3})));
  EXPECT_FALSE(cov.visible({8.0, 1.0}, grid.cell_of({8.0, 5.5})));
  std::vector<int> obs = cov.observable_cells("K");
  EXPECT_FALSE(std::binary_search(obs.begin(), obs.end(), grid.cell_of({8.0, 4.5})));
  EXPECT_TRUE(std::binary_search(obs.begin(), obs.end(), behind));
}

TEST(SearchCoverage, ObservabilityFollowsWhereTheRobotMayStand) {
  world::World w = world_of_text(kTableRoom);
  NavGrid grid(w);
  SearchCoverage cov(w, grid);
  RegionCoverage all = cov.coverage("K");
  EXPECT_GT(all.observable_cells, 0.9 * all.floor_cells);
  // Standing only 2 m or more west of the door: the room is observable
  // through the door's cone only.
  cov.set_standing({[&](int c) { return grid.centre(c).x < 2.0; }, {}});
  RegionCoverage from_hall = cov.coverage("K");
  EXPECT_EQ(from_hall.floor_cells, all.floor_cells);
  EXPECT_LT(from_hall.observable_cells, 0.5 * all.floor_cells);
  EXPECT_GT(from_hall.observable_cells, 0);
  std::vector<int> obs = cov.observable_cells("K");
  EXPECT_TRUE(std::binary_search(obs.begin(), obs.end(), grid.cell_of({5.5, 3.0})));
  EXPECT_FALSE(std::binary_search(obs.begin(), obs.end(), grid.cell_of({5.0, 5.5})));
  // Nowhere to stand: nothing observable, nothing to do.
  cov.set_standing({[](int) { return false; }, {}});
  EXPECT_EQ(cov.coverage("K").observable_cells, 0);
  EXPECT_DOUBLE_EQ(cov.fraction_seen("K"), 1.0);
  EXPECT_FALSE(cov.next_viewpoint("K", grid.distance_field({1, 3})).has_value());
  EXPECT_THROW(cov.coverage("Q"), std::invalid_argument);
}

/// The simulated camera over a map (default model: 0.3 m up, level, 60°).
struct Camera {
  backends::CameraModel model;
  backends::PrismScene scene;
  backends::SimCamera camera;
  explicit Camera(const world::Map& map)
      : scene(map, backends::SolidHeights{}), camera(model, scene) {}
  /// Frames of a full turn at p: the 5 Hz frames of a 0.8 · 1.5 rad/s turn.
  std::vector<perception::Frame> turn(Point p, std::mt19937_64* rng = nullptr) const {
    std::vector<perception::Frame> out;
    const int n = static_cast<int>(std::ceil(2 * M_PI / (0.8 * 1.5) * model.rate));
    for (int k = 0; k < n; ++k)
      out.push_back(camera.render({p.x, p.y, 2 * M_PI * k / n}, 0.2 * k, rng).frame);
    return out;
  }
};

TEST(SearchCoverage, ObserveMarksWhatTheSimulatedCameraShows) {
  world::World w = world_of("hospital");
  NavGrid grid(w);
  SearchCoverage cov(w, grid);
  Camera cam(w.map());
  std::mt19937_64 rng(11);
  const Point at{3.0, 5.0};  // room A, north of its door
  int added = 0;
  for (const perception::Frame& f : cam.turn(at, &rng)) added += cov.observe(f);
  EXPECT_GT(added, 1000);

  // The model's turn, with the camera's reach (0.25 m ahead, 0.46 m near):
  // what the frames mark lies within it (one cell of slack), and they mark
  // nearly all of the model's default turn.
  CoverageParams wide;
  wide.range = 4.5 + 0.25 + 0.1;
  wide.near = 0.3;
  SearchCoverage reach(w, grid, wide);
  reach.observe_turn(at);
  SearchCoverage model(w, grid);
  model.observe_turn(at);
  const std::size_t n = static_cast<std::size_t>(grid.width()) * grid.height();
  int seen = 0, outside = 0, model_cells = 0, model_seen = 0;
  for (std::size_t c = 0; c < n; ++c) {
    const int cell = static_cast<int>(c);
    if (model.seen(cell)) ++model_cells, model_seen += cov.seen(cell);
    if (!cov.seen(cell)) continue;
    ++seen;
    Point p = grid.centre(cell);
    EXPECT_LT(p.x, 6.0) << "behind the wall A | B: " << p.x << "," << p.y;
    bool near_model = false;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        near_model = near_model || reach.seen(grid.cell_of({p.x + 0.1 * di, p.y + 0.1 * dj}));
    if (!near_model) ++outside;
  }
  EXPECT_LT(outside, 0.01 * seen) << outside << " of " << seen;
  EXPECT_GT(model_seen, 0.95 * model_cells) << model_seen << " of " << model_cells;
  // The corridor only through the door: its cells seen lie in the door's cone.
  for (std::size_t c = 0; c < n; ++c)
    if (cov.seen(static_cast<int>(c))) {
      Point p = grid.centre(static_cast<int>(c));
      if (p.y < 3.0) {
        EXPECT_LT(std::abs(p.x - 3.0), 2.2) << p.x << "," << p.y;
      }
    }
  // Roughly a disc of the range around the robot in room A (less the bed's shadow).
  std::printf("turn at (3, 5): %d cells seen (%.1f m²), model %d\n", seen, 0.01 * seen,
              model_cells);
}

TEST(SearchCoverage, APitchedCameraSeesTheNearFloorAndNothingBehindWalls) {
  world::World w = world_of("hospital");
  NavGrid grid(w);
  Camera cam(w.map());
  backends::CameraModel pitched;
  pitched.pitch_deg = 20;
  backends::SimCamera camera(pitched, cam.scene);
  SearchCoverage level(w, grid), down(w, grid);
  const Point at{3.0, 5.0};
  for (const perception::Frame& f : cam.turn(at)) level.observe(f);
  for (int k = 0; k < 26; ++k)
    down.observe(camera.render({at.x, at.y, 2 * M_PI * k / 26}, 0).frame);
  int both = 0, only_down = 0, down_seen = 0;
  for (int c = 0; c < grid.width() * grid.height(); ++c) {
    if (!down.seen(c)) continue;
    ++down_seen;
    EXPECT_LT(grid.centre(c).x, 6.0);
    (level.seen(c) ? both : only_down)++;
  }
  // The lowest row looks 43° down: the floor from 0.21 m ahead of the
  // camera, which a level camera misses; the rest is the same floor.
  EXPECT_GT(down_seen, 0.9 * level.seen_cells("A").size());
  EXPECT_LT(only_down, 0.1 * down_seen);
  EXPECT_GT(only_down, 0);
}

TEST(SearchCoverage, AnObjectTheMapDoesNotKnowHidesTheFloorBehindIt) {
  world::World w = world_of("hospital");
  NavGrid grid(w);
  Camera cam(w.map());
  // A cabinet-sized box 1.5 m east of the robot in room B.
  backends::PlacedObject box;
  box.index = 0;
  box.position = {10.5, 5.0};
  box.shape = backends::Shape::box(0.5, 0.8, 1.2);
  const Point at{9.0, 5.0};
  const int behind = grid.cell_of({11.5, 5.0});
  {
    SearchCoverage cov(w, grid);
    for (const perception::Frame& f : cam.turn(at)) cov.observe(f);
    EXPECT_TRUE(cov.seen(behind));
  }
  cam.scene.set_objects({box});
  SearchCoverage cov(w, grid);
  for (const perception::Frame& f : cam.turn(at)) cov.observe(f);
  EXPECT_FALSE(cov.seen(behind));
  EXPECT_FALSE(cov.seen(grid.cell_of({11.0, 5.0})));
  EXPECT_TRUE(cov.seen(grid.cell_of({10.0, 5.0})));  // in front of it
  EXPECT_TRUE(cov.seen(grid.cell_of({11.5, 6.5})));  // beside its shadow
}

TEST(SearchCoverage, GreedySearchCoversEveryRegionOfTheShippedMaps) {
  for (const char* name : {"hospital", "lab", "hospital_large"}) {
    world::World w = world_of(name);
    NavGrid grid(w);
    for (const world::Region& r : w.map().regions) {
      SearchCoverage cov(w, grid);
      SearchRun run =
          greedy_search(cov, grid, r.name, w.start(), [&](Point p) { cov.observe_turn(p); });
      RegionCoverage c = cov.coverage(r.name);
      std::printf(
          "%-15s %-2s floor %6.1f m² observable %6.1f m² seen %5.3f  %2d viewpoints %6.1f m\n",
          name, r.name.c_str(), c.floor_cells * c.cell_area, c.observable_cells * c.cell_area,
          c.fraction, run.viewpoints, run.path);
      EXPECT_GE(c.fraction, 0.95) << name << " " << r.name;
      EXPECT_GT(c.observable_cells, 0.9 * c.floor_cells) << name << " " << r.name;
      // About one viewpoint per 6 m² of floor at most (a 4.5 m range sees far more).
      EXPECT_LE(run.viewpoints, 2 + c.floor_cells * c.cell_area / 6) << name << " " << r.name;
      EXPECT_TRUE(cov.region_searched(r.name));
      EXPECT_FALSE(cov.next_viewpoint(r.name, grid.distance_field(w.start())).has_value());
    }
  }
}

TEST(SearchCoverage, AForbiddenRoomIsSearchedFromOutsideAndNeverEntered) {
  world::World w = world_of("hospital");
  NavGrid grid(w);
  const world::Region& c_room = *w.map().find_region("C");
  auto allowed = [&](int c) { return !w.in_region(c_room, grid.centre(c)); };
  for (const char* region : {"C", "B", "D"}) {
    SearchCoverage cov(w, grid);
    cov.set_standing({allowed, {}});
    SearchRun run =
        greedy_search(cov, grid, region, w.start(), [&](Point p) { cov.observe_turn(p); });
    for (Point p : run.at)
      EXPECT_FALSE(w.in_region(c_room, p)) << region << ": " << p.x << "," << p.y;
    RegionCoverage c = cov.coverage(region);
    EXPECT_GE(c.fraction, 0.95) << region;
    if (std::string(region) == "C") {
      // Seen through the doors only: a part of the room.
      EXPECT_LT(c.observable_cells, 0.95 * c.floor_cells);
      EXPECT_GT(c.observable_cells, 0.5 * c.floor_cells);
    }
    std::printf("C forbidden, %s: observable %.1f of %.1f m², %d viewpoints, %.1f m\n", region,
                c.observable_cells * c.cell_area, c.floor_cells * c.cell_area, run.viewpoints,
                run.path);
  }
}

/// Frames of a turn at p with `look` applied to each render.
void turn_renders(const Camera& cam, Point p, std::mt19937_64& rng,
                  const std::function<void(const backends::CameraRender&)>& look) {
  const int n = static_cast<int>(std::ceil(2 * M_PI / (0.8 * 1.5) * cam.model.rate));
  for (int k = 0; k < n; ++k) look(cam.camera.render({p.x, p.y, 2 * M_PI * k / n}, 0.2 * k, &rng));
}

TEST(SearchCoverage, AnObjectBehindTheTableIsSeenBeforeTheRoomCountsAsSearched) {
  world::World w = world_of_text(kTableRoom);
  NavGrid grid(w);
  Camera cam(w.map());
  // A bottle east of the table, in its shadow from the door and from the
  // free point nearest the room's vertex mean (today's one look-around).
  backends::PlacedObject bottle;
  bottle.index = 0;
  bottle.position = {8.3, 3.1};
  bottle.shape = backends::Shape::cylinder(0.04, 0.25);
  cam.scene.set_objects({bottle});
  const int cell = grid.cell_of(bottle.position);
  backends::SimDetector detector(backends::DetectorModel{}, {"water"}, {});
  std::mt19937_64 rng(5);
  int boxes = 0;
  auto look = [&](SearchCoverage& cov) {
    return [&](const backends::CameraRender& r) {
      cov.observe(r.frame);
      if (!detector.true_boxes(r).empty()) ++boxes;
    };
  };
  {
    SearchCoverage cov(w, grid);
    const Point middle = region_point(w, grid, *w.map().find_region("K"));
    turn_renders(cam, middle, rng, look(cov));
    EXPECT_FALSE(cov.seen(cell)) << middle.x << "," << middle.y;
    EXPECT_EQ(boxes, 0);
    EXPECT_LT(cov.fraction_seen("K"), 0.95);
  }
  SearchCoverage cov(w, grid);
  SearchRun run = greedy_search(cov, grid, "K", w.start(),
                                [&](Point p) { turn_renders(cam, p, rng, look(cov)); });
  EXPECT_GE(cov.fraction_seen("K"), 0.95);
  EXPECT_TRUE(cov.seen(cell));
  EXPECT_GT(boxes, 0) << "the detector never had the bottle in view";
  std::printf("room K with frames: %d viewpoints, %.1f m, %.3f seen, bottle boxed in %d frames\n",
              run.viewpoints, run.path, cov.fraction_seen("K"), boxes);
}

TEST(SearchCoverage, ANarrowPocketBehindTheDeskNeedsAHigherTarget) {
  // hospital's room B: a bottle between desk_b (y 7.6..8.6) and the north
  // wall (face at 8.925), 1.7 % of the room's floor. The 95 % search may
  // stop before looking along the strip; a target of 1 does look.
  world::World w = world_of("hospital");
  NavGrid grid(w);
  Camera cam(w.map());
  backends::PlacedObject bottle;
  bottle.index = 0;
  bottle.position = {10.7, 8.76};
  bottle.shape = backends::Shape::cylinder(0.04, 0.25);
  cam.scene.set_objects({bottle});
  const int cell = grid.cell_of(bottle.position);
  std::mt19937_64 rng(5);
  CoverageParams all;
  all.target_fraction = 1.0;
  SearchCoverage cov(w, grid, all);
  SearchRun run = greedy_search(cov, grid, "B", w.start(), [&](Point p) {
    turn_renders(cam, p, rng, [&](const backends::CameraRender& r) { cov.observe(r.frame); });
  });
  EXPECT_TRUE(cov.seen(cell));
  std::printf("room B, target 1: %d viewpoints, %.1f m, %.3f seen\n", run.viewpoints, run.path,
              cov.fraction_seen("B"));
}

}  // namespace
}  // namespace vrpc::executive
