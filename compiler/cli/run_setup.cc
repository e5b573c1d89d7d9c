#include "compiler/cli/run_setup.h"

#include "runtime/backends/kinematic_backend.h"
#include "runtime/backends/mujoco_scenario_backend.h"
#include "runtime/backends/scenario_loader.h"

namespace vrpc::cli {

void add_run_options(CLI::App& app, RunCliOptions& o) {
  app.add_option("bundle", o.bundle, "Mission bundle written by vrpc compile")->required();
  app.add_option("--scenario", o.scenario, "Scenario file: the true world (docs/SCENARIO.md)")
      ->required();
  app.add_option("--backend", o.backend, "kinematic (fast, 2-D) or mujoco (the legged A1)")
      ->capture_default_str();
  app.add_option("--cycles", o.cycles, "Suffix cycles to complete (0: until the time limit)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  app.add_option("--time-limit", o.time_limit, "Seconds (default: the scenario's time_limit)");
  app.add_option("--seed", o.seed, "Random seed (default: the scenario's seed)");
  app.add_option("--camera", o.camera,
                 "mujoco: rendered (MuJoCo offscreen colour + depth) or simulated (the "
                 "scenario's ray-cast camera and detector)")
      ->capture_default_str();
  app.add_option("--detector", o.detector,
                 "rendered camera: yolo (the trained detector) or segmentation (perfect boxes)")
      ->capture_default_str();
  app.add_option("--detector-model", o.detector_model,
                 "directory of vrpc-yolo.{cfg,weights,names} (default: the committed model)");
}

std::unique_ptr<backends::Backend> make_backend(const RunCliOptions& o,
                                                const backends::Scenario& scenario) {
  if (o.camera != "rendered" && o.camera != "simulated")
    throw std::invalid_argument("unknown camera '" + o.camera + "' (valid: rendered, simulated)");
  if (o.detector != "yolo" && o.detector != "segmentation")
    throw std::invalid_argument("unknown detector '" + o.detector +
                                "' (valid: yolo, segmentation)");
  if (o.backend == "kinematic") return std::make_unique<backends::KinematicBackend>(scenario);
  if (o.backend == "mujoco") {
    backends::MujocoScenarioOptions mo;
    mo.camera = o.camera == "rendered" ? backends::CameraSource::kRendered
                                       : backends::CameraSource::kSimulated;
    mo.detector = o.detector == "yolo" ? backends::DetectorSource::kYolo
                                       : backends::DetectorSource::kSegmentation;
    mo.model_dir = o.detector_model;
    return std::make_unique<backends::MujocoScenarioBackend>(scenario, mo);
  }
  throw std::invalid_argument("unknown backend '" + o.backend + "' (valid: kinematic, mujoco)");
}

std::optional<RunSetup> make_run_setup(const RunCliOptions& o, const GlobalOptions& g) {
  RunSetup s;
  backends::ScenarioParse sp = backends::load_scenario_file(o.scenario);
  print_diagnostics(sp.diags, g);
  if (!sp.scenario) return std::nullopt;
  s.scenario = std::move(*sp.scenario);
  s.scenario_name = s.scenario.name.empty() ? o.scenario : s.scenario.name;
  if (o.seed >= 0) s.scenario.seed = static_cast<std::uint64_t>(o.seed);
  Diagnostics diags;
  std::optional<executive::MissionModel> m =
      executive::MissionModel::load(o.bundle, s.scenario.map_path, diags);
  print_diagnostics(diags, g);
  if (!m) return std::nullopt;
  s.mission = std::make_shared<const executive::MissionModel>(std::move(*m));
  try {
    s.backend = make_backend(o, s.scenario);
  } catch (const std::exception& e) {
    print_error(e.what());
    return std::nullopt;
  }
  if (o.backend == "mujoco") {
    // What the A1's controller tracks well (vrpc gait-test; docs/BENCHMARKS.md).
    s.options.max_speed = 0.35;
    s.options.max_yaw_rate = 0.5;
  }
  s.options.cycles = o.cycles;
  s.options.time_limit = o.time_limit > 0 ? o.time_limit : s.scenario.time_limit;
  return s;
}

}  // namespace vrpc::cli
