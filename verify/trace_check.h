// `vrpc verify --trace RUN.jsonl --bundle B`: re-evaluates an executed run
// (docs/EVENTLOG.md) against the bundle's automaton, independently of the
// executive that produced it: the observed letters (`label` events) are
// replayed on the NBA (every run at once), every fired `transition` must be
// an edge whose guard holds on the label observed when it fired, the states
// must chain, a `switch` to another run must go to a state some run is in,
// and a `completed` outcome must be one: an accepting state whose self-loop
// holds on the last letter, or the accepting visits the cycles asked for.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compiler/common/diagnostic.h"

namespace vrpc::verify {

/// What the re-check found.
struct TraceVerdict {
  std::size_t letters = 0;              ///< `label` events (the executed word's length)
  std::size_t transitions = 0;          ///< `transition` events
  int final_state = -1;                 ///< state the executed run ended in (-1: no run)
  /// The most accepting visits of a run of the NBA on the word that ends in
  /// the executed run's final state (what the executive counts).
  int accepting_visits = 0;
  std::set<int> reachable;              ///< states some run of the NBA on the word can be in
  bool good_prefix = false;             ///< the word reaches an accepting state whose
                                        ///< self-loop is true: every continuation satisfies
  bool hold = false;                    ///< some run is in an accepting state whose self-loop
                                        ///< holds on the last letter: staying satisfies
  std::string outcome;                  ///< the log's `outcome` ("" when the log was cut)
  std::vector<std::string> violations;  ///< transitions without an observed label, broken chains
  std::vector<std::string> notes;       ///< e.g. a cut last line
  bool ok() const { return violations.empty(); }
};

/// Errors (unreadable files, bad JSON on a line that is not the last, a log
/// of another format or version) are diagnostics; the verdict when the
/// check could run.
struct TraceCheck {
  Diagnostics diags;                    ///< located errors
  std::optional<TraceVerdict> verdict;  ///< empty on errors
};

/// Checks the run log at `trace_path` against the bundle at `bundle_path`.
TraceCheck check_trace_file(const std::string& trace_path, const std::string& bundle_path);

}  // namespace vrpc::verify
