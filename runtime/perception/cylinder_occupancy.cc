#include "runtime/perception/cylinder_occupancy.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace vrpc::perception {
namespace {

struct Bin {
  Eigen::Vector2d centre;  ///< mean floor position of the bin's points
  int count = 0;
};

struct Best {
  Eigen::Vector2d seed;
  std::optional<Eigen::Vector2d> viewpoint;
  Eigen::Vector2d centre;
  int inside = -1;
  double far = 0;    ///< distance from the viewpoint (0 without one)
  double dist2 = 0;  ///< squared distance to the seed
  void offer(const Eigen::Vector2d& c, int n) {
    const double d2 = (c - seed).squaredNorm();
    const double f = viewpoint ? (c - *viewpoint).norm() : 0.0;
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
  // Bin the points that lie within the cylinder's height band.
  const double cell = config.fine_step / 2;
  std::map<std::pair<long, long>, Bin> grid;
  for (const auto& p : points) {
    if (p.z() < 0 || p.z() > config.height) continue;
    Bin& b = grid[{std::lround((p.x() - seed.x()) / cell), std::lround((p.y() - seed.y()) / cell)}];
    b.centre += p.head<2>();
    ++b.count;
  }
  std::vector<Bin> bins;
  bins.reserve(grid.size());
  for (auto& [key, b] : grid) {
    b.centre /= b.count;
    bins.push_back(b);
  }
  const double r = config.radius + config.margin;
  const double r2 = r * r;
  Best best;
  best.seed = seed;
  best.viewpoint = viewpoint;
  search(bins, seed, config.search_radius, config.coarse_step, r2, best);
  const Eigen::Vector2d coarse = best.centre;
  search(bins, coarse, config.coarse_step, config.fine_step, r2, best);
  fit.centre = best.centre;
  fit.inside = best.inside;
  return fit;
}

}  // namespace vrpc::perception
