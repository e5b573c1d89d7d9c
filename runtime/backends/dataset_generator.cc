#include "runtime/backends/dataset_generator.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>

#include "runtime/backends/mujoco_camera.h"
#include "runtime/backends/mujoco_scene.h"
#include "runtime/perception/image_file.h"

namespace vrpc::backends {
namespace fs = std::filesystem;
namespace {

/// One map's scene with a pool of object bodies.
struct PoolScene {
  MujocoScene scene;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  struct Body {
    int id = -1;     // MuJoCo body
    int mocap = -1;  // index into mocap_pos
    int class_index = 0;
    Shape shape;
    std::vector<std::pair<int, std::string>> geoms;  // geom id, slot
  };
  std::vector<Body> bodies;
  std::vector<int> body_class;                  // body id → class index
  std::vector<std::array<float, 4>> base_rgba;  // per geom
  std::vector<int> tinted_geoms;                // walls, obstacles, steps, floor
  ~PoolScene() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

std::unique_ptr<PoolScene> make_pool(const world::Map& map, const DatasetOptions& o) {
  auto p = std::make_unique<PoolScene>();
  SceneOptions so;
  for (std::size_t c = 0; c < o.classes.size(); ++c)
    for (int k = 0; k < o.per_class; ++k) {
      SceneObject obj;
      obj.name = "obj_" + o.classes[c] + "_" + std::to_string(k);
      obj.object_class = o.classes[c];
      obj.shape = default_shape(o.classes[c]);
      so.objects.push_back(obj);
    }
  p->scene = build_scene(map, model::A1Description{}, so);
  p->m = load_mjcf(p->scene.mjcf);
  p->d = mj_makeData(p->m);
  p->body_class.assign(p->m->nbody, -1);
  for (std::size_t i = 0; i < so.objects.size(); ++i) {
    PoolScene::Body b;
    b.id = mj_name2id(p->m, mjOBJ_BODY, so.objects[i].name.c_str());
    b.mocap = p->m->body_mocapid[b.id];
    b.class_index = static_cast<int>(i) / o.per_class;
    b.shape = so.objects[i].shape;
    p->body_class[b.id] = b.class_index;
    p->bodies.push_back(b);
  }
  for (int g = 0; g < p->m->ngeom; ++g) {
    p->base_rgba.push_back({p->m->geom_rgba[4 * g], p->m->geom_rgba[4 * g + 1],
                            p->m->geom_rgba[4 * g + 2], p->m->geom_rgba[4 * g + 3]});
    const char* name = mj_id2name(p->m, mjOBJ_GEOM, g);
    const std::string n = name ? name : "";
    const int body = p->m->geom_bodyid[g];
    if (p->body_class[body] >= 0) {
      for (PoolScene::Body& b : p->bodies)
        if (b.id == body)
          b.geoms.emplace_back(g, n.substr(n.find('/') + 1, n.rfind('/') - n.find('/') - 1));
    } else if (body == 0) {
      p->tinted_geoms.push_back(g);
    }
  }
  return p;
}

/// Whether a disc of radius r at (x, y) is clear of every solid box and inside the bounds.
bool clear(const MujocoScene& s, const world::Box2& bounds, double x, double y, double r) {
  if (x - r < bounds.min.x || y - r < bounds.min.y || x + r > bounds.max.x || y + r > bounds.max.y)
    return false;
  for (const SceneBox& b : s.boxes) {
    if (b.walkable) continue;
    SceneBox grown = b;
    grown.hx += r, grown.hy += r;
    if (grown.covers(x, y)) return false;
  }
  return true;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

}  // namespace

std::vector<LabelledBox> boxes_from_segmentation(const std::vector<int>& body, int width,
                                                 int height, const std::vector<int>& body_class,
                                                 const DatasetOptions& o) {
  std::map<int, LabelledBox> per_body;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const int b = body[static_cast<std::size_t>(v) * width + u];
      if (b < 0 || b >= static_cast<int>(body_class.size()) || body_class[b] < 0) continue;
      auto [it, fresh] = per_body.try_emplace(b);
      LabelledBox& x = it->second;
      if (fresh) x = {body_class[b], u, v, u + 1, v + 1, 0};
      x.x0 = std::min(x.x0, u), x.y0 = std::min(x.y0, v);
      x.x1 = std::max(x.x1, u + 1), x.y1 = std::max(x.y1, v + 1);
      ++x.pixels;
    }
  std::vector<LabelledBox> out;
  for (const auto& [b, x] : per_body)
    if (x.pixels >= o.min_box_pixels && x.x1 - x.x0 >= o.min_box_width &&
        x.y1 - x.y0 >= o.min_box_height)
      out.push_back(x);
  return out;
}

DatasetSummary generate_dataset(const std::vector<world::Map>& maps, const std::string& out_dir,
                                const DatasetOptions& o, const std::function<void(int)>& progress) {
  if (maps.empty()) throw std::runtime_error("data set: no map to render");
  const fs::path root = fs::absolute(out_dir);
  fs::create_directories(root / "train");
  fs::create_directories(root / "val");
  std::vector<std::unique_ptr<PoolScene>> pools;
  for (const world::Map& m : maps) pools.push_back(make_pool(m, o));
  std::vector<std::unique_ptr<MujocoCamera>> cameras;
  for (const auto& p : pools)
    cameras.push_back(
        std::make_unique<MujocoCamera>(p->m, o.intrinsics, mj_name2id(p->m, mjOBJ_BODY, "trunk")));

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> U(0, 1);
  auto uni = [&](double a, double b) { return a + (b - a) * U(rng); };
  const double half_fov = std::atan2(o.intrinsics.width / 2.0, o.intrinsics.fx);
  const std::vector<std::array<double, 3>> can_colours = {
      {0.78, 0.78, 0.78}, {0.16, 0.35, 0.78}, {0.2, 0.55, 0.25}, {0.12, 0.12, 0.13},
      {0.55, 0.55, 0.58}, {0.75, 0.75, 0.78}, {0.15, 0.3, 0.6}};
  const int val_every = o.validation_fraction > 0
                            ? std::max(2, static_cast<int>(std::lround(1 / o.validation_fraction)))
                            : 0;

  DatasetSummary sum;
  sum.boxes_per_class.assign(o.classes.size(), 0);
  const fs::path named = o.list_root.empty() ? root : fs::path(o.list_root);
  std::string train_list, val_list;
  double render_s = 0;
  for (int i = 0; i < o.images; ++i) {
    PoolScene& p = *pools[i % pools.size()];
    const world::Map& map = maps[i % maps.size()];
    mjModel* m = p.m;
    mjData* d = p.d;
    // Colours and light.
    for (int g : p.tinted_geoms) {
      if (mj_id2name(m, mjOBJ_GEOM, g) == nullptr) continue;
      const double k = uni(0.6, 1.2);
      for (int c = 0; c < 3; ++c)
        m->geom_rgba[4 * g + c] =
            static_cast<float>(std::clamp(p.base_rgba[g][c] * k * uni(0.9, 1.1), 0.0, 1.0));
    }
    for (PoolScene::Body& b : p.bodies) {
      std::map<std::string, std::array<double, 3>> slot;
      const bool can = o.classes[b.class_index] == "can";
      const auto& can_rgb =
          can_colours[static_cast<std::size_t>(U(rng) * can_colours.size()) % can_colours.size()];
      for (auto& [g, s] : b.geoms) {
        auto [it, fresh] = slot.try_emplace(s);
        if (fresh) {
          const double k = uni(0.8, 1.12);
          it->second = {k * uni(0.95, 1.05), k * uni(0.95, 1.05), k * uni(0.95, 1.05)};
        }
        for (int c = 0; c < 3; ++c) {
          const double base = can && s == "main" ? can_rgb[c] : p.base_rgba[g][c];
          m->geom_rgba[4 * g + c] = static_cast<float>(std::clamp(base * it->second[c], 0.0, 1.0));
        }
      }
      d->mocap_pos[3 * b.mocap + 2] = kHiddenObjectZ;
    }
    for (int l = 0; l < m->nlight; ++l) {
      const double k = uni(0.3, 0.9);
      for (int c = 0; c < 3; ++c) m->light_diffuse[3 * l + c] = static_cast<float>(k);
      Eigen::Vector3d dir(uni(-0.6, 0.6), uni(-0.6, 0.6), -1);
      dir.normalize();
      for (int c = 0; c < 3; ++c) m->light_dir[3 * l + c] = dir[c];
    }
    const float amb = static_cast<float>(uni(0.12, 0.45)), dif = static_cast<float>(uni(0.2, 0.55));
    for (int c = 0; c < 3; ++c)
      m->vis.headlight.ambient[c] = amb, m->vis.headlight.diffuse[c] = dif;

    // The camera: somewhere free, facing anywhere.
    double cx = 0, cy = 0;
    for (int t = 0; t < 1000; ++t) {
      cx = uni(map.bounds.min.x, map.bounds.max.x);
      cy = uni(map.bounds.min.y, map.bounds.max.y);
      if (clear(p.scene, map.bounds, cx, cy, 0.35)) break;
    }
    const double yaw = uni(-M_PI, M_PI);
    const double ground = p.scene.ground_height(cx, cy);
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(cx, cy, ground + uni(0.22, 0.4));
    base.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(uni(-0.04, 0.04), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    const Eigen::Isometry3d cam = camera_on_base(base, 0, 0, uni(-0.06, 0.15));

    // Objects in front of it.
    const int n_obj = static_cast<int>(U(rng) * (o.max_objects + 1));
    std::vector<std::pair<world::Point, double>> placed;  // centre, radius
    std::vector<int> used(p.bodies.size(), 0);
    for (int k = 0; k < n_obj; ++k) {
      const int cls =
          static_cast<int>(U(rng) * o.classes.size()) % static_cast<int>(o.classes.size());
      int bi = -1;
      for (std::size_t j = 0; j < p.bodies.size(); ++j)
        if (p.bodies[j].class_index == cls && !used[j]) {
          bi = static_cast<int>(j);
          break;
        }
      if (bi < 0) continue;
      PoolScene::Body& b = p.bodies[bi];
      const bool small = b.shape.height < 1.0;
      const double r = b.shape.bounding_radius();
      for (int t = 0; t < 30; ++t) {
        const double dist = small                             ? uni(0.7, 4.5)
                            : U(rng) < o.near_people_fraction ? uni(0.5, 1.5)
                                                              : uni(1.2, 7.0);
        const double bearing = yaw + uni(-half_fov - 0.1, half_fov + 0.1);
        const double x = cx + dist * std::cos(bearing), y = cy + dist * std::sin(bearing);
        if (!clear(p.scene, map.bounds, x, y, r + 0.02)) continue;
        bool apart = true;
        for (const auto& [q, rq] : placed)
          if (std::hypot(q.x - x, q.y - y) < r + rq + 0.1) apart = false;
        if (!apart) continue;
        used[bi] = 1;
        placed.push_back({{x, y}, r});
        d->mocap_pos[3 * b.mocap] = x;
        d->mocap_pos[3 * b.mocap + 1] = y;
        d->mocap_pos[3 * b.mocap + 2] = p.scene.ground_height(x, y);
        const double oy = uni(-M_PI, M_PI);
        d->mocap_quat[4 * b.mocap] = std::cos(oy / 2);
        d->mocap_quat[4 * b.mocap + 1] = d->mocap_quat[4 * b.mocap + 2] = 0;
        d->mocap_quat[4 * b.mocap + 3] = std::sin(oy / 2);
        break;
      }
    }
    mj_kinematics(m, d);
    mj_camlight(m, d);
    const auto t0 = std::chrono::steady_clock::now();
    MujocoCamera& camera = *cameras[i % pools.size()];
    camera.set_shadows(U(rng) < o.shadow_fraction);
    MujocoRender r = camera.render(d, cam, true);
    render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int w = o.intrinsics.width, h = o.intrinsics.height;
    const std::vector<LabelledBox> boxes = boxes_from_segmentation(r.body, w, h, p.body_class, o);

    const bool val = val_every > 0 && i % val_every == val_every - 1;
    char name[32];
    std::snprintf(name, sizeof name, "%06d", i);
    const fs::path img = root / (val ? "val" : "train") / (std::string(name) + ".png");
    perception::write_png(img.string(), r.frame.rgb, w, h);
    std::string labels;
    for (const LabelledBox& b : boxes) {
      char line[128];
      std::snprintf(line, sizeof line, "%d %.6f %.6f %.6f %.6f\n", b.class_index,
                    (b.x0 + b.x1) / 2.0 / w, (b.y0 + b.y1) / 2.0 / h, (b.x1 - b.x0) / double(w),
                    (b.y1 - b.y0) / double(h));
      labels += line;
      ++sum.boxes_per_class[b.class_index];
    }
    fs::path label = img;
    label.replace_extension(".txt");
    write_text(label, labels);
    (val ? val_list : train_list) +=
        (named / (val ? "val" : "train") / (std::string(name) + ".png")).string() + "\n";
    ++(val ? sum.validation_images : sum.train_images);
    if (progress) progress(i + 1);
  }
  write_text(root / "train.txt", train_list);
  write_text(root / "val.txt", val_list);
  std::string names;
  for (const std::string& c : o.classes) names += c + "\n";
  write_text(root / "vrpc.names", names);
  write_text(root / "vrpc.data", "classes=" + std::to_string(o.classes.size()) +
                                     "\ntrain=" + (named / "train.txt").string() +
                                     "\nvalid=" + (named / "val.txt").string() +
                                     "\nnames=" + (named / "vrpc.names").string() +
                                     "\nbackup=" + (named / "backup").string() + "\n");
  fs::create_directories(root / "backup");
  sum.render_ms = o.images ? 1000 * render_s / o.images : 0;
  return sum;
}

}  // namespace vrpc::backends
