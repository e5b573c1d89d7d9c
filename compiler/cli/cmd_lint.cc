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
      "search-everywhere), bindings or regions with no free position (error), conflicting\n"
      "conjuncts (error, the smallest set), implied conjuncts (warning implied-conjunct),\n"
      "propositions an automaton edge needs together that never hold together on the map\n"
      "(warning never-together; free space scanned on a 0.1 m grid).\n"
      "Exit: 0 no error, 1 the lint found errors (or warnings with --werror), 2 the file\n"
      "cannot be read.");
  return [o, &g] { return run_lint(*o, g); };
}

}  // namespace vrpc::cli
