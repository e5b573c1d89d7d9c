#include "tests/support/runtime_trial.h"

#include <chrono>
#include <filesystem>
#include <fstream>

#include "compiler/bundle/bundle.h"
#include "compiler/pipeline/compile.h"
#include "compiler/world/map_loader.h"
#include "runtime/backends/scenario_loader.h"
#include "runtime/executive/mission_model.h"
#include "runtime/executive/monte_carlo.h"
#include "tests/support/generated_files.h"
#include "verify/bundle_check.h"

namespace vrpc::testing {

void TrialStats::add(const TrialStats& o) {
  missions += o.missions;
  bundles += o.bundles;
  infeasible += o.infeasible;
  timeouts += o.timeouts;
  errors += o.errors;
  unverified += o.unverified;
  runs += o.runs;
  feasible += o.feasible;
  completed += o.completed;
  completed_feasible += o.completed_feasible;
  completed_infeasible += o.completed_infeasible;
  violated_motion += o.violated_motion;
  violated_world += o.violated_world;
  shield += o.shield;
  ratios.insert(ratios.end(), o.ratios.begin(), o.ratios.end());
  failures.insert(failures.end(), o.failures.begin(), o.failures.end());
  seconds += o.seconds;
}

TrialStats run_trial(const TrialWorld& tw, const TrialOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  TrialStats st;
  std::filesystem::create_directories(opt.work_dir);
  world::MapParse mp = world::load_map_file(tw.map_path);
  if (!mp.map) {
    st.errors = 1;
    st.failures.push_back({tw.name, "", -1, "compile", render_to_string(mp.diags)});
    return st;
  }
  world::World w(std::move(*mp.map));
  backends::Scenario base = backends::load_scenario_or_throw(tw.scenario);
  if (opt.time_limit > 0) base.time_limit = opt.time_limit;
  std::mt19937_64 rng(opt.seed);
  for (int i = 0; i < opt.missions; ++i) {
    GeneratedMission gm = random_mission(rng, w.names(), tw.map_path, opt.gen);
    ++st.missions;
    const std::string stem = opt.work_dir + "/" + tw.name + "_" + std::to_string(i);
    { std::ofstream(stem + ".mission") << gm.text; }
    pipeline::CompileOptions co;
    co.spec_path = stem + ".mission";
    planner::set_param(co.params, "seed", static_cast<double>(opt.seed % 1000 + 1));
    co.termination = {opt.iterations, opt.compile_seconds};
    pipeline::CompileResult cr = pipeline::compile(co);
    if (cr.outcome == pipeline::Outcome::kError) {
      ++st.errors;
      st.failures.push_back({tw.name, gm.task, -1, "compile", render_to_string(cr.diags)});
      continue;
    }
    if (cr.outcome == pipeline::Outcome::kNoPlan) {
      ++(cr.status == planner::PlanStatus::kInfeasible ? st.infeasible : st.timeouts);
      continue;
    }
    ++st.bundles;
    const std::string bundle = stem + ".bundle.json";
    bundle::write_bundle(bundle, *cr.bundle);
    verify::BundleCheck vc = verify::verify_bundle_file(bundle);
    if (!vc.verdict || !vc.verdict->ok()) {
      ++st.unverified;
      st.failures.push_back({tw.name, gm.task, -1, "verify",
                             vc.verdict && !vc.verdict->violations.empty()
                                 ? vc.verdict->violations.front()
                                 : render_to_string(vc.diags)});
      continue;
    }
    Diagnostics d;
    std::optional<executive::MissionModel> m = executive::MissionModel::load(bundle, "", d);
    if (!m) {
      ++st.errors;
      st.failures.push_back({tw.name, gm.task, -1, "load", render_to_string(d)});
      continue;
    }
    executive::SimOptions so;
    so.runs = opt.worlds;
    so.seed = opt.seed * 7919 + static_cast<std::uint64_t>(i);
    so.jobs = opt.jobs;
    so.run.time_limit = base.time_limit;
    for (const executive::SimRun& r : executive::monte_carlo(*m, base, so)) {
      ++st.runs;
      const bool done = r.outcome.kind == executive::OutcomeKind::kCompleted;
      st.completed += done;
      st.shield += r.outcome.shield_interventions;
      const std::string outcome = executive::to_string(r.outcome.kind);
      if (r.outcome.kind == executive::OutcomeKind::kViolated) {
        ++(r.outcome.caused_by_world ? st.violated_world : st.violated_motion);
        if (!r.outcome.caused_by_world)
          st.failures.push_back({tw.name, gm.task, r.index, outcome, r.outcome.reason});
      }
      if (r.oracle_feasible) {
        ++st.feasible;
        st.completed_feasible += done;
        if (!done && r.outcome.kind != executive::OutcomeKind::kViolated)
          st.failures.push_back({tw.name, gm.task, r.index, outcome, r.outcome.reason});
      } else if (done) {
        ++st.completed_infeasible;
        st.failures.push_back({tw.name, gm.task, r.index, "completed (oracle: no way)", r.outcome.reason});
      }
      if (done && std::isfinite(r.oracle_length) && r.oracle_length > 0)
        st.ratios.push_back(r.outcome.path_length / r.oracle_length);
    }
  }
  st.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return st;
}

std::vector<TrialWorld> shipped_worlds(const std::string& source_dir) {
  return {
      {"hospital", source_dir + "/maps/hospital.yaml", source_dir + "/examples/scenarios/hospital_paper.yaml"},
      {"lab", source_dir + "/maps/lab.yaml", source_dir + "/examples/scenarios/lab_paper.yaml"},
      {"hospital_large", source_dir + "/maps/hospital_large.yaml",
       source_dir + "/examples/scenarios/hospital_large.yaml"},
  };
}

std::vector<TrialWorld> generated_worlds(const std::string& dir, std::uint64_t first, int count) {
  std::vector<TrialWorld> out;
  for (int k = 0; k < count; ++k) {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(k);
    gen::GeneratedFiles f = gen::write_generated(dir + "/gen_" + std::to_string(seed), seed, seed);
    out.push_back({"gen" + std::to_string(seed), f.map, f.world});
  }
  return out;
}

}  // namespace vrpc::testing
