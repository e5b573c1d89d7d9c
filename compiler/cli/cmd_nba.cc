// vrpc nba (FILE.mission | --formula 'φ') [--format text|dot|hoa|svg|png]:
// print the Büchi automaton of a task (svg and png through graphviz's dot).
#include "compiler/automata/dot.h"
#include "compiler/automata/hoa.h"
#include "compiler/automata/text.h"
#include "compiler/automata/translate.h"
#include "compiler/cli/cli.h"
#include "compiler/ltl/print.h"
#include "compiler/report/graphviz.h"

namespace vrpc::cli {

namespace {

struct NbaOptions {
  TaskSource task;
  std::string hoa;
  std::string format = "text";
  std::string output;
  bool no_simplify = false;
  bool no_reduce = false;
};

int run_nba(const NbaOptions& o, const GlobalOptions& g) {
  automata::Nba nba;
  std::string name;
  if (!o.hoa.empty()) {  // an automaton from another tool (or ours), converted
    if (!o.task.file.empty() || !o.task.formula.empty()) {
      print_error("give one of a mission file, --formula or --hoa");
      return kError;
    }
    std::shared_ptr<const SourceFile> src;
    try {
      src = SourceFile::read(o.hoa);
    } catch (const std::exception& e) {
      print_error(e.what());
      return kError;
    }
    automata::HoaParse p = automata::parse_hoa(src);
    print_diagnostics(p.diags, g);
    if (!p.nba) return kError;
    nba = std::move(*p.nba);
    name = o.hoa;
  } else {
    std::optional<TaskInput> in = load_task(o.task, g);
    if (!in) return kError;
    automata::TranslateOptions topts;
    topts.simplify = !o.no_simplify;
    topts.reduce = !o.no_reduce;
    nba = automata::translate(in->task, topts);
    name = ltl::to_string(in->task);
  }
  std::string text;
  if (o.format == "hoa")
    text = automata::to_hoa(nba, name);
  else if (o.format == "dot")
    text = automata::to_dot(nba, name);
  else if (o.format == "svg" || o.format == "png") {
    try {
      text = report::run_dot(automata::to_dot(nba, name), o.format);
    } catch (const report::DotError& e) {
      print_error(e.what());
      return kError;
    }
  } else
    text = automata::to_text(nba);
  return write_output(o.output, text) ? kOk : kError;
}

}  // namespace

Action register_nba(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<NbaOptions>();
  add_task_options(app, o->task);
  app.add_option("--hoa", o->hoa, "Read an automaton (HOA v1, Büchi) instead of translating");
  app.add_option("--format", o->format, "Output format")
      ->check(CLI::IsMember({"text", "dot", "hoa", "svg", "png"}))
      ->capture_default_str();
  app.add_option("-o,--output", o->output, "Write to this file (atomically) instead of stdout");
  app.add_flag("--no-simplify", o->no_simplify, "Do not rewrite the formula before translation");
  app.add_flag("--no-reduce", o->no_reduce, "Do not reduce the automaton after translation");
  app.footer(
      "svg and png are drawn by graphviz's `dot` (on PATH); png is binary (use -o or a pipe).\n"
      "Exit: 0 success, 2 an error.");
  return [o, &g] { return run_nba(*o, g); };
}

}  // namespace vrpc::cli
