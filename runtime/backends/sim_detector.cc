#include "runtime/backends/sim_detector.h"

#include <algorithm>
#include <cmath>

namespace vrpc::backends {

SimDetector::SimDetector(const DetectorModel& model, std::vector<std::string> classes,
                         std::vector<std::string> false_positive_classes)
    : model_(model), classes_(std::move(classes)), fp_classes_(std::move(false_positive_classes)) {}

std::vector<perception::DetectionBox> SimDetector::true_boxes(const CameraRender& r) const {
  std::vector<perception::DetectionBox> out;
  for (const TrueView& v : r.views) {
    if (v.visible_pixels < model_.min_box_pixels) continue;
    if (v.visible_fraction() < model_.min_visible_fraction) continue;
    perception::DetectionBox b;
    b.object_class = v.object >= 0 && v.object < static_cast<int>(classes_.size())
                         ? classes_[v.object]
                         : std::string("object");
    b.score = 1.0;
    b.x0 = v.x0, b.y0 = v.y0, b.x1 = v.x1, b.y1 = v.y1;
    out.push_back(std::move(b));
  }
  return out;
}

std::vector<perception::DetectionBox> SimDetector::detect(const CameraRender& r,
                                                          std::mt19937_64& rng) const {
  const int w = r.frame.intrinsics.width, h = r.frame.intrinsics.height;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, model_.box_jitter > 0 ? model_.box_jitter : 1.0);
  std::vector<perception::DetectionBox> out;
  std::vector<perception::DetectionBox> truth = true_boxes(r);
  std::size_t k = 0;
  for (const TrueView& v : r.views) {
    if (v.visible_pixels < model_.min_box_pixels) continue;
    if (v.visible_fraction() < model_.min_visible_fraction) continue;
    perception::DetectionBox b = truth[k++];
    if (unit(rng) < model_.miss_rate) continue;
    if (model_.box_jitter > 0) {
      b.x0 = static_cast<int>(std::lround(b.x0 + jitter(rng)));
      b.y0 = static_cast<int>(std::lround(b.y0 + jitter(rng)));
      b.x1 = static_cast<int>(std::lround(b.x1 + jitter(rng)));
      b.y1 = static_cast<int>(std::lround(b.y1 + jitter(rng)));
    }
    b.x0 = std::clamp(b.x0, 0, w - 1);
    b.y0 = std::clamp(b.y0, 0, h - 1);
    b.x1 = std::clamp(b.x1, b.x0 + 1, w);
    b.y1 = std::clamp(b.y1, b.y0 + 1, h);
    b.score = std::clamp(0.55 + 0.4 * v.visible_fraction(), 0.0, 1.0);
    out.push_back(std::move(b));
  }
  if (!fp_classes_.empty() && model_.false_positive_rate > 0 &&
      unit(rng) < model_.false_positive_rate) {
    std::uniform_int_distribution<std::size_t> pick(0, fp_classes_.size() - 1);
    std::string cls = fp_classes_[pick(rng)];
    // A box of plausible size somewhere on background: a few tries.
    for (int attempt = 0; attempt < 8; ++attempt) {
      int bw = std::max(4, static_cast<int>(w * (0.04 + 0.2 * unit(rng))));
      int bh = std::max(4, static_cast<int>(h * (0.05 + 0.35 * unit(rng))));
      bw = std::min(bw, w), bh = std::min(bh, h);
      int x0 = static_cast<int>(unit(rng) * (w - bw + 1));
      int y0 = static_cast<int>(unit(rng) * (h - bh + 1));
      x0 = std::min(x0, w - bw), y0 = std::min(y0, h - bh);
      bool background = true;
      for (int y = y0; y < y0 + bh && background; ++y)
        for (int x = x0; x < x0 + bw; ++x)
          if (r.object_at[static_cast<std::size_t>(y) * w + x] >= 0) {
            background = false;
            break;
          }
      if (!background) continue;
      perception::DetectionBox b;
      b.object_class = cls;
      b.score = 0.3 + 0.4 * unit(rng);
      b.x0 = x0, b.y0 = y0, b.x1 = x0 + bw, b.y1 = y0 + bh;
      out.push_back(std::move(b));
      break;
    }
  }
  return out;
}

}  // namespace vrpc::backends
