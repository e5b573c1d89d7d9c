// Detector evaluation: mean average precision at one IoU threshold, PASCAL
// VOC style (the 2010+ all-point interpolated AP). Pure C++.
//
// Per class, the detections of all images are taken in decreasing score
// order; each is matched to the ground truth of its class in its image with
// the highest IoU. It is a true positive when that IoU exceeds the threshold
// and that ground truth is not matched yet, else a false positive (a second
// box on an already matched object is a false positive even when another
// ground truth overlaps it less — VOC's rule). AP is the area under the
// precision/recall curve with precision made monotone (the maximum precision
// at any recall ≥ r). Classes without ground truth are reported but are not
// part of the mean.
#pragma once

#include <string>
#include <vector>

#include "runtime/perception/frame.h"

namespace vrpc::perception {

/// One image: the detector's boxes and the true boxes (DetectionBox with its
/// score ignored), both in the image's pixel coordinates.
struct EvalImage {
  std::vector<DetectionBox> detections;    ///< detector output (object_class, score, box)
  std::vector<DetectionBox> ground_truth;  ///< true objects (score ignored)
};

/// The result for one class.
struct ClassEval {
  std::string object_class;  ///< class name
  int ground_truths = 0;     ///< true objects of this class over all images
  int detections = 0;        ///< detections of this class over all images
  int true_positives = 0;    ///< detections matched to a new ground truth
  int false_positives = 0;   ///< the other detections (detections - true_positives)
  double ap = 0;             ///< average precision; 0 when there is no ground truth
  /// true_positives / detections at all detections (1 when there are none).
  double precision() const;
  /// true_positives / ground_truths at all detections (0 when there is no ground truth).
  double recall() const;
  /// False when the class has no ground truth (then it is not in the mean).
  bool in_mean() const { return ground_truths > 0; }
};

/// The result over all classes.
struct EvalResult {
  double iou_threshold = 0.5;      ///< the threshold used
  std::vector<ClassEval> classes;  ///< in the order of the class names given
  double mean_ap = 0;              ///< mean AP over the classes with ground truth (0 if none)
  int classes_in_mean = 0;         ///< how many classes the mean is over
};

/// Intersection over union of two pixel boxes [x0, x1) × [y0, y1); 0 when
/// both are empty.
double box_iou(const DetectionBox& a, const DetectionBox& b);

/// VOC all-point interpolated AP of a precision/recall curve given point by
/// point in order of decreasing score (recall non-decreasing, both in [0, 1],
/// same length): Σ (r_i − r_{i−1}) · max_{j ≥ i} p_j, with r_0 = 0.
double voc_average_precision(const std::vector<double>& recall,
                             const std::vector<double>& precision);

/// Evaluates `images` for the classes `class_names` at IoU threshold
/// `iou_threshold` (a match needs IoU > threshold). Ties in score keep the
/// order of the images and of the boxes in them. Throws std::invalid_argument
/// for a box whose class is not in `class_names` (naming it and the classes)
/// or a threshold outside [0, 1).
EvalResult evaluate_detections(const std::vector<EvalImage>& images,
                               const std::vector<std::string>& class_names,
                               double iou_threshold = 0.5);

}  // namespace vrpc::perception
