// The executive: runs a mission bundle on a backend. It tracks the NBA
// (a transition fires only when the observed label satisfies its guard: the
// gate), rebinds subgoal targets (greedy: a closer valid instance; gate: the
// planned instance is not there, go to the next best place; exploration when
// nothing valid is known), re-chooses the NBA path over NBA × known places
// after a rebinding when another order is now cheaper, navigates on the
// map's free space around the people it sees, picks the gait, and logs
// every event (docs/EVENTLOG.md).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/backends/backend.h"
#include "runtime/executive/event_log.h"
#include "runtime/executive/knowledge.h"
#include "runtime/executive/mission_model.h"
#include "runtime/executive/nav_grid.h"
#include "runtime/executive/plan_step.h"

namespace vrpc::executive {

/// How a run ended.
enum class OutcomeKind {
  kCompleted,   ///< prefix done and the requested cycles of the suffix (or an accepting sink)
  kInfeasible,  ///< the task cannot be done in this world (why: `Outcome::reason`)
  kTimeout,     ///< the time limit passed first
  kStuck,       ///< the robot could not reach its target
  kViolated,    ///< an observed label left no run of the NBA (the task is violated)
  kFallen,      ///< a legged backend fell
};

/// "completed", "infeasible", "timeout", "stuck", "violated", "fallen".
std::string to_string(OutcomeKind k);

/// The end of a run.
struct Outcome {
  OutcomeKind kind = OutcomeKind::kTimeout;  ///< how it ended
  std::string reason;                        ///< one sentence for people
  double time = 0;                           ///< seconds
  double path_length = 0;                    ///< metres driven
  int accepting_visits = 0;                  ///< entries into accepting states
  int cycles = 0;                            ///< suffix cycles completed
  int transitions = 0;                       ///< NBA transitions fired
  int rebinds = 0;                           ///< greedy + gate + explore decisions
  State final_state = 0;                     ///< NBA state at the end
  long frames = 0;                           ///< camera frames processed
  double perception_ms = 0;                  ///< mean perception time per frame, milliseconds
  int shield_interventions = 0;              ///< motion commands the shield refused
  /// kViolated only: the letter changed because the world changed (a person
  /// walked into the robot's disc, an object appeared beside it), not
  /// because the robot moved.
  bool caused_by_world = false;
};

/// Run options.
struct RunOptions {
  int cycles = 1;              ///< suffix cycles to complete (0: until the time limit)
  double time_limit = 600;     ///< seconds of simulated (or real) time
  double dt = 0.05;            ///< control step, seconds
  double max_speed = 0.8;      ///< m/s the executive asks for
  double max_yaw_rate = 1.2;   ///< rad/s
  double look_time = 3.0;      ///< seconds to look for an absent object at its place
  double greedy_margin = 0.3;  ///< metres a new instance must be closer by
  double pose_period = 0.5;    ///< seconds between pose events
  bool reroute = true;         ///< re-choose the NBA path after rebindings
  bool greedy = true;          ///< the greedy rule (off: follow the plan's instances)
  bool shield = true;          ///< refuse motion that could read a letter no run can take
  double search_coverage = 0.95;  ///< fraction of a region's observable floor a search must see
};

/// Runs one mission on one backend.
class Executive {
 public:
  /// `mission` and `backend` must outlive the executive.
  Executive(const MissionModel& mission, backends::Backend& backend, EventLog& log,
            RunOptions options = {});
  ~Executive();

  /// Runs until the outcome.
  Outcome run();

  /// The knowledge at the end of the run (tests).
  const Knowledge& knowledge() const { return knowledge_; }

 private:
  struct Impl;
  const MissionModel& mission_;
  backends::Backend& backend_;
  EventLog& log_;
  RunOptions opt_;
  Knowledge knowledge_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vrpc::executive
