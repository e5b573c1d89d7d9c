#include "tests/support/reach_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace vrpc::gen {

ReachGrid::ReachGrid(const world::World& world, double resolution)
    : world_(world), res_(resolution) {
  const world::Box2& b = world.map().bounds;
  w_ = std::max(1, static_cast<int>(b.width() / res_));
  h_ = std::max(1, static_cast<int>(b.height() / res_));
  cell_.assign(static_cast<std::size_t>(w_) * h_, kUnknown);
  world::Point s = world.start();
  int sc = std::clamp(static_cast<int>((s.x - b.min.x) / res_), 0, w_ - 1);
  int sr = std::clamp(static_cast<int>((s.y - b.min.y) / res_), 0, h_ - 1);
  std::deque<std::pair<int, int>> queue;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      int c = sc + dc, r = sr + dr;
      if (c < 0 || r < 0 || c >= w_ || r >= h_) continue;
      if (free(centre(c, r)) && world.is_motion_free(s, centre(c, r))) {
        cell_[static_cast<std::size_t>(r) * w_ + c] = kReached;
        queue.push_back({c, r});
      }
    }
  while (!queue.empty()) {
    auto [c, r] = queue.front();
    queue.pop_front();
    const int dc[] = {1, -1, 0, 0}, dr[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      int nc = c + dc[k], nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= w_ || nr >= h_) continue;
      std::uint8_t& st = cell_[static_cast<std::size_t>(nr) * w_ + nc];
      if (st != kUnknown) continue;
      st = free(centre(nc, nr)) ? kReached : kBlocked;
      if (st == kReached) queue.push_back({nc, nr});
    }
  }
}

world::Point ReachGrid::centre(int c, int r) const {
  const world::Box2& b = world_.map().bounds;
  return {b.min.x + (c + 0.5) * res_, b.min.y + (r + 0.5) * res_};
}

bool ReachGrid::free(world::Point p) const {
  return world_.is_free(p);
}

bool ReachGrid::reachable(world::Point p) const {
  if (!free(p)) return false;
  const world::Box2& b = world_.map().bounds;
  int c0 = static_cast<int>(std::floor((p.x - b.min.x) / res_ - 0.5));
  int r0 = static_cast<int>(std::floor((p.y - b.min.y) / res_ - 0.5));
  for (int r = r0; r <= r0 + 1; ++r)
    for (int c = c0; c <= c0 + 1; ++c) {
      if (c < 0 || r < 0 || c >= w_ || r >= h_) continue;
      if (cell_[static_cast<std::size_t>(r) * w_ + c] == kReached &&
          world_.is_motion_free(centre(c, r), p))
        return true;
    }
  return false;
}

ReachGrid::Count ReachGrid::count(const world::Box2& box) const {
  Count n;
  const world::Box2& b = world_.map().bounds;
  int c0 = std::max(0, static_cast<int>(std::floor((box.min.x - b.min.x) / res_ - 0.5)));
  int c1 = std::min(w_ - 1, static_cast<int>(std::ceil((box.max.x - b.min.x) / res_ - 0.5)));
  int r0 = std::max(0, static_cast<int>(std::floor((box.min.y - b.min.y) / res_ - 0.5)));
  int r1 = std::min(h_ - 1, static_cast<int>(std::ceil((box.max.y - b.min.y) / res_ - 0.5)));
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      world::Point p = centre(c, r);
      if (!box.contains(p)) continue;
      std::uint8_t st = cell_[static_cast<std::size_t>(r) * w_ + c];
      if (st == kReached)
        ++n.reached;
      else if (st == kUnknown && free(p))
        ++n.unreached;
    }
  return n;
}

}  // namespace vrpc::gen
