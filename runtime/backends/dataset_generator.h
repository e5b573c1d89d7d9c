// The detector's training data: labelled images rendered from the MuJoCo scene
// (mujoco_camera.h) of the project's maps, with the task objects drawn as in a
// run (object_appearance.h) at random places in front of a random head-camera
// pose, under random lighting and colours. Boxes come from MuJoCo's
// segmentation render: the bounding box of the pixels that show an object,
// kept when enough of it is visible. Written in darknet's layout (an image
// list per split, a `class cx cy w h` label file beside every image) so
// `darknet detector train` reads it as it is (scripts/train-detector.sh).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "compiler/world/map.h"
#include "runtime/perception/frame.h"

namespace vrpc::backends {

/// Choices of a data set.
struct DatasetOptions {
  int images = 4000;                  ///< images in all (both splits)
  double validation_fraction = 0.15;  ///< share of the held-out split
  std::uint64_t seed = 1;             ///< fixes every image
  /// Classes, in label-index order (the detector's names file).
  std::vector<std::string> classes = {"nurse",  "doctor", "patient", "human",
                                      "person", "can",    "water",   "bag"};
  int per_class = 2;    ///< drawable bodies of each class (objects in one image)
  int max_objects = 5;  ///< objects placed in front of the camera, at most
  /// Share of the people placed 0.5–1.5 m away, seen from the thighs or knees
  /// down as the robot's low camera sees a person it walks up to (the others
  /// stand 1.2–7 m away).
  double near_people_fraction = 0.3;
  double shadow_fraction = 0.3;             ///< share of images rendered with shadows
  int min_box_pixels = 40;                  ///< a box needs this many visible pixels
  int min_box_width = 4;                    ///< pixels
  int min_box_height = 6;                   ///< pixels
  perception::CameraIntrinsics intrinsics;  ///< the head camera (320×240, 60° wide)
  /// The directory the image lists and vrpc.data name (empty: the output
  /// directory), for rendering into a temporary that is renamed after.
  std::string list_root;
};

/// What a generated data set holds.
struct DatasetSummary {
  int train_images = 0, validation_images = 0;  ///< per split
  std::vector<int> boxes_per_class;             ///< in both splits, by class index
  double render_ms = 0;                         ///< mean per image (colour, depth, segmentation)
};

/// One labelled box (darknet label: class index and a normalized box).
struct LabelledBox {
  int class_index = 0;  ///< into DatasetOptions::classes
  int x0 = 0, y0 = 0;   ///< top-left pixel (inclusive)
  int x1 = 0, y1 = 0;   ///< bottom-right pixel (exclusive)
  int pixels = 0;       ///< visible pixels of the object
};

/// Renders the data set of `maps` (named by `map_names`, for messages) into
/// `out_dir`: train/ and val/ with NNNNNN.png + NNNNNN.txt, train.txt and
/// val.txt (absolute image paths), vrpc.names and vrpc.data. `progress` is
/// called after every image with the number done. Throws std::runtime_error
/// on a write failure or a class without a look.
DatasetSummary generate_dataset(const std::vector<world::Map>& maps, const std::string& out_dir,
                                const DatasetOptions& options,
                                const std::function<void(int)>& progress = {});

/// The boxes of the bodies listed in `body_class` (body id → class index, −1
/// = not an object) in a segmentation image `body` (MujocoRender::body) of
/// width × height, with the thresholds of `options`.
std::vector<LabelledBox> boxes_from_segmentation(const std::vector<int>& body, int width,
                                                 int height, const std::vector<int>& body_class,
                                                 const DatasetOptions& options);

}  // namespace vrpc::backends
