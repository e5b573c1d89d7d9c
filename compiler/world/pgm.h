// A reader for PGM images (P2 ASCII and P5 binary), the format ROS
// map_server writes occupancy maps in. PNG is not supported: it would pull an
// image library into the compiler; convert with `convert map.png map.pgm`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vrpc::world {

/// A grey-level image, row 0 at the top as in the file.
struct GrayImage {
  int width = 0;                      ///< pixels per row
  int height = 0;                     ///< rows
  int max_value = 255;                ///< the file's maxval (1..65535)
  std::vector<std::uint16_t> pixels;  ///< width * height values, row-major from the top
  /// The pixel at column col of row row (row 0 at the top).
  std::uint16_t at(int col, int row) const { return pixels[row * width + col]; }
};

/// Parses the bytes of a PGM file. Throws std::runtime_error with a message
/// naming what is wrong ("not a PGM image: magic 'P6'; vrpc reads P2 and P5").
GrayImage parse_pgm(const std::string& bytes);

/// Reads and parses a PGM file; throws std::runtime_error naming the path.
GrayImage read_pgm(const std::string& path);

}  // namespace vrpc::world
