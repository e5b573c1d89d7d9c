// A darknet YOLO (v3 / v3-tiny style) detector run by OpenCV's dnn module on
// the CPU: RGB image in, DetectionBoxes in the image's pixel coordinates out.
// OpenCV stays inside yolo_detector.cc; this header is plain C++.
//
//   YoloDetector det(yolo_model_files("runtime/perception/models"));
//   std::vector<DetectionBox> boxes = det.detect(frame.rgb, width, height);
//
// Preprocessing matches darknet's: the RGB image (darknet's load_image gives
// RGB, so no channel swap) is resized to the network input (plain bilinear
// resize by default; darknet's letterbox as an option — the two are the same
// when the image has the network's aspect ratio, e.g. 320×240 → 256×192) and
// scaled by 1/255. Scores are objectness × class probability, as darknet's.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/perception/frame.h"

namespace vrpc::perception {

/// Parameters of a YoloDetector.
struct YoloDetectorConfig {
  /// A box is kept for a class when objectness × class probability exceeds
  /// this (darknet 2018: 0.5 in `detector test`, 0.005 in `detector valid`;
  /// any value works: the cfg's own [yolo] thresh is overridden).
  double confidence_threshold = 0.25;
  /// Per-class non-maximum suppression: of two boxes of one class with IoU
  /// above this, the lower-scored one is dropped (darknet: 0.45).
  double nms_iou_threshold = 0.45;
  /// OpenCV worker threads (cv::setNumThreads, process-wide; ≥ 1).
  int threads = 1;
  /// Darknet's letterbox (aspect kept, grey bars) instead of a plain resize.
  bool letterbox = false;
  /// False: one box per output row, for its best class (what the runtime
  /// wants). True: one box per class above the threshold (darknet's
  /// evaluation; one object can then be boxed as two classes).
  bool all_classes = false;
};

/// The three files of a darknet model.
struct YoloModelFiles {
  std::string cfg;      ///< network description (.cfg)
  std::string weights;  ///< trained weights (.weights)
  std::string names;    ///< class names, one a line (.names)
};

/// The model files in `dir`: `<stem>.cfg`, `<stem>.weights`, `<stem>.names`
/// (`runtime/perception/models/vrpc-yolo.*` by default). When `<stem>.cfg`
/// does not exist and the directory holds exactly one file of each of the
/// three extensions, those are used. Throws std::runtime_error naming the
/// directory and the missing file otherwise.
YoloModelFiles yolo_model_files(const std::string& dir, const std::string& stem = "vrpc-yolo");

/// How network-input coordinates map to the image: the image size, the
/// network input size, and whether the image was letterboxed into it.
struct YoloGeometry {
  int image_width = 0;     ///< pixels of the image given to detect()
  int image_height = 0;    ///< pixels
  int net_width = 0;       ///< network input width ([net] width)
  int net_height = 0;      ///< network input height ([net] height)
  bool letterbox = false;  ///< image placed aspect-kept and centred (darknet's letterbox_image)
};

/// Decodes YOLO outputs and applies per-class NMS; the step after the
/// network, separate so that tests can feed it hand-made rows.
///
/// Each element of `outputs` is one [yolo] layer's output as OpenCV's Region
/// layer writes it, row-major, `5 + class_names.size()` floats a row: centre
/// x, centre y, width, height as fractions of the network input, objectness,
/// then per class objectness × class probability (OpenCV multiplies them
/// already). Boxes whose score exceeds `config.confidence_threshold` are
/// mapped to image pixels, suppressed per class (cv::dnn::NMSBoxes with
/// `config.nms_iou_threshold`, on the unclamped boxes), then rounded to
/// pixel edges and clamped to the image; boxes empty after clamping are
/// dropped. The result is sorted by decreasing score (ties: class, then row
/// order). Throws std::invalid_argument when an output's size is not a
/// multiple of the row length or the geometry is not positive.
std::vector<DetectionBox> decode_yolo_outputs(const std::vector<std::vector<float>>& outputs,
                                              const std::vector<std::string>& class_names,
                                              const YoloGeometry& geometry,
                                              const YoloDetectorConfig& config);

/// Wall time of the stages of the last detect() call, milliseconds.
struct YoloTimings {
  double preprocess_ms = 0;  ///< resize + blob
  double forward_ms = 0;     ///< network forward pass
  double decode_ms = 0;      ///< decode_yolo_outputs
  double total_ms = 0;       ///< the whole call
};

/// A darknet YOLO network loaded into OpenCV dnn (backend OpenCV, target CPU).
/// detect() is not thread-safe (one network state); use one detector per thread.
class YoloDetector {
 public:
  /// Loads `files`. Throws std::runtime_error naming the file and the fault
  /// for: a missing or unreadable file; a malformed cfg (see darknet_cfg.h);
  /// a cfg without [yolo] layers or whose [yolo] layers disagree on the
  /// class count; a names file with an empty line, a repeated name, or a
  /// different number of names than the cfg's classes; a weights file whose
  /// size does not match the cfg; OpenCV refusing the network. Throws
  /// std::invalid_argument for a config outside its ranges (thresholds in
  /// [0, 1], NMS threshold in (0, 1], threads ≥ 1).
  explicit YoloDetector(const YoloModelFiles& files, const YoloDetectorConfig& config = {});
  /// Loads `yolo_model_files(model_dir)`.
  explicit YoloDetector(const std::string& model_dir, const YoloDetectorConfig& config = {});
  ~YoloDetector();
  YoloDetector(YoloDetector&&) noexcept;             ///< moves the network
  YoloDetector& operator=(YoloDetector&&) noexcept;  ///< moves the network
  YoloDetector(const YoloDetector&) = delete;
  YoloDetector& operator=(const YoloDetector&) = delete;

  /// Detects objects in a row-major RGB image of width × height pixels (as
  /// Frame::rgb). Boxes are in the image's pixels, [x0, x1) × [y0, y1),
  /// clamped to it. Throws std::invalid_argument when `rgb` does not hold
  /// width × height × 3 bytes or a size is not positive.
  std::vector<DetectionBox> detect(const std::vector<std::uint8_t>& rgb, int width, int height);
  /// detect(frame.rgb, frame.intrinsics.width, frame.intrinsics.height).
  std::vector<DetectionBox> detect(const Frame& frame);

  /// The class names, in the network's class order.
  const std::vector<std::string>& class_names() const;
  /// Network input width, pixels ([net] width).
  int input_width() const;
  /// Network input height, pixels ([net] height).
  int input_height() const;
  /// The current parameters.
  const YoloDetectorConfig& config() const;
  /// Replaces the parameters (validated as in the constructor; threads are
  /// applied at once).
  void set_config(const YoloDetectorConfig& config);
  /// Stage timings of the last detect() call.
  const YoloTimings& last_timings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vrpc::perception
