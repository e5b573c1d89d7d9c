// Tracking: stable ids for the objects seen across frames, by class-gated
// nearest-neighbour association.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "runtime/perception/drift.h"

namespace vrpc::perception {

/// Parameters of the tracker.
struct TrackerConfig {
  double gate = 0.7;        ///< metres: a measurement farther than this from a track's prediction
                            ///< does not continue it
  double max_unseen = 2.0;  ///< seconds: a track unseen for longer is dropped
  DriftConfig drift;        ///< drift classification of each track
};

/// One object position measured in a frame.
struct TrackMeasurement {
  std::string object_class;                            ///< detector class
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world frame, metres
};

/// A tracked object.
struct Track {
  int id = 0;                                          ///< stable, from 1, never reused
  std::string object_class;                            ///< class of its measurements
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< latest measured position
  double first_seen = 0;                               ///< time of the first measurement
  double last_seen = 0;                                ///< time of the latest measurement
  int hits = 0;                                        ///< measurements so far
  DriftClassifier drift;                               ///< speed over the drift window
  /// Where the track is expected at `time`: the smoothed position, advanced
  /// by the velocity when the track is moving.
  Eigen::Vector3d predicted(double time) const;
};

/// Class-gated nearest-neighbour tracker. Per update, all (track, measurement)
/// pairs of the same class whose floor distance from the track's prediction is
/// within the gate are taken in increasing distance (ties: lower track id,
/// then lower measurement index), each track and measurement at most once; a
/// measurement left over starts a new track. Deterministic.
class Tracker {
 public:
  /// A tracker with the given parameters.
  explicit Tracker(const TrackerConfig& config = {}) : config_(config) {}

  /// Associates the measurements of the frame at `time` and returns the track
  /// id of each, in order; then drops the tracks unseen for over max_unseen.
  std::vector<int> update(double time, const std::vector<TrackMeasurement>& measurements);

  /// The live tracks, in increasing id.
  const std::vector<Track>& tracks() const { return tracks_; }

  /// The live track with this id, or nullptr.
  const Track* find(int id) const;

 private:
  TrackerConfig config_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

}  // namespace vrpc::perception
