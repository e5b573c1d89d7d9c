#include "compiler/planner/guide.h"

#include <cmath>
#include <queue>

namespace vrpc::planner {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

Guide::Guide(const Workspace& ws, double cell) : bounds_(ws.bounds()), cell_(cell) {
  nx_ = std::max(1, static_cast<int>(std::ceil(bounds_.width() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(bounds_.height() / cell_)));
  const int n = nx_ * ny_;
  free_.assign(static_cast<std::size_t>(n), 0);
  std::vector<automata::Letter> label(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    Point c = center(i);
    if (ws.valid(c)) {
      free_[static_cast<std::size_t>(i)] = 1;
      label[static_cast<std::size_t>(i)] = ws.label(c);
    }
  }
  auto passable = [&](int x, int y, int k) {
    int x2 = x + kDx[k], y2 = y + kDy[k];
    if (x2 < 0 || y2 < 0 || x2 >= nx_ || y2 >= ny_ || !free_[static_cast<std::size_t>(y2 * nx_ + x2)])
      return false;
    if (k >= 4)  // no corner cutting
      return free_[static_cast<std::size_t>(y * nx_ + x2)] && free_[static_cast<std::size_t>(y2 * nx_ + x)];
    return true;
  };
  dist_.resize(ws.props().size());
  for (std::size_t p = 0; p < ws.props().size(); ++p) {
    std::vector<float>& d = dist_[p];
    d.assign(static_cast<std::size_t>(n), kInf);
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    for (int i = 0; i < n; ++i)
      if (free_[static_cast<std::size_t>(i)] && ((label[static_cast<std::size_t>(i)] >> p) & 1))
        d[static_cast<std::size_t>(i)] = 0, pq.push({0.f, i});
    while (!pq.empty()) {
      auto [di, i] = pq.top();
      pq.pop();
      if (di > d[static_cast<std::size_t>(i)]) continue;
      int x = i % nx_, y = i / nx_;
      for (int k = 0; k < 8; ++k) {
        if (!passable(x, y, k)) continue;
        int j = (y + kDy[k]) * nx_ + (x + kDx[k]);
        float nd = di + static_cast<float>(cell_ * (k < 4 ? 1.0 : std::sqrt(2.0)));
        if (nd < d[static_cast<std::size_t>(j)]) d[static_cast<std::size_t>(j)] = nd, pq.push({nd, j});
      }
    }
  }
}

int Guide::index(Point p) const {
  int x = static_cast<int>((p.x - bounds_.min.x) / cell_);
  int y = static_cast<int>((p.y - bounds_.min.y) / cell_);
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return -1;
  return y * nx_ + x;
}

Point Guide::center(int idx) const {
  return {bounds_.min.x + (idx % nx_ + 0.5) * cell_, bounds_.min.y + (idx / nx_ + 0.5) * cell_};
}

double Guide::distance_to(std::size_t prop, Point p) const {
  int i = index(p);
  if (i < 0) return kInf;
  return dist_.at(prop)[static_cast<std::size_t>(i)];
}

Point Guide::descend(std::size_t prop, Point p, double metres) const {
  int i = index(p);
  if (i < 0 || !free_[static_cast<std::size_t>(i)]) return p;
  const std::vector<float>& d = dist_.at(prop);
  int steps = std::max(1, static_cast<int>(metres / cell_));
  bool moved = false;
  for (int s = 0; s < steps && d[static_cast<std::size_t>(i)] > 0; ++s) {
    int x = i % nx_, y = i / nx_, best = -1;
    float bd = d[static_cast<std::size_t>(i)];
    for (int k = 0; k < 8; ++k) {
      int x2 = x + kDx[k], y2 = y + kDy[k];
      if (x2 < 0 || y2 < 0 || x2 >= nx_ || y2 >= ny_) continue;
      int j = y2 * nx_ + x2;
      if (d[static_cast<std::size_t>(j)] < bd) bd = d[static_cast<std::size_t>(j)], best = j;
    }
    if (best < 0) break;
    i = best;
    moved = true;
  }
  return moved ? center(i) : p;
}

}  // namespace vrpc::planner
