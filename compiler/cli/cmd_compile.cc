// vrpc compile SPEC [--map M] -o BUNDLE [--seed N] [--time-limit S]
// [--iterations K] [--param NAME=VALUE]...: plan the mission and write its
// bundle.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "compiler/cli/cli.h"
#include "compiler/common/progress.h"
#include "compiler/pipeline/compile.h"

namespace vrpc::cli {

namespace {

struct CompileCliOptions {
  std::string spec;
  std::string map;
  std::string output;
  std::uint64_t seed = 1;
  double time_limit = 10;
  std::uint64_t iterations = 30000;
  std::vector<std::string> params;
  bool quiet = false;
};

int run_compile(const CompileCliOptions& o, const GlobalOptions& g) {
  pipeline::CompileOptions opts;
  opts.spec_path = o.spec;
  opts.map_path = o.map;
  opts.generator = "vrpc 0.1.0";
  try {
    planner::set_param(opts.params, "seed", static_cast<double>(o.seed));
    for (const std::string& p : o.params) planner::set_param(opts.params, p);
  } catch (const std::invalid_argument& e) {
    print_error(e.what());
    return kError;
  }
  opts.termination = {o.iterations, o.time_limit};
  ProgressBar bar("planning", !o.quiet && ProgressBar::stderr_is_terminal());
  pipeline::Progress progress;
  if (bar.enabled())
    progress = [&](const planner::PlannerStats& s, double best) {
      // Done when either budget runs out: iterations or the time limit.
      double f = std::max(static_cast<double>(s.iterations) / static_cast<double>(o.iterations),
                          s.seconds / o.time_limit);
      char detail[96];
      std::snprintf(detail, sizeof detail, "%llu it, %.1f s, best %s",
                    static_cast<unsigned long long>(s.iterations), s.seconds,
                    std::isinf(best) ? "-" : (std::to_string(best).substr(0, 6) + " m").c_str());
      bar.update(f, detail);
    };
  pipeline::CompileResult r = pipeline::compile(opts, progress);
  bar.finish();
  print_diagnostics(r.diags, g);
  switch (r.outcome) {
    case pipeline::Outcome::kError: return kError;
    case pipeline::Outcome::kNoPlan:
      std::cerr << "vrpc: " << o.spec << ": no plan (" << planner::to_string(r.status)
                << "): " << r.explanation << '\n';
      return kNegative;
    case pipeline::Outcome::kBundle: break;
  }
  try {
    bundle::write_bundle(o.output, *r.bundle);
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  const bundle::Bundle& b = *r.bundle;
  std::ostringstream ss;
  ss.precision(4);
  ss << "vrpc: " << o.spec << ": plan found (" << b.planner.status << "), cost "
     << b.lasso.cost << " m (prefix " << b.lasso.prefix_cost << " m + " << b.lasso.beta
     << " x suffix " << b.lasso.suffix_cost << " m), " << b.subgoals.size() << " subgoals, "
     << static_cast<long long>(b.planner.stats.at("iterations")) << " iterations in "
     << b.planner.stats.at("seconds") << " s\n";
  if (!r.explored.empty()) {
    std::string props, relying;
    for (const std::string& p : r.explored) props += (props.empty() ? "" : ", ") + p;
    for (const bundle::Subgoal& s : b.subgoals)
      if (s.relies_on_exploration) relying += (relying.empty() ? "" : ", ") + std::to_string(s.index);
    ss << "  planned by exploration: " << props
       << " (no qualifying prior instance: taken to hold wherever the binding holds); "
       << (relying.empty() ? std::string("no subgoal relies on it")
                           : "subgoals relying on it: " + relying)
       << '\n';
  }
  ss << "  bundle written to " << o.output << '\n';
  std::cout << ss.str();
  return kOk;
}

}  // namespace

Action register_compile(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<CompileCliOptions>();
  app.add_option("spec", o->spec, "Mission file (.mission)")->required();
  app.add_option("--map", o->map, "Map (YAML); default: the mission's map line");
  app.add_option("-o,--output", o->output, "Bundle to write (JSON, atomically)")->required();
  app.add_option("--seed", o->seed, "Random seed of the planner")->capture_default_str();
  app.add_option("--time-limit", o->time_limit, "Planning time limit, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--iterations", o->iterations, "Planning iterations (the plan is a function "
                                                "of seed and iterations when the time limit "
                                                "does not cut in)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--param", o->params, "Planner parameter NAME=VALUE (repeatable)");
  app.add_flag("-q,--quiet", o->quiet, "No progress line");
  std::ostringstream footer;
  footer << "Planner parameters (--param NAME=VALUE):\n";
  planner::PlannerParams defaults;
  for (const planner::ParamSpec& p : planner::planner_param_specs())
    footer << "  " << p.name << " = " << defaults.*p.field << "  in [" << p.min << ", " << p.max
           << "]  " << p.help << '\n';
  footer << "Exit: 0 bundle written, 1 no plan (with the reason), 2 an error.";
  app.footer(footer.str());
  return [o, &g] { return run_compile(*o, g); };
}

}  // namespace vrpc::cli
