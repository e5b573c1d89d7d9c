#include "runtime/perception/darknet_cfg.h"

#include "runtime/perception/darknet_labels.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vrpc::perception {

namespace {


[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

int to_int(const DarknetSection& s, const std::string& key, int fallback, const std::string& path) {
  const std::string v = s.get(key);
  if (v.empty()) return fallback;
  try {
    std::size_t used = 0;
    const int n = std::stoi(v, &used);
    if (used == v.size()) return n;
  } catch (const std::exception&) {
  }
  fail(path, s.line, "[" + s.type + "] " + key + "=" + v + " is not an integer");
}

template <typename T>
std::vector<T> to_list(const DarknetSection& s, const std::string& key, const std::string& path) {
  std::vector<T> out;
  std::stringstream in(s.get(key));
  std::string item;
  while (std::getline(in, item, ',')) {
    item = trim_blanks(item);
    if (item.empty()) continue;
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
      out.push_back(static_cast<T>(v));
    } catch (const std::exception&) {
      fail(path, s.line, "[" + s.type + "] " + key + ": '" + item + "' is not a number");
    }
  }
  return out;
}

}  // namespace

std::string DarknetSection::get(const std::string& key, const std::string& fallback) const {
  for (const auto& [k, v] : values)
    if (k == key) return v;
  return fallback;
}

std::size_t DarknetConv::weight_count() const {
  const std::size_t n = static_cast<std::size_t>(filters);
  return n * (batch_normalize ? 4 : 1) +
         n * static_cast<std::size_t>(in_channels) * static_cast<std::size_t>(size) * size;
}

std::size_t DarknetCfg::weight_count() const {
  std::size_t total = 0;
  for (const DarknetConv& c : convolutions) total += c.weight_count();
  return total;
}

std::string DarknetCfg::text_with_yolo_threshold(float value) const {
  std::ostringstream out;
  out.precision(9);
  for (const DarknetSection& s : sections) {
    out << '[' << s.type << "]\n";
    for (const auto& [k, v] : s.values)
      if (!(s.type == "yolo" && k == "thresh")) out << k << '=' << v << '\n';
    if (s.type == "yolo") out << "thresh=" << value << '\n';
    out << '\n';
  }
  return out.str();
}

std::size_t darknet_weights_header_bytes(int major, int minor) {
  return (major * 10 + minor) >= 2 ? 20 : 16;
}

DarknetCfg parse_darknet_cfg(const std::string& text, const std::string& path) {
  DarknetCfg cfg;
  cfg.path = path;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    std::string line = raw;
    const auto comment = line.find_first_of("#;");
    if (comment != std::string::npos) line.erase(comment);
    line = trim_blanks(line);
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3)
        fail(path, line_no, "malformed section header '" + line + "'");
      cfg.sections.push_back({trim_blanks(line.substr(1, line.size() - 2)), line_no, {}});
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      fail(path, line_no, "expected key=value or [section], got '" + line + "'");
    if (cfg.sections.empty()) fail(path, line_no, "key=value before the first [section]");
    std::string key = trim_blanks(line.substr(0, eq));
    std::string value;
    for (char ch : line.substr(eq + 1))
      if (ch != ' ' && ch != '\t') value += ch;
    cfg.sections.back().values.emplace_back(std::move(key), std::move(value));
  }
  if (cfg.sections.empty() || (cfg.sections[0].type != "net" && cfg.sections[0].type != "network"))
    fail(path, cfg.sections.empty() ? 1 : cfg.sections[0].line, "the first section must be [net]");

  const DarknetSection& net = cfg.sections[0];
  cfg.width = to_int(net, "width", 0, path);
  cfg.height = to_int(net, "height", 0, path);
  cfg.channels = to_int(net, "channels", 3, path);
  if (cfg.width <= 0 || cfg.height <= 0 || cfg.channels <= 0)
    fail(path, net.line,
         "[net] needs positive width, height and channels (got " + std::to_string(cfg.width) +
             " x " + std::to_string(cfg.height) + " x " + std::to_string(cfg.channels) + ")");

  // Follow the channel count from layer to layer as darknet does.
  std::vector<int> out_channels;  // per layer, -1 when unknown
  for (std::size_t si = 1; si < cfg.sections.size(); ++si) {
    const DarknetSection& s = cfg.sections[si];
    const int index = static_cast<int>(si) - 1;
    const int in_c = index == 0 ? cfg.channels : out_channels.back();
    int out_c = in_c;
    if (s.type == "convolutional" || s.type == "conv") {
      DarknetConv c;
      c.index = index;
      c.in_channels = in_c;
      c.filters = to_int(s, "filters", 1, path);
      c.size = to_int(s, "size", 1, path);
      c.batch_normalize = to_int(s, "batch_normalize", 0, path) != 0;
      if (c.filters <= 0 || c.size <= 0)
        fail(path, s.line, "[convolutional] needs positive filters and size");
      if (to_int(s, "groups", 1, path) != 1) cfg.channels_known = false;
      cfg.convolutions.push_back(c);
      out_c = c.filters;
    } else if (s.type == "route") {
      const std::vector<int> layers = to_list<int>(s, "layers", path);
      if (layers.empty()) fail(path, s.line, "[route] needs layers=");
      out_c = 0;
      for (int l : layers) {
        const int target = l < 0 ? index + l : l;
        if (target < 0 || target >= index)
          fail(path, s.line,
               "[route] layer " + std::to_string(l) + " refers to layer " + std::to_string(target) +
                   ", which is not before this layer (" + std::to_string(index) + ")");
        if (out_channels[target] < 0 || out_c < 0)
          out_c = -1;
        else
          out_c += out_channels[target];
      }
    } else if (s.type == "reorg") {
      const int stride = to_int(s, "stride", 1, path);
      out_c = in_c < 0 ? -1 : in_c * stride * stride;
    } else if (s.type == "maxpool" || s.type == "avgpool" || s.type == "upsample" ||
               s.type == "shortcut" || s.type == "dropout" || s.type == "yolo" ||
               s.type == "region" || s.type == "softmax" || s.type == "identity") {
      out_c = in_c;
    } else {
      out_c = -1;  // connected, local, ...: not followed
    }
    if (out_c < 0) cfg.channels_known = false;
    out_channels.push_back(out_c);

    if (s.type == "yolo") {
      DarknetYolo y;
      y.index = index;
      y.classes = to_int(s, "classes", 0, path);
      y.anchors = to_list<float>(s, "anchors", path);
      y.mask = to_list<int>(s, "mask", path);
      y.input_channels = in_c;
      if (y.classes <= 0) fail(path, s.line, "[yolo] needs classes= (a positive number)");
      if (y.anchors.empty() || y.anchors.size() % 2 != 0)
        fail(path, s.line,
             "[yolo] needs anchors= as w,h pairs (got " + std::to_string(y.anchors.size()) +
                 " numbers)");
      const int num = static_cast<int>(y.anchors.size() / 2);
      if (y.mask.empty())
        for (int a = 0; a < num; ++a) y.mask.push_back(a);
      for (int m : y.mask)
        if (m < 0 || m >= num)
          fail(path, s.line,
               "[yolo] mask index " + std::to_string(m) + " is not an anchor (0.." +
                   std::to_string(num - 1) + ")");
      const int need = static_cast<int>(y.mask.size()) * (5 + y.classes);
      if (in_c >= 0 && in_c != need)
        fail(path, s.line,
             "[yolo] with " + std::to_string(y.mask.size()) + " masks and classes=" +
                 std::to_string(y.classes) + " needs " + std::to_string(need) +
                 " input channels (filters= of the layer before), got " + std::to_string(in_c));
      cfg.yolo_layers.push_back(std::move(y));
    }
  }
  return cfg;
}

DarknetCfg read_darknet_cfg(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the darknet cfg file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_darknet_cfg(text.str(), path);
}

}  // namespace vrpc::perception
