#include "runtime/backends/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace vrpc::backends {

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width,
               int height) {
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw std::invalid_argument("write_png: " + std::to_string(rgb.size()) +
                                " bytes is not a " + std::to_string(width) + "x" +
                                std::to_string(height) + " RGB image");
  cv::Mat bgr(height, width, CV_8UC3);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const std::uint8_t* px = &rgb[(static_cast<std::size_t>(v) * width + u) * 3];
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(px[2], px[1], px[0]);
    }
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("cannot write " + path);
}

}  // namespace vrpc::backends
