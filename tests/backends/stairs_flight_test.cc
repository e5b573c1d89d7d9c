// The large hospital's flight (stairs_1: 1.5 m in 15 steps of 10 cm, tread 0.4 m) climbed by the
// MuJoCo A1: trotting toward it at the speed `vrpc run --backend mujoco` asks for, the gait
// selector (fed the stairs ahead as the executive computes them) switches to walk before the
// first step, and the walk climbs to the landing without a fall (on the landing, flat again, the
// selector may go back to trot). About 30 s simulated, ~20 s CPU.
#include <gtest/gtest.h>

#include <cmath>

#include "compiler/world/map_loader.h"
#include "compiler/world/world.h"
#include "runtime/backends/mujoco_backend.h"
#include "runtime/control/gait_selector.h"

namespace vrpc::backends {
namespace {

TEST(StairsFlight, TrotsToTheHospitalFlightSwitchesToWalkAndClimbsIt) {
  const auto parse = world::load_map_file(VRPC_SOURCE_DIR "/maps/hospital_large.yaml");
  ASSERT_TRUE(parse.map.has_value());
  world::Map map = *parse.map;
  map.robot.start = {21.5, 0.8, M_PI / 2};  // 2.2 m before the first step, facing up the flight
  const world::World w(map);
  MujocoBackend sim(map);  // trot
  control::GaitSelector selector;
  double walk_from_y = -1;  // trunk y when the walk took effect
  double flight_t0 = -1, flight_y0 = 0;
  bool trotted_on_stairs = false;
  while (sim.time() < 45 && sim.pose().y < 9.6) {
    const world::Pose2 p = sim.pose();
    control::SceneObservation obs;  // stairs ahead, as the executive looks for them
    for (double ahead = 0; ahead <= 2.0 + 1e-9; ahead += 0.1) {
      const world::Point q{p.x + ahead * std::cos(p.yaw), p.y + ahead * std::sin(p.yaw)};
      if (const world::TerrainArea* a = w.terrain_at(q)) {
        obs.stairs_ahead = ahead;
        obs.stairs_name = a->name;
        break;
      }
    }
    const control::GaitDecision d = selector.update(obs, sim.time());
    if (d.changed) sim.request_gait(d.gait);
    sim.command({0.35, 0, 0});  // the mujoco run's speed cap; the walk tracks at most 0.3
    ASSERT_EQ(sim.step(0.02), StepStatus::kOk) << "fell at t = " << sim.time() << " s, y = " << p.y;
    if (walk_from_y < 0 && sim.gait() == control::GaitKind::kWalk) walk_from_y = sim.pose().y;
    const double y = sim.pose().y;  // the trunk over the flight (y 3 … 9): walk only
    if (y >= 3.0 && y <= 9.0 && sim.gait() == control::GaitKind::kTrot) trotted_on_stairs = true;
    if (flight_t0 < 0 && sim.pose().y >= 3.0) flight_t0 = sim.time(), flight_y0 = sim.pose().y;
  }
  EXPECT_GE(sim.pose().y, 9.6) << "stopped at t = " << sim.time() << " s";
  EXPECT_NEAR(sim.scene().ground_height(sim.pose().x, sim.pose().y), 1.5, 1e-9);
  EXPECT_GT(walk_from_y, 0);
  EXPECT_LT(walk_from_y, 3.0 - 0.18);  // before the front feet reach the first step
  EXPECT_FALSE(trotted_on_stairs);
  EXPECT_NEAR(sim.pose().x, 21.5, 0.3);  // stayed in the middle of the 3 m wide flight
  // Up the flight (y 3 → 9.6) at no less than 3/4 of the walk's 0.3 m/s.
  const double v = (sim.pose().y - flight_y0) / (sim.time() - flight_t0);
  EXPECT_GT(v, 0.225) << "mean speed on the flight " << v << " m/s";
  RecordProperty("flight_speed", std::to_string(v));
  RecordProperty("simulated_s", std::to_string(sim.time()));
}

}  // namespace
}  // namespace vrpc::backends
