#include "runtime/executive/nav_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace vrpc::executive {

using world::Point;

NavGrid::NavGrid(const world::World& world, double resolution, double margin) : res_(resolution) {
  const world::Box2& b = world.map().bounds;
  origin_ = b.min;
  w_ = std::max(1, static_cast<int>(std::ceil(b.width() / res_)));
  h_ = std::max(1, static_cast<int>(std::ceil(b.height() / res_)));
  free_.assign(static_cast<std::size_t>(w_) * h_, 0);
  exact_.assign(static_cast<std::size_t>(w_) * h_, 0);
  // A cell is free when the footprint fits at its centre and `margin` away
  // from it in the four axis directions: the footprint inflated by about the
  // margin, so that paths between cell centres keep clear of corners.
  const double m = margin;
  for (int c = 0; c < w_ * h_; ++c) {
    Point p = centre(c);
    exact_[c] = world.is_free(p) ? 1 : 0;
    free_[c] = exact_[c] && (m <= 0 || (world.is_free({p.x + m, p.y}) && world.is_free({p.x - m, p.y}) &&
                                        world.is_free({p.x, p.y + m}) && world.is_free({p.x, p.y - m})))
                   ? 1
                   : 0;
  }
}

int NavGrid::cell_of(Point p) const {
  int i = std::clamp(static_cast<int>(std::floor((p.x - origin_.x) / res_)), 0, w_ - 1);
  int j = std::clamp(static_cast<int>(std::floor((p.y - origin_.y) / res_)), 0, h_ - 1);
  return j * w_ + i;
}

Point NavGrid::centre(int c) const {
  return {origin_.x + (c % w_ + 0.5) * res_, origin_.y + (c / w_ + 0.5) * res_};
}

bool NavGrid::blocked(int c, const std::vector<DiscObstacle>& extra, bool exact) const {
  if (!(exact ? exact_[c] : free_[c])) return true;
  Point p = centre(c);
  for (const DiscObstacle& d : extra)
    if (world::distance(p, d.centre) < d.radius) return true;
  return false;
}

std::optional<int> NavGrid::nearest_free(Point p, double max_dist,
                                         const std::vector<DiscObstacle>& extra, bool exact) const {
  int c0 = cell_of(p);
  int r = static_cast<int>(std::ceil(max_dist / res_));
  int ci = c0 % w_, cj = c0 / w_;
  std::optional<int> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int j = std::max(0, cj - r); j <= std::min(h_ - 1, cj + r); ++j)
    for (int i = std::max(0, ci - r); i <= std::min(w_ - 1, ci + r); ++i) {
      int c = j * w_ + i;
      if (blocked(c, extra, exact)) continue;
      double d = world::distance(centre(c), p);
      if (d <= max_dist && d < best_d) best_d = d, best = c;
    }
  return best;
}

namespace {
constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kCost[8] = {1, 1, 1, 1, M_SQRT2, M_SQRT2, M_SQRT2, M_SQRT2};
constexpr int kDi16[16] = {1, -1, 0, 0, 1, 1, -1, -1, 2, 2, -2, -2, 1, -1, 1, -1};
constexpr int kDj16[16] = {0, 0, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 2, 2, -2, -2};
const double kSqrt5 = std::sqrt(5.0);
const double kCost16[16] = {1,      1,      1,      1,      M_SQRT2, M_SQRT2, M_SQRT2, M_SQRT2,
                            kSqrt5, kSqrt5, kSqrt5, kSqrt5, kSqrt5,  kSqrt5,  kSqrt5,  kSqrt5};
}  // namespace

bool NavGrid::line_free(Point a, Point b, const std::vector<DiscObstacle>& extra, bool exact) const {
  double len = world::distance(a, b);
  int n = std::max(1, static_cast<int>(std::ceil(len / (res_ * 0.25))));
  for (int k = 0; k <= n; ++k)
    if (blocked(cell_of(world::lerp(a, b, static_cast<double>(k) / n)), extra, exact)) return false;
  return true;
}

std::optional<std::vector<Point>> NavGrid::path(Point a, Point b,
                                                const std::vector<DiscObstacle>& extra) const {
  // Start and goal snap to the nearest free cell (the robot may stand on a
  // cell whose centre is just inside an inflated obstacle).
  std::optional<int> s = nearest_free(a, 0.6, extra), g = nearest_free(b, 0.6, extra);
  if (!s || !g) return std::nullopt;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(free_.size(), inf);
  std::vector<int> parent(free_.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  Point gp = centre(*g);
  auto h = [&](int c) { return world::distance(centre(c), gp) / res_; };
  cost[*s] = 0;
  open.push({h(*s), *s});
  while (!open.empty()) {
    auto [f, c] = open.top();
    open.pop();
    if (c == *g) break;
    if (f - h(c) > cost[c] + 1e-9) continue;
    int ci = c % w_, cj = c / w_;
    for (int k = 0; k < 8; ++k) {
      int i = ci + kDi[k], j = cj + kDj[k];
      if (i < 0 || j < 0 || i >= w_ || j >= h_) continue;
      int n = j * w_ + i;
      if (blocked(n, extra)) continue;
      if (k >= 4 && (blocked(cj * w_ + i, extra) || blocked(j * w_ + ci, extra))) continue;
      double nc = cost[c] + kCost[k];
      if (nc < cost[n]) {
        cost[n] = nc;
        parent[n] = c;
        open.push({nc + h(n), n});
      }
    }
  }
  if (cost[*g] == inf) return std::nullopt;
  std::vector<Point> cells;
  for (int c = *g; c != -1; c = parent[c]) cells.push_back(centre(c));
  std::reverse(cells.begin(), cells.end());
  // Line-of-sight shortening.
  std::vector<Point> out{a};
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t j = cells.size() - 1;
    while (j > i + 1 && !line_free(i == 0 ? a : cells[i], cells[j], extra)) --j;
    out.push_back(cells[j]);
    i = j;
  }
  if (world::distance(out.back(), b) > 1e-9 && line_free(out.back(), b, extra)) out.push_back(b);
  return out;
}

std::vector<double> NavGrid::distance_field(Point p) const {
  return distance_field_from_disc(p, 0);
}

/// The free cells within r of c.
static std::vector<int> cells_in_disc(const NavGrid& g, Point c, double r) {
  std::vector<int> out;
  if (r <= 0) return out;
  int rc = static_cast<int>(std::ceil(r / g.resolution()));
  int c0 = g.cell_of(c), ci = c0 % g.width(), cj = c0 / g.width();
  for (int j = std::max(0, cj - rc); j <= std::min(g.height() - 1, cj + rc); ++j)
    for (int i = std::max(0, ci - rc); i <= std::min(g.width() - 1, ci + rc); ++i) {
      int cell = j * g.width() + i;
      if (g.free(cell) && world::distance(g.centre(cell), c) <= r) out.push_back(cell);
    }
  return out;
}

double NavGrid::distance_to_disc(const std::vector<double>& field, Point c, double r) const {
  std::vector<int> cells = cells_in_disc(*this, c, r);
  if (cells.empty()) return distance_in(field, c);
  double best = std::numeric_limits<double>::infinity();
  for (int cell : cells) best = std::min(best, field[cell]);
  return best;
}

std::vector<double> NavGrid::distance_field_from_disc(Point p, double r) const {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(free_.size(), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::vector<int> sources = cells_in_disc(*this, p, r);
  for (int cell : sources) d[cell] = 0, open.push({0.0, cell});
  if (sources.empty()) {
    std::optional<int> s = nearest_free(p, 1.0);
    if (!s) return d;
    d[*s] = world::distance(p, centre(*s));
    open.push({d[*s], *s});
  }
  while (!open.empty()) {
    auto [dc, c] = open.top();
    open.pop();
    if (dc > d[c]) continue;
    int ci = c % w_, cj = c / w_;
    // 16 neighbours (the 8 of the grid and 8 knight moves through the two
    // cells they cross): distances within about 3 % of Euclidean in the
    // open, where 8 neighbours overestimate by up to 8 %.
    for (int k = 0; k < 16; ++k) {
      int i = ci + kDi16[k], j = cj + kDj16[k];
      if (i < 0 || j < 0 || i >= w_ || j >= h_) continue;
      int n = j * w_ + i;
      if (!free_[n]) continue;
      if (k >= 4 && k < 8 && (!free_[cj * w_ + i] || !free_[j * w_ + ci])) continue;
      if (k >= 8) {
        // A knight move (di, dj) crosses cells (ci + di/2, cj + dj/2) rounded both ways.
        int di = kDi16[k], dj = kDj16[k];
        int a = (cj + (dj / 2)) * w_ + (ci + (di / 2));
        int b = (cj + dj - (dj / 2)) * w_ + (ci + di - (di / 2));
        int m1 = std::abs(di) == 2 ? (cj)*w_ + ci + di / 2 : (cj + dj / 2) * w_ + ci;
        int m2 = std::abs(di) == 2 ? (cj + dj) * w_ + ci + di / 2 : (cj + dj / 2) * w_ + ci + di;
        if (!free_[a] || !free_[b] || !free_[m1] || !free_[m2]) continue;
      }
      double nd = dc + kCost16[k] * res_;
      if (nd < d[n]) {
        d[n] = nd;
        open.push({nd, n});
      }
    }
  }
  return d;
}

double NavGrid::distance_in(const std::vector<double>& field, Point q) const {
  std::optional<int> c = nearest_free(q, 1.5);
  if (!c) return std::numeric_limits<double>::infinity();
  return field[*c] + world::distance(q, centre(*c));
}

Point region_point(const world::World& world, const NavGrid& grid, const world::Region& r) {
  Point c{0, 0};
  for (const Point& v : r.polygon) c = c + v;
  c = (1.0 / r.polygon.size()) * c;
  double best = std::numeric_limits<double>::infinity();
  Point out = c;
  for (int cell = 0; cell < grid.width() * grid.height(); ++cell) {
    if (!grid.free(cell)) continue;
    Point p = grid.centre(cell);
    double d = world::distance(p, c);
    if (d < best && world.in_region(r, p)) best = d, out = p;
  }
  return out;
}

}  // namespace vrpc::executive
