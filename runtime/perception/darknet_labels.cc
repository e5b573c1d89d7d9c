#include "runtime/perception/darknet_labels.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vrpc::perception {

std::string trim_blanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

namespace {


std::string read_text(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Lines of `text`; a final newline does not start another line.
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

}  // namespace

std::vector<std::string> read_class_names(const std::string& path) {
  const std::vector<std::string> lines = split_lines(read_text(path, "class names file"));
  std::vector<std::string> names;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string name = trim_blanks(lines[i]);
    const std::string where = path + ":" + std::to_string(i + 1) + ": ";
    if (name.empty())
      throw std::runtime_error(
          where +
          "empty line in the class names file (darknet would count it as a class; "
          "one name per line, no blank lines)");
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw std::runtime_error(where + "class name '" + name + "' given twice");
    names.push_back(name);
  }
  if (names.empty()) throw std::runtime_error(path + ": the class names file has no names");
  return names;
}

std::vector<std::string> read_image_list(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(path).parent_path();
  std::vector<std::string> images;
  for (const std::string& raw : split_lines(read_text(path, "image list"))) {
    const std::string line = trim_blanks(raw);
    if (line.empty()) continue;
    fs::path p(line);
    if (p.is_relative() && !fs::exists(p) && !dir.empty()) p = dir / p;
    images.push_back(p.string());
  }
  if (images.empty()) throw std::runtime_error(path + ": the image list has no images");
  return images;
}

std::string label_path_for(const std::string& image_path) {
  return std::filesystem::path(image_path).replace_extension(".txt").string();
}

std::vector<DarknetLabel> parse_darknet_labels(const std::string& text, const std::string& path,
                                               int num_classes) {
  std::vector<DarknetLabel> labels;
  const std::vector<std::string> lines = split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string line = trim_blanks(lines[i]);
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(i + 1) + ": ";
    std::istringstream in(line);
    double cls = 0;
    DarknetLabel l;
    std::string rest;
    if (!(in >> cls >> l.cx >> l.cy >> l.w >> l.h) || (in >> rest))
      throw std::runtime_error(where + "expected 'class cx cy w h' (five numbers), got '" + line +
                               "'");
    if (cls != std::floor(cls) || cls < 0 || (num_classes > 0 && cls >= num_classes))
      throw std::runtime_error(
          where + "class " + std::to_string(cls) + " is not a class index" +
          (num_classes > 0 ? " (0.." + std::to_string(num_classes - 1) + ")" : ""));
    l.class_id = static_cast<int>(cls);
    if (!(l.w > 0 && l.h > 0) || !(l.cx >= 0 && l.cx <= 1) || !(l.cy >= 0 && l.cy <= 1))
      throw std::runtime_error(
          where + "box '" + line +
          "' needs a centre in [0, 1] and a positive size (fractions of the image)");
    labels.push_back(l);
  }
  return labels;
}

std::vector<DarknetLabel> read_darknet_labels(const std::string& path, int num_classes) {
  return parse_darknet_labels(read_text(path, "label file"), path, num_classes);
}

DetectionBox to_pixel_box(const DarknetLabel& label, const std::vector<std::string>& class_names,
                          int width, int height) {
  if (label.class_id < 0 || label.class_id >= static_cast<int>(class_names.size()))
    throw std::runtime_error("label class " + std::to_string(label.class_id) +
                             " is not one of the " + std::to_string(class_names.size()) +
                             " classes");
  const auto edge = [](double v, int size) {
    return std::clamp(static_cast<int>(std::lround(v * size)), 0, size);
  };
  DetectionBox b;
  b.object_class = class_names[label.class_id];
  b.score = 1.0;
  b.x0 = edge(label.cx - label.w / 2, width);
  b.x1 = edge(label.cx + label.w / 2, width);
  b.y0 = edge(label.cy - label.h / 2, height);
  b.y1 = edge(label.cy + label.h / 2, height);
  return b;
}

}  // namespace vrpc::perception
