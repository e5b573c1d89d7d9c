#include "runtime/perception/detection_eval.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vrpc::perception {
namespace {

DetectionBox box(const std::string& cls, int x0, int y0, int x1, int y1, double score = 1.0) {
  DetectionBox b;
  b.object_class = cls;
  b.score = score;
  b.x0 = x0;
  b.y0 = y0;
  b.x1 = x1;
  b.y1 = y1;
  return b;
}

const std::vector<std::string> kClasses = {"person", "can"};

const ClassEval& of(const EvalResult& r, const std::string& cls) {
  for (const ClassEval& c : r.classes)
    if (c.object_class == cls) return c;
  throw std::runtime_error("no class " + cls);
}

TEST(BoxIou, OverlapDisjointAndEmpty) {
  EXPECT_DOUBLE_EQ(box_iou(box("a", 0, 0, 10, 10), box("a", 0, 0, 10, 10)), 1.0);
  // 5×10 overlap of two 10×10 boxes: 50 / 150.
  EXPECT_DOUBLE_EQ(box_iou(box("a", 0, 0, 10, 10), box("a", 5, 0, 15, 10)), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(box_iou(box("a", 0, 0, 10, 10), box("a", 10, 0, 20, 10)),
                   0.0);  // touching edges
  EXPECT_DOUBLE_EQ(box_iou(box("a", 3, 3, 3, 3), box("a", 3, 3, 3, 3)), 0.0);
}

TEST(VocAp, AllPointInterpolation) {
  // Precision is made monotone from the right: 1, .667, .667, .5.
  const double ap = voc_average_precision({1. / 3, 1. / 3, 2. / 3, 2. / 3}, {1, 0.5, 2. / 3, 0.5});
  EXPECT_NEAR(ap, 1. / 3 + (1. / 3) * (2. / 3), 1e-12);
  EXPECT_DOUBLE_EQ(voc_average_precision({}, {}), 0.0);
  EXPECT_THROW(voc_average_precision({0.5}, {}), std::invalid_argument);
}

TEST(DetectionEval, PerfectDetectionsGiveOne) {
  std::vector<EvalImage> images(2);
  images[0].ground_truth = {box("person", 10, 10, 50, 100), box("can", 100, 100, 110, 120)};
  images[0].detections = {box("person", 11, 10, 50, 101, 0.9), box("can", 100, 100, 110, 120, 0.8)};
  images[1].ground_truth = {box("person", 200, 10, 240, 100)};
  images[1].detections = {box("person", 200, 10, 240, 100, 0.7)};
  const EvalResult r = evaluate_detections(images, kClasses);
  EXPECT_DOUBLE_EQ(r.mean_ap, 1.0);
  EXPECT_EQ(r.classes_in_mean, 2);
  EXPECT_EQ(of(r, "person").ground_truths, 2);
  EXPECT_EQ(of(r, "person").true_positives, 2);
  EXPECT_EQ(of(r, "person").false_positives, 0);
  EXPECT_DOUBLE_EQ(of(r, "person").precision(), 1.0);
  EXPECT_DOUBLE_EQ(of(r, "person").recall(), 1.0);
}

TEST(DetectionEval, OneMissHalvesTheAp) {
  std::vector<EvalImage> images(1);
  images[0].ground_truth = {box("person", 10, 10, 50, 100), box("person", 200, 10, 240, 100)};
  images[0].detections = {box("person", 10, 10, 50, 100, 0.9)};
  const EvalResult r = evaluate_detections(images, {"person"});
  EXPECT_DOUBLE_EQ(of(r, "person").ap, 0.5);
  EXPECT_DOUBLE_EQ(of(r, "person").recall(), 0.5);
  EXPECT_DOUBLE_EQ(of(r, "person").precision(), 1.0);
  EXPECT_DOUBLE_EQ(r.mean_ap, 0.5);
}

TEST(DetectionEval, DuplicateIsAFalsePositive) {
  std::vector<EvalImage> images(1);
  images[0].ground_truth = {box("person", 10, 10, 50, 100)};
  images[0].detections = {box("person", 12, 10, 50, 100, 0.8), box("person", 10, 10, 50, 100, 0.9)};
  const EvalResult r = evaluate_detections(images, {"person"});
  const ClassEval& p = of(r, "person");
  EXPECT_EQ(p.detections, 2);
  EXPECT_EQ(p.true_positives, 1);
  EXPECT_EQ(p.false_positives, 1);
  // The higher-scored one matched first: recall 1 at precision 1.
  EXPECT_DOUBLE_EQ(p.ap, 1.0);
  EXPECT_DOUBLE_EQ(p.precision(), 0.5);
}

TEST(DetectionEval, DuplicateDoesNotFallBackToAWorseOverlappingTruth) {
  // VOC: a detection goes to its best-IoU truth; if that one is taken, it is
  // a false positive even though another truth overlaps it above threshold.
  std::vector<EvalImage> images(1);
  images[0].ground_truth = {box("person", 0, 0, 100, 100), box("person", 10, 0, 110, 100)};
  images[0].detections = {box("person", 0, 0, 100, 100, 0.9), box("person", 1, 0, 101, 100, 0.8)};
  const EvalResult r = evaluate_detections(images, {"person"});
  EXPECT_EQ(of(r, "person").true_positives, 1);
  EXPECT_EQ(of(r, "person").false_positives, 1);
}

TEST(DetectionEval, WrongClassCountsForNeither) {
  std::vector<EvalImage> images(1);
  images[0].ground_truth = {box("person", 10, 10, 50, 100)};
  images[0].detections = {box("can", 10, 10, 50, 100, 0.9)};
  const EvalResult r = evaluate_detections(images, kClasses);
  EXPECT_DOUBLE_EQ(of(r, "person").ap, 0.0);
  EXPECT_EQ(of(r, "person").detections, 0);
  EXPECT_EQ(of(r, "can").ground_truths, 0);
  EXPECT_EQ(of(r, "can").false_positives, 1);
  EXPECT_FALSE(of(r, "can").in_mean());  // reported, not averaged
  EXPECT_EQ(r.classes_in_mean, 1);
  EXPECT_DOUBLE_EQ(r.mean_ap, 0.0);
}

TEST(DetectionEval, TwoClassesWithApComputedByHand) {
  // person: 3 truths in two images; detections by score TP, FP, TP, FP.
  //   recall    1/3, 1/3, 2/3, 2/3;  precision 1, 1/2, 2/3, 1/2
  //   AP = 1/3 · 1 + 1/3 · 2/3 = 5/9.
  // can: 2 truths; detections FP (0.95), TP (0.5).
  //   recall 0, 1/2; precision 0, 1/2 → AP = 1/2 · 1/2 = 1/4.
  std::vector<EvalImage> images(2);
  images[0].ground_truth = {box("person", 0, 0, 40, 100), box("person", 100, 0, 140, 100),
                            box("can", 200, 200, 210, 220)};
  images[0].detections = {box("person", 0, 0, 40, 100, 0.9), box("person", 300, 0, 340, 100, 0.8),
                          box("can", 250, 200, 260, 220, 0.95),
                          box("can", 200, 200, 210, 220, 0.5)};
  images[1].ground_truth = {box("person", 50, 50, 90, 150), box("can", 10, 10, 20, 30)};
  images[1].detections = {box("person", 50, 52, 90, 150, 0.7), box("person", 0, 0, 20, 20, 0.6)};
  const EvalResult r = evaluate_detections(images, kClasses);
  EXPECT_NEAR(of(r, "person").ap, 5.0 / 9.0, 1e-12);
  EXPECT_NEAR(of(r, "can").ap, 0.25, 1e-12);
  EXPECT_NEAR(r.mean_ap, (5.0 / 9.0 + 0.25) / 2, 1e-12);
  EXPECT_EQ(of(r, "person").true_positives, 2);
  EXPECT_EQ(of(r, "person").false_positives, 2);
  EXPECT_EQ(of(r, "can").ground_truths, 2);
  EXPECT_DOUBLE_EQ(of(r, "can").recall(), 0.5);
}

TEST(DetectionEval, NoDetectionsGiveZero) {
  std::vector<EvalImage> images(1);
  images[0].ground_truth = {box("person", 0, 0, 40, 100), box("can", 200, 200, 210, 220)};
  const EvalResult r = evaluate_detections(images, kClasses);
  EXPECT_DOUBLE_EQ(r.mean_ap, 0.0);
  EXPECT_EQ(r.classes_in_mean, 2);
  EXPECT_DOUBLE_EQ(of(r, "person").precision(), 1.0);  // nothing claimed
  EXPECT_DOUBLE_EQ(of(r, "person").recall(), 0.0);
}

TEST(DetectionEval, IouMustExceedTheThreshold) {
  // Truth 0..30 × 0..10, detection 0..20 × 0..10: IoU = 200 / 300 = 2/3,
  // a match above 0.6 but not at exactly 2/3.
  std::vector<EvalImage> images(1);
  images[0].ground_truth = {box("person", 0, 0, 30, 10)};
  images[0].detections = {box("person", 0, 0, 20, 10, 0.9)};
  EXPECT_EQ(of(evaluate_detections(images, {"person"}, 0.6), "person").true_positives, 1);
  EXPECT_EQ(of(evaluate_detections(images, {"person"}, 2.0 / 3.0), "person").true_positives, 0);
}

TEST(DetectionEval, RejectsUnknownClassesAndBadThresholds) {
  std::vector<EvalImage> images(1);
  images[0].detections = {box("cat", 0, 0, 10, 10, 0.9)};
  try {
    evaluate_detections(images, kClasses);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'cat'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("person, can"), std::string::npos) << e.what();
  }
  EXPECT_THROW(evaluate_detections({}, kClasses, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace vrpc::perception
