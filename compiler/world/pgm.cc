#include "compiler/world/pgm.h"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vrpc::world {
namespace {

/// Skips whitespace and `#` comments of the header.
void skip_space(const std::string& s, std::size_t& i) {
  while (i < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) {
      ++i;
    } else if (s[i] == '#') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else {
      break;
    }
  }
}

long read_int(const std::string& s, std::size_t& i, const char* what) {
  skip_space(s, i);
  if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i])))
    throw std::runtime_error(std::string("bad PGM image: expected the ") + what);
  long v = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
    v = v * 10 + (s[i++] - '0');
    if (v > 1000000) throw std::runtime_error(std::string("bad PGM image: ") + what + " too large");
  }
  return v;
}

}  // namespace

GrayImage parse_pgm(const std::string& bytes) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '2' && bytes[1] != '5'))
    throw std::runtime_error("not a PGM image: magic '" + bytes.substr(0, 2) +
                             "'; vrpc reads P2 (ASCII) and P5 (binary) PGM");
  bool binary = bytes[1] == '5';
  std::size_t i = 2;
  GrayImage img;
  img.width = static_cast<int>(read_int(bytes, i, "width"));
  img.height = static_cast<int>(read_int(bytes, i, "height"));
  img.max_value = static_cast<int>(read_int(bytes, i, "maximum value"));
  if (img.width <= 0 || img.height <= 0)
    throw std::runtime_error("bad PGM image: empty (" + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + ")");
  if (img.max_value <= 0 || img.max_value > 65535)
    throw std::runtime_error("bad PGM image: maximum value " + std::to_string(img.max_value) +
                             " is not in 1..65535");
  std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  img.pixels.resize(n);
  if (binary) {
    ++i;  // exactly one whitespace byte after maxval
    int bpp = img.max_value > 255 ? 2 : 1;
    if (bytes.size() < i + n * bpp)
      throw std::runtime_error("bad PGM image: " + std::to_string(bytes.size() - i) +
                               " pixel bytes, expected " + std::to_string(n * bpp));
    for (std::size_t k = 0; k < n; ++k) {
      unsigned char hi = bytes[i + k * bpp];
      img.pixels[k] = bpp == 1 ? hi
                               : static_cast<std::uint16_t>(
                                     hi << 8 | static_cast<unsigned char>(bytes[i + 2 * k + 1]));
    }
  } else {
    for (std::size_t k = 0; k < n; ++k)
      img.pixels[k] = static_cast<std::uint16_t>(read_int(bytes, i, "pixel value"));
  }
  for (std::uint16_t v : img.pixels)
    if (v > img.max_value)
      throw std::runtime_error("bad PGM image: pixel value " + std::to_string(v) +
                               " exceeds the maximum value " + std::to_string(img.max_value));
  return img;
}

GrayImage read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open image '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  try {
    return parse_pgm(ss.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace vrpc::world
