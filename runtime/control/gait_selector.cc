#include "runtime/control/gait_selector.h"

#include <algorithm>
#include <cstdio>

namespace vrpc::control {
namespace {

std::string metres(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f m", d);
  return buf;
}

}  // namespace

GaitSelector::GaitSelector(const GaitSelectorParams& params, GaitKind initial)
    : params_(params), current_(initial) {}

GaitDecision GaitSelector::update(const SceneObservation& obs, double now) {
  const bool walking = current_ == GaitKind::kWalk;
  // Distances widen by the margin while the rule that put us in walk still holds.
  const double stairs_d = params_.stairs_distance + (walking ? params_.margin : 0);
  const double radius = params_.person_radius;
  GaitKind want = GaitKind::kTrot;
  std::string why = "flat ground, no resting person nearby";
  bool urgent = false;
  int moving = 0, resting = 0;
  double nearest_resting = 1e300;
  for (const PersonObservation& p : obs.people) {
    if (p.moving && p.distance <= radius) ++moving;
    const double r = radius + (walking ? params_.margin : 0);
    if (!p.moving && p.still_for >= params_.resting_time && p.distance <= r) {
      ++resting;
      nearest_resting = std::min(nearest_resting, p.distance);
    }
  }
  if (obs.stairs_ahead && *obs.stairs_ahead <= stairs_d) {
    want = GaitKind::kWalk;
    urgent = true;
    why =
        "stairs" + (obs.stairs_name.empty() ? std::string() : " '" + obs.stairs_name + "'") +
        (*obs.stairs_ahead <= 0 ? " under the robot" : " " + metres(*obs.stairs_ahead) + " ahead");
  } else if (resting > 0) {
    want = GaitKind::kWalk;
    why = "resting person at " + metres(nearest_resting) + " (stay quiet)";
  } else if (moving >= params_.moving_for_trot) {
    want = GaitKind::kTrot;
    why = std::to_string(moving) + " moving people within " + metres(radius);
  }

  GaitDecision d;
  if (want == current_) {
    pending_.reset();
    if (reason_ != why && want == GaitKind::kWalk) reason_ = why;
    d.gait = current_;
    d.reason = reason_;
    return d;
  }
  if (!urgent) {
    if (!pending_ || *pending_ != want) {
      pending_ = want;
      pending_since_ = now;
    }
    const double hold = current_ == GaitKind::kWalk && want == GaitKind::kTrot
                            ? std::max(params_.hold_time, params_.leave_walk_time)
                            : params_.hold_time;
    if (now - pending_since_ < hold) {
      d.gait = current_;
      d.reason = reason_;
      return d;
    }
  }
  pending_.reset();
  current_ = want;
  reason_ = why;
  d.gait = current_;
  d.reason = reason_;
  d.changed = true;
  return d;
}

}  // namespace vrpc::control
