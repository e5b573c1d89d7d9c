// Drift classification (from the paper): a track whose position drifts faster
// than a speed threshold is a moving object; slower drift is robot jitter and
// sensor noise, and the position is smoothed.
#pragma once

#include <Eigen/Core>
#include <deque>

namespace vrpc::perception {

/// Parameters of drift classification.
struct DriftConfig {
  double window = 1.0;            ///< seconds of history used for the speed estimate
  double speed_threshold = 0.25;  ///< m/s: faster is moving, slower is jitter
  double min_span = 0.3;          ///< seconds: a shorter history is never called moving
  int min_samples = 3;            ///< fewer samples are never called moving
};

/// The drift estimate of one track.
struct DriftState {
  bool moving = false;  ///< speed > speed_threshold (with enough history)
  double speed = 0;     ///< |velocity|, m/s
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< floor-plane velocity, m/s
  /// Smoothed position: when moving, the least-squares line's value at the
  /// latest sample time; otherwise the window's mean (jitter averaged out).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int samples = 0;  ///< samples in the window
};

/// Speed of a position over a sliding time window by a least-squares line fit
/// of x(t) and y(t) (robust to per-sample noise, unlike a two-point difference).
class DriftClassifier {
 public:
  /// A classifier with the given parameters.
  explicit DriftClassifier(const DriftConfig& config = {}) : config_(config) {}

  /// Adds an observation; samples older than `window` before `time` are
  /// dropped. Times must not decrease (an earlier time clears the history).
  void add(double time, const Eigen::Vector3d& position);

  /// The current estimate (all zero without samples).
  DriftState state() const { return state_; }

  /// Time of the latest sample (0 without samples).
  double last_time() const { return samples_.empty() ? 0.0 : samples_.back().time; }

 private:
  struct Sample {
    double time;
    Eigen::Vector3d position;
  };
  void recompute();
  DriftConfig config_;
  std::deque<Sample> samples_;
  DriftState state_;
};

}  // namespace vrpc::perception
