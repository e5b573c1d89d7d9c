// Writing rendered images to disk (PNG through OpenCV's imgcodecs; the only
// file of the backends with OpenCV headers).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vrpc::backends {

/// Writes a row-major RGB image (width × height × 3, as perception::Frame::rgb)
/// to `path` as PNG. Throws std::runtime_error naming the path on failure.
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width,
               int height);

}  // namespace vrpc::backends
