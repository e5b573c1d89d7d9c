#include "runtime/perception/cylinder_occupancy.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace vrpc::perception {
namespace {

struct Bin {
  Eigen::Vector2d centre;  ///< mean floor position of the bin's points
  int count = 0;
};

struct Best {
  Eigen::Vector2d seed = Eigen::Vector2d::Zero();
  bool has_view = false;
  Eigen::Vector2d view = Eigen::Vector2d::Zero();  ///< the viewpoint when has_view
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  int inside = -1;
  double far = 0;    ///< distance from the viewpoint (0 without one)
  double dist2 = 0;  ///< squared distance to the seed
  void offer(const Eigen::Vector2d& c, int n) {
    const double d2 = (c - seed).squaredNorm();
    const double f = has_view ? (c - view).norm() : 0.0;
    bool better = n > inside;
    if (n == inside) {
      if (f > far + 1e-9)
        better = true;
      else if (f > far - 1e-9)
        better = d2 < dist2;
    }
    if (better) centre = c, inside = n, far = f, dist2 = d2;
  }
};

/// Points within the height band and within `reach` (per axis) of `around`,
/// binned on a grid of `cell` metres (bin position: the mean of its points).
std::vector<Bin> bin_points(const std::vector<Eigen::Vector3d>& points,
                            const Eigen::Vector2d& around, double reach, double cell,
                            double height) {
  std::unordered_map<std::uint64_t, std::size_t> index;
  std::vector<Bin> bins;
  for (const auto& p : points) {
    if (p.z() < 0 || p.z() > height) continue;
    const Eigen::Vector2d d = p.head<2>() - around;
    if (std::abs(d.x()) > reach || std::abs(d.y()) > reach) continue;
    const auto ix = static_cast<std::uint32_t>(std::lround(d.x() / cell) + (1 << 30));
    const auto iy = static_cast<std::uint32_t>(std::lround(d.y() / cell) + (1 << 30));
    const std::uint64_t key = (static_cast<std::uint64_t>(ix) << 32) | iy;
    auto [it, fresh] = index.try_emplace(key, bins.size());
    if (fresh) bins.push_back({Eigen::Vector2d::Zero(), 0});
    Bin& b = bins[it->second];
    b.centre += p.head<2>();
    ++b.count;
  }
  for (Bin& b : bins) b.centre /= b.count;
  return bins;
}

int count_inside(const std::vector<Bin>& bins, const Eigen::Vector2d& c, double r2) {
  int n = 0;
  for (const Bin& b : bins)
    if ((b.centre - c).squaredNorm() <= r2) n += b.count;
  return n;
}

void search(const std::vector<Bin>& bins, const Eigen::Vector2d& around, double half, double step,
            double r2, Best& best) {
  const int k = static_cast<int>(std::floor(half / step + 1e-9));
  for (int i = -k; i <= k; ++i)
    for (int j = -k; j <= k; ++j) {
      const Eigen::Vector2d c = around + Eigen::Vector2d(i * step, j * step);
      best.offer(c, count_inside(bins, c, r2));
    }
}

}  // namespace

CylinderFit fit_cylinder(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector2d& seed,
                         const CylinderConfig& config,
                         const std::optional<Eigen::Vector2d>& viewpoint) {
  CylinderFit fit;
  fit.centre = seed;
  fit.total = static_cast<int>(points.size());
  if (points.empty()) return fit;
  const double r = config.radius + config.margin;
  const bool has_view = viewpoint.has_value();
  const Eigen::Vector2d view = viewpoint.value_or(Eigen::Vector2d::Zero());
  Best best{seed, has_view, view, seed, -1, 0, 0};
  // Levels: the coarse grid over the whole search square, then grids 4× finer
  // over ±(previous step) around the best so far, down to fine_step. Each
  // level counts points binned at half its step, near the searched square.
  Eigen::Vector2d around = seed;
  double half = config.search_radius;
  double step = std::max(config.coarse_step, config.fine_step);
  for (;;) {
    const std::vector<Bin> bins = bin_points(points, around, half + r, step / 2, config.height);
    // Counts of different levels use different bins: compare within a level.
    best = Best{seed, has_view, view, around, -1, 0, 0};
    search(bins, around, half, step, r * r, best);
    if (step <= config.fine_step * (1 + 1e-9)) break;
    around = best.centre;
    half = step;
    step = std::max(config.fine_step, step / 4);
  }
  fit.centre = best.centre;
  fit.inside = best.inside;
  return fit;
}

}  // namespace vrpc::perception
