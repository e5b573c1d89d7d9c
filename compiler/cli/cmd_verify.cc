// vrpc verify BUNDLE [--spec S --map M]: re-check a mission bundle
// independently of the planner that produced it.
#include <iostream>

#include "compiler/automata/hoa.h"
#include "compiler/cli/cli.h"
#include "compiler/ltl/print.h"
#include "verify/bundle_check.h"
#include "verify/nba_check.h"
#include "verify/trace_check.h"

namespace vrpc::cli {

namespace {

struct VerifyOptions {
  std::string bundle;
  std::string spec;
  std::string map;
  std::string nba;
  std::string formula;
  std::string trace;
  std::size_t words = 1000;
  std::uint64_t seed = 1;
};

int run_verify_nba(const VerifyOptions& o, const GlobalOptions& g) {
  if (o.formula.empty() || !o.bundle.empty()) {
    print_error("--nba AUT.hoa needs --formula 'φ' (and no bundle)");
    return kError;
  }
  std::shared_ptr<const SourceFile> src;
  try {
    src = SourceFile::read(o.nba);
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  automata::HoaParse hp = automata::parse_hoa(src);
  spec::FormulaParse fp = spec::parse_formula(o.formula);
  print_diagnostics(hp.diags, g);
  print_diagnostics(fp.diags, g);
  if (!hp.nba || !fp.formula) return kError;
  verify::NbaCheckOptions opts;
  opts.words = o.words;
  opts.seed = o.seed;
  verify::NbaCheckResult r = verify::check_nba(*hp.nba, fp.formula, opts);
  if (r.agree) {
    std::cout << "vrpc: " << o.nba << ": agrees with '" << ltl::to_string(fp.formula) << "' on "
              << r.words_checked
              << " random lasso words and by emptiness of the product with "
                 "the automaton of its negation\n";
    return kOk;
  }
  std::cout << "vrpc: " << o.nba << ": disagrees with '" << ltl::to_string(fp.formula) << "' ("
            << r.how << ")\n  word: " << automata::to_string(*r.word) << "\n  the automaton "
            << (r.automaton_accepts ? "accepts" : "rejects") << " it; the formula "
            << (r.formula_holds ? "holds" : "does not hold") << " on it\n";
  return kNegative;
}

int run_verify_trace(const VerifyOptions& o, const GlobalOptions& g) {
  if (o.bundle.empty()) {
    print_error("--trace RUN.jsonl needs the bundle the run executed (--bundle B or BUNDLE)");
    return kError;
  }
  verify::TraceCheck c = verify::check_trace_file(o.trace, o.bundle);
  print_diagnostics(c.diags, g);
  if (!c.verdict) return kError;
  const verify::TraceVerdict& v = *c.verdict;
  std::string states;
  for (int q : v.reachable) states += (states.empty() ? "" : ", ") + std::to_string(q);
  std::cout << "vrpc: " << o.trace << ": " << (v.ok() ? "consistent" : "INCONSISTENT") << " with "
            << o.bundle << '\n'
            << "  word: " << v.letters << " observed labels, " << v.transitions
            << " transitions fired, executed run ends in NBA state " << v.final_state << '\n'
            << "  accepting visits: " << v.accepting_visits << '\n'
            << "  states any run can be in after the word: {" << states << "}\n"
            << "  task: "
            << (v.good_prefix ? "satisfied (the word reached an accepting state with a true "
                                "self-loop: every continuation satisfies it)"
                : v.hold ? "satisfied if the robot stays (an accepting state's self-loop holds on "
                           "the last letter)"
                : v.accepting_visits > 0 ? "not decided by a finite trace; the run kept visiting "
                                           "accepting states"
                                         : "not satisfied by this trace")
            << '\n'
            << "  outcome in the log: "
            << (v.outcome.empty() ? "(none: the log was cut)" : v.outcome) << '\n';
  for (const std::string& n : v.notes) std::cout << "  note: " << n << '\n';
  for (const std::string& x : v.violations) std::cout << "  FAIL: " << x << '\n';
  return v.ok() ? kOk : kNegative;
}

int run_verify(const VerifyOptions& o, const GlobalOptions& g) {
  if (!o.trace.empty()) return run_verify_trace(o, g);
  if (!o.nba.empty()) return run_verify_nba(o, g);
  if (o.bundle.empty()) {
    print_error("give a bundle, or --nba AUT.hoa --formula 'φ'");
    return kError;
  }
  verify::BundleCheck c = verify::verify_bundle_file(o.bundle, o.spec, o.map);
  print_diagnostics(c.diags, g);
  if (!c.verdict) return kError;
  const verify::BundleVerdict& v = *c.verdict;
  if (v.ok()) {
    std::cout << "vrpc: " << o.bundle << ": verified\n";
    for (const std::string& p : v.passed) std::cout << "  ok: " << p << '\n';
    for (const std::string& n : v.notes) std::cout << "  note: " << n << '\n';
    return kOk;
  }
  std::cout << "vrpc: " << o.bundle << ": " << v.violations.size() << " violation"
            << (v.violations.size() == 1 ? "" : "s") << '\n';
  for (const std::string& p : v.passed) std::cout << "  ok: " << p << '\n';
  for (const std::string& n : v.notes) std::cout << "  note: " << n << '\n';
  for (const std::string& x : v.violations) std::cout << "  FAIL: " << x << '\n';
  return kNegative;
}

}  // namespace

Action register_verify(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<VerifyOptions>();
  app.add_option("bundle", o->bundle, "Mission bundle (JSON) written by vrpc compile");
  app.add_option("--spec", o->spec, "Mission file to check against (default: the bundle's)");
  app.add_option("--map", o->map, "Map to check against (default: the bundle's)");
  app.add_option("--bundle", o->bundle, "The bundle (same as the positional BUNDLE)");
  app.add_option("--trace", o->trace, "Re-check a run's event log (JSONL) against the bundle");
  app.add_option("--nba", o->nba, "Check an automaton (HOA) against --formula instead");
  app.add_option("-f,--formula", o->formula, "The formula the --nba automaton should accept");
  app.add_option("--words", o->words, "Random lasso words for --nba")->capture_default_str();
  app.add_option("--seed", o->seed, "Seed of the random words")->capture_default_str();
  app.footer(
      "Checks, without the planner: the bundle is well formed and not stale (spec and map\n"
      "SHA-256), every segment is collision-free (loop closure included), the lasso's word,\n"
      "recomputed from the map, satisfies the task by LTL semantics, the bundle's automaton\n"
      "agrees, subgoal targets satisfy their bindings, subgoals chain through NBA edges, avoid\n"
      "sets hold. With --nba AUT.hoa --formula 'φ': compares any tool's automaton with φ on\n"
      "random lasso words (LTL semantics) and by emptiness of its product with the automaton\n"
      "of ¬φ (the witness re-judged by the semantics); reports the first disagreeing word.\n"
      "With --trace RUN.jsonl --bundle B: replays the run's observed labels on the bundle's NBA\n"
      "and checks that every fired transition is an edge whose guard held on the observed label\n"
      "(docs/EVENTLOG.md); reports the final state and the accepting visits.\n"
      "Exit: 0 verified, 1 a violation (with a counterexample), 2 an error.");
  return [o, &g] { return run_verify(*o, g); };
}

}  // namespace vrpc::cli
