// The gait clock: which legs are in stance now and over an MPC horizon, and gait switches that
// take effect only when the gait cycle wraps (a phase boundary).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "runtime/control/gait.h"

namespace vrpc::control {

/// One row of a contact table: true for a leg in stance (legs LF, LH, RH, RF).
using Contacts = std::array<bool, 4>;

/// A periodic gait clock. The cycle phase φ runs over [0, 1) in `period` seconds; leg i is in
/// stance while its own phase (φ − offset_i) mod 1 is below the duty factor ρ, in swing after.
/// A requested gait replaces the current one when φ wraps from 1 to 0, so every leg's phase
/// restarts from its new offset at a well-defined instant.
class GaitSchedule {
 public:
  /// Starts `kind` with the paper's parameters at phase 0.
  explicit GaitSchedule(GaitKind kind = GaitKind::kTrot);

  /// The gait in use now.
  GaitKind gait() const { return kind_; }
  /// Its parameters.
  const GaitParams& params() const { return params_; }
  /// The gait that will be used after the next wrap (the current one when nothing is pending).
  GaitKind next_gait() const { return pending_.value_or(kind_); }
  /// Asks for `kind` from the next phase boundary on (a request for the current gait cancels
  /// a pending switch).
  void request(GaitKind kind);

  /// Advances the clock by dt seconds (dt ≥ 0). Returns true when a gait switch happened.
  bool advance(double dt);

  /// Cycle phase φ in [0, 1).
  double phase() const { return phase_; }
  /// Seconds since the clock started.
  double time() const { return time_; }
  /// Leg `leg`'s own phase (φ − offset) mod 1, in [0, 1).
  double leg_phase(int leg) const;
  /// Whether leg `leg` is in stance.
  bool in_stance(int leg) const { return leg_phase(leg) < params_.duty; }
  /// The contacts of all four legs now.
  Contacts contacts() const;
  /// Progress through the current stance, in [0, 1) (0 when in swing).
  double stance_progress(int leg) const;
  /// Progress through the current swing, in [0, 1) (0 when in stance).
  double swing_progress(int leg) const;
  /// Seconds of one stance of the current gait: ρ·T.
  double stance_duration() const { return params_.duty * params_.period; }
  /// Seconds of one swing of the current gait: (1 − ρ)·T.
  double swing_duration() const { return (1 - params_.duty) * params_.period; }

  /// The contact table over an MPC horizon: row k is the contacts at time now + k·dt (k = 0 …
  /// steps − 1), with a pending switch applied where the cycle wraps.
  std::vector<Contacts> contact_table(int steps, double dt) const;

 private:
  GaitKind kind_;
  GaitParams params_;
  std::optional<GaitKind> pending_;
  double phase_ = 0;
  double time_ = 0;
};

}  // namespace vrpc::control
