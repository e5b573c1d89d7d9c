// What `vrpc run` and `vrpc sim` share: the options naming a bundle, a
// scenario and a backend, and building the mission model and the backend.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "compiler/cli/cli.h"
#include "runtime/backends/backend.h"
#include "runtime/backends/scenario.h"
#include "runtime/executive/executive.h"
#include "runtime/executive/mission_model.h"

namespace vrpc::cli {

/// Options of a run.
struct RunCliOptions {
  std::string bundle;                 ///< the mission bundle
  std::string scenario;               ///< the scenario file
  std::string backend = "kinematic";  ///< kinematic | mujoco
  std::string log;                    ///< event log path (run)
  int cycles = 1;                     ///< suffix cycles (0: until the time limit)
  double time_limit = -1;             ///< seconds; < 0: the scenario's
  long long seed = -1;                ///< < 0: the scenario's
  std::string camera = "rendered";    ///< mujoco: rendered | simulated
  std::string detector = "yolo";      ///< mujoco, rendered camera: yolo | segmentation
  std::string detector_model;         ///< directory of vrpc-yolo.*; empty: the committed model
};

/// Registers BUNDLE, --scenario, --backend, --cycles, --time-limit, --seed,
/// --camera, --detector, --detector-model.
void add_run_options(CLI::App& app, RunCliOptions& o);

/// A ready run.
struct RunSetup {
  std::shared_ptr<const executive::MissionModel> mission;  ///< the bundle, loaded
  backends::Scenario scenario;                             ///< the scenario, loaded
  std::string scenario_name;                               ///< for messages
  std::unique_ptr<backends::Backend> backend;              ///< started
  executive::RunOptions options;                           ///< executive options
};

/// Loads the scenario and the bundle (on the scenario's map) and starts the
/// backend. Prints diagnostics and returns nullopt on errors.
std::optional<RunSetup> make_run_setup(const RunCliOptions& o, const GlobalOptions& g);

/// Starts the backend `o.backend` (with o's camera and detector) on
/// `scenario`; throws std::invalid_argument naming the valid choices, and
/// std::runtime_error when the detector's model cannot be loaded.
std::unique_ptr<backends::Backend> make_backend(const RunCliOptions& o,
                                                const backends::Scenario& scenario);

}  // namespace vrpc::cli
