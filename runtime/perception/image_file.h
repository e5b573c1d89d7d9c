// Images on disk as row-major RGB (the layout of perception::Frame::rgb):
// reading PNG (libpng) and binary PPM, writing PNG. Not OpenCV's imgcodecs:
// it loads GDAL and ~130 other libraries, which made every vrpc command
// start ~0.1 s slower.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vrpc::perception {

/// A row-major RGB image.
struct RgbImage {
  std::vector<std::uint8_t> rgb;  ///< width × height × 3
  int width = 0;                  ///< pixels
  int height = 0;                 ///< pixels
};

/// Reads an image file (PNG of any color type, converted to 8-bit RGB; or
/// binary PPM, P6 with maxval 255). Throws std::runtime_error naming the
/// path when it cannot be read.
RgbImage read_rgb_image(const std::string& path);

/// Writes `rgb` (width × height × 3) to `path` as PNG (with
/// write_file_atomically). Throws
/// std::invalid_argument for a buffer of the wrong size and
/// std::runtime_error naming the path when it cannot be written.
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width,
               int height);

}  // namespace vrpc::perception
