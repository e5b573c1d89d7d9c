// The MuJoCo scene built from a map: stairs geometry and ground heights, walls as boxes, the
// large hospital's flight and upper floor, and MuJoCo accepting the result.
#include "runtime/backends/mujoco_scene.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>

#include "compiler/world/map_loader.h"

namespace vrpc::backends {
namespace {

/// Whether MuJoCo loads `xml`; fills `err` otherwise.
bool mujoco_loads(const std::string& xml, std::string& err) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], xml.data(), xml.size());
  char buf[1000] = "";
  mjModel* m = mj_loadXML("scene.xml", vfs.get(), buf, sizeof buf);
  mj_deleteVFS(vfs.get());
  err = buf;
  if (!m) return false;
  mj_deleteModel(m);
  return true;
}

TEST(MujocoScene, TestStairsClimbTenCentimetreSteps) {
  const MujocoScene s = build_scene(test_map(true, 5, 0.10));
  EXPECT_DOUBLE_EQ(s.ground_height(0.5, 0), 0);
  // Steps of 0.30 m from x = 1.5: step k covers [1.5 + 0.3 (k − 1), 1.5 + 0.3 k].
  for (int k = 1; k <= 5; ++k) EXPECT_NEAR(s.ground_height(1.5 + 0.3 * k - 0.15, 0), 0.1 * k, 1e-9);
  EXPECT_NEAR(s.ground_height(3.5, 0), 0.5, 1e-9);   // landing
  EXPECT_NEAR(s.ground_height(10.0, 0), 0.5, 1e-9);  // level-1 floor
  EXPECT_DOUBLE_EQ(s.ground_height(2.0, 1.5), 0);    // beside the flight
  std::string err;
  EXPECT_TRUE(mujoco_loads(s.mjcf, err)) << err;
  EXPECT_NE(s.mjcf.find("timestep=\"0.001\""), std::string::npos);
}

TEST(MujocoScene, FlatTestMapIsTheFloorOnly) {
  const MujocoScene s = build_scene(test_map(false));
  EXPECT_TRUE(s.boxes.empty());
  EXPECT_EQ(s.ground_height(3, 1), 0);
}

TEST(MujocoScene, LargeHospitalHasWallsAFlightAndAnUpperFloor) {
  const world::MapParse parse = world::load_map_file(VRPC_SOURCE_DIR "/maps/hospital_large.yaml");
  ASSERT_TRUE(parse.map) << "map did not load";
  const MujocoScene s = build_scene(*parse.map);
  int walls = 0, steps = 0;
  for (const SceneBox& b : s.boxes) {
    walls += b.name.rfind("wall_", 0) == 0;
    steps += b.name.find("_step") != std::string::npos;
  }
  EXPECT_EQ(walls, static_cast<int>(parse.map->walls.size()));
  // Rise 1.5 m in steps of at most 10 cm: 15 steps of 0.10 m over the 6 m long area.
  EXPECT_EQ(steps, 15);
  EXPECT_NEAR(s.ground_height(21.5, 3.2), 0.1, 1e-9);
  EXPECT_NEAR(s.ground_height(21.5, 8.9), 1.5, 1e-9);
  EXPECT_NEAR(s.ground_height(24.0, 13.0), 1.5, 1e-9);  // hall H on level 1
  EXPECT_EQ(s.ground_height(3.0, 6.5), 0);              // ward A on level 0
  std::string err;
  EXPECT_TRUE(mujoco_loads(s.mjcf, err)) << err;
}

TEST(MujocoScene, RotatedRectangleBecomesAnOrientedBox) {
  world::Map m = test_map(false);
  world::Obstacle o;
  // A 2 × 1 rectangle rotated by 45° around (5, 0).
  const double c = std::sqrt(0.5);
  o.polygon = {{5 - c * 1 + c * 0.5, 0 - c * 1 - c * 0.5},
               {5 + c * 1 + c * 0.5, 0 + c * 1 - c * 0.5},
               {5 + c * 1 - c * 0.5, 0 + c * 1 + c * 0.5},
               {5 - c * 1 - c * 0.5, 0 - c * 1 + c * 0.5}};
  m.obstacles.push_back(o);
  const MujocoScene s = build_scene(m);
  ASSERT_EQ(s.boxes.size(), 1u);
  EXPECT_NEAR(s.boxes[0].cx, 5, 1e-9);
  EXPECT_NEAR(s.boxes[0].hx, 1, 1e-9);
  EXPECT_NEAR(s.boxes[0].hy, 0.5, 1e-9);
  EXPECT_NEAR(std::abs(std::remainder(s.boxes[0].yaw, M_PI)), M_PI / 4, 1e-9);
  EXPECT_FALSE(s.boxes[0].walkable);
}

}  // namespace
}  // namespace vrpc::backends
