// Reading a run's event log (`vrpc-run` version 1, docs/EVENTLOG.md) into
// plain data for the run report. All knowledge of the log format is in
// this header and event_log.cc, so format changes stay local.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/common/diagnostic.h"
#include "compiler/common/source.h"
#include "compiler/world/geometry.h"

namespace vrpc::report {

/// The `format` value of a run log's first line.
inline constexpr const char* kRunLogFormat = "vrpc-run";
/// The version this reader understands.
inline constexpr int kRunLogVersion = 1;

/// A step's target (`{kind, at, id?, region?, prop?}`).
struct RunTarget {
  std::string kind;    ///< instance, region, explore or point
  world::Point at;     ///< where
  std::string id;      ///< instance id (instance), may be empty
  std::string region;  ///< region searched (explore), may be empty
  std::string prop;    ///< the proposition it makes true, may be empty
};

/// A `pose` sample.
struct PoseSample {
  double t = 0;      ///< seconds since the start
  world::Point at;   ///< position
  double yaw = 0;    ///< radians
  int q = 0;         ///< NBA state
  std::string gait;  ///< trot / walk
};

/// A `gait` change.
struct GaitChange {
  double t = 0;        ///< when
  std::string gait;    ///< the new gait
  std::string reason;  ///< why
};

/// A `transition` of the NBA.
struct RunTransition {
  double t = 0;            ///< when
  int from = 0, to = 0;    ///< NBA states
  std::string label;       ///< the letter that fired it (`{p, q}`)
  world::Point at;         ///< where
  bool planned = true;     ///< false: the plan did not expect it
  bool accepting = false;  ///< `to` is accepting
};

/// A `step` (a plan step begins).
struct RunStep {
  double t = 0;          ///< when
  int from = 0, to = 0;  ///< NBA states
  int subgoal = -1;      ///< bundle subgoal index, -1 when re-routed
  std::string phase;     ///< prefix / suffix
  RunTarget target;      ///< where it goes
};

/// A decision of the executive shown as a marker: `declined` (the gate),
/// `rebind` (greedy, greedy-explore, gate, explore), `reroute`, `blocked`,
/// and events the format may add (`contact`, ...) that carry an `at`.
struct Decision {
  double t = 0;      ///< when
  std::string kind;  ///< "declined", "rebind greedy", "reroute", "blocked", ...
  std::string text;  ///< one line: what and why
  world::Point at;   ///< the event's `at`, or the robot's last pose before t
};

/// A world-model change (`world`): an instance perceived new, moved,
/// missing or found.
struct WorldChange {
  double t = 0;              ///< when
  std::string change;        ///< new, moved, missing, found
  std::string id;            ///< world-model instance id
  std::string object_class;  ///< its class
  world::Point at;           ///< position
  std::string source;        ///< perception or gate
};

/// One event of any type, for the timeline and the event table.
struct LogEvent {
  double t = 0;            ///< when
  std::string type;        ///< the `type` field
  std::string text;        ///< a one-line summary of its fields
  std::uint32_t line = 0;  ///< 1-based line in the log
  int decision = -1;       ///< index in RunLog::decisions when it is drawn as one, else -1
};

/// The `outcome` line.
struct RunOutcome {
  std::string outcome;        ///< completed, infeasible, timeout, stuck, violated, fallen
  std::string reason;         ///< why
  double time = 0;            ///< seconds
  double path_length = 0;     ///< metres
  int accepting_visits = 0;   ///< visits of accepting NBA states
  int cycles = 0;             ///< suffix cycles completed
  int transitions = 0;        ///< NBA transitions
  int rebinds = 0;            ///< target changes
  int final_state = 0;        ///< NBA state at the end
  double frames = -1;         ///< camera frames processed (-1: not in the log)
  double perception_ms = -1;  ///< mean perception time per frame (-1: not in the log)
};

/// A whole run log.
struct RunLog {
  // run_start
  int version = kRunLogVersion;           ///< format version
  std::string backend;                    ///< simulator or robot backend
  std::string task;                       ///< Spot syntax
  std::string spec;                       ///< mission path (as in the bundle)
  std::string map;                        ///< map path (as in the bundle)
  std::string map_sha256;                 ///< its digest
  std::string bundle;                     ///< bundle path when the log names it, else ""
  std::vector<std::string> propositions;  ///< NBA AP order
  std::string nba_hoa;                    ///< the bundle's NBA
  double cycles_requested = 0;            ///< 0 = until the time limit
  double time_limit = 0;                  ///< seconds
  // the run
  std::vector<PoseSample> poses;           ///< in time order
  std::vector<GaitChange> gaits;           ///< in time order
  std::vector<RunTransition> transitions;  ///< in time order
  std::vector<RunStep> steps;              ///< in time order
  std::vector<Decision> decisions;         ///< in time order
  std::vector<WorldChange> world;          ///< in time order
  std::vector<LogEvent> events;            ///< every event but pose, detections and label
  std::size_t detection_frames = 0;        ///< `detections` events
  std::size_t labels = 0;                  ///< `label` events (letters of the executed word)
  std::optional<RunOutcome> outcome;       ///< absent when the run was cut short
  double end_time = 0;                     ///< t of the last event
};

/// The result of parse_run_log.
struct RunLogRead {
  std::optional<RunLog> log;  ///< absent on errors
  Diagnostics diags;          ///< located at the offending line
};

/// Whether `text` starts like a run log: its first line is a JSON object
/// with `"type": "run_start"` (cheap check used to choose the reader).
bool looks_like_run_log(const std::string& text);

/// Reads a run log. Errors (located at the line): a line that is not a JSON
/// object, a first line that is not a `run_start` of format `vrpc-run`
/// version 1, a missing or mistyped field of a known event. A last line
/// without its newline that does not parse (a run killed mid-write) is a
/// warning `truncated-log`; unknown event types are kept in `events` only.
RunLogRead parse_run_log(std::shared_ptr<const SourceFile> src);

}  // namespace vrpc::report
