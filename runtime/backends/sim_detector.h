// The simulated object detector: the stand-in for YOLO. From what the camera
// really sees (CameraRender::views, occlusion already respected) it makes
// perception::DetectionBox-es with the scenario's errors: a box only for an
// object visible enough, misses, jittered edges, and false positives on
// background.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "runtime/backends/scenario.h"
#include "runtime/backends/sim_camera.h"
#include "runtime/perception/frame.h"

namespace vrpc::backends {

/// Detector boxes from true views.
class SimDetector {
 public:
  /// `classes[i]` is the class of object index i (Scenario::instances order);
  /// `false_positive_classes` are drawn from for false positives.
  SimDetector(const DetectorModel& model, std::vector<std::string> classes,
              std::vector<std::string> false_positive_classes);

  /// The boxes a perfect detector gives: one per view with at least
  /// min_box_pixels visible pixels and visible_fraction() >=
  /// min_visible_fraction, exactly the visible pixels' bounding box, score 1.
  std::vector<perception::DetectionBox> true_boxes(const CameraRender& r) const;

  /// The noisy boxes: each true box is missed with probability miss_rate,
  /// otherwise its edges move by round(N(0, box_jitter²)) pixels (clamped to
  /// the image, at least one pixel wide and tall) and its score is
  /// 0.55 + 0.4 · visible fraction (clamped to [0, 1]); then with probability
  /// false_positive_rate one box of a random class is added where the image
  /// shows no object (score in [0.3, 0.7)). Draws from `rng` in a fixed
  /// order, so a seed fixes the output.
  std::vector<perception::DetectionBox> detect(const CameraRender& r, std::mt19937_64& rng) const;

  /// The model.
  const DetectorModel& model() const { return model_; }

 private:
  DetectorModel model_;
  std::vector<std::string> classes_;
  std::vector<std::string> fp_classes_;
};

}  // namespace vrpc::backends
