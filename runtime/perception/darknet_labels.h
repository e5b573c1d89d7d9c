// Darknet's data set files: the class names file (one name a line), an image
// list (one image path a line) and the label file of an image (one
// `class cx cy w h` line per object, centre and size as fractions of the
// image). Pure C++; errors a user can cause throw std::runtime_error naming
// the file, the line and what is wrong.
#pragma once

#include <string>
#include <vector>

#include "runtime/perception/frame.h"

namespace vrpc::perception {

/// One object of a darknet label file: class index and the box as fractions
/// of the image width (cx, w) and height (cy, h).
struct DarknetLabel {
  int class_id = 0;  ///< index into the names file
  double cx = 0;     ///< box centre x / image width
  double cy = 0;     ///< box centre y / image height
  double w = 0;      ///< box width / image width
  double h = 0;      ///< box height / image height
};

/// Reads a darknet names file: one class name per line, a final newline
/// optional, `\r` and surrounding spaces removed. Throws std::runtime_error
/// for an unreadable file, an empty file, an empty line (darknet would count
/// it as a class) or a name given twice.
std::vector<std::string> read_class_names(const std::string& path);

/// `s` without leading and trailing blanks (space, tab, CR, LF); the darknet
/// text files (names, lists, labels, cfg) are read line by line through it.
std::string trim_blanks(const std::string& s);

/// Reads a darknet image list: one path per non-empty line. Relative paths
/// are taken relative to the list's directory unless they exist relative to
/// the working directory (darknet's own rule). Throws std::runtime_error for
/// an unreadable or empty list.
std::vector<std::string> read_image_list(const std::string& path);

/// The label file darknet reads for an image: the image path with its
/// extension replaced by `.txt` (`data/0001.png` → `data/0001.txt`).
std::string label_path_for(const std::string& image_path);

/// Parses the text of a label file; `path` names it in messages. Empty lines
/// are skipped. Throws std::runtime_error naming path:line for a line that is
/// not five numbers, a class index outside [0, num_classes) (when
/// num_classes > 0), or a box with a non-positive size or a centre outside
/// [0, 1].
std::vector<DarknetLabel> parse_darknet_labels(const std::string& text, const std::string& path,
                                               int num_classes = 0);

/// Reads a label file (see parse_darknet_labels); a missing file throws.
std::vector<DarknetLabel> read_darknet_labels(const std::string& path, int num_classes = 0);

/// A label as a pixel box [x0, x1) × [y0, y1) in a width × height image
/// (edges rounded to the nearest pixel boundary, clamped to the image), with
/// `object_class = class_names[label.class_id]` and score 1.
DetectionBox to_pixel_box(const DarknetLabel& label, const std::vector<std::string>& class_names,
                          int width, int height);

}  // namespace vrpc::perception
