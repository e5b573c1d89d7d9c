// darknet_labels.h (names, image lists, label files) and darknet_cfg.h.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "runtime/perception/darknet_cfg.h"
#include "runtime/perception/darknet_labels.h"
#include "tests/perception/scratch_dir.h"

namespace vrpc::perception {
namespace {

namespace fs = std::filesystem;

const std::string kTestModelDir = std::string(VRPC_SOURCE_DIR) + "/tests/perception/data/yolo-test";

/// A fresh scratch directory for one test.
fs::path scratch(const std::string& name) { return test_util::scratch_dir("vrpc_darknet_files", name); }

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// The message of the std::runtime_error `f` throws ("" if none).
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ClassNames, ReadsOneNameALine) {
  const fs::path d = scratch("names");
  write(d / "a.names", "nurse\ndoctor\r\n patient \n");
  EXPECT_EQ(read_class_names((d / "a.names").string()),
            (std::vector<std::string>{"nurse", "doctor", "patient"}));
  write(d / "b.names", "nurse\ndoctor");  // no final newline
  EXPECT_EQ(read_class_names((d / "b.names").string()).size(), 2u);
}

TEST(ClassNames, EmptyLineDuplicateAndMissingFileAreErrors) {
  const fs::path d = scratch("names_bad");
  write(d / "gap.names", "nurse\n\ndoctor\n");
  const std::string gap = error_of([&] { read_class_names((d / "gap.names").string()); });
  EXPECT_NE(gap.find("gap.names:2:"), std::string::npos) << gap;
  EXPECT_NE(gap.find("empty line"), std::string::npos) << gap;
  write(d / "tail.names", "nurse\ndoctor\n\n");
  EXPECT_NE(error_of([&] { read_class_names((d / "tail.names").string()); }).find("tail.names:3:"),
            std::string::npos);
  write(d / "dup.names", "can\nbag\ncan\n");
  EXPECT_NE(
      error_of([&] { read_class_names((d / "dup.names").string()); }).find("'can' given twice"),
      std::string::npos);
  write(d / "empty.names", "");
  EXPECT_NE(error_of([&] { read_class_names((d / "empty.names").string()); }).find("no names"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_class_names((d / "none.names").string()); }).find("cannot open"),
            std::string::npos);
}

TEST(DarknetLabelsFile, ParsesBoxesAndSkipsBlankLines) {
  const auto labels =
      parse_darknet_labels("0 0.5 0.25 0.1 0.2\n\n7 0.1 0.9 0.05 0.1\n", "x.txt", 8);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].class_id, 0);
  EXPECT_DOUBLE_EQ(labels[0].cx, 0.5);
  EXPECT_DOUBLE_EQ(labels[0].cy, 0.25);
  EXPECT_DOUBLE_EQ(labels[0].w, 0.1);
  EXPECT_DOUBLE_EQ(labels[0].h, 0.2);
  EXPECT_EQ(labels[1].class_id, 7);
  EXPECT_TRUE(parse_darknet_labels("", "empty.txt").empty());
}

TEST(DarknetLabelsFile, BadLinesNameFileAndLine) {
  const auto msg = [](const std::string& text) {
    return error_of([&] { parse_darknet_labels(text, "img.txt", 8); });
  };
  EXPECT_NE(msg("0 0.5 0.5 0.1\n").find("img.txt:1: expected 'class cx cy w h'"),
            std::string::npos);
  EXPECT_NE(msg("0 0.5 0.5 0.1 0.1 9\n").find("img.txt:1:"), std::string::npos);
  EXPECT_NE(msg("0 0.5 0.5 0.1 0.1\n8 0.5 0.5 0.1 0.1\n").find("img.txt:2: class 8"),
            std::string::npos);
  EXPECT_NE(msg("1.5 0.5 0.5 0.1 0.1\n").find("not a class index"), std::string::npos);
  EXPECT_NE(msg("1 0.5 0.5 0 0.1\n").find("positive size"), std::string::npos);
  EXPECT_NE(msg("1 1.5 0.5 0.1 0.1\n").find("centre in [0, 1]"), std::string::npos);
  EXPECT_NE(error_of([] {
              read_darknet_labels("/nonexistent/x.txt");
            }).find("cannot open the label file"),
            std::string::npos);
}

TEST(DarknetLabelsFile, LabelPathAndPixelBox) {
  EXPECT_EQ(label_path_for("data/img/0001.png"), "data/img/0001.txt");
  EXPECT_EQ(label_path_for("/a/b.c/7.ppm"), "/a/b.c/7.txt");
  const std::vector<std::string> names = {"nurse", "doctor"};
  // 320×240: centre (160, 60), size 32 × 48 → [144, 176) × [36, 84).
  const DetectionBox b = to_pixel_box({1, 0.5, 0.25, 0.1, 0.2}, names, 320, 240);
  EXPECT_EQ(b.object_class, "doctor");
  EXPECT_EQ(b.x0, 144);
  EXPECT_EQ(b.x1, 176);
  EXPECT_EQ(b.y0, 36);
  EXPECT_EQ(b.y1, 84);
  // Clamped at the border.
  const DetectionBox c = to_pixel_box({0, 0.02, 0.98, 0.1, 0.1}, names, 320, 240);
  EXPECT_EQ(c.x0, 0);
  EXPECT_EQ(c.y1, 240);
  EXPECT_THROW(to_pixel_box({2, 0.5, 0.5, 0.1, 0.1}, names, 320, 240), std::runtime_error);
}

TEST(ImageList, RelativePathsAreFromTheListsDirectory) {
  const fs::path d = scratch("list");
  write(d / "list.txt", "/abs/0.png\n\nimg/1.ppm\n");
  const auto images = read_image_list((d / "list.txt").string());
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0], "/abs/0.png");
  EXPECT_EQ(images[1], (d / "img/1.ppm").string());
  write(d / "empty.txt", "\n");
  EXPECT_NE(error_of([&] { read_image_list((d / "empty.txt").string()); }).find("no images"),
            std::string::npos);
}

TEST(DarknetCfgFile, TheTestModelHasTheProjectsShape) {
  const DarknetCfg cfg = read_darknet_cfg(kTestModelDir + "/vrpc-yolo.cfg");
  EXPECT_EQ(cfg.width, 256);
  EXPECT_EQ(cfg.height, 192);
  ASSERT_EQ(cfg.yolo_layers.size(), 2u);
  EXPECT_EQ(cfg.yolo_layers[0].classes, 8);
  EXPECT_EQ(cfg.yolo_layers[0].mask, (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(cfg.yolo_layers[1].mask, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(cfg.yolo_layers[0].anchors.size(), 12u);
  EXPECT_TRUE(cfg.channels_known);
  ASSERT_EQ(cfg.convolutions.size(), 10u);
  // The route -1, 8 concatenates 8 + 8 channels into layer 17.
  EXPECT_EQ(cfg.convolutions[8].index, 17);
  EXPECT_EQ(cfg.convolutions[8].in_channels, 16);
  // By hand: 124 + 320 + 4 · 608 + 351 + 96 + 1184 + 351.
  EXPECT_EQ(cfg.weight_count(), 4858u);
  EXPECT_EQ(darknet_weights_header_bytes(0, 2), 20u);
  EXPECT_EQ(darknet_weights_header_bytes(0, 1), 16u);
}

TEST(DarknetCfgFile, YoloThresholdIsRewritten) {
  const DarknetCfg cfg = parse_darknet_cfg(
      "[net]\nwidth=32\nheight=32\n[convolutional]\nfilters=18\nsize=1\n"
      "[yolo]\nmask=0\nanchors=1,2\nclasses=13\nthresh=0.7\n",
      "t.cfg");
  const DarknetCfg again = parse_darknet_cfg(cfg.text_with_yolo_threshold(0.0f), "t2.cfg");
  EXPECT_EQ(again.sections.back().get("thresh"), "0");
  EXPECT_EQ(again.yolo_layers[0].classes, 13);
  EXPECT_EQ(again.weight_count(), cfg.weight_count());
}

TEST(DarknetCfgFile, ErrorsNameFileAndLine) {
  const auto msg = [](const std::string& text) {
    return error_of([&] { parse_darknet_cfg(text, "m.cfg"); });
  };
  EXPECT_NE(msg("[convolutional]\nfilters=3\n").find("m.cfg:1: the first section must be [net]"),
            std::string::npos);
  EXPECT_NE(msg("[net]\nwidth=32\n").find("positive width, height"), std::string::npos);
  EXPECT_NE(msg("[net]\nwidth=32\nheight=32\nbogus\n").find("m.cfg:4: expected key=value"),
            std::string::npos);
  EXPECT_NE(msg("[net]\nwidth=3x\nheight=32\n").find("width=3x is not an integer"),
            std::string::npos);
  // 1 mask × (5 + 8) = 13 channels needed, the convolution gives 39.
  const std::string filters =
      msg("[net]\nwidth=32\nheight=32\n[convolutional]\nfilters=39\nsize=1\n[yolo]\nmask="
          "0\nanchors=1,2\n"
          "classes=8\n");
  EXPECT_NE(filters.find("m.cfg:7: [yolo] with 1 masks and classes=8 needs 13 input channels"),
            std::string::npos)
      << filters;
  EXPECT_NE(msg("[net]\nwidth=32\nheight=32\n[route]\nlayers=-1\n").find("not before this layer"),
            std::string::npos);
  EXPECT_NE(msg("[net]\nwidth=32\nheight=32\n[convolutional]\nfilters=13\n[yolo]\nmask=1\nanchors="
                "1,2\nclasses=8\n")
                .find("mask index 1 is not an anchor"),
            std::string::npos);
  EXPECT_NE(error_of([] { read_darknet_cfg("/nonexistent/m.cfg"); }).find("cannot open"),
            std::string::npos);
}

}  // namespace
}  // namespace vrpc::perception
