#include "runtime/control/terrain_foothold.h"

#include <cmath>
#include <vector>

namespace vrpc::control {

Eigen::Vector3d foothold_off_edges(const Eigen::Vector3d& f, const Eigen::Vector2d& dir,
                                   const GroundFn& ground, const EdgeMargins& m,
                                   std::optional<double> keep_height) {
  const double res = m.resolution;
  const int back = static_cast<int>(std::ceil((m.max_shift + m.after_nosing) / res));
  const int ahead = static_cast<int>(std::ceil((m.max_shift + m.before_riser) / res));
  // Heights along the direction: sample i is at f + (i − back)·res·dir.
  std::vector<double> h(back + ahead + 1);
  bool flat = true;
  for (int i = 0; i < static_cast<int>(h.size()); ++i) {
    const Eigen::Vector2d p = f.head<2>() + (i - back) * res * dir;
    h[i] = ground(p.x(), p.y());
    if (std::abs(h[i] - h[0]) > m.level_change) flat = false;
  }
  auto at = [&](int i) {
    return Eigen::Vector3d(f.x() + (i - back) * res * dir.x(), f.y() + (i - back) * res * dir.y(),
                           h[i]);
  };
  if (flat && (!keep_height || std::abs(h[back] - *keep_height) <= m.level_change)) return at(back);
  const int nb = static_cast<int>(std::ceil(m.after_nosing / res - 1e-9));
  const int na = static_cast<int>(std::ceil(m.before_riser / res - 1e-9));
  const int ns = static_cast<int>(std::floor(m.max_shift / res + 1e-9));
  auto ok = [&](int i) {
    if (keep_height && std::abs(h[i] - *keep_height) > m.level_change) return false;
    for (int j = i - nb; j <= i + na; ++j)
      if (std::abs(h[j] - h[i]) > m.level_change) return false;
    return true;
  };
  for (int k = 0; k <= ns; ++k) {
    if (ok(back + k)) return at(back + k);  // forward first on a tie
    if (k > 0 && ok(back - k)) return at(back - k);
  }
  if (keep_height) return foothold_off_edges(f, dir, ground, m, std::nullopt);
  return at(back);
}

}  // namespace vrpc::control
