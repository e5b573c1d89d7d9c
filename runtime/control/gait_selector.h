// Gait selection from scene understanding (the paper's rule): stairs ahead → walk; a resting
// person nearby → walk, to stay quiet; several moving people → trot; flat and clear → trot. Plain
// data in, a gait and the reason out, with hysteresis so the gait does not chatter.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/control/gait.h"

namespace vrpc::control {

/// A person the perception tracks.
struct PersonObservation {
  double distance = 0;   ///< from the robot, m
  bool moving = false;   ///< drift above the threshold now
  double still_for = 0;  ///< seconds its drift has stayed below the threshold
};

/// What the robot knows about its surroundings now.
struct SceneObservation {
  std::optional<double> stairs_ahead;     ///< distance to a stairs area ahead (0 = on it), m
  std::string stairs_name;                ///< its name, for the reason
  std::vector<PersonObservation> people;  ///< people seen or remembered
};

/// Thresholds of the rule.
struct GaitSelectorParams {
  double stairs_distance = 1.5;  ///< walk when stairs are at most this far ahead, m
  double person_radius = 3.0;    ///< people within this distance count, m
  double resting_time = 3.0;     ///< a still person counts as resting after this long, s
  int moving_for_trot = 2;       ///< this many moving people nearby → trot
  double margin = 0.5;           ///< hysteresis on the distances once a rule holds, m
  double hold_time = 1.0;        ///< a non-stairs change must persist this long, s
  /// Leaving walk for trot must persist this long, s: a resting person who drops out of view
  /// for a moment must not cause walk → trot → walk within two seconds (each switch is a risk,
  /// more so while turning beside someone).
  double leave_walk_time = 3.0;
};

/// One decision.
struct GaitDecision {
  GaitKind gait = GaitKind::kTrot;  ///< the gait to use
  std::string reason;               ///< why (for the log)
  bool changed = false;             ///< differs from the previous decision
};

/// The selector. Stairs switch to walk at once (safety); other changes wait for hold_time.
class GaitSelector {
 public:
  explicit GaitSelector(const GaitSelectorParams& params = {}, GaitKind initial = GaitKind::kTrot);
  /// The decision for observation `obs` at time `now` (seconds, non-decreasing).
  GaitDecision update(const SceneObservation& obs, double now);
  /// The current gait.
  GaitKind current() const { return current_; }
  /// The reason of the current gait.
  const std::string& reason() const { return reason_; }

 private:
  GaitSelectorParams params_;
  GaitKind current_;
  std::string reason_ = "initial gait";
  std::optional<GaitKind> pending_;
  double pending_since_ = 0;
};

}  // namespace vrpc::control
