// The camera rendered from the MuJoCo scene (OSMesa): depth in metres along the optical axis,
// colours of the objects' looks, the segmentation, the robot left out of its own picture, the
// boxes of the segmentation; the data set generator's files; the mujoco scenario backend's
// rendered frames with objects where the scenario puts them.
#include "runtime/backends/mujoco_camera.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/backends/dataset_generator.h"
#include "runtime/backends/mujoco_scenario_backend.h"
#include "runtime/backends/mujoco_scene.h"
#include "runtime/backends/scenario_loader.h"
#include "runtime/backends/sim_camera.h"

namespace vrpc::backends {
namespace {

/// A scene of the flat test map with one can (grey) and one nurse, both hidden.
struct CanScene {
  MujocoScene scene;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int can = -1, nurse = -1, trunk = -1;
  CanScene() {
    SceneOptions so;
    so.objects.push_back({"can_0", "can", default_shape("can"), {128, 128, 128}});
    so.objects.push_back({"nurse_0", "nurse", default_shape("nurse"), {200, 200, 200}});
    scene = build_scene(test_map(false), model::A1Description{}, so);
    m = load_mjcf(scene.mjcf);
    d = mj_makeData(m);
    mj_forward(m, d);
    can = mj_name2id(m, mjOBJ_BODY, "can_0");
    nurse = mj_name2id(m, mjOBJ_BODY, "nurse_0");
    trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  }
  ~CanScene() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  void place(int body, double x, double y) {
    const int k = m->body_mocapid[body];
    d->mocap_pos[3 * k] = x, d->mocap_pos[3 * k + 1] = y, d->mocap_pos[3 * k + 2] = 0;
    mj_kinematics(m, d);
  }
};

/// A camera at (x, y, h) looking along +x, level.
Eigen::Isometry3d level_camera(double x, double y, double h) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(x, y, h);
  return camera_on_base(base, 0, 0, 0);
}

TEST(MujocoCamera, DepthIsMetresAlongTheOpticalAxis) {
  CanScene s;
  s.place(s.can, 3.0, 0);  // can r 0.2: its front 2.8 m ahead of a camera at x = 0
  MujocoCamera cam(s.m, perception::CameraIntrinsics{}, s.trunk);
  const MujocoRender r = cam.render(s.d, level_camera(0, 0, 0.3), true);
  const perception::Frame& f = r.frame;
  ASSERT_EQ(f.depth.size(), 320u * 240u);
  ASSERT_EQ(f.rgb.size(), 320u * 240u * 3);
  // The centre pixel shows the can's front.
  EXPECT_NEAR(f.depth_at(160, 120), 2.8, 0.02);
  EXPECT_EQ(r.body[120 * 320 + 160], s.can);
  // A floor pixel below the horizon: depth h · fy / (v + 0.5 − cy).
  const int v = 230;
  const double expect = 0.3 * f.intrinsics.fy / (v + 0.5 - f.intrinsics.cy);
  EXPECT_NEAR(f.depth_at(20, v), expect, 0.01 * expect);
  // Above the horizon there is nothing within range (no walls in the test map).
  EXPECT_EQ(f.depth_at(20, 10), 0.0f);
  EXPECT_EQ(r.body[10 * 320 + 20], -1);
  // The can's body colour (grey 128) at its middle, shaded but grey.
  const std::uint8_t* px = &f.rgb[(static_cast<std::size_t>(120) * 320 + 160) * 3];
  EXPECT_NEAR(px[0], px[1], 6);
  EXPECT_NEAR(px[1], px[2], 6);
}

TEST(MujocoCamera, LeavesOutTheRobotAndDrawsHiddenObjectsNowhere) {
  CanScene s;
  // The robot stands at the origin; a camera inside its trunk would see the trunk's walls
  // unless the robot's tree is left out.
  const double trunk_z = s.d->xpos[3 * s.trunk + 2];
  MujocoCamera hidden(s.m, perception::CameraIntrinsics{}, s.trunk);
  const MujocoRender r = hidden.render(s.d, level_camera(0, 0, trunk_z), true);
  for (int b : r.body) ASSERT_NE(s.m->body_rootid[b < 0 ? 0 : b], s.trunk);
  for (float z : r.frame.depth) ASSERT_TRUE(z == 0 || z > 0.5);
  MujocoCamera all(s.m, perception::CameraIntrinsics{});
  const MujocoRender seen = all.render(s.d, level_camera(0, 0, trunk_z), true);
  int robot_pixels = 0;
  for (int b : seen.body) robot_pixels += b >= 0 && s.m->body_rootid[b] == s.trunk;
  EXPECT_GT(robot_pixels, 1000);
  // Hidden objects are below the floor: never in the picture.
  for (int b : r.body) ASSERT_TRUE(b != s.can && b != s.nurse);
}

TEST(MujocoCamera, SegmentationBoxesFollowTheObjects) {
  CanScene s;
  s.place(s.can, 2.5, 0.6);     // left of the axis (+y is left)
  s.place(s.nurse, 4.0, -0.8);  // right
  MujocoCamera cam(s.m, perception::CameraIntrinsics{}, s.trunk);
  const MujocoRender r = cam.render(s.d, level_camera(0, 0, 0.3), true);
  std::vector<int> body_class(s.m->nbody, -1);
  body_class[s.can] = 5;
  body_class[s.nurse] = 0;
  const auto boxes = boxes_from_segmentation(r.body, 320, 240, body_class, DatasetOptions{});
  ASSERT_EQ(boxes.size(), 2u);
  const LabelledBox& nurse = boxes[0].class_index == 0 ? boxes[0] : boxes[1];
  const LabelledBox& can = boxes[0].class_index == 5 ? boxes[0] : boxes[1];
  ASSERT_EQ(can.class_index, 5);
  ASSERT_EQ(nurse.class_index, 0);
  EXPECT_LT(can.x1, 160);   // left half
  EXPECT_GT(nurse.x0, 160);  // right half
  // The can's width: 2 r fx / depth (±3 px).
  const double fx = perception::CameraIntrinsics{}.fx;
  EXPECT_NEAR(can.x1 - can.x0, 2 * 0.2 * 0.94 * fx / 2.35, 4);
  // The nurse's cap (1.70 m, about 3.9 m away) seen from 0.3 m: row cy − 1.4 fy / 3.9.
  EXPECT_NEAR(nurse.y0, 120 - 1.4 * fx / 3.9, 3);
  EXPECT_NEAR(nurse.y1, 120 + 0.3 * fx / 4.0, 3);  // her feet, below the horizon
  // Nothing left when the objects' bodies are no objects.
  EXPECT_TRUE(boxes_from_segmentation(r.body, 320, 240, std::vector<int>(s.m->nbody, -1),
                                      DatasetOptions{})
                  .empty());
}

TEST(DatasetGenerator, WritesDarknetFilesAndIsDeterministic) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "vrpc_dataset_test";
  fs::remove_all(root);
  DatasetOptions o;
  o.images = 8;
  o.validation_fraction = 0.25;
  o.seed = 7;
  world::Map map = test_map(true);
  const DatasetSummary a = generate_dataset({map}, (root / "a").string(), o);
  const DatasetSummary b = generate_dataset({map}, (root / "b").string(), o);
  EXPECT_EQ(a.train_images, 6);
  EXPECT_EQ(a.validation_images, 2);
  int boxes = 0;
  for (int n : a.boxes_per_class) boxes += n;
  EXPECT_GT(boxes, 0);
  EXPECT_EQ(a.boxes_per_class, b.boxes_per_class);
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  // The generator's classes are the committed detector's, in its label order.
  EXPECT_EQ(slurp(root / "a" / "vrpc.names"),
            slurp(fs::path(VRPC_SOURCE_DIR) / "runtime/perception/models/vrpc-yolo.names"));
  std::istringstream list(slurp(root / "a" / "train.txt"));
  int listed = 0;
  for (std::string line; std::getline(list, line); ++listed) {
    ASSERT_TRUE(fs::exists(line)) << line;
    fs::path label = line;
    label.replace_extension(".txt");
    const fs::path other = root / "b" / "train" / label.filename();
    EXPECT_EQ(slurp(label), slurp(other));  // same seed, same labels
    std::istringstream ls(slurp(label));
    int c;
    double cx, cy, w, h;
    while (ls >> c >> cx >> cy >> w >> h) {
      EXPECT_GE(c, 0);
      EXPECT_LT(c, 8);
      EXPECT_GT(w, 0);
      EXPECT_LE(cx + w / 2, 1.0 + 1e-6);
      EXPECT_LE(cy + h / 2, 1.0 + 1e-6);
    }
  }
  EXPECT_EQ(listed, 6);
  EXPECT_NE(slurp(root / "a" / "vrpc.data").find("classes=8"), std::string::npos);
  fs::remove_all(root);
}

TEST(MujocoScenarioBackend, RenderedFramesShowTheScenarioObjects) {
  // hospital_paper: the robot starts in the corridor; a perfect detector (segmentation) on the
  // rendered camera, objects moved as the scenario says.
  ScenarioParse sp = load_scenario_file(std::string(VRPC_SOURCE_DIR) +
                                        "/examples/scenarios/hospital_paper.yaml");
  ASSERT_TRUE(sp.scenario);
  MujocoScenarioOptions o;
  o.detector = DetectorSource::kSegmentation;
  MujocoScenarioBackend be(*sp.scenario, o);
  auto f = be.capture();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->intrinsics.width, sp.scenario->camera.width);
  EXPECT_EQ(f->rgb.size(), static_cast<std::size_t>(f->intrinsics.width) * f->intrinsics.height * 3);
  // The camera sits on the trunk, at the robot's start, looking along its heading.
  const Eigen::Vector3d axis = f->world_from_camera.linear() * Eigen::Vector3d(0, 0, 1);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), be.pose().yaw, 0.05);
  EXPECT_NEAR(f->world_from_camera.translation().x(),
              be.pose().x + sp.scenario->camera.forward * std::cos(be.pose().yaw), 0.05);
  // Every box is of a scenario class; the second capture waits for the camera's period.
  for (const auto& b : f->boxes) {
    const auto classes = sp.scenario->classes();
    EXPECT_NE(std::find(classes.begin(), classes.end(), b.object_class), classes.end());
  }
  EXPECT_FALSE(be.capture().has_value());
  // Turning in place for 4 s sweeps the corridor: some object is boxed on the way.
  be.command({0, 0, 0.5});
  int boxed = 0;
  while (be.time() < 4.0) {
    ASSERT_NE(be.step(0.02), StepStatus::kFallen);
    if (auto g = be.capture()) boxed += static_cast<int>(g->boxes.size());
  }
  EXPECT_GT(boxed, 0);
}

}  // namespace
}  // namespace vrpc::backends
