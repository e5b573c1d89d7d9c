// The perception pipeline: detector boxes + depth -> object observations with
// stable track ids, and world-model changes.
#pragma once

#include <string>
#include <vector>

#include "runtime/perception/box_lifting.h"
#include "runtime/perception/cylinder_occupancy.h"
#include "runtime/perception/dbscan.h"
#include "runtime/perception/frame.h"
#include "runtime/perception/observation.h"
#include "runtime/perception/tracker.h"
#include "runtime/perception/world_model.h"

namespace vrpc::perception {

/// Every parameter of the pipeline, with its default.
struct PerceptionConfig {
  LiftingConfig lifting;  ///< box -> points
  DbscanConfig dbscan;    ///< clustering of a box's points
  /// DBSCAN's eps grows to at least this many sampled-pixel spacings at the
  /// box's median depth (stride × depth / fx), so sparse far or strided boxes
  /// still form clusters.
  double eps_pixel_spacings = 2.5;
  CylinderConfig cylinder;  ///< person positions
  TrackerConfig tracker;    ///< track ids and drift
  WorldModelConfig world;   ///< instances and changes
  /// Classes whose position is given by the cylinder rule.
  std::vector<std::string> person_classes = {"person", "human", "nurse", "doctor", "patient"};
  double min_score = 0.3;  ///< boxes with a lower detector score are ignored
  int min_points = 10;     ///< boxes whose largest cluster has fewer points are ignored
  /// Observations of the same class closer than this (metres) in one frame are
  /// one object seen in two boxes; the one with more points is kept.
  double merge_distance = 0.3;
};

/// Wall-clock time of each stage of one process() call, microseconds.
struct StageTimings {
  double lift_us = 0;      ///< box lifting
  double cluster_us = 0;   ///< DBSCAN
  double hull_us = 0;      ///< centroids and convex hulls
  double cylinder_us = 0;  ///< cylinder occupancy
  double track_us = 0;     ///< tracking and drift
  double world_us = 0;     ///< world-model update
  double total_us = 0;     ///< the whole call
};

/// The output of one frame.
struct PerceptionResult {
  std::vector<Observation> observations;  ///< in box order (merged duplicates dropped)
  std::vector<WorldChange> changes;       ///< world-model changes of this frame
  StageTimings timings;                   ///< per-stage cost
};

/// The pipeline of the paper: per box, the lifted points (floor dropped),
/// DBSCAN, the largest cluster as the object (centroid, hull), a person's
/// position by the cylinder rule (viewpoint: the camera), other classes at
/// the centroid; then tracking with drift classification, and the world model.
/// Holds the tracker and world-model state between frames; frames must come
/// in non-decreasing time.
class Perception {
 public:
  /// A pipeline with these parameters and the map's instances. Throws
  /// std::invalid_argument for a parameter out of its declared range
  /// (perception_params.h) or a duplicate instance id.
  explicit Perception(const PerceptionConfig& config = {}, std::vector<PriorInstance> priors = {});

  /// Processes one frame. Throws std::invalid_argument when the depth image
  /// does not have width × height values or the intrinsics are not positive.
  PerceptionResult process(const Frame& frame);

  /// Whether `object_class` is one of the configured person classes.
  bool is_person(const std::string& object_class) const;

  /// The world model (instances as currently believed).
  const WorldModel& world() const { return world_; }

  /// The tracker (live tracks).
  const Tracker& tracker() const { return tracker_; }

  /// The parameters.
  const PerceptionConfig& config() const { return config_; }

 private:
  PerceptionConfig config_;
  Tracker tracker_;
  WorldModel world_;
};

}  // namespace vrpc::perception
