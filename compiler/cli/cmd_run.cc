// vrpc run BUNDLE --scenario S [--backend kinematic|mujoco] [--log RUN.jsonl]
// [--cycles N] [--time-limit S]: execute a mission bundle and log every event.
#include <iomanip>
#include <iostream>

#include "compiler/cli/cli.h"
#include "compiler/cli/run_setup.h"
#include "runtime/backends/mujoco_scenario_backend.h"
#include "runtime/executive/executive.h"

namespace vrpc::cli {

namespace {

int run_run(const RunCliOptions& o, const GlobalOptions& g) {
  std::optional<RunSetup> setup = make_run_setup(o, g);
  if (!setup) return kError;
  std::unique_ptr<executive::EventLog> log;
  try {
    log = o.log.empty() ? std::make_unique<executive::EventLog>()
                        : std::make_unique<executive::EventLog>(o.log);
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  log->set_keep(false);
  executive::Executive ex(*setup->mission, *setup->backend, *log, setup->options);
  executive::Outcome out = ex.run();
  std::cout << "vrpc: run " << o.bundle << " on " << setup->backend->name() << " ("
            << setup->scenario_name << "): " << executive::to_string(out.kind) << " — "
            << out.reason << "\n  time " << std::fixed << std::setprecision(1) << out.time
            << " s, path " << out.path_length << " m, " << out.transitions << " NBA transitions, "
            << out.accepting_visits << " accepting visits, " << out.cycles << " cycle(s), "
            << out.rebinds << " rebinding(s)";
  if (const auto* mj = dynamic_cast<const backends::MujocoScenarioBackend*>(setup->backend.get());
      mj && mj->frames() > 0)
    std::cout << "\n  camera: " << mj->frames() << " rendered frames, " << std::setprecision(1)
              << 1000 * mj->render_seconds() << " ms a render, " << 1000 * mj->detect_seconds()
              << " ms a detection (" << o.detector << ")";
  if (!o.log.empty()) std::cout << "\n  log: " << o.log;
  std::cout << '\n';
  return out.kind == executive::OutcomeKind::kCompleted ? kOk : kNegative;
}

}  // namespace

Action register_run(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<RunCliOptions>();
  add_run_options(app, *o);
  app.add_option("--log", o->log, "Write the event log (JSONL, docs/EVENTLOG.md) to this file");
  app.footer(
      "Executes the bundle's plan on the backend: perception on every camera frame, the NBA\n"
      "tracked on observed labels (the gate), greedy and gate rebinding, re-routing over\n"
      "NBA × known places, local navigation, gait selection. The scenario (docs/SCENARIO.md)\n"
      "is the true world; it must start from the map the bundle was planned on.\n"
      "Exit: 0 completed, 1 not completed (infeasible, timeout, stuck, violated, fallen), 2 an\n"
      "error.");
  return [o, &g] { return run_run(*o, g); };
}

}  // namespace vrpc::cli
