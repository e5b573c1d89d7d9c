// A darknet network description (.cfg) as far as the YOLO detector needs it:
// the input size, the convolutional layers (for the size of a matching
// .weights file) and the [yolo] layers (classes, masks, anchors). Pure C++;
// OpenCV reads the network itself (yolo_detector.cc).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace vrpc::perception {

/// One `[section]` of a cfg file with its `key=value` lines in file order
/// (comments after `#` or `;` and surrounding spaces removed).
struct DarknetSection {
  std::string type;                                         ///< `net`, `convolutional`, `yolo`, ...
  int line = 0;                                             ///< 1-based line of the `[type]` header
  std::vector<std::pair<std::string, std::string>> values;  ///< in file order

  /// The value of `key`, or `fallback` when the section has no such key.
  std::string get(const std::string& key, const std::string& fallback = "") const;
};

/// A convolutional layer with its input channel count (what its weights need).
struct DarknetConv {
  int index = 0;                 ///< darknet layer index (0 = first section after [net])
  int in_channels = 0;           ///< channels of its input
  int filters = 0;               ///< output channels
  int size = 0;                  ///< kernel size
  bool batch_normalize = false;  ///< has scales, rolling mean and variance

  /// Floats this layer takes in a .weights file: biases, (scales, mean,
  /// variance,) then filters × in_channels × size × size kernel weights.
  std::size_t weight_count() const;
};

/// A [yolo] output layer.
struct DarknetYolo {
  int index = 0;               ///< darknet layer index
  int classes = 0;             ///< `classes=`
  std::vector<int> mask;       ///< anchor indices this layer predicts (`mask=`)
  std::vector<float> anchors;  ///< all anchors, w h pairs in network-input pixels (`anchors=`)
  int input_channels = 0;      ///< channels of the layer feeding it (mask.size() × (5 + classes))
};

/// The parts of a cfg file the detector checks before OpenCV reads it.
struct DarknetCfg {
  std::string path;                       ///< file it was read from (for messages)
  int width = 0;                          ///< [net] width, network input pixels
  int height = 0;                         ///< [net] height, network input pixels
  int channels = 3;                       ///< [net] channels
  std::vector<DarknetSection> sections;   ///< every section, [net] first
  std::vector<DarknetConv> convolutions;  ///< in file (= weights file) order
  std::vector<DarknetYolo> yolo_layers;   ///< in file (= output) order
  /// False when a layer type this parser cannot follow the channels of
  /// occurs (then weight_count() is not known and not checked).
  bool channels_known = true;

  /// Floats of a matching .weights file after its header (sum over the
  /// convolutional layers); meaningful only when channels_known.
  std::size_t weight_count() const;
  /// The cfg text again, with `thresh=value` set in every [yolo] section
  /// (OpenCV's Region layer zeroes class scores at or below it; default 0.2).
  std::string text_with_yolo_threshold(float value) const;
};

/// Parses cfg text. Throws std::runtime_error naming `path` and the line for
/// a malformed line, a missing or non-positive [net] width/height, a [yolo]
/// section without classes/mask/anchors, a route to a layer that does not
/// exist, or a convolution before each [yolo] whose filters are not
/// mask count × (5 + classes).
DarknetCfg parse_darknet_cfg(const std::string& text, const std::string& path);

/// Reads and parses a cfg file; throws std::runtime_error when it cannot be
/// read or is malformed (see parse_darknet_cfg).
DarknetCfg read_darknet_cfg(const std::string& path);

/// Size in bytes of the header of a darknet .weights file with this version
/// (major, minor): 20 from version 0.2 on (64-bit `seen`), else 16.
std::size_t darknet_weights_header_bytes(int major, int minor);

}  // namespace vrpc::perception
