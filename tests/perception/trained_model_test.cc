// The committed detector (runtime/perception/models/vrpc-yolo.*, trained by
// scripts/train-detector.sh) on committed rendered images it was not trained
// on (tests/perception/data/rendered: `vrpc dataset --images 30 --val 0
// --seed 2027` over the three maps, the first images that together hold every
// class; labels from the segmentation render). It must load, find the
// objects of every class with the right class, and not invent many.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/perception/darknet_labels.h"
#include "runtime/perception/detection_eval.h"
#include "runtime/perception/image_file.h"
#include "runtime/perception/yolo_detector.h"

namespace vrpc::perception {
namespace {

namespace fs = std::filesystem;

TEST(TrainedModel, FindsTheObjectsOfRenderedImages) {
  const std::string models = std::string(VRPC_SOURCE_DIR) + "/runtime/perception/models";
  YoloDetectorConfig cfg;
  cfg.confidence_threshold = 0.3;  // what the mujoco backend uses
  YoloDetector det(models, cfg);
  ASSERT_EQ(det.class_names().size(), 8u);
  const fs::path dir = fs::path(VRPC_SOURCE_DIR) / "tests/perception/data/rendered";
  std::vector<fs::path> images;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") images.push_back(e.path());
  std::sort(images.begin(), images.end());
  ASSERT_GE(images.size(), 7u);

  std::vector<EvalImage> eval;
  int ground_truths = 0, found = 0, detections = 0;
  for (const fs::path& p : images) {
    const RgbImage img = read_rgb_image(p.string());
    ASSERT_EQ(img.width, 320);
    EvalImage e;
    for (const DarknetLabel& l : read_darknet_labels(label_path_for(p.string())))
      e.ground_truth.push_back(to_pixel_box(l, det.class_names(), img.width, img.height));
    e.detections = det.detect(img.rgb, img.width, img.height);
    for (const DetectionBox& g : e.ground_truth) {
      ++ground_truths;
      for (const DetectionBox& d : e.detections)
        if (d.object_class == g.object_class && box_iou(d, g) > 0.5) {
          ++found;
          break;
        }
    }
    detections += static_cast<int>(e.detections.size());
    eval.push_back(std::move(e));
  }
  ASSERT_GT(ground_truths, 10);
  // Most objects found with their class; few boxes beyond the objects.
  EXPECT_GE(found, 0.75 * ground_truths) << found << " of " << ground_truths;
  EXPECT_LE(detections, ground_truths + 4);
  const EvalResult r = evaluate_detections(eval, det.class_names(), 0.5);
  EXPECT_EQ(r.classes_in_mean, 8);
  EXPECT_GE(r.mean_ap, 0.6);
}

}  // namespace
}  // namespace vrpc::perception
