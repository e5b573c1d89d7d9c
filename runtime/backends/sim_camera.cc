#include "runtime/backends/sim_camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vrpc::backends {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

/// The first surface along a camera ray, in depth z along the optical axis.
/// The ray's point at depth z is k·z along the floor ray and at height
/// cam_h + dz·z. Returns the depth (kInf: no surface) and the object hit.
struct RayHit {
  double z = kInf;
  int object = -1;
  Surface surface = Surface::kFloor;
};

/// Where the ray meets prism interval iv (kInf: it does not, or it meets the
/// floor first). inv_k = 1 / k.
inline double prism_hit(const PrismInterval& iv, double inv_k, double cam_h, double dz) {
  double z_in = iv.s_in * inv_k;
  double h_in = cam_h + dz * z_in;
  if (h_in >= 0 && h_in <= iv.height) return z_in;  // the side face
  if (h_in > iv.height && dz < 0) {                 // from above: the top face
    double z_top = (iv.height - cam_h) / dz;
    if (z_top <= iv.s_out * inv_k) return z_top;
  }
  return kInf;
}

/// The nearest hit among sorted intervals and the floor.
inline RayHit first_hit(const std::vector<PrismInterval>& ivs, double inv_k, double cam_h,
                        double dz) {
  RayHit best;
  if (dz < 0) best.z = -cam_h / dz;  // the floor
  for (const PrismInterval& iv : ivs) {
    if (iv.s_in * inv_k >= best.z) break;  // sorted by s_in: nothing nearer follows
    double z = prism_hit(iv, inv_k, cam_h, dz);
    if (z < best.z) best = {z, iv.object, iv.surface};
  }
  return best;
}

}  // namespace

perception::CameraIntrinsics intrinsics_of(const CameraModel& model) {
  perception::CameraIntrinsics in;
  in.width = model.width;
  in.height = model.height_px;
  in.fx = 0.5 * model.width / std::tan(0.5 * model.hfov_deg * kPi / 180);
  in.fy = in.fx;
  in.cx = 0.5 * model.width;
  in.cy = 0.5 * model.height_px;
  in.min_range = model.min_range;
  in.max_range = model.max_range;
  return in;
}

SimCamera::SimCamera(const CameraModel& model, const PrismScene& scene)
    : model_(model), scene_(scene), intr_(intrinsics_of(model)) {}

Eigen::Isometry3d SimCamera::world_from_camera(const world::Pose2& base) const {
  double c = std::cos(base.yaw), s = std::sin(base.yaw);
  double p = model_.pitch_deg * kPi / 180, cp = std::cos(p), sp = std::sin(p);
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(s, -c, 0);               // x: right of the heading
  r.col(1) = Eigen::Vector3d(-sp * c, -sp * s, -cp);  // y: down (tilted back when pitched)
  r.col(2) = Eigen::Vector3d(cp * c, cp * s, -sp);    // z: forward (tilted down)
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() =
      Eigen::Vector3d(base.x + model_.forward * c, base.y + model_.forward * s, model_.height);
  return t;
}

CameraRender SimCamera::render(const world::Pose2& base, double time, std::mt19937_64* rng) const {
  const int w = intr_.width, h = intr_.height;
  CameraRender out;
  perception::Frame& f = out.frame;
  f.time = time;
  f.intrinsics = intr_;
  f.world_from_camera = world_from_camera(base);
  f.depth.assign(static_cast<std::size_t>(w) * h, 0.0f);
  out.object_at.assign(static_cast<std::size_t>(w) * h, -1);

  const Eigen::Matrix3d& r = f.world_from_camera.linear();
  const world::Point origin{f.world_from_camera.translation().x(),
                            f.world_from_camera.translation().y()};
  const double cam_h = model_.height;
  const double zmin = intr_.min_range, zmax = intr_.max_range;

  // Per-object pixel counts and boxes, indexed by object index.
  int max_index = -1;
  for (const PlacedObject& o : scene_.objects()) max_index = std::max(max_index, o.index);
  std::vector<TrueView> views(static_cast<std::size_t>(max_index + 1));
  for (std::size_t i = 0; i < views.size(); ++i) {
    views[i].object = static_cast<int>(i);
    views[i].x0 = w, views[i].y0 = h, views[i].x1 = 0, views[i].y1 = 0;
  }
  std::vector<std::array<std::uint8_t, 3>> colour_of(views.size());
  for (const PlacedObject& o : scene_.objects()) colour_of[o.index] = o.colour;
  if (model_.rgb) f.rgb.assign(static_cast<std::size_t>(w) * h * 3, 0);
  // Flat colours by surface, darker with distance; the floor a 1 m checker.
  auto shade = [&](std::size_t px, int u, int v, const RayHit& hit) {
    std::array<double, 3> c{160, 190, 230};  // nothing: the sky
    if (hit.z < kInf) {
      switch (hit.surface) {
        case Surface::kWall:
          c = {225, 222, 210};
          break;
        case Surface::kObstacle:
          c = {150, 110, 70};
          break;
        case Surface::kGrid:
          c = {205, 205, 200};
          break;
        case Surface::kObject: {
          const auto& oc = colour_of[hit.object];
          c = {double(oc[0]), double(oc[1]), double(oc[2])};
          break;
        }
        case Surface::kFloor: {
          Eigen::Vector3d p =
              f.world_from_camera * Eigen::Vector3d((u + 0.5 - intr_.cx) / intr_.fx * hit.z,
                                                    (v + 0.5 - intr_.cy) / intr_.fy * hit.z, hit.z);
          bool dark =
              (static_cast<long>(std::floor(p.x())) + static_cast<long>(std::floor(p.y()))) & 1;
          c = dark ? std::array<double, 3>{95, 95, 105} : std::array<double, 3>{125, 125, 135};
          break;
        }
      }
      double fade = 1 / (1 + 0.05 * hit.z);
      for (double& x : c) x *= fade;
    }
    for (int i = 0; i < 3; ++i) f.rgb[3 * px + i] = static_cast<std::uint8_t>(std::lround(c[i]));
  };
  auto record = [&](int u, int v, const RayHit& hit, const std::vector<PrismInterval>& ivs,
                    double inv_k, double dz) {
    // Unoccluded projection: each object alone with the floor (an object
    // stands on the floor, so the floor never hides it).
    for (const PrismInterval& iv : ivs)
      if (iv.object >= 0 && prism_hit(iv, inv_k, cam_h, dz) < kInf)
        ++views[iv.object].projected_pixels;
    std::size_t px = static_cast<std::size_t>(v) * w + u;
    if (model_.rgb) shade(px, u, v, hit);
    if (hit.z == kInf || hit.z < zmin || hit.z > zmax) return;
    f.depth[px] = static_cast<float>(hit.z);
    if (hit.object >= 0) {
      out.object_at[px] = hit.object;
      TrueView& tv = views[hit.object];
      ++tv.visible_pixels;
      tv.x0 = std::min(tv.x0, u), tv.x1 = std::max(tv.x1, u + 1);
      tv.y0 = std::min(tv.y0, v), tv.y1 = std::max(tv.y1, v + 1);
    }
  };
  auto by_entry = [](const PrismInterval& a, const PrismInterval& b) { return a.s_in < b.s_in; };

  std::vector<PrismInterval> ivs;
  ivs.reserve(64);
  // An interval up to this far along the floor can still lie within max range.
  if (model_.pitch_deg == 0) {
    for (int u = 0; u < w; ++u) {
      double xn = (u + 0.5 - intr_.cx) / intr_.fx;
      // Direction of (xn, yn, 1) on the floor: the same for every row.
      Eigen::Vector3d dir = r * Eigen::Vector3d(xn, 0, 1);
      double k = std::hypot(dir.x(), dir.y());
      world::Point d{dir.x() / k, dir.y() / k};
      ivs.clear();
      scene_.cast(origin, d, zmax * k * 1.0001, ivs);
      std::sort(ivs.begin(), ivs.end(), by_entry);
      double inv_k = 1 / k;
      for (int v = 0; v < h; ++v) {
        double dz = -(v + 0.5 - intr_.cy) / intr_.fy;
        record(u, v, first_hit(ivs, inv_k, cam_h, dz), ivs, inv_k, dz);
      }
    }
  } else {
    // Per column, the rays' headings on the floor move monotonically from
    // the top row to the bottom one while the rays point forward: the
    // prisms that can matter are the ones in that wedge.
    PrismScene::Candidates cands;
    const Eigen::Vector3d fwd = r.col(2);
    for (int u = 0; u < w; ++u) {
      double xn = (u + 0.5 - intr_.cx) / intr_.fx;
      Eigen::Vector3d top = r * Eigen::Vector3d(xn, (0.5 - intr_.cy) / intr_.fy, 1);
      Eigen::Vector3d bottom = r * Eigen::Vector3d(xn, (h - 0.5 - intr_.cy) / intr_.fy, 1);
      double fwd_norm = std::hypot(fwd.x(), fwd.y());
      auto ahead = [&](const Eigen::Vector3d& d) {
        return d.x() * fwd.x() + d.y() * fwd.y() > 1e-6 * fwd_norm;
      };
      bool wedge = fwd_norm > 1e-9 && ahead(top) && ahead(bottom);
      if (wedge) {
        double k_max = std::max(std::hypot(top.x(), top.y()), std::hypot(bottom.x(), bottom.y()));
        scene_.candidates(origin, std::atan2(top.y(), top.x()), std::atan2(bottom.y(), bottom.x()),
                          zmax * k_max * 1.0001, cands);
      }
      for (int v = 0; v < h; ++v) {
        double yn = (v + 0.5 - intr_.cy) / intr_.fy;
        Eigen::Vector3d dir = r * Eigen::Vector3d(xn, yn, 1);
        double k = std::hypot(dir.x(), dir.y());
        ivs.clear();
        if (k > 1e-9) {
          world::Point d{dir.x() / k, dir.y() / k};
          if (wedge)
            scene_.cast(origin, d, zmax * k * 1.0001, cands, ivs);
          else
            scene_.cast(origin, d, zmax * k * 1.0001, ivs);
          std::sort(ivs.begin(), ivs.end(), by_entry);
        }
        double inv_k = k > 1e-9 ? 1 / k : kInf;
        record(u, v, first_hit(ivs, inv_k, cam_h, dir.z()), ivs, inv_k, dir.z());
      }
    }
  }

  if (rng && model_.depth_noise > 0) {
    // Per pixel, the sum of four uniform 16-bit numbers from one draw of a
    // SplitMix64 stream seeded by `rng` (Irwin–Hall: σ exact, tails cut at
    // 3.46σ): a twentieth of the cost of std::normal_distribution.
    std::uint64_t state = (*rng)();
    const double scale = model_.depth_noise * std::sqrt(3.0) / 65536.0;
    for (float& z : f.depth) {
      state += 0x9e3779b97f4a7c15ULL;
      std::uint64_t x = state;
      x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
      x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
      x ^= x >> 31;
      if (z <= 0) continue;
      double sum = static_cast<double>((x & 0xffff) + ((x >> 16) & 0xffff) + ((x >> 32) & 0xffff) +
                                       (x >> 48));
      z = std::max(0.0f, static_cast<float>(z + (sum - 131070.0) * scale));
    }
  }
  for (TrueView& tv : views)
    if (tv.projected_pixels > 0) {
      if (tv.visible_pixels == 0) tv.x0 = tv.y0 = tv.x1 = tv.y1 = 0;
      out.views.push_back(tv);
    }
  return out;
}

}  // namespace vrpc::backends
