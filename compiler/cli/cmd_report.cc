// vrpc report (BUNDLE | RUN.jsonl) -o DIR [--map M] [--bundle B]: a
// self-contained HTML report (DIR/index.html) of a mission bundle or of a
// run's event log.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "compiler/bundle/bundle.h"
#include "compiler/cli/cli.h"
#include "compiler/common/sha256.h"
#include "compiler/report/bundle_report.h"
#include "compiler/report/event_log.h"
#include "compiler/report/graphviz.h"
#include "compiler/report/run_report.h"
#include "compiler/report/write_report.h"
#include "compiler/world/map_loader.h"

namespace vrpc::cli {

namespace {

struct ReportOptions {
  std::string input;
  std::string output;
  std::string map;
  std::string bundle;
  bool quiet = false;
};

/// Loads the map at `path` (the one recorded in a bundle or log, or
/// `override_path`); warns when its digest differs from `sha256`. Prints
/// diagnostics; nullopt on errors.
std::optional<world::Map> load_recorded_map(const std::string& path, const std::string& sha256,
                                            const std::string& override_path,
                                            const GlobalOptions& g) {
  std::string p = override_path.empty() ? path : override_path;
  world::MapLoadOptions lo;
  lo.geometric_checks = false;
  world::MapParse mp = world::load_map_file(p, lo);
  if (!mp.map) {
    print_diagnostics(mp.diags, g);
    if (override_path.empty())
      std::cerr << "vrpc: note: the recorded map path is '" << path
                << "' (relative to where it was made); pass --map to give it from here\n";
    return std::nullopt;
  }
  if (!sha256.empty() && mp.map->source && sha256_hex(mp.map->source->text()) != sha256)
    std::cerr << "vrpc: warning: " << p
              << " has changed since it was recorded (sha256 differs); drawing the map as it "
                 "is now\n";
  return std::move(mp.map);
}

/// The HTML of a run log's report; "" after printing errors.
std::string run_log_html(std::shared_ptr<const SourceFile> src, const ReportOptions& o,
                         const GlobalOptions& g) {
  report::RunLogRead lr = report::parse_run_log(src);
  print_diagnostics(lr.diags, g);
  if (!lr.log) return "";
  std::optional<bundle::Bundle> plan;
  std::string bundle_path = o.bundle.empty() ? lr.log->bundle : o.bundle;
  if (!bundle_path.empty()) {
    std::shared_ptr<const SourceFile> bsrc;
    try {
      bsrc = SourceFile::read(bundle_path);
    } catch (const std::exception& e) {
      print_error(e.what());
      return "";
    }
    bundle::BundleRead br = bundle::parse_bundle(bsrc);
    print_diagnostics(br.diags, g);
    if (!br.bundle) return "";
    plan = std::move(br.bundle);
  }
  std::optional<world::Map> map = load_recorded_map(lr.log->map, lr.log->map_sha256, o.map, g);
  if (!map) return "";
  return report::render(report::run_report(*lr.log, *map, plan ? &*plan : nullptr));
}

/// The HTML of a bundle's report; "" after printing errors.
std::string bundle_html(std::shared_ptr<const SourceFile> src, const ReportOptions& o,
                        const GlobalOptions& g) {
  bundle::BundleRead br = bundle::parse_bundle(src);
  if (!br.bundle) {
    print_diagnostics(br.diags, g);
    std::cerr << "vrpc: note: 'report' takes a mission bundle (vrpc compile) or a run's event "
                 "log (vrpc run)\n";
    return "";
  }
  if (!o.bundle.empty()) {
    print_error("--bundle goes with a run's event log, not with a bundle");
    return "";
  }
  std::optional<world::Map> map =
      load_recorded_map(br.bundle->map.path, br.bundle->map.sha256, o.map, g);
  if (!map) return "";
  return report::render(report::bundle_report(*br.bundle, *map));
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
  std::string html;
  try {
    html =
        report::looks_like_run_log(src->text()) ? run_log_html(src, o, g) : bundle_html(src, o, g);
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  if (html.empty()) return kError;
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
  app.add_option("--map", o->map, "The map (YAML); default: the path the bundle or log records");
  app.add_option("--bundle", o->bundle,
                 "With a run log: the bundle that was run, to draw its plan under the trajectory");
  app.add_flag("-q,--quiet", o->quiet, "No summary line");
  app.footer(
      "The page is self-contained (inline SVG, CSS and script; opens from disk). Drawing the\n"
      "automaton needs graphviz's `dot` on PATH.\n"
      "Exit: 0 report written, 2 an error (nothing is written then).");
  return [o, &g] { return run_report(*o, g); };
}

}  // namespace vrpc::cli
