// The automaton of a report: a styled DOT graph of an Nba laid out by
// graphviz (accepting states double and green, guards one disjunct per
// line, the plan's edges and, for a run, the visited states highlighted),
// rendered to inline SVG with stable element ids.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "compiler/automata/nba.h"

namespace vrpc::report {

/// What to emphasise in the picture.
struct AutomatonStyle {
  std::string label;                         ///< graph label (the task), may be empty
  std::set<std::pair<int, int>> plan_edges;  ///< (src, dst) edges the plan takes: drawn thick
  std::vector<bool> visited;                 ///< per state, for runs (may be empty)
  std::string id_prefix = "nba";             ///< node ids are PREFIX_qN, edges PREFIX_eS_D
                                             ///< (graphviz would escape '-' as &#45;)
};

/// A guard in Spot syntax for display: the double quotes Spot puts around
/// names with special characters (`"doctor^{B | C}"`) dropped — bound
/// names keep their braces, so they stay unambiguous.
std::string display_guard(const std::string& guard);

/// A guard in Spot syntax split at its top-level `|` (outside parentheses
/// and braces), one disjunct per line (lines joined by "\n").
std::string guard_lines(const std::string& guard);

/// The DOT text of `nba` with `style` (every node and edge has an `id`
/// attribute; accepting nodes have class "accepting", visited ones
/// "visited", plan edges "plan").
std::string automaton_dot(const automata::Nba& nba, const AutomatonStyle& style);

/// automaton_dot rendered by `dot -Tsvg` as an inline <svg> element with
/// id `id` and class "automaton". Throws DotError (graphviz.h) when dot is
/// missing or fails.
std::string automaton_svg(const automata::Nba& nba, const AutomatonStyle& style,
                          const std::string& id = "automaton");

}  // namespace vrpc::report
