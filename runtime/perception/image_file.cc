#include "runtime/perception/image_file.h"

#include <png.h>

#include <cstring>
#include <fstream>
#include <stdexcept>

#include "compiler/common/atomic_write.h"

namespace vrpc::perception {

namespace {

/// Reads a binary PPM (P6, maxval 255) into `out`; false when the file is
/// not one.
bool read_ppm(const std::string& path, RgbImage& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string magic;
  in >> magic;
  if (magic != "P6") return false;
  // Width, height and maxval, with comment lines allowed between them.
  int v[3];
  for (int& x : v) {
    while (in >> std::ws && in.peek() == '#') in.ignore(1 << 20, '\n');
    if (!(in >> x) || x <= 0) return false;
  }
  if (v[2] != 255 || v[0] > (1 << 15) || v[1] > (1 << 15)) return false;
  in.get();  // the single whitespace before the raster
  out.width = v[0];
  out.height = v[1];
  out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  return static_cast<bool>(in.read(reinterpret_cast<char*>(out.rgb.data()),
                                   static_cast<std::streamsize>(out.rgb.size())));
}

}  // namespace

RgbImage read_rgb_image(const std::string& path) {
  RgbImage out;
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) != 0) {
    image.format = PNG_FORMAT_RGB;  // gray, palette and alpha converted (alpha composed on black)
    out.width = static_cast<int>(image.width);
    out.height = static_cast<int>(image.height);
    out.rgb.resize(PNG_IMAGE_SIZE(image));
    if (png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr) != 0) return out;
    png_image_free(&image);
  } else if (read_ppm(path, out)) {
    return out;
  }
  throw std::runtime_error(path + ": cannot read the image (PNG or PPM expected)");
}

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width,
               int height) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw std::invalid_argument("write_png: " + std::to_string(rgb.size()) + " bytes is not a " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " RGB image");
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  // Encoded in memory (the first call gives the size), then written as
  // every output file is: never a half-written image.
  png_alloc_size_t size = 0;
  std::string png;
  if (png_image_write_to_memory(&image, nullptr, &size, 0, rgb.data(), 0, nullptr) != 0) {
    png.resize(size);
    if (png_image_write_to_memory(&image, png.data(), &size, 0, rgb.data(), 0, nullptr) == 0)
      size = 0;
  }
  if (size == 0) throw std::runtime_error("cannot encode " + path + " as PNG");
  png.resize(size);
  write_file_atomically(path, png);
}

}  // namespace vrpc::perception
