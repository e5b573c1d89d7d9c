#include "runtime/perception/detection_eval.h"

#include <algorithm>
#include <stdexcept>

namespace vrpc::perception {

namespace {

int class_index(const std::vector<std::string>& names, const std::string& cls, const char* what) {
  const auto it = std::find(names.begin(), names.end(), cls);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument(std::string(what) + " of class '" + cls +
                              "', which is not one of the classes (" + list + ")");
}

}  // namespace

double ClassEval::precision() const {
  return detections == 0 ? 1.0 : static_cast<double>(true_positives) / detections;
}

double ClassEval::recall() const {
  return ground_truths == 0 ? 0.0 : static_cast<double>(true_positives) / ground_truths;
}

double box_iou(const DetectionBox& a, const DetectionBox& b) {
  const double iw = std::max(0, std::min(a.x1, b.x1) - std::max(a.x0, b.x0));
  const double ih = std::max(0, std::min(a.y1, b.y1) - std::max(a.y0, b.y0));
  const double inter = iw * ih;
  const auto area = [](const DetectionBox& r) {
    return static_cast<double>(std::max(0, r.x1 - r.x0)) * std::max(0, r.y1 - r.y0);
  };
  const double uni = area(a) + area(b) - inter;
  return uni > 0 ? inter / uni : 0.0;
}

double voc_average_precision(const std::vector<double>& recall,
                             const std::vector<double>& precision) {
  if (recall.size() != precision.size())
    throw std::invalid_argument("voc_average_precision: recall and precision differ in length");
  // Monotone precision envelope from the right, then the area over recall steps.
  std::vector<double> envelope(precision);
  for (std::size_t i = envelope.size(); i-- > 1;)
    envelope[i - 1] = std::max(envelope[i - 1], envelope[i]);
  double ap = 0, prev_recall = 0;
  for (std::size_t i = 0; i < recall.size(); ++i) {
    ap += (recall[i] - prev_recall) * envelope[i];
    prev_recall = recall[i];
  }
  return ap;
}

EvalResult evaluate_detections(const std::vector<EvalImage>& images,
                               const std::vector<std::string>& class_names, double iou_threshold) {
  if (!(iou_threshold >= 0 && iou_threshold < 1))
    throw std::invalid_argument("IoU threshold " + std::to_string(iou_threshold) +
                                " is not in [0, 1)");
  EvalResult result;
  result.iou_threshold = iou_threshold;
  const std::size_t nc = class_names.size();
  result.classes.resize(nc);
  for (std::size_t c = 0; c < nc; ++c) result.classes[c].object_class = class_names[c];

  struct Candidate {
    double score;
    std::size_t image;
    std::size_t box;
  };
  std::vector<std::vector<Candidate>> per_class(nc);
  for (std::size_t i = 0; i < images.size(); ++i) {
    for (const DetectionBox& g : images[i].ground_truth)
      ++result.classes[class_index(class_names, g.object_class, "a ground truth box")]
            .ground_truths;
    for (std::size_t k = 0; k < images[i].detections.size(); ++k) {
      const DetectionBox& d = images[i].detections[k];
      per_class[class_index(class_names, d.object_class, "a detection")].push_back({d.score, i, k});
    }
  }

  double ap_sum = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    ClassEval& ce = result.classes[c];
    std::vector<Candidate>& cands = per_class[c];
    std::stable_sort(cands.begin(), cands.end(),
                     [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    ce.detections = static_cast<int>(cands.size());
    // matched[image][gt index]
    std::vector<std::vector<bool>> matched(images.size());
    for (std::size_t i = 0; i < images.size(); ++i)
      matched[i].assign(images[i].ground_truth.size(), false);
    std::vector<double> recall, precision;
    int tp = 0, fp = 0;
    for (const Candidate& cand : cands) {
      const EvalImage& img = images[cand.image];
      const DetectionBox& d = img.detections[cand.box];
      double best = -1;
      std::size_t best_g = 0;
      for (std::size_t g = 0; g < img.ground_truth.size(); ++g) {
        if (img.ground_truth[g].object_class != class_names[c]) continue;
        const double iou = box_iou(d, img.ground_truth[g]);
        if (iou > best) {
          best = iou;
          best_g = g;
        }
      }
      if (best > iou_threshold && !matched[cand.image][best_g]) {
        matched[cand.image][best_g] = true;
        ++tp;
      } else {
        ++fp;
      }
      if (ce.ground_truths > 0) {
        recall.push_back(static_cast<double>(tp) / ce.ground_truths);
        precision.push_back(static_cast<double>(tp) / (tp + fp));
      }
    }
    ce.true_positives = tp;
    ce.false_positives = fp;
    if (ce.in_mean()) {
      ce.ap = voc_average_precision(recall, precision);
      ap_sum += ce.ap;
      ++result.classes_in_mean;
    }
  }
  result.mean_ap = result.classes_in_mean > 0 ? ap_sum / result.classes_in_mean : 0.0;
  return result;
}

}  // namespace vrpc::perception
