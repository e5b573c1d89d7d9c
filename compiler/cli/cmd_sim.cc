// vrpc sim --bundle B --scenario S --runs N --seed K [--jobs J]: Monte Carlo
// runs over randomized variations of a scenario, with a full-knowledge oracle.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "compiler/cli/cli.h"
#include "compiler/cli/run_setup.h"
#include "compiler/common/atomic_write.h"
#include "compiler/common/progress.h"
#include "runtime/executive/monte_carlo.h"

namespace vrpc::cli {

namespace {

struct SimCliOptions {
  RunCliOptions run;
  std::string bundle_opt;
  int runs = 20;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::string csv;
  std::string log_dir;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

int run_sim(SimCliOptions& o, const GlobalOptions& g) {
  if (!o.bundle_opt.empty()) o.run.bundle = o.bundle_opt;
  if (o.run.bundle.empty()) {
    print_error("give the bundle: vrpc sim --bundle B --scenario S");
    return kError;
  }
  if (o.run.backend == "mujoco" && o.jobs > 1) {
    // Two MuJoCo runs rendering in one process crashed (free(): invalid pointer); processes
    // are independent.
    print_error("--jobs " + std::to_string(o.jobs) +
                " with --backend mujoco: the mujoco backend runs one at a time in a process "
                "(valid: --jobs 1); run several vrpc sim processes with different --seed instead");
    return kError;
  }
  std::optional<RunSetup> setup = make_run_setup(o.run, g);
  if (!setup) return kError;
  executive::SimOptions so;
  so.runs = o.runs;
  so.seed = o.seed;
  so.jobs = o.jobs;
  so.run = setup->options;
  if (!o.log_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.log_dir, ec);
    if (ec || !std::filesystem::is_directory(o.log_dir)) {
      print_error("--log-dir " + o.log_dir + ": cannot create the directory (" + ec.message() +
                  ")");
      return kError;
    }
    so.log_dir = o.log_dir;
  }
  if (o.run.backend != "kinematic") {
    setup->backend.reset();  // built to check the options; each run builds its own
    const RunCliOptions ro = o.run;
    so.backend = [ro](const backends::Scenario& sc) { return make_backend(ro, sc); };
  }
  ProgressBar bar("sim");
  std::vector<executive::SimRun> runs =
      executive::monte_carlo(*setup->mission, setup->scenario, so, [&](int done) {
        bar.update(static_cast<double>(done) / o.runs,
                   std::to_string(done) + "/" + std::to_string(o.runs) + " runs");
      });
  bar.finish();

  std::map<std::string, int> outcomes;
  std::vector<double> times, lengths, ratios, perception;
  int completed = 0, feasible = 0, completed_feasible = 0, completed_infeasible = 0;
  int violated_motion = 0, violated_world = 0;
  long shield = 0;
  for (const executive::SimRun& r : runs) {
    bool ok = r.outcome.kind == executive::OutcomeKind::kCompleted;
    if (r.oracle_feasible) ++feasible, completed_feasible += ok;
    else completed_infeasible += ok;
    if (r.outcome.kind == executive::OutcomeKind::kViolated)
      ++(r.outcome.caused_by_world ? violated_world : violated_motion);
    shield += r.outcome.shield_interventions;
    ++outcomes[executive::to_string(r.outcome.kind)];
    perception.push_back(r.perception_ms);
    if (r.outcome.kind != executive::OutcomeKind::kCompleted) continue;
    ++completed;
    times.push_back(r.outcome.time);
    lengths.push_back(r.outcome.path_length);
    if (std::isfinite(r.oracle_length) && r.oracle_length > 0)
      ratios.push_back(r.outcome.path_length / r.oracle_length);
  }
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "vrpc: sim " << o.run.bundle << " on " << setup->scenario_name << ": " << o.runs
            << " runs, seed " << o.seed << ", " << o.jobs << " job(s), " << o.run.backend;
  if (o.run.backend == "mujoco")
    std::cout << " (" << o.run.camera << " camera"
              << (o.run.camera == "rendered" ? ", " + o.run.detector + " detector" : "") << ")";
  std::cout << '\n';
  std::cout << "  success rate     " << 100.0 * completed / std::max(1, o.runs) << " % ("
            << completed << "/" << o.runs << ")\n";
  std::cout << "  feasible worlds  " << feasible << "/" << o.runs
            << " (the oracle has a way that never breaks the task); completed among them: "
            << completed_feasible << '\n';
  if (completed_infeasible)
    std::cout << "  oracle defect    " << completed_infeasible
              << " run(s) completed where the oracle found no way\n";
  std::cout << "  violated         " << violated_motion << " by the robot's motion, " << violated_world
            << " by the world; shield interventions " << shield << '\n';
  std::cout << "  outcomes        ";
  for (const auto& [k, n] : outcomes) std::cout << ' ' << k << ' ' << n;
  std::cout << '\n';
  std::cout << "  time (s)         median " << median(times) << ", mean " << mean(times)
            << "   (completed runs)\n";
  std::cout << "  path (m)         median " << median(lengths) << ", mean " << mean(lengths)
            << '\n';
  std::cout << "  path / oracle    median " << median(ratios) << ", mean " << mean(ratios)
            << "   (oracle: the product of the NBA with the true world)\n";
  std::cout << "  perception (ms)  mean per frame " << mean(perception) << '\n';
  if (!o.csv.empty()) {
    std::ostringstream csv;
    csv << "run,outcome,time_s,path_m,oracle_feasible,oracle_m,ratio,rebinds,accepting_visits,"
           "shield,reason\n";
    for (const executive::SimRun& r : runs) {
      std::string reason = r.outcome.reason;
      std::replace(reason.begin(), reason.end(), '"', '\'');
      csv << r.index << ',' << executive::to_string(r.outcome.kind) << ',' << r.outcome.time << ','
          << r.outcome.path_length << ',' << (r.oracle_feasible ? 1 : 0) << ',' << r.oracle_length
          << ',' << (r.oracle_length > 0 ? r.outcome.path_length / r.oracle_length : NAN) << ','
          << r.outcome.rebinds << ',' << r.outcome.accepting_visits << ','
          << r.outcome.shield_interventions << ",\"" << reason << "\"\n";
    }
    if (!write_output(o.csv, csv.str())) return kError;
  }
  return completed == o.runs ? kOk : kNegative;
}

}  // namespace

Action register_sim(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<SimCliOptions>();
  app.add_option("bundle", o->run.bundle, "Mission bundle (or --bundle)");
  app.add_option("--bundle", o->bundle_opt, "Mission bundle written by vrpc compile");
  app.add_option("--scenario", o->run.scenario, "Base scenario (docs/SCENARIO.md)")->required();
  app.add_option("--runs", o->runs, "Number of randomized runs")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  app.add_option("--seed", o->seed, "Seed of the variations")->capture_default_str();
  app.add_option("--jobs,-j", o->jobs, "Threads")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--cycles", o->run.cycles, "Suffix cycles per run (0: until the time limit)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  app.add_option("--time-limit", o->run.time_limit, "Seconds per run (default: the scenario's)");
  app.add_option("--csv", o->csv, "Write one line per run to this CSV file");
  app.add_option("--log-dir", o->log_dir,
                 "Write each run's event log to DIR/run_<i>.jsonl (created if needed)");
  app.add_option("--backend", o->run.backend,
                 "kinematic (fast, 2-D) or mujoco (the legged A1; minutes a run)")
      ->capture_default_str();
  app.add_option("--camera", o->run.camera, "mujoco: rendered or simulated (as vrpc run)")
      ->capture_default_str();
  app.add_option("--detector", o->run.detector, "rendered camera: yolo or segmentation")
      ->capture_default_str();
  app.add_option("--detector-model", o->run.detector_model,
                 "directory of vrpc-yolo.{cfg,weights,names} (default: the committed model)");
  app.footer(
      "Each run changes the scenario at random (backends/scenario_variation.h: objects moved\n"
      "within their regions, some missing, extra instances, random walkers, route timing,\n"
      "detector rates) and executes the bundle on the backend (kinematic unless --backend\n"
      "mujoco). The oracle knows the true world and re-chooses the NBA path over it.\n"
      "Exit: 0 every run completed, 1 some did not, 2 an error.");
  return [o, &g] { return run_sim(*o, g); };
}

}  // namespace vrpc::cli
