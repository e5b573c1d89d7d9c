// Helpers shared by the backends tests: small maps and scenarios written to
// a temporary directory, and the shipped scenarios.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "runtime/backends/scenario.h"
#include "runtime/backends/scenario_loader.h"

namespace vrpc::backends::testing {

/// A room [0, 10] × [0, 6] without walls around it (the bounds stop the
/// robot), one wall slab x in [5, 5.2] over the whole height, nothing else.
inline const char* kWallRoomMap = R"(format: vrpc-map
version: 1
name: room
bounds: {min: [0, 0], max: [10, 6]}
walls:
  - polygon: [[5, 0], [5.2, 0], [5.2, 6], [5, 6]]
objects:
  - {class: doctor, id: doctor_1, position: [3, 4], movable: true}
  - {class: can, id: can_1, position: [2, 1]}
start: {x: 1, y: 3, yaw: 0}
)";

/// The scenario header over `map` (a path relative to the scenario file).
inline std::string scenario_header(const std::string& map = "room.yaml") {
  return "format: vrpc-scenario\nversion: 1\nmap: " + map + "\n";
}

/// Writes `text` to `name` in a fresh temporary directory of this test and
/// returns its path; the room map is written next to it as room.yaml.
inline std::string write_files(const std::string& name, const std::string& text,
                               const std::string& map_text = kWallRoomMap) {
  namespace fs = std::filesystem;
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(::testing::TempDir()) /
                 (std::string("vrpc_backends_") + info->test_suite_name() + "_" + info->name());
  fs::create_directories(dir);
  std::ofstream(dir / "room.yaml") << map_text;
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

/// Loads scenario text (written with write_files); fails the test on errors.
inline Scenario scenario_from_text(const std::string& text,
                                   const std::string& map_text = kWallRoomMap) {
  ScenarioParse p = load_scenario_file(write_files("s.yaml", text, map_text));
  EXPECT_FALSE(p.diags.has_errors()) << render_to_string(p.diags);
  if (!p.scenario) throw std::runtime_error("test scenario did not load");
  return std::move(*p.scenario);
}

/// A noise-free detector and camera: no misses, no false positives, no
/// jitter, no depth noise.
inline void make_exact(Scenario& s) {
  s.camera.depth_noise = 0;
  s.detector.miss_rate = 0;
  s.detector.false_positive_rate = 0;
  s.detector.box_jitter = 0;
}

/// The path of a file of the source tree.
inline std::string source_path(const std::string& rel) {
  return std::string(VRPC_SOURCE_DIR) + "/" + rel;
}

}  // namespace vrpc::backends::testing
