// YoloDetector: the decode + per-class NMS step on hand-made rows, the
// loading errors, and the whole detector on the small test network of
// tests/perception/data/yolo-test (the project's shape: 256×192 input, [yolo]
// grids 8×6 and 16×12, 8 classes) with weights written by the test.
#include "runtime/perception/yolo_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>

#include "runtime/perception/darknet_cfg.h"
#include "tests/perception/scratch_dir.h"

namespace vrpc::perception {
namespace {

namespace fs = std::filesystem;

const std::string kTestModelDir = std::string(VRPC_SOURCE_DIR) + "/tests/perception/data/yolo-test";
const std::vector<std::string> kNames = {"nurse",  "doctor", "patient", "human",
                                         "person", "can",    "water",   "bag"};

// ---------------------------------------------------------------- decode

/// A Region-layer row: box as fractions of the network input, objectness,
/// and the (already multiplied) class scores given as {class, score} pairs.
std::vector<float> row(float cx, float cy, float w, float h,
                       std::vector<std::pair<int, float>> scores) {
  std::vector<float> r = {cx, cy, w, h, 0};
  r.resize(5 + kNames.size(), 0.0f);
  for (const auto& [c, s] : scores) {
    r[5 + c] = s;
    r[4] = std::max(r[4], s);
  }
  return r;
}

std::vector<float> concat(std::initializer_list<std::vector<float>> rows) {
  std::vector<float> out;
  for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

// 320×240 image, 256×192 network, plain resize.
const YoloGeometry kStretch{320, 240, 256, 192, false};

TEST(DecodeYolo, MapsARowToImagePixels) {
  YoloDetectorConfig cfg;
  // Centre (0.5, 0.5), size 0.25 × 0.5 of the input → 80 × 120 image pixels at (160, 120).
  const auto boxes = decode_yolo_outputs({row(0.5f, 0.5f, 0.25f, 0.5f, {{1, 0.7f}, {2, 0.3f}})},
                                         kNames, kStretch, cfg);
  ASSERT_EQ(boxes.size(), 1u);  // best class only
  EXPECT_EQ(boxes[0].object_class, "doctor");
  EXPECT_FLOAT_EQ(static_cast<float>(boxes[0].score), 0.7f);
  EXPECT_EQ(std::tie(boxes[0].x0, boxes[0].y0, boxes[0].x1, boxes[0].y1),
            std::make_tuple(120, 60, 200, 180));
}

TEST(DecodeYolo, AllClassesGivesOneBoxPerClassAboveThreshold) {
  YoloDetectorConfig cfg;
  cfg.all_classes = true;
  const auto boxes = decode_yolo_outputs(
      {row(0.5f, 0.5f, 0.25f, 0.5f, {{1, 0.7f}, {2, 0.3f}, {3, 0.1f}})}, kNames, kStretch, cfg);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[0].object_class, "doctor");
  EXPECT_EQ(boxes[1].object_class, "patient");
}

TEST(DecodeYolo, NmsIsPerClass) {
  YoloDetectorConfig cfg;  // NMS IoU 0.45
  // Rows 1 and 2: one class, IoU 0.6 → the 0.8 one goes. Row 3: another class
  // on the same place → stays. Row 4: first class, far away → stays.
  const std::vector<float> out =
      concat({row(0.5f, 0.5f, 0.25f, 0.5f, {{4, 0.9f}}),
              row(0.5f + 0.25f / 4, 0.5f, 0.25f, 0.5f, {{4, 0.8f}}),
              row(0.5f, 0.5f, 0.25f, 0.5f, {{0, 0.6f}}), row(0.1f, 0.1f, 0.1f, 0.1f, {{4, 0.5f}})});
  const auto boxes = decode_yolo_outputs({out}, kNames, kStretch, cfg);
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_EQ(boxes[0].object_class, "person");
  EXPECT_FLOAT_EQ(static_cast<float>(boxes[0].score), 0.9f);
  EXPECT_EQ(boxes[1].object_class, "nurse");
  EXPECT_EQ(boxes[2].object_class, "person");
  EXPECT_FLOAT_EQ(static_cast<float>(boxes[2].score), 0.5f);
  // A looser NMS threshold keeps the overlapping pair.
  cfg.nms_iou_threshold = 0.7;
  EXPECT_EQ(decode_yolo_outputs({out}, kNames, kStretch, cfg).size(), 4u);
}

TEST(DecodeYolo, NmsAcrossOutputsOfOneClass) {
  YoloDetectorConfig cfg;
  const auto boxes = decode_yolo_outputs(
      {row(0.5f, 0.5f, 0.25f, 0.5f, {{5, 0.6f}}), row(0.5f, 0.5f, 0.24f, 0.5f, {{5, 0.9f}})},
      kNames, kStretch, cfg);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(boxes[0].score), 0.9f);
}

TEST(DecodeYolo, ConfidenceThresholdIsStrict) {
  YoloDetectorConfig cfg;
  cfg.confidence_threshold = 0.5;
  const std::vector<float> out =
      concat({row(0.2f, 0.2f, 0.1f, 0.1f, {{1, 0.5f}}), row(0.7f, 0.7f, 0.1f, 0.1f, {{1, 0.51f}})});
  const auto boxes = decode_yolo_outputs({out}, kNames, kStretch, cfg);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(boxes[0].score), 0.51f);
  cfg.confidence_threshold = 0.6;
  EXPECT_TRUE(decode_yolo_outputs({out}, kNames, kStretch, cfg).empty());
}

TEST(DecodeYolo, BoxesAreClampedAndEmptyOnesDropped) {
  YoloDetectorConfig cfg;
  const std::vector<float> out =
      concat({row(0.0f, 1.0f, 0.5f, 0.5f, {{1, 0.9f}}),     // corner: clamped
              row(-0.5f, 0.5f, 0.2f, 0.2f, {{2, 0.8f}})});  // outside: dropped
  const auto boxes = decode_yolo_outputs({out}, kNames, kStretch, cfg);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(std::tie(boxes[0].x0, boxes[0].y0, boxes[0].x1, boxes[0].y1),
            std::make_tuple(0, 180, 80, 240));
}

TEST(DecodeYolo, LetterboxGeometry) {
  YoloDetectorConfig cfg;
  // 320×320 letterboxed into 256×192: scaled to 192×192, 32 columns of bars on each side.
  const YoloGeometry g{320, 320, 256, 192, true};
  // Network x 128 ± 32 → image (128 ± 32 − 32) · 320/192 = 106.7 .. 213.3; y 96 ± 48 → 80 .. 240.
  const auto boxes =
      decode_yolo_outputs({row(0.5f, 0.5f, 0.25f, 0.5f, {{1, 0.9f}})}, kNames, g, cfg);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(std::tie(boxes[0].x0, boxes[0].y0, boxes[0].x1, boxes[0].y1),
            std::make_tuple(107, 80, 213, 240));
  // Same aspect ratio: letterbox is the plain resize.
  const auto same = decode_yolo_outputs({row(0.5f, 0.5f, 0.25f, 0.5f, {{1, 0.9f}})}, kNames,
                                        YoloGeometry{320, 240, 256, 192, true}, cfg);
  EXPECT_EQ(std::tie(same[0].x0, same[0].y0, same[0].x1, same[0].y1),
            std::make_tuple(120, 60, 200, 180));
}

TEST(DecodeYolo, RejectsRaggedOutputs) {
  EXPECT_THROW(decode_yolo_outputs({std::vector<float>(14, 0.0f)}, kNames, kStretch, {}),
               std::invalid_argument);
  EXPECT_THROW(decode_yolo_outputs({}, kNames, YoloGeometry{0, 240, 256, 192, false}, {}),
               std::invalid_argument);
}

// ---------------------------------------------------------------- loading

fs::path scratch(const std::string& name) { return test_util::scratch_dir("vrpc_yolo_detector", name); }

/// Writes a darknet 0.2 weights file for `cfg`: kernels N(0, sigma²) (He
/// scaled when sigma < 0) from a fixed seed, batch norm as identity (scale 1,
/// mean 0, variance 1), biases from `bias(conv, channel)` (0 if null).
void write_weights(const fs::path& path, const DarknetCfg& cfg, double sigma, unsigned seed,
                   const std::function<float(const DarknetConv&, int)>& bias = nullptr) {
  std::mt19937 rng(seed);
  std::ofstream out(path, std::ios::binary);
  const std::int32_t version[3] = {0, 2, 0};
  const std::uint64_t seen = 0;
  out.write(reinterpret_cast<const char*>(version), sizeof version);
  out.write(reinterpret_cast<const char*>(&seen), sizeof seen);
  const auto put = [&](float v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); };
  for (const DarknetConv& c : cfg.convolutions) {
    for (int i = 0; i < c.filters; ++i) put(bias ? bias(c, i) : 0.0f);
    if (c.batch_normalize) {
      for (int i = 0; i < c.filters; ++i) put(1.0f);
      for (int i = 0; i < c.filters; ++i) put(0.0f);
      for (int i = 0; i < c.filters; ++i) put(1.0f);
    }
    const double s = sigma < 0 ? std::sqrt(2.0 / (c.in_channels * c.size * c.size)) : sigma;
    std::normal_distribution<double> n(0.0, s);
    const std::size_t k = static_cast<std::size_t>(c.filters) * c.in_channels * c.size * c.size;
    for (std::size_t i = 0; i < k; ++i) put(s > 0 ? static_cast<float>(n(rng)) : 0.0f);
  }
}

/// A model directory with the test cfg and names and random weights.
fs::path model_dir(const std::string& name, double sigma = -1, unsigned seed = 1,
                   const std::function<float(const DarknetConv&, int)>& bias = nullptr) {
  const fs::path d = scratch(name);
  fs::copy_file(kTestModelDir + "/vrpc-yolo.cfg", d / "vrpc-yolo.cfg");
  fs::copy_file(kTestModelDir + "/vrpc-yolo.names", d / "vrpc-yolo.names");
  write_weights(d / "vrpc-yolo.weights", read_darknet_cfg((d / "vrpc-yolo.cfg").string()), sigma,
                seed, bias);
  return d;
}

std::string load_error(const YoloModelFiles& files) {
  try {
    YoloDetector det(files);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

YoloModelFiles files_in(const fs::path& d) {
  return {(d / "vrpc-yolo.cfg").string(), (d / "vrpc-yolo.weights").string(),
          (d / "vrpc-yolo.names").string()};
}

TEST(YoloDetectorLoad, MissingFilesAreNamed) {
  const fs::path d = model_dir("missing");
  YoloModelFiles f = files_in(d);
  f.weights = (d / "nope.weights").string();
  const std::string w = load_error(f);
  EXPECT_NE(w.find("nope.weights: cannot open the darknet weights file"), std::string::npos) << w;
  f = files_in(d);
  f.cfg = (d / "nope.cfg").string();
  EXPECT_NE(load_error(f).find("nope.cfg: cannot open"), std::string::npos);
  f = files_in(d);
  f.names = (d / "nope.names").string();
  EXPECT_NE(load_error(f).find("nope.names: cannot open"), std::string::npos);
  // A model directory without the files.
  try {
    yolo_model_files(scratch("empty_dir").string());
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vrpc-yolo.cfg: missing model file"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(yolo_model_files((d / "not_a_dir").string()), std::runtime_error);
}

TEST(YoloDetectorLoad, ModelDirectoryWithOtherFileNames) {
  // No vrpc-yolo.cfg, but one .cfg, one .weights and one .names: those.
  const fs::path d = model_dir("other_names");
  fs::rename(d / "vrpc-yolo.cfg", d / "net.cfg");
  fs::rename(d / "vrpc-yolo.weights", d / "net_final.weights");
  fs::rename(d / "vrpc-yolo.names", d / "obj.names");
  const YoloModelFiles f = yolo_model_files(d.string());
  EXPECT_EQ(f.cfg, (d / "net.cfg").string());
  EXPECT_EQ(f.weights, (d / "net_final.weights").string());
  EXPECT_EQ(f.names, (d / "obj.names").string());
  EXPECT_EQ(YoloDetector(d.string()).class_names().size(), 8u);
}

TEST(YoloDetectorLoad, YoloLayersDisagreeingOnClasses) {
  const fs::path d = scratch("disagree");
  std::ofstream(d / "m.cfg")
      << "[net]\nwidth=64\nheight=64\nchannels=3\n"
         "[convolutional]\nfilters=18\nsize=1\n[yolo]\nmask=0\nanchors=8,8\nclasses=13\n"
         "[route]\nlayers=-2\n"
         "[convolutional]\nfilters=19\nsize=1\n[yolo]\nmask=0\nanchors=8,8\nclasses=14\n";
  std::ofstream(d / "m.names") << "a\n";
  std::ofstream(d / "m.weights") << "";
  const std::string msg =
      load_error({(d / "m.cfg").string(), (d / "m.weights").string(), (d / "m.names").string()});
  EXPECT_NE(msg.find("m.cfg: the [yolo] layers disagree on classes= (13 and 14)"),
            std::string::npos)
      << msg;
}

TEST(YoloDetectorLoad, ClassCountMismatchAndEmptyNameLine) {
  const fs::path d = model_dir("names");
  std::ofstream(d / "vrpc-yolo.names") << "nurse\ndoctor\npatient\nhuman\nperson\ncan\nwater\n";
  const std::string seven = load_error(files_in(d));
  EXPECT_NE(seven.find("vrpc-yolo.names: 7 class names, but the cfg"), std::string::npos) << seven;
  EXPECT_NE(seven.find("has classes=8"), std::string::npos) << seven;
  std::ofstream(d / "vrpc-yolo.names")
      << "nurse\ndoctor\npatient\nhuman\n\nperson\ncan\nwater\nbag\n";
  const std::string gap = load_error(files_in(d));
  EXPECT_NE(gap.find("vrpc-yolo.names:5: empty line"), std::string::npos) << gap;
}

TEST(YoloDetectorLoad, WeightsOfAnotherNetworkAreRejected) {
  const fs::path d = model_dir("short");
  fs::resize_file(d / "vrpc-yolo.weights", fs::file_size(d / "vrpc-yolo.weights") - 4);
  const std::string msg = load_error(files_in(d));
  EXPECT_NE(msg.find("vrpc-yolo.weights: 19448 bytes, but the cfg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs 19452 (4858 weights and a header)"), std::string::npos) << msg;
}

TEST(YoloDetectorLoad, InvalidConfigIsRejected) {
  const fs::path d = model_dir("config");
  YoloDetectorConfig c;
  c.threads = 0;
  EXPECT_THROW(YoloDetector(files_in(d), c), std::invalid_argument);
  c = {};
  c.nms_iou_threshold = 0;
  EXPECT_THROW(YoloDetector(files_in(d), c), std::invalid_argument);
  c = {};
  c.confidence_threshold = 1.5;
  EXPECT_THROW(YoloDetector(files_in(d), c), std::invalid_argument);
}

// ---------------------------------------------------------------- running

std::vector<std::uint8_t> random_rgb(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 255);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  for (auto& v : rgb) v = static_cast<std::uint8_t>(u(rng));
  return rgb;
}

TEST(YoloDetectorRun, RandomWeightsGiveBoxesInsideTheImage) {
  YoloDetectorConfig cfg;
  cfg.confidence_threshold = 0.05;
  YoloDetector det(model_dir("smoke").string(), cfg);
  EXPECT_EQ(det.input_width(), 256);
  EXPECT_EQ(det.input_height(), 192);
  EXPECT_EQ(det.class_names(), kNames);
  const auto boxes = det.detect(random_rgb(320, 240, 3), 320, 240);
  ASSERT_FALSE(boxes.empty());
  const std::set<std::string> names(kNames.begin(), kNames.end());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const DetectionBox& b = boxes[i];
    EXPECT_TRUE(names.count(b.object_class)) << b.object_class;
    EXPECT_GT(b.score, 0.05);
    EXPECT_LE(b.score, 1.0);
    EXPECT_GE(b.x0, 0);
    EXPECT_GE(b.y0, 0);
    EXPECT_LE(b.x1, 320);
    EXPECT_LE(b.y1, 240);
    EXPECT_LT(b.x0, b.x1);
    EXPECT_LT(b.y0, b.y1);
    if (i > 0) {
      EXPECT_GE(boxes[i - 1].score, b.score);
    }
  }
  EXPECT_GT(det.last_timings().forward_ms, 0.0);
  // Deterministic, and the Frame overload is the same call.
  Frame frame;
  frame.rgb = random_rgb(320, 240, 3);
  const auto again = det.detect(frame);
  ASSERT_EQ(again.size(), boxes.size());
  EXPECT_EQ(again[0].x0, boxes[0].x0);
  EXPECT_DOUBLE_EQ(again[0].score, boxes[0].score);
  // Another image size is resized to the network input; boxes stay inside it.
  for (const DetectionBox& b : det.detect(random_rgb(100, 60, 4), 100, 60)) {
    EXPECT_LE(b.x1, 100);
    EXPECT_LE(b.y1, 60);
  }
  EXPECT_THROW(det.detect(random_rgb(320, 240, 3), 320, 239), std::invalid_argument);
}

float logit(double p) {
  return static_cast<float>(std::log(p / (1 - p)));
}

TEST(YoloDetectorRun, KnownOutputsDecodeToKnownBoxes) {
  // Zero kernels: every layer's output is its bias, so the [yolo] inputs are
  // the last convolutions' biases in every cell. The coarse layer (8×6,
  // anchors 3..5 = 40×110, 60×150, 100×180) predicts, with its first anchor
  // only, a 32×32 network-pixel box centred in each cell, class doctor, with
  // objectness 0.88 and class probability 0.95; everything else is off. That
  // is 48 boxes tiling the 320×240 image in 40×40 squares (scale 1.25), none
  // overlapping, each scored 0.88 · 0.95 — which also checks that widths are
  // taken relative to the input width and heights to its height.
  const double obj = 0.88, cls = 0.95;
  const auto bias = [&](const DarknetConv& c, int ch) -> float {
    if (c.filters != 39) return 0.0f;  // hidden layers: 0
    const int anchor = ch / 13, field = ch % 13;
    const bool on = c.index == 11 && anchor == 0;
    switch (field) {
      case 0:
      case 1:
        return 0.0f;  // centre of the cell
      case 2:
        return static_cast<float>(std::log(32.0 / 40.0));
      case 3:
        return static_cast<float>(std::log(32.0 / 110.0));
      case 4:
        return on ? logit(obj) : -12.0f;
      default:
        return on && field - 5 == 1 ? logit(cls) : -12.0f;
    }
  };
  YoloDetector det(model_dir("known", 0.0, 1, bias).string());
  const auto boxes = det.detect(random_rgb(320, 240, 5), 320, 240);
  ASSERT_EQ(boxes.size(), 48u);
  std::set<std::tuple<int, int, int, int>> got;
  for (const DetectionBox& b : boxes) {
    EXPECT_EQ(b.object_class, "doctor");
    EXPECT_NEAR(b.score, obj * cls, 1e-5);
    got.insert({b.x0, b.y0, b.x1, b.y1});
  }
  std::set<std::tuple<int, int, int, int>> want;
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x) want.insert({40 * x, 40 * y, 40 * x + 40, 40 * y + 40});
  EXPECT_EQ(got, want);
  // Above the score: nothing.
  YoloDetectorConfig strict;
  strict.confidence_threshold = 0.9;
  det.set_config(strict);
  EXPECT_TRUE(det.detect(random_rgb(320, 240, 5), 320, 240).empty());
}

}  // namespace
}  // namespace vrpc::perception
