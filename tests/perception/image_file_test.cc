// Image files: PNG written and read back exactly, PPM read, errors that name
// the file, no temporary left behind.
#include "runtime/perception/image_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

#include "tests/perception/scratch_dir.h"

namespace vrpc::perception {
namespace {

namespace fs = std::filesystem;
using test_util::scratch_dir;

std::vector<std::uint8_t> noise(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> v(static_cast<std::size_t>(w) * h * 3);
  for (auto& x : v) x = static_cast<std::uint8_t>(rng());
  return v;
}

TEST(ImageFile, PngRoundTripIsExact) {
  const fs::path d = scratch_dir("vrpc_image_file", "png");
  for (auto [w, h] : {std::pair{1, 1}, {7, 3}, {64, 48}}) {
    const auto rgb = noise(w, h, static_cast<unsigned>(w * 100 + h));
    const fs::path p = d / ("i" + std::to_string(w) + ".png");
    write_png(p.string(), rgb, w, h);
    const RgbImage img = read_rgb_image(p.string());
    EXPECT_EQ(img.width, w);
    EXPECT_EQ(img.height, h);
    EXPECT_EQ(img.rgb, rgb);
  }
  // The three images and nothing else (no temporary left behind).
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 3);
}

TEST(ImageFile, ReadsBinaryPpmWithComments) {
  const fs::path p = scratch_dir("vrpc_image_file", "ppm") / "a.ppm";
  const std::vector<std::uint8_t> rgb = noise(3, 2, 7);
  {
    std::ofstream out(p, std::ios::binary);
    out << "P6\n# made by a test\n3 2\n255\n";
    out.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  }
  const RgbImage img = read_rgb_image(p.string());
  EXPECT_EQ(img.width, 3);
  EXPECT_EQ(img.height, 2);
  EXPECT_EQ(img.rgb, rgb);
}

TEST(ImageFile, ErrorsNameTheFile) {
  const fs::path d = scratch_dir("vrpc_image_file", "errors");
  const std::string missing = (d / "missing.png").string();
  try {
    read_rgb_image(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  // Not an image, and a PPM cut short.
  std::ofstream(d / "text.png") << "hello";
  EXPECT_THROW(read_rgb_image((d / "text.png").string()), std::runtime_error);
  std::ofstream(d / "short.ppm") << "P6 4 4 255\nabc";
  EXPECT_THROW(read_rgb_image((d / "short.ppm").string()), std::runtime_error);
  // Wrong buffer size; an unwritable path leaves nothing behind.
  EXPECT_THROW(write_png((d / "x.png").string(), noise(2, 2, 1), 3, 2), std::invalid_argument);
  EXPECT_THROW(write_png((d / "no_dir" / "x.png").string(), noise(2, 2, 1), 2, 2),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

}  // namespace
}  // namespace vrpc::perception
