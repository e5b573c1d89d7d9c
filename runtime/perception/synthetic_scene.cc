#include "runtime/perception/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "runtime/perception/pinhole.h"

namespace vrpc::perception {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Smallest t > 0 where o + t d hits the cylinder (side or top cap).
double hit_cylinder(const SceneCylinder& c, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = kInf;
  const double ox = o.x() - c.centre.x(), oy = o.y() - c.centre.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = 2 * (ox * d.x() + oy * d.y());
  const double cc = ox * ox + oy * oy - c.radius * c.radius;
  if (a > 1e-12) {
    const double disc = b * b - 4 * a * cc;
    if (disc >= 0) {
      const double s = std::sqrt(disc);
      for (double t : {(-b - s) / (2 * a), (-b + s) / (2 * a)}) {
        const double z = o.z() + t * d.z();
        if (t > 1e-6 && z >= c.z0 && z <= c.z1) {
          best = std::min(best, t);
          break;
        }
      }
    }
  }
  for (double zc : {c.z1, c.z0}) {
    if (std::abs(d.z()) < 1e-12) break;
    const double t = (zc - o.z()) / d.z();
    if (t <= 1e-6 || t >= best) continue;
    const double x = ox + t * d.x(), y = oy + t * d.y();
    if (x * x + y * y <= c.radius * c.radius) best = t;
  }
  return best;
}

/// Smallest t > 0 where o + t d enters the box (slab method).
double hit_box(const SceneBox& bx, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 1e-6, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < bx.min[i] || o[i] > bx.max[i]) return kInf;
      continue;
    }
    double a = (bx.min[i] - o[i]) / d[i], b = (bx.max[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return kInf;
  }
  return t0;
}

}  // namespace

Eigen::Isometry3d camera_pose(const Eigen::Vector3d& eye, double yaw, double pitch) {
  // Optical frame: z forward, x right, y down.
  const Eigen::Vector3d fwd(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                            -std::sin(pitch));
  const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0);
  const Eigen::Vector3d down = fwd.cross(right);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = right;
  t.linear().col(1) = down;
  t.linear().col(2) = fwd;
  t.translation() = eye;
  return t;
}

Frame render(const SyntheticScene& scene, const Eigen::Isometry3d& world_from_camera, double time,
             const RenderOptions& options) {
  Frame f;
  f.time = time;
  f.intrinsics = options.intrinsics;
  f.world_from_camera = world_from_camera;
  const CameraIntrinsics& k = f.intrinsics;
  f.depth.assign(static_cast<std::size_t>(k.width) * k.height, 0.0f);
  const std::size_t shapes = scene.cylinders.size() + scene.boxes.size();
  struct Rect {
    int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1,
        y1 = -1, pixels = 0;
  };
  std::vector<Rect> rects(shapes);
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> noise(0.0, options.depth_noise);
  const Eigen::Vector3d o = world_from_camera.translation();
  const Eigen::Matrix3d r = world_from_camera.linear();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      // Direction with unit optical z, so t is the depth along the optical axis.
      const Eigen::Vector3d d = r * unproject(k, u, v, 1.0);
      double best = kInf;
      int hit = -1;
      if (d.z() < -1e-12) best = -o.z() / d.z();  // the floor z = 0
      for (std::size_t i = 0; i < scene.cylinders.size(); ++i) {
        const double t = hit_cylinder(scene.cylinders[i], o, d);
        if (t < best) best = t, hit = static_cast<int>(i);
      }
      for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
        const double t = hit_box(scene.boxes[i], o, d);
        if (t < best) best = t, hit = static_cast<int>(scene.cylinders.size() + i);
      }
      if (!std::isfinite(best)) continue;
      double z = best;
      if (options.depth_noise > 0) z += noise(rng);
      if (!valid_depth(k, z)) continue;
      f.depth[static_cast<std::size_t>(v) * k.width + u] = static_cast<float>(z);
      if (hit >= 0) {
        Rect& rc = rects[hit];
        rc.x0 = std::min(rc.x0, u), rc.y0 = std::min(rc.y0, v);
        rc.x1 = std::max(rc.x1, u), rc.y1 = std::max(rc.y1, v);
        ++rc.pixels;
      }
    }
  }
  for (std::size_t i = 0; i < shapes; ++i) {
    const std::string& cls = i < scene.cylinders.size()
                                 ? scene.cylinders[i].object_class
                                 : scene.boxes[i - scene.cylinders.size()].object_class;
    const Rect& rc = rects[i];
    if (cls.empty() || rc.pixels < options.min_box_pixels) continue;
    DetectionBox b;
    b.object_class = cls;
    b.score = 0.9;
    b.x0 = std::max(0, rc.x0 - options.box_padding);
    b.y0 = std::max(0, rc.y0 - options.box_padding);
    b.x1 = std::min(k.width, rc.x1 + 1 + options.box_padding);
    b.y1 = std::min(k.height, rc.y1 + 1 + options.box_padding);
    f.boxes.push_back(b);
  }
  return f;
}

}  // namespace vrpc::perception
