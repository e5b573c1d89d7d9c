// Loading scenario files: the shipped ones, defaults, and located errors
// that name the valid choices.
#include "runtime/backends/scenario_loader.h"

#include <gtest/gtest.h>

#include "tests/backends/backends_test_util.h"

namespace vrpc::backends {
namespace {

using testing::scenario_from_text;
using testing::scenario_header;
using testing::write_files;

/// The rendered diagnostics of loading `text`.
std::string errors_of(const std::string& text) {
  ScenarioParse p = load_scenario_file(write_files("bad.yaml", text));
  EXPECT_FALSE(p.scenario.has_value());
  return render_to_string(p.diags);
}

TEST(ScenarioLoader, ShippedScenariosLoadWithoutDiagnostics) {
  for (const char* name : {"hospital_paper", "lab_paper", "hospital_busy", "hospital_doorway",
                           "hospital_vanish", "hospital_noisy"}) {
    ScenarioParse p = load_scenario_file(
        testing::source_path(std::string("examples/scenarios/") + name + ".yaml"));
    EXPECT_EQ(render_to_string(p.diags), "") << name;
    ASSERT_TRUE(p.scenario) << name;
    EXPECT_EQ(p.scenario->name, name);
  }
}

TEST(ScenarioLoader, HospitalPaperContents) {
  Scenario s =
      load_scenario_or_throw(testing::source_path("examples/scenarios/hospital_paper.yaml"));
  EXPECT_EQ(s.map.name, "hospital");
  const SimInstance* doctor = s.find("doctor_1");
  ASSERT_TRUE(doctor);
  EXPECT_TRUE(doctor->moved);
  EXPECT_DOUBLE_EQ(doctor->position.x, 15.0);
  const SimInstance* a = s.find("a");
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->from_map);
  EXPECT_EQ(a->object_class, "can");
  // Leaving room C by its door (15, 3) for a can, a is nearer than the map's b.
  EXPECT_TRUE(world::contains(s.map.find_region("D")->polygon, a->position));
  EXPECT_LT(world::distance(a->position, {15, 3}), world::distance(s.find("b")->position, {15, 3}));
  EXPECT_FALSE(s.find("nurse_1")->moved);
  EXPECT_DOUBLE_EQ(s.start.x, 1.0);
  EXPECT_DOUBLE_EQ(s.start.y, 1.5);
}

TEST(ScenarioLoader, LabPaperObjectsInA) {
  Scenario s = load_scenario_or_throw(testing::source_path("examples/scenarios/lab_paper.yaml"));
  const world::Region* a = s.map.find_region("A");
  const world::Region* b = s.map.find_region("B");
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(world::contains(a->polygon, s.find("water_1")->position));
  EXPECT_TRUE(world::contains(a->polygon, s.find("bag_1")->position));
  EXPECT_TRUE(world::contains(b->polygon, s.find("human_1")->position));
}

TEST(ScenarioLoader, DefaultsWithOnlyTheMap) {
  Scenario s = scenario_from_text(scenario_header());
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.limits.max_speed, 1.0);
  EXPECT_DOUBLE_EQ(s.limits.max_yaw_rate, 1.5);
  EXPECT_DOUBLE_EQ(s.limits.max_accel, 1.5);
  EXPECT_EQ(s.camera.width, 320);
  EXPECT_EQ(s.camera.height_px, 240);
  EXPECT_DOUBLE_EQ(s.camera.height, 0.3);
  EXPECT_DOUBLE_EQ(s.camera.rate, 5);
  EXPECT_DOUBLE_EQ(s.start.x, 1.0);
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.instances[0].id, "doctor_1");
  EXPECT_EQ(s.instances[0].shape.kind, Shape::kCylinder);
  EXPECT_DOUBLE_EQ(s.instances[0].shape.radius, 0.22);
  EXPECT_DOUBLE_EQ(s.instances[0].shape.height, 1.7);
  EXPECT_DOUBLE_EQ(s.instances[1].shape.radius, 0.2);
  EXPECT_DOUBLE_EQ(s.instances[1].shape.height, 0.6);
}

TEST(ScenarioLoader, EveryFieldIsRead) {
  Scenario s = scenario_from_text(scenario_header() + R"(name: full
seed: 42
time_limit: 120
robot:
  start: {x: 2, y: 2, yaw: 1.0}
  max_speed: 0.8
  max_reverse_speed: 0.3
  max_lateral_speed: 0.2
  max_yaw_rate: 1.0
  max_accel: 1.0
  max_yaw_accel: 2.0
heights: {walls: 3.0, obstacles: 0.5, grid: 2.0}
camera: {forward: 0.2, height: 0.4, pitch_deg: 10, hfov_deg: 70, image: [160, 120], rate: 10,
         min_range: 0.2, max_range: 6, depth_noise: 0.02}
detector: {miss_rate: 0.1, false_positive_rate: 0.05, box_jitter: 1.5,
           min_visible_fraction: 0.5, min_box_pixels: 8}
instances:
  - {id: doctor_1, position: [4, 5], shape: {kind: cylinder, radius: 0.25, height: 1.8},
     colour: [255, 0, 0], appear: 1, vanish: 50}
  - {id: can_1, absent: true}
objects:
  - id: bag_9
    class: bag
    position: [3, 2]
    shape: {kind: box, size: [0.4, 0.3, 0.5], yaw: 0.5}
    solid: false
    route: {waypoints: [[4, 2], {at: [4, 1], pause: 3}], speed: 0.5, mode: once, start: 2}
)");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.time_limit, 120);
  EXPECT_DOUBLE_EQ(s.start.yaw, 1.0);
  EXPECT_DOUBLE_EQ(s.limits.max_lateral_speed, 0.2);
  EXPECT_DOUBLE_EQ(s.limits.max_yaw_accel, 2.0);
  EXPECT_DOUBLE_EQ(s.heights.obstacles, 0.5);
  EXPECT_DOUBLE_EQ(s.camera.pitch_deg, 10);
  EXPECT_EQ(s.camera.width, 160);
  EXPECT_DOUBLE_EQ(s.camera.depth_noise, 0.02);
  EXPECT_DOUBLE_EQ(s.detector.min_visible_fraction, 0.5);
  EXPECT_EQ(s.detector.min_box_pixels, 8);
  const SimInstance* d = s.find("doctor_1");
  EXPECT_TRUE(d->moved);
  EXPECT_DOUBLE_EQ(d->shape.radius, 0.25);
  EXPECT_EQ(d->colour[0], 255);
  EXPECT_DOUBLE_EQ(d->appear_time, 1);
  EXPECT_DOUBLE_EQ(d->vanish_time, 50);
  EXPECT_TRUE(s.find("can_1")->absent);
  const SimInstance* bag = s.find("bag_9");
  ASSERT_TRUE(bag && bag->route);
  EXPECT_EQ(bag->shape.kind, Shape::kBox);
  EXPECT_DOUBLE_EQ(bag->shape.size_y, 0.3);
  EXPECT_FALSE(bag->solid);
  EXPECT_FALSE(bag->route->loop);
  EXPECT_DOUBLE_EQ(bag->route->waypoints[1].pause, 3);
  EXPECT_DOUBLE_EQ(bag->route->start_time, 2);
}

TEST(ScenarioLoader, UnknownKeyIsLocatedWithSuggestion) {
  std::string e = errors_of(scenario_header() + "sede: 3\n");
  EXPECT_NE(e.find("bad.yaml:4:1: error: unknown key 'sede' in the scenario; did you mean 'seed'?"),
            std::string::npos)
      << e;
}

TEST(ScenarioLoader, BadFieldValueIsLocated) {
  std::string e = errors_of(scenario_header() + "detector:\n  miss_rate: 1.5\n");
  EXPECT_NE(e.find("bad.yaml:5:14: error: detector miss_rate must be a probability in [0, 1], "
                   "got 1.5"),
            std::string::npos)
      << e;
  e = errors_of(scenario_header() + "camera: {rate: -1}\n");
  EXPECT_NE(e.find("bad.yaml:4:16: error: camera rate must be positive, got -1"), std::string::npos)
      << e;
}

TEST(ScenarioLoader, UnknownInstanceIdNamesTheMapsIds) {
  std::string e =
      errors_of(scenario_header() + "instances:\n  - {id: doktor_1, position: [1, 1]}\n");
  EXPECT_NE(
      e.find("bad.yaml:5:10: error: the map 'room' has no instance 'doktor_1' (did you mean "
             "'doctor_1'?); its instances are doctor_1, can_1 (put new ones under 'objects')"),
      std::string::npos)
      << e;
}

TEST(ScenarioLoader, ExtraObjectMayNotReuseAMapId) {
  std::string e =
      errors_of(scenario_header() + "objects:\n  - {id: can_1, class: can, position: [1, 1]}\n");
  EXPECT_NE(e.find("bad.yaml:5:10: error: id 'can_1' is already used by an instance of the map"),
            std::string::npos)
      << e;
}

TEST(ScenarioLoader, BadShapeNamesTheKinds) {
  std::string e = errors_of(scenario_header() +
                            "objects:\n  - {id: x, class: can, position: [1, 1], "
                            "shape: {kind: sphere, radius: 1}}\n");
  EXPECT_NE(e.find("bad.yaml:5:57: error: object 'x': unknown shape kind 'sphere'; shapes are "
                   "cylinder, box"),
            std::string::npos)
      << e;
  e = errors_of(scenario_header() +
                "objects:\n  - {id: x, class: can, position: [1, 1], "
                "shape: {kind: box, radius: 1}}\n");
  EXPECT_NE(e.find("error: object 'x': a box has 'size: [sx, sy, sz]' and 'yaw', not 'radius'"),
            std::string::npos)
      << e;
}

TEST(ScenarioLoader, BadRouteModeNamesTheModes) {
  std::string e = errors_of(scenario_header() +
                            "objects:\n  - {id: p, class: person, position: [1, 1], route: "
                            "{waypoints: [[2, 2]], mode: forever}}\n");
  EXPECT_NE(e.find("bad.yaml:5:81: error: object 'p' route mode 'forever' is not a mode; modes are "
                   "loop, once"),
            std::string::npos)
      << e;
}

TEST(ScenarioLoader, WrongFormatVersionAndMissingMap) {
  std::string e = errors_of("format: vrpc-map\nversion: 2\nmap: room.yaml\n");
  EXPECT_NE(e.find("bad.yaml:1:9: error: format is 'vrpc-map'; a vrpc scenario says 'format: "
                   "vrpc-scenario'"),
            std::string::npos)
      << e;
  // Another format is the only error (a map given as a scenario does not
  // list every map key as unknown).
  EXPECT_EQ(e.find("version"), std::string::npos) << e;
  e = errors_of("format: vrpc-scenario\nversion: 2\nmap: room.yaml\n");
  EXPECT_NE(e.find("bad.yaml:2:10: error: scenario format version 2 is not supported"),
            std::string::npos)
      << e;
  e = errors_of("format: vrpc-scenario\nversion: 1\nmap: nowhere.yaml\n");
  EXPECT_NE(e.find("bad.yaml:3:6: error: map file"), std::string::npos) << e;
  e = errors_of("format: vrpc-scenario\nversion: 1\n");
  EXPECT_NE(e.find("error: the scenario needs a 'map'"), std::string::npos) << e;
}

TEST(ScenarioLoader, ErrorsOfTheMapAreReportedInTheMapFile) {
  ScenarioParse p = load_scenario_file(
      write_files("s.yaml", scenario_header(), "format: vrpc-map\nversion: 1\nbounds: 3\n"));
  EXPECT_FALSE(p.scenario);
  std::string e = render_to_string(p.diags);
  EXPECT_NE(e.find("room.yaml:3:9: error: bounds must be a mapping"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:3:6: error: the map 'room.yaml' has errors (reported above)"),
            std::string::npos)
      << e;
}

TEST(ScenarioLoader, AnAbsentInstanceHasNoPosition) {
  std::string e = errors_of(scenario_header() +
                            "instances:\n  - {id: can_1, absent: true, position: [1, 1]}\n");
  EXPECT_NE(e.find("bad.yaml:5:31: error: instance 'can_1' is absent; 'position' means nothing "
                   "for it"),
            std::string::npos)
      << e;
  e = errors_of(scenario_header() + "instances:\n  - {id: can_1}\n  - {id: can_1}\n");
  EXPECT_NE(e.find("bad.yaml:6:10: error: instance 'can_1' is listed twice"), std::string::npos)
      << e;
}

TEST(ScenarioLoader, NamedObstacleHeights) {
  const char* map = R"(format: vrpc-map
version: 1
name: room
bounds: {min: [0, 0], max: [10, 6]}
obstacles:
  - {name: bed, polygon: [[3, 3], [4, 3], [4, 4], [3, 4]]}
  - {name: desk, polygon: [[6, 3], [7, 3], [7, 4], [6, 4]]}
start: {x: 1, y: 1, yaw: 0}
)";
  Scenario s =
      scenario_from_text(scenario_header() + "heights: {obstacles: 0.7, named: {bed: 0.5}}\n", map);
  EXPECT_DOUBLE_EQ(s.heights.obstacle("bed"), 0.5);
  EXPECT_DOUBLE_EQ(s.heights.obstacle("desk"), 0.7);
  ScenarioParse p = load_scenario_file(
      write_files("bad.yaml", scenario_header() + "heights: {named: {bet: 0.5}}\n", map));
  std::string e = render_to_string(p.diags);
  EXPECT_NE(e.find("bad.yaml:4:19: error: unknown key 'bet' in heights named; did you mean 'bed'?"),
            std::string::npos)
      << e;
}

TEST(ScenarioLoader, RouteThroughAWallIsAWarning) {
  ScenarioParse p = load_scenario_file(write_files(
      "w.yaml", scenario_header() +
                    "objects:\n  - {id: p, class: person, position: [1, 1], route: {waypoints: "
                    "[[3, 1], [8, 1]], mode: once}}\n"));
  ASSERT_TRUE(p.scenario);
  std::string e = render_to_string(p.diags);
  ASSERT_EQ(p.diags.list().size(), 1u) << e;
  EXPECT_EQ(p.diags.list()[0].name, "route-through-solid");
  EXPECT_NE(e.find("the route of 'p' from (3, 1) to (8, 1) passes through a wall or obstacle"),
            std::string::npos)
      << e;
}

TEST(ScenarioLoader, StartInCollisionAndVanishBeforeAppear) {
  std::string e = errors_of(scenario_header() + "robot:\n  start: {x: 5.1, y: 3}\n");
  EXPECT_NE(e.find("bad.yaml:5:10: error: robot start (5.1, 3) is in collision"), std::string::npos)
      << e;
  e = errors_of(scenario_header() + "instances:\n  - {id: can_1, appear: 5, vanish: 2}\n");
  EXPECT_NE(e.find("error: instance 'can_1' vanishes at 2 s, not after it appears (5 s)"),
            std::string::npos)
      << e;
}

TEST(ScenarioLoader, InstanceInAWallIsAWarning) {
  ScenarioParse p = load_scenario_file(write_files(
      "w.yaml", scenario_header() + "objects:\n  - {id: x, class: can, position: [5.1, 1]}\n"));
  ASSERT_TRUE(p.scenario);
  ASSERT_EQ(p.diags.list().size(), 1u);
  EXPECT_EQ(p.diags.list()[0].name, "instance-in-solid");
}

TEST(ScenarioLoader, ThrowingLoaderRendersTheDiagnostics) {
  std::string path = write_files("bad.yaml", scenario_header() + "seed: -3\n");
  try {
    load_scenario_or_throw(path);
    FAIL() << "no throw";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("vrpc: " + path +
                                         ":4:7: error: seed must be a "
                                         "non-negative integer, got -3"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vrpc::backends
