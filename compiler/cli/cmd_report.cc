// vrpc report (BUNDLE | RUN.jsonl) -o DIR [--map M]: a self-contained HTML
// report (DIR/index.html) of a mission bundle or of a run's event log.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "compiler/bundle/bundle.h"
#include "compiler/cli/cli.h"
#include "compiler/common/sha256.h"
#include "compiler/report/bundle_report.h"
#include "compiler/report/graphviz.h"
#include "compiler/report/write_report.h"
#include "compiler/world/map_loader.h"

namespace vrpc::cli {

namespace {

struct ReportOptions {
  std::string input;
  std::string output;
  std::string map;
  bool quiet = false;
};

/// Loads the map a bundle was compiled on (or `override`); warns when its
/// digest differs from the bundle's. Prints diagnostics; nullopt on errors.
std::optional<world::Map> load_bundle_map(const bundle::Bundle& b, const std::string& override_path,
                                          const GlobalOptions& g) {
  std::string path = override_path.empty() ? b.map.path : override_path;
  world::MapLoadOptions lo;
  lo.geometric_checks = false;
  world::MapParse mp = world::load_map_file(path, lo);
  if (!mp.map) {
    print_diagnostics(mp.diags, g);
    if (override_path.empty())
      std::cerr << "vrpc: note: the bundle's map path is '" << b.map.path
                << "' (as given to compile); pass --map to give it from here\n";
    return std::nullopt;
  }
  if (mp.map->source && sha256_hex(mp.map->source->text()) != b.map.sha256)
    std::cerr << "vrpc: warning: " << path
              << " has changed since the bundle was compiled (sha256 differs); the plan is "
                 "drawn over the map as it is now\n";
  return std::move(mp.map);
}

int run_report(const ReportOptions& o, const GlobalOptions& g) {
  auto t0 = std::chrono::steady_clock::now();
  std::shared_ptr<const SourceFile> src;
  try {
    src = SourceFile::read(o.input);
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  bundle::BundleRead br = bundle::parse_bundle(src);
  if (!br.bundle) {
    print_diagnostics(br.diags, g);
    std::cerr << "vrpc: note: 'report' takes a mission bundle (vrpc compile) or a run's event "
                 "log (vrpc run)\n";
    return kError;
  }
  std::optional<world::Map> map = load_bundle_map(*br.bundle, o.map, g);
  if (!map) return kError;
  std::string html;
  try {
    html = report::render(report::bundle_report(*br.bundle, *map));
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  try {
    report::write_report(o.output, html);
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet)
    std::cout << "vrpc: report of " << o.input << " written to "
              << (std::filesystem::path(o.output) / "index.html").string() << " ("
              << html.size() / 1024 << " KiB, " << static_cast<long>(ms) << " ms)\n";
  return kOk;
}

}  // namespace

Action register_report(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<ReportOptions>();
  app.add_option("input", o->input, "A mission bundle (JSON) or a run's event log (JSONL)")
      ->required();
  app.add_option("-o,--output", o->output, "Directory to write index.html into")->required();
  app.add_option("--map", o->map, "The map (YAML); default: the bundle's map path");
  app.add_flag("-q,--quiet", o->quiet, "No summary line");
  app.footer(
      "The page is self-contained (inline SVG, CSS and script; opens from disk). Drawing the\n"
      "automaton needs graphviz's `dot` on PATH.\n"
      "Exit: 0 report written, 2 an error (nothing is written then).");
  return [o, &g] { return run_report(*o, g); };
}

}  // namespace vrpc::cli
