// The world model: the object instances the robot believes in, seeded with
// the map's priors and updated from observations frame by frame.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "runtime/perception/frame.h"
#include "runtime/perception/observation.h"

namespace vrpc::perception {

/// A known object instance (the executive converts the map's instances to
/// these; perception does not depend on compiler/world).
struct PriorInstance {
  std::string id;                                      ///< unique (`can_b`, `doctor`)
  std::string object_class;                            ///< detector class
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< floor position, metres
  double radius = 1.0;   ///< interaction radius: observations of the class within it are this one
  bool movable = false;  ///< whether it may move (people) or not (a trash can)
  /// Height, metres, of the point checked for visibility (on the object's
  /// body: a can's middle, a person's chest).
  double height = 0.5;
  /// The object's full height, metres, when known (> 0): then the instance is
  /// expected to be seen only when the middle half of it (from 1/4 to 3/4 of
  /// this height) is in view — a detector cannot name a person from the shins,
  /// which is all a low camera sees of someone a step away.
  double extent = 0;
};

/// A kind of world-model change.
enum class ChangeKind {
  kNew,      ///< a new instance (an object of no known instance)
  kMoved,    ///< a movable instance observed elsewhere (including after it was missing)
  kMissing,  ///< a known instance not seen where it should be visible, K frames running
  kRefound,  ///< a missing instance observed again near its position
};

/// `new`, `moved`, `missing`, `refound`.
const char* to_string(ChangeKind kind);

/// One change of the world model, for the executive to act on and log.
struct WorldChange {
  ChangeKind kind = ChangeKind::kNew;                  ///< what happened
  std::string id;                                      ///< instance id
  std::string object_class;                            ///< its class
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< its (new) position
  int track_id = 0;                                    ///< the track involved (0 for kMissing)
  double time = 0;                                     ///< frame time
};

/// An instance as the world model currently believes it.
struct Instance {
  PriorInstance info;      ///< id, class, position (current belief), radius, movable, height
  bool from_prior = true;  ///< seeded from the map, or created by a kNew change
  bool missing = false;    ///< found missing (and not found since)
  int unseen_frames = 0;   ///< consecutive frames where it should have been seen and was not
  double last_seen = -1;   ///< time of the latest observation bound to it (-1: never)
  int track_id = 0;        ///< the track bound to it (0: none yet)
  Eigen::Vector2d reported = Eigen::Vector2d::Zero();  ///< position of the last change report
  /// A fixed instance perception found: the weight of its position estimate,
  /// a running mean of its sightings weighted by 1/range² (see `update`).
  double estimate_weight = 0;
};

/// Parameters of the world model.
struct WorldModelConfig {
  int missing_after = 5;         ///< K: consecutive frames before kMissing
  double max_check_range = 5.0;  ///< metres: farther instances are not expected to be seen
  double image_margin = 4;       ///< pixels: the projection must be this far inside the image
  double occlusion_margin =
      0.3;                      ///< metres: a depth this much nearer than the instance occludes it
  int confirm_hits = 3;         ///< a track needs this many hits before it makes an instance
  double move_threshold = 0.5;  ///< metres of displacement before a kMoved report
  /// Seconds: an instance whose bound track was seen more recently than this is
  /// not given to another track.
  double binding_timeout = 2.0;
  double new_radius = 1.0;     ///< interaction radius given to new instances, metres
  double person_extent = 1.7;  ///< PriorInstance::extent given to new instances of people, metres
  /// A confirmed track of a movable class far from every instance of its class
  /// takes over a movable instance of the class that no other track holds
  /// (kMoved) rather than making a new one: a person seen elsewhere is the
  /// known person, not a second one, unless both are seen at once.
  bool relocate_movables = true;
};

/// Instances and their updates. An observation's track, once bound to an
/// instance, stays bound. An unbound track binds to the nearest instance of
/// its class within that instance's radius (and not held by another recent
/// track); failing that, once confirmed (confirm_hits), to the nearest missing
/// movable instance of its class (kMoved), then (relocate_movables) to the
/// nearest movable instance of its class not held by another recent track
/// (kMoved), or else it becomes a new instance
/// `class#n` (kNew, n = the class's instance count + 1, skipping used ids;
/// movable when the observation is a person's, its checked height the
/// observation's z).
/// A bound movable instance follows its track and reports kMoved when it is
/// move_threshold from its last report; a missing one observed again reports
/// kRefound (or kMoved when far). An instance not observed although it should
/// be visible (in the image, within max_check_range, its checked point not
/// occluded by a depth nearer by occlusion_margin) and with no observation of
/// its class within its radius, for missing_after consecutive frames, reports
/// kMissing. Per frame the changes come in observation order, then kMissing in
/// instance order. Deterministic.
class WorldModel {
 public:
  /// A world model seeded with the map's instances. Throws
  /// std::invalid_argument on a duplicate or empty id.
  explicit WorldModel(std::vector<PriorInstance> priors = {}, const WorldModelConfig& config = {});

  /// Updates from one frame's observations (each with its track id) and
  /// returns the changes.
  std::vector<WorldChange> update(const Frame& frame, const std::vector<Observation>& observations);

  /// All instances, priors first (in the given order), then new ones in order of creation.
  const std::vector<Instance>& instances() const { return instances_; }

  /// The instance with this id, or nullptr.
  const Instance* find(const std::string& id) const;

  /// The instance a track is bound to, or nullptr.
  const Instance* instance_of_track(int track_id) const;

  /// Whether the instance's checked point should be visible in `frame`
  /// (in the image, within range, not occluded).
  bool expected_visible(const Frame& frame, const PriorInstance& instance) const;

 private:
  int bind(const Observation& o, double time);
  std::string fresh_id(const std::string& object_class) const;
  WorldModelConfig config_;
  std::vector<Instance> instances_;
  std::map<int, int> track_to_instance_;  ///< track id -> index into instances_
};

}  // namespace vrpc::perception
