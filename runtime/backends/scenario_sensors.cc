#include "runtime/backends/scenario_sensors.h"

#include <cmath>

namespace vrpc::backends {

namespace {

std::vector<std::string> classes_by_index(const Scenario& s) {
  std::vector<std::string> out;
  for (const SimInstance& i : s.instances) out.push_back(i.object_class);
  return out;
}

}  // namespace

ScenarioSensors::ScenarioSensors(const Scenario& scenario)
    : scenario_(scenario),
      scene_(scenario.map, scenario.heights),
      camera_(scenario.camera, scene_),
      detector_(scenario.detector, classes_by_index(scenario), scenario.classes()),
      rng_(scenario.seed) {}

void ScenarioSensors::place_objects(double time) {
  std::vector<PlacedObject> objs;
  for (std::size_t i = 0; i < scenario_.instances.size(); ++i) {
    const SimInstance& si = scenario_.instances[i];
    if (!si.present_at(time)) continue;
    objs.push_back({static_cast<int>(i), si.position_at(time), si.shape, si.colour});
  }
  scene_.set_objects(std::move(objs));
}

CameraRender ScenarioSensors::render_now(const world::Pose2& pose, double time) {
  place_objects(time);
  return camera_.render(pose, time, nullptr);
}

std::optional<perception::Frame> ScenarioSensors::capture(const world::Pose2& pose, double time) {
  double due = next_frame_ / scenario_.camera.rate;
  if (time + 1e-9 < due) return std::nullopt;
  next_frame_ = static_cast<long>(std::floor(time * scenario_.camera.rate + 1e-9)) + 1;
  place_objects(time);
  CameraRender r = camera_.render(pose, time, &rng_);
  r.frame.boxes = detector_.detect(r, rng_);
  return std::move(r.frame);
}

std::vector<TrueInstance> ScenarioSensors::truth(double time) const {
  std::vector<TrueInstance> out;
  for (const SimInstance& si : scenario_.instances) {
    TrueInstance t;
    t.id = si.id;
    t.object_class = si.object_class;
    t.position = si.position_at(time);
    t.present = si.present_at(time);
    t.moving = t.present && si.moving_at(time);
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace vrpc::backends
