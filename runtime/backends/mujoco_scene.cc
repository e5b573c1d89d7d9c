#include "runtime/backends/mujoco_scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "runtime/backends/object_appearance.h"
#include "runtime/model/mjcf.h"

namespace vrpc::backends {
namespace {

/// The oriented rectangle of a 4-vertex rectangle, else the axis-aligned bounding box.
SceneBox footprint(const world::Polygon& poly) {
  SceneBox b;
  if (poly.size() == 4) {
    const world::Point e0 = poly[1] - poly[0], e1 = poly[2] - poly[1];
    const world::Point e2 = poly[3] - poly[2], e3 = poly[0] - poly[3];
    const double l0 = world::norm(e0), l1 = world::norm(e1);
    const bool rect = l0 > 0 && l1 > 0 && std::abs(world::dot(e0, e1)) < 1e-6 * l0 * l1 &&
                      world::norm(e0 + e2) < 1e-6 * l0 && world::norm(e1 + e3) < 1e-6 * l1;
    if (rect) {
      const world::Point c = 0.5 * (poly[0] + poly[2]);
      b.cx = c.x, b.cy = c.y;
      b.hx = l0 / 2, b.hy = l1 / 2;
      b.yaw = std::atan2(e0.y, e0.x);
      return b;
    }
  }
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const world::Point& p : poly) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  b.cx = (x0 + x1) / 2, b.cy = (y0 + y1) / 2, b.hx = (x1 - x0) / 2, b.hy = (y1 - y0) / 2;
  return b;
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

}  // namespace

bool SceneBox::covers(double x, double y) const {
  const double dx = x - cx, dy = y - cy;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double u = c * dx + s * dy, v = -s * dx + c * dy;
  return std::abs(u) <= hx && std::abs(v) <= hy;
}

double MujocoScene::ground_height(double x, double y) const {
  double h = 0;
  for (const SceneBox& b : boxes)
    if (b.walkable && b.z1 > h && b.covers(x, y)) h = b.z1;
  return h;
}

MujocoScene build_scene(const world::Map& map, const model::A1Description& desc,
                        const SceneOptions& opt) {
  MujocoScene scene;
  int n = 0;
  for (const world::Wall& w : map.walls) {
    SceneBox b = footprint(w.polygon);
    b.name = "wall_" + std::to_string(n++);
    b.z1 = opt.wall_height;
    scene.boxes.push_back(b);
  }
  n = 0;
  for (const world::Obstacle& o : map.obstacles) {
    SceneBox b = footprint(o.polygon);
    b.name = "obstacle_" + std::to_string(n++);
    b.z1 = 1.0;
    scene.boxes.push_back(b);
  }
  if (map.occupancy) {
    // Blocked cells as wall boxes, unless the image is raw speckle.
    const std::vector<world::Box2> rects = map.occupancy->blocked_rectangles();
    if (rects.size() <= opt.max_grid_boxes) {
      n = 0;
      for (const world::Box2& q : rects) {
        SceneBox b;
        b.name = "grid_" + std::to_string(n++);
        b.cx = (q.min.x + q.max.x) / 2, b.cy = (q.min.y + q.max.y) / 2;
        b.hx = q.width() / 2, b.hy = q.height() / 2;
        b.z1 = opt.wall_height;
        scene.boxes.push_back(b);
      }
    }
  }
  std::map<int, double> rise_to;  // level → rise of the flight that reaches it
  n = 0;
  for (const world::TerrainArea& t : map.terrain) {
    if (t.kind != world::TerrainKind::kStairs) continue;
    const double rise = t.rise > 0 ? t.rise : std::clamp(t.step_height, 0.08, 0.10);
    const int steps = std::max(1, static_cast<int>(std::ceil(rise / opt.max_step_height - 1e-9)));
    const double h = rise / steps;
    rise_to[t.to_level] = rise;
    // Extent of the area along the ascent (u) and across it (w).
    const world::Point u{std::cos(t.up_yaw), std::sin(t.up_yaw)};
    const world::Point w{-u.y, u.x};
    double s0 = 1e300, s1 = -1e300, w0 = 1e300, w1 = -1e300;
    for (const world::Point& p : t.polygon) {
      s0 = std::min(s0, world::dot(p, u)), s1 = std::max(s1, world::dot(p, u));
      w0 = std::min(w0, world::dot(p, w)), w1 = std::max(w1, world::dot(p, w));
    }
    const double tread = (s1 - s0) / steps;
    auto add = [&](const std::string& name, double a, double b, double top) {
      SceneBox box;
      box.name = name;
      const double sc = (a + b) / 2, wc = (w0 + w1) / 2;
      box.cx = sc * u.x + wc * w.x;
      box.cy = sc * u.y + wc * w.y;
      box.hx = (b - a) / 2;
      box.hy = (w1 - w0) / 2;
      box.yaw = t.up_yaw;
      box.z1 = top;
      box.walkable = true;
      scene.boxes.push_back(box);
    };
    const std::string base = "stairs" + std::to_string(n++) + "_";
    for (int k = 1; k <= steps; ++k)
      add(base + "step" + std::to_string(k), s0 + (k - 1) * tread, s0 + k * tread, k * h);
    add(base + "landing", s1, s1 + opt.landing_length, rise);
  }
  n = 0;
  for (const world::Region& r : map.regions) {
    if (r.level <= 0) continue;
    double top = 0;
    for (int l = 1; l <= r.level; ++l) top += rise_to.count(l) ? rise_to[l] : 0;
    if (top <= 0) continue;
    SceneBox b = footprint(r.polygon);
    b.name = "level" + std::to_string(r.level) + "_" + std::to_string(n++);
    b.z1 = top;
    b.walkable = true;
    scene.boxes.push_back(b);
  }

  scene.start = map.robot.start;
  scene.start_ground = scene.ground_height(scene.start.x, scene.start.y);

  std::string xml = model::to_mjcf(desc);
  std::ostringstream geoms;
  for (const SceneBox& b : scene.boxes) {
    geoms << "    <geom name=\"" << b.name << "\" type=\"box\" pos=\"" << num(b.cx) << " "
          << num(b.cy) << " " << num((b.z0 + b.z1) / 2) << "\" size=\"" << num(b.hx) << " "
          << num(b.hy) << " " << num((b.z1 - b.z0) / 2) << "\" euler=\"0 0 " << num(b.yaw)
          << "\" contype=\"1\" conaffinity=\"1\" rgba=\""
          << (b.walkable ? "0.6 0.55 0.5 1" : "0.7 0.7 0.75 1") << "\"/>\n";
  }
  for (const SceneObject& o : opt.objects)
    geoms << object_body_mjcf(o.name, object_appearance(o.object_class, o.shape, o.colour), 0, 0,
                              kHiddenObjectZ, kObjectGeomGroup);
  // After the floor plane of the robot's model.
  const std::size_t floor = xml.find("<geom name=\"floor\"");
  const std::size_t eol = xml.find('\n', floor);
  xml.insert(eol + 1, geoms.str());
  // The simulator step.
  const std::size_t ts = xml.find("timestep=\"");
  const std::size_t ts_end = xml.find('"', ts + 10);
  xml.replace(ts + 10, ts_end - ts - 10, num(opt.timestep));
  // Offscreen rendering (mujoco_camera.h): buffer size and a soft headlight.
  const std::size_t option_end = xml.find('\n', xml.find("<option "));
  xml.insert(option_end + 1, "  <visual>\n    <global offwidth=\"" +
                                 std::to_string(opt.offscreen_width) + "\" offheight=\"" +
                                 std::to_string(opt.offscreen_height) +
                                 "\"/>\n    <headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.4 0.4 "
                                 "0.4\" specular=\"0 0 0\"/>\n  </visual>\n");
  scene.mjcf = std::move(xml);
  return scene;
}

mjModel_* load_mjcf(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "vrpc_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the in-memory model file");
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo rejected the scene: ") + err);
  return m;
}

world::Map test_map(bool stairs, int steps, double step_height) {
  world::Map m;
  m.name = stairs ? "gait-test stairs" : "gait-test flat";
  m.bounds = {{-5, -6}, {35, 6}};
  m.robot.start = {0, 0, 0};
  if (stairs) {
    const double x0 = 1.5, tread = 0.30, x1 = x0 + steps * tread;
    world::TerrainArea t;
    t.kind = world::TerrainKind::kStairs;
    t.name = "stairs";
    t.polygon = {{x0, -1}, {x1, -1}, {x1, 1}, {x0, 1}};
    t.rise = steps * step_height;
    t.step_height = step_height;
    t.up_yaw = 0;
    m.terrain.push_back(t);
    world::Region top;
    top.name = "top";
    top.level = 1;
    top.polygon = {{x1, -1}, {x1 + 20, -1}, {x1 + 20, 1}, {x1, 1}};
    m.regions.push_back(top);
  }
  return m;
}

}  // namespace vrpc::backends
