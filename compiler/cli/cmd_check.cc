// vrpc check (FILE.mission | --formula 'φ'): parse, resolve, translate, and
// say whether the task is satisfiable.
#include <iostream>
#include <sstream>

#include "compiler/automata/map_language.h"
#include "compiler/automata/satisfiability.h"
#include "compiler/cli/cli.h"
#include "compiler/ltl/print.h"
#include "compiler/world/map_letters.h"

namespace vrpc::cli {

namespace {

struct CheckOptions {
  TaskSource task;
  std::string syntax = "spot";
};

ltl::Syntax parse_syntax(const std::string& s) {
  return s == "unicode" ? ltl::Syntax::kUnicode
         : s == "latex" ? ltl::Syntax::kLatex
                        : ltl::Syntax::kSpot;
}

std::string props_of(const automata::Nba& nba, ltl::Syntax syn) {
  std::string out;
  for (std::size_t i = 0; i < nba.aps.size(); ++i) {
    if (i) out += ", ";
    out += ltl::to_string(nba.aps[i], syn);
  }
  return out;
}

int run_check(const CheckOptions& o, const GlobalOptions& g) {
  std::optional<TaskInput> in = load_task(o.task, g);
  if (!in) return kError;
  const ltl::Syntax syn = parse_syntax(o.syntax);
  std::vector<ltl::Formula> cs;
  for (const spec::Conjunct& c : in->conjuncts) cs.push_back(c.formula);
  automata::SatReport r = automata::analyze_satisfiability(cs);

  // With a map: the automaton restricted to the letters the map produces,
  // read from the start's letter (the same computation as lint's).
  std::optional<automata::MapSatisfiability> on_map;
  std::optional<world::MapLetters> letters;
  std::vector<ltl::Formula> props = ltl::atomic_propositions(r.task);
  std::string explored;
  if (r.example && in->world && props.size() <= world::Labeling::kMaxProps) {
    world::TaskLabeling lab(*in->world, props);
    letters = world::map_letters(lab);
    on_map = automata::satisfiable_over(r.nba, props, letters->letters, letters->start);
    for (std::size_t i = 0; i < props.size(); ++i)
      if (lab.exploring(i)) explored += (explored.empty() ? "" : ", ") + ltl::to_string(props[i], syn);
  }
  const bool map_ok = !on_map || on_map->verdict == automata::MapVerdict::kSatisfiable;

  std::ostream& out = std::cout;
  std::size_t acc = 0;
  for (bool a : r.nba.accepting) acc += a;
  out << "vrpc: " << in->display << ": "
      << (!r.example ? "unsatisfiable"
          : !on_map  ? "satisfiable"
          : map_ok   ? "satisfiable on " + in->map_path
                     : "satisfiable, but not on " + in->map_path)
      << '\n';
  out << "  task: " << ltl::to_string(r.task, syn) << '\n';
  out << "  propositions (" << r.nba.aps.size() << "): " << props_of(r.nba, syn) << '\n';
  auto count = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  std::ostringstream ms;
  ms.precision(3);
  ms << r.translate_ms;
  out << "  automaton: " << count(r.nba.num_states(), "state") << ", "
      << count(r.nba.num_edges(), "edge") << ", " << acc << " accepting (translated in "
      << ms.str() << " ms)\n";

  Diagnostics ds;
  auto span_of = [&](std::size_t i) {
    return in->conjuncts[i].span.end > in->conjuncts[i].span.begin
               ? in->conjuncts[i].span
               : Span{0, static_cast<std::uint32_t>(in->source->text().size())};
  };
  if (!r.example) {
    out << "  " << (r.core_is_minimum ? "smallest" : "minimal") << " conflicting set ("
        << r.core.size() << " of " << cs.size() << " conjuncts):\n";
    for (std::size_t i : r.core) {
      out << "    " << (i + 1) << ": " << ltl::to_string(cs[i], syn) << '\n';
      Diagnostic& d = ds.error(in->source, span_of(i),
                               "conjunct " + std::to_string(i + 1) + " is part of the conflict");
      d.severity = Severity::kNote;
    }
    std::cout.flush();
    print_diagnostics(ds, g);
    return kNegative;
  }
  if (on_map) {
    out << "  map: " << count(letters->letters.size(), "letter") << " the robot can read from its start ("
        << letters->grid << " m scan); the start's label is "
        << automata::letter_set_string(letters->start, props) << '\n';
    if (!explored.empty())
      out << "  planned by exploration: " << explored
          << " (no qualifying prior instance: taken to hold wherever the binding holds)\n";
  }
  if (on_map && !map_ok) {
    // No example word: every word the automaton accepts needs a letter the
    // map cannot produce, or does not begin with the start's label.
    out << "  on this map: " << automata::why_not(*on_map, props, letters->start) << '\n';
  } else {
    out << "  example word" << (on_map ? " on the map" : "") << ": "
        << automata::to_string(on_map ? on_map->example->word : r.example->word) << '\n';
  }
  if (r.valid)
    ds.warning(in->source, Span{0, static_cast<std::uint32_t>(in->source->text().size())},
               "valid-task", "the task is valid: every behaviour satisfies it");
  for (std::size_t k = 0; k < r.implied.size(); ++k) {
    std::size_t i = r.implied[k];
    std::string msg = "conjunct " + std::to_string(i + 1) + " '" + ltl::to_string(cs[i], syn) +
                      "' ";
    msg += r.repeats[k] ? "repeats conjunct " + std::to_string(*r.repeats[k] + 1)
                        : std::string("is implied by the other conjuncts");
    ds.warning(in->source, span_of(i), "implied-conjunct", msg);
  }
  std::cout.flush();
  print_diagnostics(ds, g);
  return map_ok ? kOk : kNegative;
}

}  // namespace

Action register_check(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<CheckOptions>();
  add_task_options(app, o->task);
  app.add_option("--syntax", o->syntax, "Notation of printed formulas")
      ->check(CLI::IsMember({"spot", "unicode", "latex"}))
      ->capture_default_str();
  app.footer(
      "A mission that names a map is also decided on that map: the automaton restricted to the\n"
      "letters the robot can read there from its start (a 0.1 m scan of the reachable free\n"
      "space, the start's label first); the example word is then made of those letters.\n"
      "Exit: 0 satisfiable (on the map, when there is one), 1 unsatisfiable (with the smallest\n"
      "conflicting set of conjuncts) or not satisfiable on the map (with the reason), 2 an\n"
      "error. Warnings: valid-task, implied-conjunct (switch off with -W no-NAME).");
  return [o, &g] { return run_check(*o, g); };
}

}  // namespace vrpc::cli
