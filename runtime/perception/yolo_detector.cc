#include "runtime/perception/yolo_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "runtime/perception/darknet_cfg.h"
#include "runtime/perception/darknet_labels.h"

namespace vrpc::perception {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

void validate(const YoloDetectorConfig& c) {
  if (!(c.confidence_threshold >= 0 && c.confidence_threshold <= 1))
    throw std::invalid_argument("YOLO confidence threshold " +
                                std::to_string(c.confidence_threshold) + " is not in [0, 1]");
  if (!(c.nms_iou_threshold > 0 && c.nms_iou_threshold <= 1))
    throw std::invalid_argument("YOLO NMS IoU threshold " + std::to_string(c.nms_iou_threshold) +
                                " is not in (0, 1]");
  if (c.threads < 1)
    throw std::invalid_argument("YOLO threads " + std::to_string(c.threads) + " is not ≥ 1");
}

std::string read_binary(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the " + std::string(what));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Darknet's letterbox_image: the resized size and offset of the image in the canvas.
struct Letterbox {
  int new_w, new_h, dx, dy;
};

Letterbox letterbox_of(const YoloGeometry& g) {
  Letterbox l{g.net_width, g.net_height, 0, 0};
  if (!g.letterbox) return l;
  if (static_cast<double>(g.net_width) / g.image_width <
      static_cast<double>(g.net_height) / g.image_height) {
    l.new_w = g.net_width;
    l.new_h = g.image_height * g.net_width / g.image_width;
  } else {
    l.new_h = g.net_height;
    l.new_w = g.image_width * g.net_height / g.image_height;
  }
  l.new_w = std::max(1, l.new_w);
  l.new_h = std::max(1, l.new_h);
  l.dx = (g.net_width - l.new_w) / 2;
  l.dy = (g.net_height - l.new_h) / 2;
  return l;
}

}  // namespace

YoloModelFiles yolo_model_files(const std::string& dir, const std::string& stem) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw std::runtime_error(dir + ": not a model directory");
  YoloModelFiles f{(d / (stem + ".cfg")).string(), (d / (stem + ".weights")).string(),
                   (d / (stem + ".names")).string()};
  if (!fs::exists(f.cfg)) {
    std::vector<std::string> cfgs, weights, names;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".cfg") cfgs.push_back(e.path().string());
      if (ext == ".weights") weights.push_back(e.path().string());
      if (ext == ".names") names.push_back(e.path().string());
    }
    if (cfgs.size() == 1 && weights.size() == 1 && names.size() == 1)
      return {cfgs[0], weights[0], names[0]};
  }
  for (const std::string* p : {&f.cfg, &f.weights, &f.names})
    if (!fs::exists(*p))
      throw std::runtime_error(*p + ": missing model file (a model directory holds " + stem +
                               ".cfg, " + stem + ".weights and " + stem + ".names)");
  return f;
}

std::vector<DetectionBox> decode_yolo_outputs(const std::vector<std::vector<float>>& outputs,
                                              const std::vector<std::string>& class_names,
                                              const YoloGeometry& geometry,
                                              const YoloDetectorConfig& config) {
  const YoloGeometry& g = geometry;
  if (g.image_width <= 0 || g.image_height <= 0 || g.net_width <= 0 || g.net_height <= 0)
    throw std::invalid_argument("decode_yolo_outputs: image and network sizes must be positive");
  const int nc = static_cast<int>(class_names.size());
  const std::size_t cols = 5 + class_names.size();
  const Letterbox lb = letterbox_of(g);
  // Network fraction -> image pixel.
  const double sx = static_cast<double>(g.image_width) / lb.new_w;
  const double sy = static_cast<double>(g.image_height) / lb.new_h;
  const float thr = static_cast<float>(config.confidence_threshold);

  struct Candidate {
    cv::Rect2d box;
    float score;
  };
  std::vector<std::vector<Candidate>> per_class(nc);
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const std::vector<float>& out = outputs[o];
    if (out.size() % cols != 0)
      throw std::invalid_argument("decode_yolo_outputs: output " + std::to_string(o) + " has " +
                                  std::to_string(out.size()) + " values, not a multiple of 5 + " +
                                  std::to_string(nc) + " classes");
    for (std::size_t r = 0; r < out.size() / cols; ++r) {
      const float* row = out.data() + r * cols;
      const auto add = [&](int c) {
        const double cx = (row[0] * g.net_width - lb.dx) * sx;
        const double cy = (row[1] * g.net_height - lb.dy) * sy;
        const double w = row[2] * g.net_width * sx;
        const double h = row[3] * g.net_height * sy;
        per_class[c].push_back({cv::Rect2d(cx - w / 2, cy - h / 2, w, h), row[5 + c]});
      };
      if (config.all_classes) {
        for (int c = 0; c < nc; ++c)
          if (row[5 + c] > thr) add(c);
      } else if (nc > 0) {
        const int best = static_cast<int>(std::max_element(row + 5, row + 5 + nc) - (row + 5));
        if (row[5 + best] > thr) add(best);
      }
    }
  }

  struct Kept {
    DetectionBox box;
    int cls;
    std::size_t order;
  };
  std::vector<Kept> kept;
  for (int c = 0; c < nc; ++c) {
    const std::vector<Candidate>& cands = per_class[c];
    if (cands.empty()) continue;
    std::vector<cv::Rect2d> rects;
    std::vector<float> scores;
    for (const Candidate& k : cands) {
      rects.push_back(k.box);
      scores.push_back(k.score);
    }
    std::vector<int> indices;
    cv::dnn::NMSBoxes(rects, scores, thr, static_cast<float>(config.nms_iou_threshold), indices);
    for (int i : indices) {
      const cv::Rect2d& r = rects[i];
      DetectionBox b;
      b.object_class = class_names[c];
      b.score = scores[i];
      b.x0 = std::clamp(static_cast<int>(std::lround(r.x)), 0, g.image_width);
      b.y0 = std::clamp(static_cast<int>(std::lround(r.y)), 0, g.image_height);
      b.x1 = std::clamp(static_cast<int>(std::lround(r.x + r.width)), 0, g.image_width);
      b.y1 = std::clamp(static_cast<int>(std::lround(r.y + r.height)), 0, g.image_height);
      if (b.x1 > b.x0 && b.y1 > b.y0) kept.push_back({b, c, static_cast<std::size_t>(i)});
    }
  }
  std::sort(kept.begin(), kept.end(), [](const Kept& a, const Kept& b) {
    if (a.box.score != b.box.score) return a.box.score > b.box.score;
    if (a.cls != b.cls) return a.cls < b.cls;
    return a.order < b.order;
  });
  std::vector<DetectionBox> result;
  result.reserve(kept.size());
  for (Kept& k : kept) result.push_back(std::move(k.box));
  return result;
}

struct YoloDetector::Impl {
  cv::dnn::Net net;
  std::vector<std::string> out_names;
  std::vector<std::string> classes;
  int width = 0, height = 0;
  YoloDetectorConfig config;
  YoloTimings timings;
  cv::Mat resized, canvas, blob;
};

YoloDetector::YoloDetector(const std::string& model_dir, const YoloDetectorConfig& config)
    : YoloDetector(yolo_model_files(model_dir), config) {}

YoloDetector::YoloDetector(const YoloModelFiles& files, const YoloDetectorConfig& config)
    : impl_(std::make_unique<Impl>()) {
  validate(config);
  impl_->config = config;
  const DarknetCfg cfg = read_darknet_cfg(files.cfg);
  if (cfg.yolo_layers.empty())
    throw std::runtime_error(files.cfg + ": the cfg has no [yolo] layer");
  const int classes = cfg.yolo_layers[0].classes;
  for (const DarknetYolo& y : cfg.yolo_layers)
    if (y.classes != classes)
      throw std::runtime_error(files.cfg + ": the [yolo] layers disagree on classes= (" +
                               std::to_string(classes) + " and " + std::to_string(y.classes) + ")");
  if (cfg.channels != 3)
    throw std::runtime_error(files.cfg + ": [net] channels=" + std::to_string(cfg.channels) +
                             ", the detector feeds RGB (3)");
  impl_->classes = read_class_names(files.names);
  if (static_cast<int>(impl_->classes.size()) != classes)
    throw std::runtime_error(files.names + ": " + std::to_string(impl_->classes.size()) +
                             " class names, but the cfg " + files.cfg +
                             " has classes=" + std::to_string(classes));

  const std::string weights = read_binary(files.weights, "darknet weights file");
  if (weights.size() < 16)
    throw std::runtime_error(files.weights + ": too short for a darknet weights file (" +
                             std::to_string(weights.size()) + " bytes)");
  std::int32_t version[2];
  std::memcpy(version, weights.data(), sizeof version);
  const std::size_t header = darknet_weights_header_bytes(version[0], version[1]);
  if (version[0] > 1000 || version[1] > 1000)
    throw std::runtime_error(files.weights + ": not a darknet weights file (version " +
                             std::to_string(version[0]) + "." + std::to_string(version[1]) + ")");
  if (cfg.channels_known) {
    const std::size_t need = header + 4 * cfg.weight_count();
    if (weights.size() != need)
      throw std::runtime_error(
          files.weights + ": " + std::to_string(weights.size()) + " bytes, but the cfg " +
          files.cfg + " needs " + std::to_string(need) + " (" + std::to_string(cfg.weight_count()) +
          " weights and a header); the weights were not trained with this cfg");
  }

  // OpenCV's Region layer zeroes scores at or below the cfg's thresh (0.2 by
  // default); set it below any confidence threshold so that ours decides.
  const std::string text = cfg.text_with_yolo_threshold(0.0f);
  try {
    impl_->net =
        cv::dnn::readNetFromDarknet(text.data(), text.size(), weights.data(), weights.size());
  } catch (const cv::Exception& e) {
    throw std::runtime_error(files.cfg + ", " + files.weights +
                             ": OpenCV cannot load the network: " + e.what());
  }
  if (impl_->net.empty()) throw std::runtime_error(files.cfg + ": OpenCV loaded an empty network");
  impl_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  for (const cv::String& n : impl_->net.getUnconnectedOutLayersNames())
    impl_->out_names.push_back(n);
  if (impl_->out_names.size() != cfg.yolo_layers.size())
    throw std::runtime_error(files.cfg + ": the network has " +
                             std::to_string(impl_->out_names.size()) + " outputs but " +
                             std::to_string(cfg.yolo_layers.size()) + " [yolo] layers");
  impl_->width = cfg.width;
  impl_->height = cfg.height;
  cv::setNumThreads(config.threads);
}

YoloDetector::~YoloDetector() = default;
YoloDetector::YoloDetector(YoloDetector&&) noexcept = default;
YoloDetector& YoloDetector::operator=(YoloDetector&&) noexcept = default;

std::vector<DetectionBox> YoloDetector::detect(const std::vector<std::uint8_t>& rgb, int width,
                                               int height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("YoloDetector::detect: image size " + std::to_string(width) +
                                " x " + std::to_string(height) + " is not positive");
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw std::invalid_argument("YoloDetector::detect: " + std::to_string(rgb.size()) +
                                " RGB bytes for a " + std::to_string(width) + " x " +
                                std::to_string(height) + " image (needs " +
                                std::to_string(static_cast<std::size_t>(width) * height * 3) + ")");
  Impl& m = *impl_;
  const auto t0 = Clock::now();
  const cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  const YoloGeometry geometry{width, height, m.width, m.height, m.config.letterbox};
  const cv::Mat* input = &image;
  if (m.config.letterbox) {
    const Letterbox lb = letterbox_of(geometry);
    cv::resize(image, m.resized, cv::Size(lb.new_w, lb.new_h), 0, 0, cv::INTER_LINEAR);
    m.canvas.create(m.height, m.width, CV_8UC3);
    m.canvas.setTo(cv::Scalar(128, 128, 128));  // darknet fills with 0.5
    m.resized.copyTo(m.canvas(cv::Rect(lb.dx, lb.dy, lb.new_w, lb.new_h)));
    input = &m.canvas;
  } else if (width != m.width || height != m.height) {
    cv::resize(image, m.resized, cv::Size(m.width, m.height), 0, 0, cv::INTER_LINEAR);
    input = &m.resized;
  }
  // RGB in, RGB to the network (darknet trains on RGB): no swap.
  cv::dnn::blobFromImage(*input, m.blob, 1.0 / 255.0, cv::Size(), cv::Scalar(), /*swapRB=*/false,
                         /*crop=*/false, CV_32F);
  const auto t1 = Clock::now();
  m.net.setInput(m.blob);
  std::vector<cv::Mat> outs;
  m.net.forward(outs, m.out_names);
  const auto t2 = Clock::now();
  std::vector<std::vector<float>> rows(outs.size());
  for (std::size_t i = 0; i < outs.size(); ++i) {
    const cv::Mat o = outs[i].isContinuous() ? outs[i] : outs[i].clone();
    if (o.dims != 2 || o.cols != static_cast<int>(5 + m.classes.size()))
      throw std::runtime_error("YOLO output " + m.out_names[i] + " has " + std::to_string(o.cols) +
                               " columns, expected 5 + " + std::to_string(m.classes.size()) +
                               " classes");
    const float* p = o.ptr<float>();
    rows[i].assign(p, p + o.total());
  }
  std::vector<DetectionBox> boxes = decode_yolo_outputs(rows, m.classes, geometry, m.config);
  const auto t3 = Clock::now();
  m.timings = {ms_between(t0, t1), ms_between(t1, t2), ms_between(t2, t3), ms_between(t0, t3)};
  return boxes;
}

std::vector<DetectionBox> YoloDetector::detect(const Frame& frame) {
  return detect(frame.rgb, frame.intrinsics.width, frame.intrinsics.height);
}

const std::vector<std::string>& YoloDetector::class_names() const {
  return impl_->classes;
}
int YoloDetector::input_width() const {
  return impl_->width;
}
int YoloDetector::input_height() const {
  return impl_->height;
}
const YoloDetectorConfig& YoloDetector::config() const {
  return impl_->config;
}
const YoloTimings& YoloDetector::last_timings() const {
  return impl_->timings;
}

void YoloDetector::set_config(const YoloDetectorConfig& config) {
  validate(config);
  impl_->config = config;
  cv::setNumThreads(config.threads);
}

}  // namespace vrpc::perception
