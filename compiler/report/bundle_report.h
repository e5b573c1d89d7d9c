// The report of a mission bundle: the map with the planned lasso and its
// subgoals, the automaton, the planner's convergence and the bundle's
// statistics, as one self-contained HTML page.
#pragma once

#include <set>
#include <string>
#include <utility>

#include "compiler/automata/nba.h"
#include "compiler/bundle/bundle.h"
#include "compiler/report/html.h"
#include "compiler/report/map_view.h"
#include "compiler/world/map.h"

namespace vrpc::report {

/// The planned lasso and subgoals as map overlay elements: the prefix
/// (id `lasso-prefix`, solid blue) and the suffix cycle closed back to its
/// first waypoint (id `lasso-suffix`, dashed orange), every subgoal's path
/// (class `subgoal-path`), its number at the locate point (id
/// `subgoal-N`, class `subgoal`; subgoals located at the same place share
/// one marker labelled "0,3" with the first one's id) and its targets
/// (class `target`). With
/// `faded` (under a run's trajectory) the lines are thinner and lighter and
/// the ids get the prefix `plan-`.
MapOverlay plan_overlay(const bundle::Bundle& b, bool faded = false);

/// The (src, dst) NBA edges the plan takes: every subgoal's edges and the
/// state changes along the lasso.
std::set<std::pair<int, int>> plan_edges(const bundle::Bundle& b);

/// The automaton of a bundle (its `nba.hoa`), or throws std::runtime_error
/// with the HOA diagnostics' first message.
automata::Nba bundle_nba(const bundle::Bundle& b);

/// The sections of a bundle's report in order: summary (`summary`), map
/// (`map-section`, svg `map`), automaton (`automaton-section`, svg
/// `automaton`), subgoals (`subgoals`), convergence (`convergence`, svgs
/// `plot-time` and `plot-iterations`), statistics (`statistics`), mission
/// text (`mission`). Throws DotError when graphviz's dot is missing.
Page bundle_report(const bundle::Bundle& b, const world::Map& map);

/// The subgoal table (id `subgoal-table`).
std::string subgoal_table(const bundle::Bundle& b);

/// The convergence plots of `history` ([iteration, seconds, cost] rows):
/// cost against seconds (`plot-time`) and against iterations
/// (`plot-iterations`), each extended to the planner's budget when known.
std::string convergence_plots(const bundle::PlannerInfo& planner);

/// A number for tables: up to 4 significant digits, integers as integers.
std::string short_number(double v);

}  // namespace vrpc::report
