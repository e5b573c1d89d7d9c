// Shared pieces of the vrpc subcommands: exit codes, input loading,
// diagnostics printing.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/common/diagnostic.h"
#include "compiler/common/source.h"
#include "compiler/ltl/formula.h"
#include "compiler/spec/parse.h"
#include "compiler/world/world.h"

namespace vrpc::cli {

/// Documented exit codes (docs/CLI.md).
enum Exit : int {
  kOk = 0,        ///< success
  kNegative = 1,  ///< a negative answer: unsatisfiable, no plan, not formatted
  kError = 2,     ///< an error: bad input, bad usage, I/O failure
};

/// Options every subcommand shares.
struct GlobalOptions {
  std::string color = "auto";          ///< auto | always | never
  std::vector<std::string> warnings;   ///< -W flags: "no-NAME" switches a warning off
  /// Rendering options derived from the above (colour only on a terminal).
  RenderOptions render() const;
};

/// A subcommand: registers its options on `app` and returns the action run
/// when it is chosen.
using Action = std::function<int()>;
using Register = Action (*)(CLI::App& app, const GlobalOptions& global);

/// Prints diagnostics to stderr.
void print_diagnostics(const Diagnostics& ds, const GlobalOptions& g);
/// Prints `vrpc: error: message` to stderr (no location).
void print_error(const std::string& message);

/// The task of a command that takes `FILE.mission` or `--formula 'φ'`:
/// the formula, its top-level conjuncts (for check) and the source.
struct TaskInput {
  std::string display;                      ///< file path or "<formula>"
  ltl::Formula task;                        ///< the formula
  std::vector<spec::Conjunct> conjuncts;    ///< top-level conjuncts as written
  std::shared_ptr<const SourceFile> source; ///< for diagnostics
  std::string map_path;                     ///< the map its names were resolved against ("" if none)
  std::shared_ptr<const world::World> world; ///< that map (null without one)
};

/// Where a task comes from: a mission file or a formula (check, nba).
struct TaskSource {
  std::string file;     ///< mission file
  std::string formula;  ///< or a formula
  bool no_map = false;  ///< do not resolve names against the mission's map
};

/// Registers the `file`, `--formula` and `--no-map` options of a task source.
void add_task_options(CLI::App& app, TaskSource& src);

/// Loads a task from a mission file or a formula string (exactly one must be
/// given). A mission that names a map has its names resolved against it
/// unless `src.no_map`. Prints diagnostics; returns nullopt on errors.
std::optional<TaskInput> load_task(const TaskSource& src, const GlobalOptions& g);

/// Writes `text` to `path` atomically, or to stdout when path is "" or "-".
/// Returns false (after printing an error) on failure.
bool write_output(const std::string& path, const std::string& text);

// The subcommands (one file each).
Action register_check(CLI::App& app, const GlobalOptions& g);
Action register_nba(CLI::App& app, const GlobalOptions& g);
Action register_ltl2nba(CLI::App& app, const GlobalOptions& g);
Action register_fmt(CLI::App& app, const GlobalOptions& g);
Action register_compile(CLI::App& app, const GlobalOptions& g);
Action register_verify(CLI::App& app, const GlobalOptions& g);
Action register_lint(CLI::App& app, const GlobalOptions& g);
Action register_run(CLI::App& app, const GlobalOptions& g);
Action register_sim(CLI::App& app, const GlobalOptions& g);
Action register_gait_test(CLI::App& app, const GlobalOptions& g);
Action register_dataset(CLI::App& app, const GlobalOptions& g);
Action register_report(CLI::App& app, const GlobalOptions& g);

}  // namespace vrpc::cli
