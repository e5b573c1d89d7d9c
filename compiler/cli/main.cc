// vrpc: the mission compiler, verifier and runtime, one command with
// subcommands. Exit codes: 0 success, 1 a negative answer, 2 an error.
#include <algorithm>
#include <iostream>

#include "compiler/cli/cli.h"

int main(int argc, char** argv) {
  using namespace vrpc::cli;
  CLI::App app{
      "vrpc: formal-methods mission compiler, verifier and runtime for legged robots.\n"
      "Exit codes: 0 success, 1 a negative answer (unsatisfiable, no plan), 2 an error.",
      "vrpc"};
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  app.set_version_flag("--version", "vrpc 0.1.0");
  GlobalOptions global;
  app.add_option("--color", global.color, "Coloured diagnostics")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
  app.add_option("-W", global.warnings,
                 "Switch a named warning off: -W no-NAME (names in docs/CLI.md)");

  struct Sub {
    const char* name;
    const char* help;
    Register reg;
  };
  const Sub subs[] = {
      {"check", "Parse, resolve and translate a task; report satisfiability", register_check},
      {"nba", "Print the Büchi automaton of a task (text, DOT or HOA)", register_nba},
      {"ltl2nba", "Translate formulas (one per line) to HOA, or print statistics",
       register_ltl2nba},
      {"fmt", "Print a mission file in canonical form", register_fmt},
      {"compile", "Plan a mission on its map (TL-RRT*) and write the mission bundle",
       register_compile},
      {"verify", "Re-check a mission bundle independently of the planner", register_verify},
      {"lint", "Find a mission's problems before planning", register_lint},
      {"run", "Execute a mission bundle on a backend (simulator or robot); write an event log",
       register_run},
      {"sim", "Monte Carlo: run a bundle over randomized variations of a scenario", register_sim},
      {"gait-test", "Try the A1's locomotion alone (MuJoCo, headless)", register_gait_test},
      {"report", "Write an HTML report of a bundle or a run", register_report},
      {"dataset", "Render labelled images of maps' scenes for training the detector (darknet)",
       register_dataset},
  };
  std::vector<std::pair<CLI::App*, Action>> actions;
  for (const Sub& s : subs) {
    CLI::App* sub = app.add_subcommand(s.name, s.help);
    actions.emplace_back(sub, s.reg(*sub, global));
  }
  // An unknown first word gets the list of subcommands (CLI11 would only say
  // that one is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const Sub& s : subs) names.push_back(s.name);
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::string hint = vrpc::closest_match(argv[1], names), list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      std::cerr << "vrpc: error: unknown subcommand '" << argv[1] << "'"
                << (hint.empty() ? "" : "; did you mean '" + hint + "'?")
                << "\nsubcommands are: " << list << " (see 'vrpc --help')\n";
      return kError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "vrpc: error: " << e.what() << "\n(run 'vrpc --help' or 'vrpc SUBCOMMAND --help')\n";
    return kError;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  return kError;
}
