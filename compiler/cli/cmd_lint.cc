// vrpc lint SPEC [--map M] [--werror]: a mission's problems before planning.
#include <algorithm>
#include <iostream>

#include "compiler/cli/cli.h"
#include "verify/lint.h"

namespace vrpc::cli {

namespace {

struct LintCliOptions {
  std::string spec;
  std::string map;
  bool werror = false;
};

int run_lint(const LintCliOptions& o, const GlobalOptions& g) {
  verify::LintOptions opts;
  opts.map_path = o.map;
  Diagnostics d = verify::lint_mission(o.spec, opts);
  print_diagnostics(d, g);
  // A file that cannot be read at all is an error of the command.
  for (const Diagnostic& x : d)
    if (x.severity == Severity::kError && !x.file) return kError;
  std::size_t warnings = 0;
  RenderOptions ro = g.render();
  for (const Diagnostic& x : d)
    if (x.severity == Severity::kWarning &&
        std::find(ro.disabled.begin(), ro.disabled.end(), x.name) == ro.disabled.end())
      ++warnings;
  std::cout << "vrpc: " << o.spec << ": " << d.error_count() << " error(s), " << warnings
            << " warning(s)\n";
  if (d.has_errors() || (o.werror && warnings)) return kNegative;
  return kOk;
}

}  // namespace

Action register_lint(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<LintCliOptions>();
  app.add_option("spec", o->spec, "Mission file (.mission)")->required();
  app.add_option("--map", o->map, "Map (YAML); default: the mission's map line");
  app.add_flag("--werror", o->werror, "Exit 1 on warnings too");
  app.footer(
      "Reports: unknown names (error), objects with no instance and no binding (warning\n"
      "search-everywhere), bound objects no prior instance satisfies (warning\n"
      "no-qualifying-instance: planned by exploration), bindings or regions with no free\n"
      "position reachable from the start (error), conflicting conjuncts (error, the smallest\n"
      "set), implied conjuncts (warning implied-conjunct), conjuncts or a task that cannot hold\n"
      "on the letters the map produces, propositions needed together that never hold together\n"
      "there included (error), a task that cannot hold from the start's label (error). The map's\n"
      "letters: the free space reachable from the start, scanned on a 0.1 m grid.\n"
      "Exit: 0 no error, 1 the lint found errors (or warnings with --werror), 2 the file\n"
      "cannot be read.");
  return [o, &g] { return run_lint(*o, g); };
}

}  // namespace vrpc::cli
