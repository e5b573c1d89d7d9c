// bench_detector: the darknet YOLO detector (runtime/perception/yolo_detector.h)
// on a darknet image list: per-class VOC AP, mAP at one IoU, and the latency
// per frame. Target (issue #7): mAP@0.5 ≥ 0.8.
//
//   build/bin/bench_detector --model DIR --data LIST.txt [--iou 0.5] [--conf 0.25]
//                            [--nms 0.45] [--threads 1] [--all-classes] [--letterbox]
//
// DIR holds vrpc-yolo.{cfg,weights,names} (or one file of each extension);
// LIST has one image path a line (PNG or PPM; relative paths from the list's
// directory), each with its darknet label file beside it (same name, .txt).
// Exit: 0 when the run completed (target met or not), 2 on an error.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_timing.h"
#include "runtime/perception/darknet_labels.h"
#include "runtime/perception/detection_eval.h"
#include "runtime/perception/image_file.h"
#include "runtime/perception/yolo_detector.h"

using namespace vrpc::perception;
namespace bench = vrpc::bench;

namespace {

using bench::Clock;
using bench::cpu_ms;
using bench::ms_since;
using bench::quantile;

/// Parses a number option; throws naming the option and the value.
double number(const char* option, const char* value, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(value, &end);
  if (end == value || *end != '\0' || !(v >= lo && v <= hi))
    throw std::invalid_argument(std::string(option) + " " + value + ": expected a number in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

int usage() {
  std::fprintf(
      stderr,
      "usage: bench_detector --model DIR --data LIST.txt [--iou 0.5] [--conf 0.25] [--nms 0.45]\n"
      "                      [--threads 1] [--all-classes] [--letterbox]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model, data;
  double iou = 0.5;
  YoloDetectorConfig config;
  try {
    for (int i = 1; i < argc; ++i) {
      const auto value = [&]() -> const char* {
        if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
        return argv[++i];
      };
      if (!std::strcmp(argv[i], "--model")) {
        model = value();
      } else if (!std::strcmp(argv[i], "--data")) {
        data = value();
      } else if (!std::strcmp(argv[i], "--iou")) {
        iou = number("--iou", value(), 0, 0.99);
      } else if (!std::strcmp(argv[i], "--conf")) {
        config.confidence_threshold = number("--conf", value(), 0, 1);
      } else if (!std::strcmp(argv[i], "--nms")) {
        config.nms_iou_threshold = number("--nms", value(), 0.01, 1);
      } else if (!std::strcmp(argv[i], "--threads")) {
        config.threads = static_cast<int>(number("--threads", value(), 1, 64));
      } else if (!std::strcmp(argv[i], "--all-classes")) {
        config.all_classes = true;
      } else if (!std::strcmp(argv[i], "--letterbox")) {
        config.letterbox = true;
      } else {
        std::fprintf(stderr, "bench_detector: unknown option '%s'\n", argv[i]);
        return usage();
      }
    }
    if (model.empty() || data.empty()) return usage();

    const YoloModelFiles files = yolo_model_files(model);
    YoloDetector detector(files, config);
    const std::vector<std::string>& names = detector.class_names();
    const std::vector<std::string> images = read_image_list(data);

    std::vector<EvalImage> eval(images.size());
    std::vector<double> wall, cpu, pre, fwd, dec;
    std::map<std::string, int> sizes;  // "WxH" -> frames
    for (std::size_t i = 0; i < images.size(); ++i) {
      const RgbImage img = read_rgb_image(images[i]);
      for (const DarknetLabel& l :
           read_darknet_labels(label_path_for(images[i]), static_cast<int>(names.size())))
        eval[i].ground_truth.push_back(to_pixel_box(l, names, img.width, img.height));
      if (i == 0) (void)detector.detect(img.rgb, img.width, img.height);  // warm-up, not timed
      const double c0 = cpu_ms();
      const auto t0 = Clock::now();
      eval[i].detections = detector.detect(img.rgb, img.width, img.height);
      wall.push_back(ms_since(t0));
      cpu.push_back(cpu_ms() - c0);
      const YoloTimings& t = detector.last_timings();
      pre.push_back(t.preprocess_ms);
      fwd.push_back(t.forward_ms);
      dec.push_back(t.decode_ms);
      ++sizes[std::to_string(img.width) + "x" + std::to_string(img.height)];
    }
    const EvalResult r = evaluate_detections(eval, names, iou);

    std::printf("bench_detector: model %s (%dx%d input, %zu classes), data %s (%zu images)\n",
                files.cfg.c_str(), detector.input_width(), detector.input_height(), names.size(),
                data.c_str(), images.size());
    std::printf("IoU > %.2f, confidence > %.3f, NMS IoU %.2f, %s, %s, %d thread%s\n", iou,
                config.confidence_threshold, config.nms_iou_threshold,
                config.all_classes ? "all classes per box" : "best class per box",
                config.letterbox ? "letterbox" : "plain resize", config.threads,
                config.threads == 1 ? "" : "s");
    std::printf("%-10s %6s %6s %6s %6s %9s %7s %7s\n", "class", "gt", "det", "tp", "fp",
                "precision", "recall", "AP");
    for (const ClassEval& c : r.classes) {
      if (c.in_mean())
        std::printf("%-10s %6d %6d %6d %6d %9.3f %7.3f %7.3f\n", c.object_class.c_str(),
                    c.ground_truths, c.detections, c.true_positives, c.false_positives,
                    c.precision(), c.recall(), c.ap);
      else
        std::printf("%-10s %6d %6d %6d %6d %9s %7s %7s  (no ground truth: not in the mean)\n",
                    c.object_class.c_str(), c.ground_truths, c.detections, c.true_positives,
                    c.false_positives, "-", "-", "-");
    }
    char iou_label[16];
    std::snprintf(iou_label, sizeof iou_label, "%g", iou);
    std::printf("mAP@%s = %.4f over %d classes with ground truth\n", iou_label, r.mean_ap,
                r.classes_in_mean);

    std::string size_list;
    for (const auto& [s, n] : sizes) size_list += (size_list.empty() ? "" : ", ") + s;
    std::printf(
        "latency per frame (%s input, %zu frames): median %.2f ms, p90 %.2f ms, max %.2f ms\n",
        size_list.c_str(), wall.size(), quantile(wall, 0.5), quantile(wall, 0.9),
        quantile(wall, 1.0));
    std::printf(
        "  stages (median ms): preprocess %.2f, forward %.2f, decode+NMS %.2f; thread CPU median "
        "%.2f ms\n",
        quantile(pre, 0.5), quantile(fwd, 0.5), quantile(dec, 0.5), quantile(cpu, 0.5));
    if (sizes.size() != 1 || sizes.begin()->first != "320x240")
      std::printf("  note: the latency target is stated for 320x240 frames; these are %s\n",
                  size_list.c_str());
    std::printf("target: mAP@%s >= 0.8: %s\n", iou_label, r.mean_ap >= 0.8 ? "met" : "NOT met");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_detector: %s\n", e.what());
    return 2;
  }
}
