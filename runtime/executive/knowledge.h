// What the executive knows of the world during a run: the map's prior
// instances, what perception added or found missing, when each instance was
// last seen, and which regions have been searched. The observed label L(x)
// is computed from it (the gate: only what has been seen lately counts).
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "runtime/executive/mission_model.h"

namespace vrpc::executive {

/// An instance the executive knows about.
struct KnownInstance {
  std::string id;             ///< map id, or a perception id for new ones (`can#2`)
  std::string object_class;   ///< class
  world::Point position;      ///< last known position
  double radius = 1.0;        ///< interaction radius
  bool prior = false;         ///< from the map
  bool missing = false;       ///< looked for at its position and not found
  double missing_since = -1;  ///< when the gate gave it up (sightings after it clear `missing`)
  bool moving = false;        ///< perception's drift classification, last frame
  /// Where perception last saw it (its surface as seen; NaN until seen):
  /// the local planner keeps clear of this, which for fixed objects may
  /// differ from the map's position.
  world::Point seen_at{std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::quiet_NaN()};
  double last_seen = -std::numeric_limits<double>::infinity();  ///< seconds; -inf: never
  /// Times of the camera frames it was seen in lately (the last few seconds).
  std::vector<double> sightings;
  /// Metres: the radius of its body on the floor as perception saw it (half
  /// the largest horizontal extent of its points); 0 until seen.
  double body = 0;
};

/// The executive's world knowledge.
class Knowledge {
 public:
  /// Starts from the map's prior instances; every region unsearched.
  explicit Knowledge(const MissionModel& mission);

  /// All instances (missing ones included).
  const std::vector<KnownInstance>& instances() const { return instances_; }
  /// The instance with `id`, or null.
  KnownInstance* find(const std::string& id);
  const KnownInstance* find(const std::string& id) const;
  /// Adds an instance perception found (radius: the map's radius of that
  /// class if it has instances, else `default_radius`). Returns it.
  KnownInstance& add(const std::string& id, const std::string& object_class, world::Point at,
                     double default_radius = 0.8);

  /// Whether proposition `prop` (an object one) may be satisfied by `inst`:
  /// same class and its position satisfies the binding.
  bool valid_for(int prop, const KnownInstance& inst) const;
  /// Whether instance `inst` counts as observed at time t: not missing, and
  /// seen in at least `min_sightings` camera frames within the observation
  /// window (one detector box is no evidence: a false positive beside a
  /// believed instance would fire the gate).
  bool observed(const KnownInstance& inst, double t) const {
    const bool person = std::find(person_classes.begin(), person_classes.end(),
                                  inst.object_class) != person_classes.end();
    const double since = t - (person ? observe_window : fixed_observe_window);
    if (inst.missing || inst.last_seen < since) return false;
    int n = 0;
    for (double s : inst.sightings) n += s >= since;
    return n >= min_sightings;
  }
  /// Camera frames an instance must be seen in within the window to count as observed.
  int min_sightings = 2;

  /// The observed label at x at time t: region propositions by position;
  /// an object proposition when an observed valid instance is within its
  /// interaction radius of x.
  Letter observed_label(world::Point x, double t) const;

  /// Region search bookkeeping (exploration).
  bool searched(const std::string& region) const;
  void mark_searched(const std::string& region);
  /// Regions searched thoroughly (a second pass over what the first, at the
  /// usual coverage, left unseen): not searched again.
  bool exhausted(const std::string& region) const;
  void mark_exhausted(const std::string& region);
  /// Makes a searched region unsearched again (for a thorough pass).
  void reopen(const std::string& region);
  /// The regions searched so far, in the order they were.
  const std::vector<std::string>& searched_regions() const { return searched_; }

  /// Seconds a person stays observed after its last sighting.
  double observe_window = 0.6;
  /// Seconds any other object stays observed after its last sighting: the
  /// head camera, 0.3 m up, loses a bottle or a bin under its nose in the
  /// last half metre of the approach, and such objects do not walk away
  /// (perception still reports them missing when their place is in view and
  /// empty, which ends the window at once).
  double fixed_observe_window = 3.0;
  /// The classes `observe_window` is for (by default perception's person classes).
  std::vector<std::string> person_classes;

 private:
  /// The label at x where an object proposition counts the instances
  /// `counts` accepts.
  Letter label_with(world::Point x, const std::function<bool(const KnownInstance&)>& counts) const;

  const MissionModel& mission_;
  std::vector<KnownInstance> instances_;
  std::vector<std::string> searched_;
  std::vector<std::string> exhausted_;
};

}  // namespace vrpc::executive
