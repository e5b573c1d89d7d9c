// The report of a run (an event log, docs/EVENTLOG.md): the executed
// trajectory over the plan with the executive's decisions, the automaton
// with the states visited, a timeline of NBA states, gaits, steps and
// events, and the outcome — one self-contained HTML page.
#pragma once

#include <string>

#include "compiler/bundle/bundle.h"
#include "compiler/report/event_log.h"
#include "compiler/report/html.h"
#include "compiler/report/map_view.h"
#include "compiler/world/map.h"

namespace vrpc::report {

/// The run drawn over the map: the trajectory as one polyline per gait
/// stretch (class `trajectory gait-G`), the NBA transitions (class
/// `transition`), the decisions (class `decision`, ids `decision-N`, their
/// reason as <title>), the instances perception reported (class
/// `perceived`) and, without a plan, the steps' targets (class `target`).
MapOverlay run_overlay(const RunLog& log, bool with_targets);

/// The timeline as an inline <svg id="timeline">: lanes `lane-nba` (one
/// <rect> per stretch in an NBA state, accepting ones green), `lane-gait`,
/// `lane-steps` and `lane-events` (one mark per listed event with its text
/// as <title>), over a time axis in seconds. `accepting` flags NBA states
/// (may be empty).
std::string timeline_svg(const RunLog& log, const std::vector<bool>& accepting);

/// The sections of a run's report: outcome (`outcome`), map
/// (`run-map-section`, svg `run-map`), automaton (`run-automaton-section`,
/// svg `run-automaton`, visited states marked), timeline
/// (`timeline-section`), events (`events`, table `event-table`). With
/// `plan` (the bundle that was run) its lasso is drawn faded under the
/// trajectory. Throws DotError when graphviz's dot is missing, and
/// std::runtime_error when the log's automaton does not read.
Page run_report(const RunLog& log, const world::Map& map, const bundle::Bundle* plan);

}  // namespace vrpc::report
