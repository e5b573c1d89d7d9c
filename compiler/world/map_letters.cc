#include "compiler/world/map_letters.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <set>

namespace vrpc::world {

MapLetters map_letters(const TaskLabeling& lab, double grid) {
  const World& w = lab.world();
  MapLetters out;
  out.grid = grid;
  const Point s = w.start();
  out.start = lab.label_at(s);
  std::set<Label> seen{out.start};
  const Box2& b = w.map().bounds;
  const int cols = std::max(1, static_cast<int>(b.width() / grid));
  const int rows = std::max(1, static_cast<int>(b.height() / grid));
  auto centre = [&](int c, int r) {
    return Point{b.min.x + (c + 0.5) * grid, b.min.y + (r + 0.5) * grid};
  };
  // 0 unknown, 1 free and reached, 2 blocked.
  std::vector<std::uint8_t> cell(static_cast<std::size_t>(cols) * rows, 0);
  std::deque<std::pair<int, int>> queue;
  auto reach = [&](int c, int r) {
    cell[static_cast<std::size_t>(r) * cols + c] = 1;
    seen.insert(lab.label_at(centre(c, r)));
    queue.push_back({c, r});
  };
  if (w.is_free(s)) {
    const int sc = std::clamp(static_cast<int>((s.x - b.min.x) / grid), 0, cols - 1);
    const int sr = std::clamp(static_cast<int>((s.y - b.min.y) / grid), 0, rows - 1);
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        int c = sc + dc, r = sr + dr;
        if (c < 0 || r < 0 || c >= cols || r >= rows) continue;
        Point p = centre(c, r);
        if (w.is_free(p) && w.is_motion_free(s, p)) reach(c, r);
      }
  }
  while (!queue.empty()) {
    auto [c, r] = queue.front();
    queue.pop_front();
    const int dc[] = {1, -1, 0, 0}, dr[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      int nc = c + dc[k], nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= cols || nr >= rows) continue;
      std::uint8_t& st = cell[static_cast<std::size_t>(nr) * cols + nc];
      if (st != 0) continue;
      if (w.is_free(centre(nc, nr)))
        reach(nc, nr);
      else
        st = 2;
    }
  }
  out.letters.assign(seen.begin(), seen.end());
  return out;
}

}  // namespace vrpc::world
