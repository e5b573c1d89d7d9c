// Issue 17's property at run time: random missions over a map's names are
// compiled and verified, then executed in randomized true worlds, and every
// run is judged against the oracle. Shared by the ctest slice
// (tests/executive/mission_runs_test.cc) and the benchmark
// (bench/runtime_missions_bench.cc).
//
// The properties: every bundle compile writes verifies; no run is
// `violated` by the robot's own motion; no run completes where the oracle
// (the executive's product over the true world) finds no way; completion in
// the worlds the oracle calls feasible (the benchmark's target: 99 %).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/backends/scenario.h"
#include "tests/support/mission_gen.h"

namespace vrpc::testing {

/// A map and the true world missions on it run in (each run a variation of it).
struct TrialWorld {
  std::string name;      ///< for tables
  std::string map_path;  ///< the map file
  std::string scenario;  ///< the base scenario file (its `map:` is map_path)
};

/// Options of run_trial.
struct TrialOptions {
  int missions = 4;                 ///< random missions on the map
  int worlds = 10;                  ///< randomized worlds per mission
  std::uint64_t seed = 1;           ///< missions and worlds
  std::uint64_t iterations = 4000;  ///< planner budget per mission
  double compile_seconds = 20;      ///< planner time bound per mission
  double time_limit = 0;            ///< seconds per run (0: the scenario's)
  int jobs = 2;                     ///< threads of the Monte Carlo runs
  MissionGenOptions gen;            ///< the missions' shapes
  std::string work_dir;             ///< where missions and bundles are written (created)
};

/// One run that did not end as it should.
struct TrialFailure {
  std::string map;      ///< TrialWorld::name
  std::string task;     ///< the mission
  int world = -1;       ///< run index (-1: the compile or verify step)
  std::string outcome;  ///< outcome, or "verify" / "compile"
  std::string reason;   ///< the outcome's or the tool's reason
};

/// The tally of a trial.
struct TrialStats {
  int missions = 0;          ///< drawn
  int bundles = 0;           ///< compiled to a plan
  int infeasible = 0;        ///< `no plan (infeasible)`
  int timeouts = 0;          ///< `no plan (timeout)`
  int errors = 0;            ///< errors of compile (should be none)
  int unverified = 0;        ///< bundles verify rejected (must be none)
  int runs = 0;              ///< executed runs
  int feasible = 0;          ///< of them, worlds the oracle has a way in
  int completed = 0;         ///< runs completed
  int completed_feasible = 0;    ///< completed in feasible worlds
  int completed_infeasible = 0;  ///< completed where the oracle found no way (an oracle defect)
  int violated_motion = 0;   ///< violated by the robot's motion (must be none)
  int violated_world = 0;    ///< violated because the world changed around the robot
  long shield = 0;           ///< shield interventions over all runs
  std::vector<double> ratios;   ///< path / oracle length of completed runs
  std::vector<TrialFailure> failures;  ///< runs in feasible worlds that did not complete, and the rest above
  double seconds = 0;        ///< wall time

  /// Adds another tally.
  void add(const TrialStats& o);
};

/// Draws `missions` random missions over the map's names, compiles each,
/// verifies every bundle, and runs each bundle in `worlds` variations of the
/// world's scenario (executive::monte_carlo, kinematic backend, one cycle).
TrialStats run_trial(const TrialWorld& world, const TrialOptions& options);

/// The shipped maps with their paper scenarios (hospital, lab, hospital_large).
std::vector<TrialWorld> shipped_worlds(const std::string& source_dir);

/// Generated maps and worlds (tests/support/map_generator.h) for seeds
/// `first` .. `first + count - 1`, written under `dir`.
std::vector<TrialWorld> generated_worlds(const std::string& dir, std::uint64_t first, int count);

}  // namespace vrpc::testing
