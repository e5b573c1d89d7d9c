// vrpc ltl2nba [--file F | -] [--stats]: batch translation, one formula per
// line in Spot syntax, HOA out (automata concatenated) or a CSV of sizes and
// in-process translation times.
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/hoa.h"
#include "compiler/automata/translate.h"
#include "compiler/cli/cli.h"
#include "compiler/ltl/print.h"

namespace vrpc::cli {

namespace {

struct Ltl2NbaOptions {
  std::string file = "-";
  bool stats = false;
  std::string output;
};

int run_ltl2nba(const Ltl2NbaOptions& o, const GlobalOptions& g) {
  std::string text;
  if (o.file == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    text = ss.str();
  } else {
    try {
      text = SourceFile::read(o.file)->text();
    } catch (const std::exception& e) {
      print_error(e.what());
      return kError;
    }
  }
  const std::string display = o.file == "-" ? "<stdin>" : o.file;
  std::ostringstream out;
  if (o.stats) out << "index,states,edges,time_us,formula\n";
  automata::ensure_bdd_init();  // not part of the first formula's time
  bool errors = false;
  std::size_t index = 0, line_no = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    ++line_no;
    std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    // Leading newlines keep the diagnostics' line numbers those of the file.
    auto src = std::make_shared<const SourceFile>(display, std::string(line_no - 1, '\n') + line);
    spec::FormulaParse p = spec::parse_formula(src);
    if (p.diags.has_errors() || !p.formula) {
      print_diagnostics(p.diags, g);
      errors = true;
      ++index;  // indices stay those of the file's formula lines
      continue;
    }
    auto t0 = std::chrono::steady_clock::now();
    automata::Nba nba = automata::translate(p.formula);
    auto us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                  .count();
    if (o.stats) {
      std::string f = line.substr(first);
      while (!f.empty() && (f.back() == '\r' || f.back() == ' ')) f.pop_back();
      std::string quoted = "\"";
      for (char c : f) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      out << index << ',' << nba.num_states() << ',' << nba.num_edges() << ','
          << static_cast<long long>(us + 0.5) << ',' << quoted << "\"\n";
    } else {
      out << automata::to_hoa(nba, ltl::to_string(p.formula));
    }
    ++index;
  }
  if (!write_output(o.output, out.str())) return kError;
  return errors ? kError : kOk;
}

}  // namespace

Action register_ltl2nba(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<Ltl2NbaOptions>();
  app.add_option("--file,file", o->file, "Formulas, one per line ('-' for stdin)")
      ->capture_default_str();
  app.add_flag("--stats", o->stats,
               "Print CSV 'index,states,edges,time_us,formula' instead of HOA (edges = distinct "
               "(source, destination) pairs; time_us = in-process translation time)");
  app.add_option("-o,--output", o->output, "Write to this file (atomically) instead of stdout");
  app.footer(
      "Blank lines and lines starting with '#' are skipped. Exit: 0 success, 2 if any line\n"
      "failed to parse (the others are still translated).");
  return [o, &g] { return run_ltl2nba(*o, g); };
}

}  // namespace vrpc::cli
