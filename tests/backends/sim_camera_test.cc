// The simulated RGB-D camera and detector: analytic depths (walls, floor,
// grid cells, pitched camera), occlusion, visible fractions, pinhole
// lifting, noise and its determinism, and the time per frame.
#include "runtime/backends/sim_camera.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "runtime/backends/kinematic_backend.h"
#include "runtime/backends/sim_detector.h"
#include "tests/backends/backends_test_util.h"

namespace vrpc::backends {
namespace {

using testing::make_exact;
using testing::scenario_from_text;
using testing::scenario_header;

/// A room with a full-height pillar at x in [3, 3.2], y in [3, 4].
const char* kPillarMap = R"(format: vrpc-map
version: 1
name: pillar
bounds: {min: [0, 0], max: [10, 6]}
obstacles:
  - {name: pillar, polygon: [[3, 3], [3.2, 3], [3.2, 4], [3, 4]]}
start: {x: 1, y: 3, yaw: 0}
)";

/// The optical-frame point of pixel (u, v) at depth z, in the world.
Eigen::Vector3d lift(const perception::Frame& f, int u, int v) {
  const perception::CameraIntrinsics& in = f.intrinsics;
  double z = f.depth_at(u, v);
  Eigen::Vector3d p((u + 0.5 - in.cx) / in.fx * z, (v + 0.5 - in.cy) / in.fy * z, z);
  return f.world_from_camera * p;
}

const TrueView* view_of(const CameraRender& r, int object) {
  for (const TrueView& v : r.views)
    if (v.object == object) return &v;
  return nullptr;
}

int index_of(const Scenario& s, const std::string& id) {
  for (std::size_t i = 0; i < s.instances.size(); ++i)
    if (s.instances[i].id == id) return static_cast<int>(i);
  return -1;
}

TEST(SimCamera, IntrinsicsAndPose) {
  Scenario s = scenario_from_text(scenario_header());
  KinematicBackend k(std::move(s));
  const perception::CameraIntrinsics& in = k.camera().intrinsics();
  EXPECT_EQ(in.width, 320);
  EXPECT_EQ(in.height, 240);
  EXPECT_NEAR(in.fx, 160 / std::tan(M_PI / 6), 1e-9);
  EXPECT_DOUBLE_EQ(in.cx, 160);
  EXPECT_DOUBLE_EQ(in.cy, 120);
  Eigen::Isometry3d t = k.camera().world_from_camera({1, 3, M_PI / 2});
  // Optical z forward = world +y, x right = world +x, y down = world -z.
  EXPECT_TRUE(t.linear().col(2).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(t.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(t.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(1, 3.25, 0.3), 1e-12));
}

TEST(SimCamera, WallStraightAheadAndFloorAreAnalytic) {
  Scenario s = scenario_from_text(scenario_header());
  s.instances.clear();
  make_exact(s);
  KinematicBackend k(std::move(s));
  perception::Frame f = k.capture().value();
  // The wall's face x = 5 is perpendicular to the optical axis: depth
  // 5 - (1 + 0.25) everywhere it is seen (rows above the floor's crossing).
  int wall_pixels = 0;
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) {
      double yn = (v + 0.5 - 120) / f.intrinsics.fy;
      float z = f.depth_at(u, v);
      if (yn * 3.75 < 0.3 - 1e-6) {
        ASSERT_FLOAT_EQ(z, 3.75f) << u << "," << v;
        ++wall_pixels;
      } else if (yn * 3.75 > 0.3 + 1e-6) {
        ASSERT_NEAR(z, 0.3 / yn, 1e-5) << u << "," << v;  // the floor
      }
    }
  EXPECT_GT(wall_pixels, 320 * 140);
  EXPECT_TRUE(f.boxes.empty());
}

TEST(SimCamera, PitchedCameraDepthIsAnalytic) {
  Scenario s = scenario_from_text(scenario_header() + "camera: {pitch_deg: 15}\n");
  s.instances.clear();
  make_exact(s);
  KinematicBackend k(std::move(s));
  perception::Frame f = k.capture().value();
  const Eigen::Matrix3d& r = f.world_from_camera.linear();
  int checked = 0;
  for (int v = 0; v < 240; v += 7)
    for (int u = 0; u < 320; u += 11) {
      Eigen::Vector3d d = r * Eigen::Vector3d((u + 0.5 - 160) / f.intrinsics.fx,
                                              (v + 0.5 - 120) / f.intrinsics.fy, 1);
      double z_wall = (5.0 - 1.25) / d.x();
      double z_floor = d.z() < 0 ? -0.3 / d.z() : INFINITY;
      double h_wall = 0.3 + d.z() * z_wall;
      double expect = h_wall >= 0 && h_wall <= 2.5 ? std::min(z_wall, z_floor) : z_floor;
      if (expect > 8.0) expect = 0;
      ASSERT_NEAR(f.depth_at(u, v), expect, 1e-5) << u << "," << v;
      // Lifting lands on the wall or the floor.
      if (expect > 0) {
        Eigen::Vector3d p = lift(f, u, v);
        EXPECT_TRUE(std::abs(p.x() - 5.0) < 1e-4 || std::abs(p.z()) < 1e-4) << p.transpose();
      }
      ++checked;
    }
  EXPECT_GT(checked, 900);
}

TEST(SimCamera, OccupancyGridCellsAreColumns) {
  Scenario s = load_scenario_or_throw(testing::source_path("examples/scenarios/lab_paper.yaml"));
  s.instances.clear();
  make_exact(s);
  KinematicBackend k(std::move(s));
  perception::Frame f = k.capture().value();
  // From (1, 1) facing +x: the A|B partition's face at x = 4.95 (grid cells
  // of 0.05 m from the origin -0.2), 2.5 m tall.
  EXPECT_NEAR(f.depth_at(160, 110), 4.95 - 1.25, 1e-6);
  EXPECT_NEAR(f.depth_at(160, 60), 4.95 - 1.25, 1e-6);
  // Lifted points lie on the face.
  Eigen::Vector3d p = lift(f, 150, 100);
  EXPECT_NEAR(p.x(), 4.95, 1e-6);
}

TEST(SimCamera, GridRectanglesAndGridWalkAgree) {
  // The lab's blocked cells as merged rectangles (the default) and walked
  // cell by cell: the same depth image from several poses.
  Scenario s = load_scenario_or_throw(testing::source_path("examples/scenarios/lab_paper.yaml"));
  s.instances.clear();
  PrismScene pieces(s.map, s.heights), walk(s.map, s.heights, 0);
  EXPECT_FALSE(pieces.walks_grid());
  EXPECT_TRUE(walk.walks_grid());
  EXPECT_LT(pieces.piece_count(), 64u);
  SimCamera a(s.camera, pieces), b(s.camera, walk);
  for (world::Pose2 p : {world::Pose2{1, 1, 0}, world::Pose2{4, 3.5, 2.0},
                         world::Pose2{8, 5.6, -1.2}, world::Pose2{2.2, 2.4, 0.7}}) {
    CameraRender ra = a.render(p, 0), rb = b.render(p, 0);
    int differ = 0;
    for (std::size_t i = 0; i < ra.frame.depth.size(); ++i)
      differ += std::abs(ra.frame.depth[i] - rb.frame.depth[i]) > 1e-4;
    EXPECT_EQ(differ, 0) << p.x << ", " << p.y;
  }
}

TEST(SimCamera, ColumnAndPerPixelCastingAgree) {
  // A pitch of 1e-9 degrees takes the per-pixel path (with its wedge
  // culling), pitch 0 the per-column one: the same depths, ids and views.
  struct Case {
    const char* scenario;
    world::Pose2 pose;
  };
  for (const Case& c :
       {Case{"hospital_paper", {13.0, 1.8, -0.3}}, Case{"hospital_paper", {15, 2.5, 1.6}},
        Case{"hospital_busy", {8.0, 2.0, 3.1}}, Case{"lab_paper", {2.0, 3.2, -2.2}},
        Case{"lab_paper", {7.0, 3.5, -1.0}}}) {
    Scenario s = load_scenario_or_throw(
        testing::source_path(std::string("examples/scenarios/") + c.scenario + ".yaml"));
    s.start = c.pose;
    Scenario t = s;
    t.camera.pitch_deg = 1e-9;
    KinematicBackend a(std::move(s)), b(std::move(t));
    CameraRender ra = a.render_now(), rb = b.render_now();
    int depth_differ = 0, id_differ = 0;
    for (std::size_t i = 0; i < ra.frame.depth.size(); ++i) {
      depth_differ += std::abs(ra.frame.depth[i] - rb.frame.depth[i]) > 1e-4;
      id_differ += ra.object_at[i] != rb.object_at[i];
    }
    EXPECT_LE(depth_differ, 5) << c.scenario;  // rays grazing an edge may round either way
    EXPECT_LE(id_differ, 5) << c.scenario;
    ASSERT_EQ(ra.views.size(), rb.views.size()) << c.scenario;
    for (std::size_t i = 0; i < ra.views.size(); ++i) {
      EXPECT_NEAR(ra.views[i].visible_pixels, rb.views[i].visible_pixels, 5);
      EXPECT_NEAR(ra.views[i].projected_pixels, rb.views[i].projected_pixels, 5);
    }
    int objects_seen = 0;
    for (const TrueView& v : ra.views) objects_seen += v.visible_pixels > 0;
    EXPECT_GT(objects_seen, 0) << c.scenario;
  }
}

TEST(SimCamera, ColourImageShowsObjectsInTheirColour) {
  Scenario s = scenario_from_text(scenario_header() + R"(camera: {rgb: true}
objects:
  - {id: p, class: person, position: [4, 3.0], colour: [250, 20, 20]}
)");
  s.instances.erase(s.instances.begin(), s.instances.begin() + 2);
  make_exact(s);
  KinematicBackend k(std::move(s));
  perception::Frame f = k.capture().value();
  ASSERT_EQ(f.rgb.size(), 320u * 240 * 3);
  ASSERT_EQ(f.boxes.size(), 1u);
  const perception::DetectionBox& b = f.boxes[0];
  std::size_t px = static_cast<std::size_t>((b.y0 + b.y1) / 2) * 320 + (b.x0 + b.x1) / 2;
  EXPECT_GT(f.rgb[3 * px], 150);  // red, darkened with distance
  EXPECT_LT(f.rgb[3 * px + 1], 30);
  // Off the object: the grey wall above, the floor below.
  std::size_t wall = 60 * 320 + 20;
  EXPECT_GT(f.rgb[3 * wall + 1], 150);
  // Without rgb the image stays empty.
  Scenario t = scenario_from_text(scenario_header());
  KinematicBackend m(std::move(t));
  EXPECT_TRUE(m.capture().value().rgb.empty());
}

TEST(SimCamera, AnObjectBehindAWallGivesNoBox) {
  Scenario s = scenario_from_text(scenario_header() +
                                  "objects:\n  - {id: hidden, class: can, position: [6, 3]}\n");
  s.instances.erase(s.instances.begin(), s.instances.begin() + 2);  // the map's doctor and can
  make_exact(s);
  int hidden = index_of(s, "hidden");
  KinematicBackend k(std::move(s));
  CameraRender r = k.render_now();
  const TrueView* v = view_of(r, hidden);
  ASSERT_TRUE(v);
  EXPECT_GT(v->projected_pixels, 100);
  EXPECT_EQ(v->visible_pixels, 0);
  EXPECT_TRUE(k.detector().true_boxes(r).empty());
  EXPECT_TRUE(k.capture().value().boxes.empty());
}

TEST(SimCamera, AHalfOccludedObjectNeedsTheVisibleFraction) {
  std::string text = scenario_header() + "heights: {obstacles: 2.5}\n" +
                     "objects:\n  - {id: p, class: person, position: [6, 3.0]}\n";
  Scenario s = scenario_from_text(text, kPillarMap);
  make_exact(s);
  int p = index_of(s, "p");
  double fraction;
  {
    KinematicBackend k(s);
    CameraRender r = k.render_now();
    const TrueView* v = view_of(r, p);
    ASSERT_TRUE(v);
    fraction = v->visible_fraction();
    EXPECT_GT(fraction, 0.3);
    EXPECT_LT(fraction, 0.7);
    // Only the right half (y < 3 in the world: the image's right) is seen.
    EXPECT_GT(v->x0, 155);
    // The visible pixels are exactly the ones the id image marks.
    int marked = 0;
    for (int id : r.object_at) marked += id == p;
    EXPECT_EQ(marked, v->visible_pixels);
  }
  {
    // A low pillar (named height 0.2 m, below the camera) hides little.
    Scenario low = s;
    low.heights.named = {{"pillar", 0.2}};
    KinematicBackend k(std::move(low));
    CameraRender r = k.render_now();
    const TrueView* v = view_of(r, p);
    ASSERT_TRUE(v);
    EXPECT_GT(v->visible_fraction(), 0.9);
  }
  for (double thr : {fraction - 0.05, fraction + 0.05}) {
    Scenario t = s;
    t.detector.min_visible_fraction = thr;
    KinematicBackend k(std::move(t));
    perception::Frame f = k.capture().value();
    if (thr < fraction) {
      ASSERT_EQ(f.boxes.size(), 1u) << thr;
      EXPECT_EQ(f.boxes[0].object_class, "person");
    } else {
      EXPECT_TRUE(f.boxes.empty()) << thr;
    }
  }
}

TEST(SimCamera, LiftingTheCentreOfABoxLandsOnTheObject) {
  Scenario s = scenario_from_text(scenario_header() + R"(objects:
  - {id: p, class: person, position: [4, 3.5]}
  - {id: bag, class: bag, position: [3, 2.2], shape: {kind: box, size: [0.4, 0.3, 0.45], yaw: 0.4}}
  - {id: w, class: water, position: [2.6, 3.0]}
)");
  s.instances.erase(s.instances.begin(), s.instances.begin() + 2);  // the map's doctor and can
  make_exact(s);
  KinematicBackend k(s);
  perception::Frame f = k.capture().value();
  ASSERT_EQ(f.boxes.size(), 3u);
  for (const perception::DetectionBox& b : f.boxes) {
    int u = (b.x0 + b.x1) / 2, v = (b.y0 + b.y1) / 2;
    ASSERT_GT(f.depth_at(u, v), 0) << b.object_class;
    Eigen::Vector3d p = lift(f, u, v);
    const SimInstance* si = nullptr;
    for (const SimInstance& i : s.instances)
      if (i.object_class == b.object_class) si = &i;
    ASSERT_TRUE(si) << b.object_class;
    EXPECT_GE(p.z(), -1e-6);
    EXPECT_LE(p.z(), si->shape.height + 1e-6);
    world::Point q{p.x(), p.y()};
    if (si->shape.kind == Shape::kCylinder) {
      EXPECT_NEAR(world::distance(q, si->position), si->shape.radius, 1e-5) << b.object_class;
    } else {
      double c = std::cos(si->shape.yaw), sn = std::sin(si->shape.yaw);
      world::Point rel = q - si->position;
      double lx = std::abs(c * rel.x + sn * rel.y), ly = std::abs(-sn * rel.x + c * rel.y);
      bool on_face = (std::abs(lx - 0.2) < 1e-5 && ly <= 0.15 + 1e-5) ||
                     (std::abs(ly - 0.15) < 1e-5 && lx <= 0.2 + 1e-5);
      EXPECT_TRUE(on_face) << lx << " " << ly;
    }
  }
}

TEST(SimCamera, DetectorNoiseHasTheConfiguredRates) {
  Scenario s = scenario_from_text(scenario_header() + R"(seed: 5
detector: {miss_rate: 0.25, false_positive_rate: 0.4, box_jitter: 2}
objects:
  - {id: p, class: person, position: [4, 3.2]}
)");
  KinematicBackend k(std::move(s));
  CameraRender exact = k.render_now();
  std::vector<perception::DetectionBox> truth = k.detector().true_boxes(exact);
  ASSERT_EQ(truth.size(), 2u);  // the person and the map's doctor
  std::mt19937_64 rng(5);
  int trials = 2000, kept = 0, fps = 0, person = 0;
  double shift = 0;
  for (int i = 0; i < trials; ++i) {
    std::vector<perception::DetectionBox> boxes = k.detector().detect(exact, rng);
    for (const perception::DetectionBox& b : boxes) {
      bool real = false;
      for (const perception::DetectionBox& t : truth)
        if (t.object_class == b.object_class && std::abs(b.x0 - t.x0) < 12 &&
            std::abs(b.y1 - t.y1) < 12) {
          real = true;
          if (b.object_class == "person") shift += std::abs(b.x0 - t.x0), ++person;
        }
      if (real)
        ++kept;
      else {
        ++fps;
        for (int y = b.y0; y < b.y1; ++y)
          for (int x = b.x0; x < b.x1; ++x)
            ASSERT_LT(exact.object_at[static_cast<std::size_t>(y) * 320 + x], 0);
      }
    }
  }
  EXPECT_NEAR(kept / (2.0 * trials), 0.75, 0.03);
  EXPECT_NEAR(fps / static_cast<double>(trials), 0.4, 0.04);
  EXPECT_NEAR(shift / person, 2 * std::sqrt(2 / M_PI), 0.15);  // E|N(0, 2²)|, about (rounded)
}

TEST(SimCamera, DepthNoiseHasTheConfiguredSigma) {
  Scenario s = scenario_from_text(scenario_header() + "camera: {depth_noise: 0.02}\n");
  s.instances.clear();
  KinematicBackend k(std::move(s));
  perception::Frame f = k.capture().value();
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 0; v < 100; ++v)
    for (int u = 0; u < 320; ++u) {
      double e = f.depth_at(u, v) - 3.75;
      sum += e, sum2 += e * e, ++n;
    }
  EXPECT_NEAR(sum / n, 0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.001);
}

/// Time per frame of the shipped scenarios while driving and turning
/// (printed; the figures of runtime/backends/README.md come from this test).
/// Pitch 0 casts a floor ray per column; a pitched camera one per pixel.
TEST(SimCameraTiming, FrameTime) {
  for (const char* name : {"hospital_paper", "lab_paper", "hospital_busy"})
    for (double pitch : {0.0, 10.0}) {
      Scenario s = load_scenario_or_throw(
          testing::source_path(std::string("examples/scenarios/") + name + ".yaml"));
      s.camera.pitch_deg = pitch;
      KinematicBackend k(std::move(s));
      k.command({0.5, 0, 0.4});
      int frames = 0;
      double total = 0, render = 0;
      for (int i = 0; i < (pitch == 0 ? 200 : 40); ++i) {
        auto t0 = std::chrono::steady_clock::now();
        std::optional<perception::Frame> f = k.capture();
        auto t1 = std::chrono::steady_clock::now();
        if (f) {
          total += std::chrono::duration<double, std::milli>(t1 - t0).count();
          ++frames;
          auto t2 = std::chrono::steady_clock::now();
          CameraRender r = k.render_now();
          auto t3 = std::chrono::steady_clock::now();
          render += std::chrono::duration<double, std::milli>(t3 - t2).count();
        }
        k.step(0.05);
      }
      ASSERT_GT(frames, 0);
      std::printf(
          "[ timing ] %s, pitch %g deg: %d frames of 320x240, %.3f ms per frame "
          "(render + depth noise + detector), %.3f ms the noise-free render alone\n",
          name, pitch, frames, total / frames, render / frames);
      EXPECT_LT(total / frames, pitch == 0 ? 50.0 : 500.0);
    }
}

}  // namespace
}  // namespace vrpc::backends
