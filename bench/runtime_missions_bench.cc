// bench_runtime_missions: issue 17's property at scale. Random missions
// (tests/support/mission_gen.h) over the shipped maps (with their paper
// scenarios) and a family of generated maps and worlds
// (tests/support/map_generator.h, world_generator.h) are compiled, verified
// and each bundle run in randomized variations of its world on the
// kinematic backend; every run is judged against the oracle (the
// executive's product over the true world). Prints per map: missions,
// bundles (infeasible, timeouts), runs, feasible worlds, completed among
// them, violated by the robot's motion / by the world, completions the
// oracle calls impossible, shield interventions, path / oracle, seconds;
// then every run in a feasible world that did not complete.
//
// Targets: every bundle verifies; 0 runs violated by the robot's motion;
// 0 completions where the oracle finds no way; completion in >= 99 % of
// the worlds the oracle calls feasible. Exit 1 when one is missed.
//
//   build/bin/bench_runtime_missions [--missions N] [--worlds W] [--generated G] [--seed S]
//                                    [--iterations K] [--jobs J] [--time-limit T] [--only MAP]
#include <cstdio>
#include <cstring>
#include <string>

#include "bench/bench_timing.h"
#include "tests/support/runtime_trial.h"

using namespace vrpc;
using vrpc::testing::TrialStats;

namespace {

void row(const std::string& name, const TrialStats& s) {
  std::printf("%-15s %4d %4d %3d %3d %6d %6d %6d %5.1f%% %4d %4d %4d %7ld %6.2f %7.0f\n", name.c_str(),
              s.missions, s.bundles, s.infeasible, s.timeouts, s.runs, s.feasible, s.completed_feasible,
              s.feasible ? 100.0 * s.completed_feasible / s.feasible : 100.0, s.violated_motion,
              s.violated_world, s.completed_infeasible, s.shield, bench::quantile(s.ratios, 0.5),
              s.seconds);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  testing::TrialOptions o;
  o.missions = 6;
  o.worlds = 100;
  o.iterations = 5000;
  int generated = 7;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return i + 1 < argc ? argv[++i] : "0"; };
    if (!std::strcmp(argv[i], "--missions")) o.missions = std::atoi(next());
    else if (!std::strcmp(argv[i], "--worlds")) o.worlds = std::atoi(next());
    else if (!std::strcmp(argv[i], "--generated")) generated = std::atoi(next());
    else if (!std::strcmp(argv[i], "--seed")) o.seed = std::strtoull(next(), nullptr, 10);
    else if (!std::strcmp(argv[i], "--iterations")) o.iterations = std::strtoull(next(), nullptr, 10);
    else if (!std::strcmp(argv[i], "--jobs")) o.jobs = std::atoi(next());
    else if (!std::strcmp(argv[i], "--time-limit")) o.time_limit = std::atof(next());
    else if (!std::strcmp(argv[i], "--only")) only = next();
    else {
      std::fprintf(stderr, "bench_runtime_missions: unknown option '%s'\n", argv[i]);
      return 2;
    }
  }
  o.work_dir = "/tmp/vrpc_bench_runtime_missions";
  std::vector<testing::TrialWorld> worlds = testing::shipped_worlds(VRPC_SOURCE_DIR);
  for (const testing::TrialWorld& w : testing::generated_worlds(o.work_dir, 100, generated)) worlds.push_back(w);
  std::printf("random missions: %d per map, %d worlds each, seed %llu, planner %llu iterations, %d jobs\n",
              o.missions, o.worlds, static_cast<unsigned long long>(o.seed),
              static_cast<unsigned long long>(o.iterations), o.jobs);
  std::printf("%-15s %4s %4s %3s %3s %6s %6s %6s %6s %4s %4s %4s %7s %6s %7s\n", "map", "miss", "bund",
              "inf", "t/o", "runs", "feas", "done", "done%", "vmot", "vwld", "orcl", "shield",
              "p/orc", "seconds");
  TrialStats all;
  for (const testing::TrialWorld& w : worlds) {
    if (!only.empty() && w.name != only) continue;
    TrialStats s = testing::run_trial(w, o);
    row(w.name, s);
    all.add(s);
  }
  row("all", all);
  if (!all.failures.empty()) {
    std::printf("\nruns that did not end as they should:\n");
    for (const testing::TrialFailure& f : all.failures)
      std::printf("  %s '%s' world %d: %s - %s\n", f.map.c_str(), f.task.c_str(), f.world,
                  f.outcome.c_str(), f.reason.c_str());
  }
  const bool ok = all.unverified == 0 && all.violated_motion == 0 && all.completed_infeasible == 0 &&
                  all.completed_feasible >= 0.99 * all.feasible;
  std::printf("\n%s: %d runs, %d/%d feasible completed (%.2f %%), %d violated by motion, %d oracle "
              "defects, %d unverified bundles\n",
              ok ? "targets met" : "TARGETS MISSED", all.runs, all.completed_feasible, all.feasible,
              all.feasible ? 100.0 * all.completed_feasible / all.feasible : 100.0, all.violated_motion,
              all.completed_infeasible, all.unverified);
  return ok ? 0 : 1;
}
