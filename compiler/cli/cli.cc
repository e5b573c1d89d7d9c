#include "compiler/cli/cli.h"

#include <unistd.h>

#include <iostream>

#include "compiler/common/atomic_write.h"
#include "compiler/ltl/formula.h"
#include "compiler/front/load.h"

namespace vrpc::cli {

RenderOptions GlobalOptions::render() const {
  RenderOptions r;
  r.color = color == "always" || (color == "auto" && ::isatty(STDERR_FILENO));
  for (const std::string& w : warnings)
    if (w.rfind("no-", 0) == 0) r.disabled.push_back(w.substr(3));
  return r;
}

void print_diagnostics(const Diagnostics& ds, const GlobalOptions& g) {
  render(std::cerr, ds, g.render());
}

void print_error(const std::string& message) { std::cerr << "vrpc: error: " << message << '\n'; }

void add_task_options(CLI::App& app, TaskSource& src) {
  app.add_option("file", src.file, "Mission file (.mission)");
  app.add_option("-f,--formula", src.formula, "An LTL formula instead of a file");
  app.add_flag("--no-map", src.no_map,
               "Do not resolve names against the mission's map (names stay free propositions)");
}

std::optional<TaskInput> load_task(const TaskSource& src, const GlobalOptions& g) {
  const std::string& file = src.file;
  const std::string& formula = src.formula;
  const bool use_map = !src.no_map;
  if (file.empty() == formula.empty()) {
    print_error(file.empty() ? "give a mission file or --formula 'φ'"
                             : "give either a mission file or --formula, not both");
    return std::nullopt;
  }
  TaskInput in;
  if (!formula.empty()) {
    in.display = "<formula>";
    in.source = std::make_shared<const SourceFile>("<formula>", formula);
    spec::FormulaParse p = spec::parse_formula(in.source);
    print_diagnostics(p.diags, g);
    if (p.diags.has_errors() || !p.formula) return std::nullopt;
    in.task = p.formula;
    // Top-level conjuncts of a bare formula: the children of its `&`.
    if (p.formula.kind() == ltl::Op::kAnd)
      for (ltl::Formula c : p.formula.children()) in.conjuncts.push_back({c, Span{}});
    else
      in.conjuncts.push_back({p.formula, Span{0, static_cast<std::uint32_t>(formula.size())}});
    return in;
  }
  in.display = file;
  Diagnostics diags;
  std::optional<front::LoadedMission> lm = front::load_mission(
      file, "", use_map ? front::MapUse::kIfNamed : front::MapUse::kNone, diags);
  print_diagnostics(diags, g);
  if (!lm) return std::nullopt;
  in.source = lm->spec;
  in.task = lm->mission.task;
  in.conjuncts = lm->mission.conjuncts;
  in.map_path = lm->map_path;
  in.world = std::move(lm->world);
  return in;
}

bool write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    return static_cast<bool>(std::cout);
  }
  try {
    write_file_atomically(path, text);
  } catch (const std::exception& e) {
    print_error(e.what());
    return false;
  }
  return true;
}

}  // namespace vrpc::cli
