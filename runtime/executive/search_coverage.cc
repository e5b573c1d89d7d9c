#include "runtime/executive/search_coverage.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vrpc::executive {

using world::Point;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Whether p lies in the closed convex counterclockwise polygon `poly`.
bool in_convex(const world::Polygon& poly, Point p) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    Point a = poly[i], b = poly[(i + 1) % n];
    if (world::cross(b - a, p - a) < -1e-12) return false;
  }
  return true;
}

/// Whether the segment p + t·d, t in [0, t_max], meets the box [x0, x1] × [y0, y1].
bool segment_meets_box(double px, double py, double dx, double dy, double t_max, double x0,
                       double y0, double x1, double y1) {
  double t0 = 0, t1 = t_max;
  auto slab = [&](double p, double d, double lo, double hi) {
    if (std::abs(d) < 1e-12) return p >= lo && p <= hi;
    double a = (lo - p) / d, b = (hi - p) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    return t0 <= t1;
  };
  return slab(px, dx, x0, x1) && slab(py, dy, y0, y1);
}

}  // namespace

double detection_range(double focal_px, double width, double height, int min_box_pixels,
                       double min_width_px) {
  double by_width = focal_px * width / std::max(min_width_px, 1e-9);
  double by_pixels = focal_px * std::sqrt(width * height / std::max(min_box_pixels, 1));
  return std::min(by_width, by_pixels);
}

SearchCoverage::SearchCoverage(const world::World& world, const NavGrid& grid,
                               CoverageParams params)
    : grid_(grid), params_(params) {
  w_ = grid.width();
  h_ = grid.height();
  res_ = grid.resolution();
  origin_ = grid.centre(0) - Point{0.5 * res_, 0.5 * res_};
  const std::size_t n = static_cast<std::size_t>(w_) * h_;
  solid_.assign(n, 0);
  stairs_.assign(n, 0);
  seen_.assign(n, 0);

  // The cells of a polygon's bounding box, clamped to the grid.
  auto cell_box = [&](const world::Polygon& poly, int& i0, int& j0, int& i1, int& j1) {
    world::Box2 b = world::bounding_box(poly);
    i0 = std::max(0, static_cast<int>(std::floor((b.min.x - origin_.x) / res_)));
    j0 = std::max(0, static_cast<int>(std::floor((b.min.y - origin_.y) / res_)));
    i1 = std::min(w_ - 1, static_cast<int>(std::floor((b.max.x - origin_.x) / res_)));
    j1 = std::min(h_ - 1, static_cast<int>(std::floor((b.max.y - origin_.y) / res_)));
  };
  // Map solids: any of the four sub-cell centres inside a convex piece.
  const double q = 0.25 * res_;
  for (const world::Polygon& piece : world.collision().pieces()) {
    int i0, j0, i1, j1;
    cell_box(piece, i0, j0, i1, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        int c = j * w_ + i;
        if (solid_[c]) continue;
        Point p = grid.centre(c);
        if (in_convex(piece, {p.x - q, p.y - q}) || in_convex(piece, {p.x + q, p.y - q}) ||
            in_convex(piece, {p.x - q, p.y + q}) || in_convex(piece, {p.x + q, p.y + q}))
          solid_[c] = 1;
      }
  }
  for (const world::TerrainArea& t : world.map().terrain) {
    if (t.kind != world::TerrainKind::kStairs) continue;
    int i0, j0, i1, j1;
    cell_box(t.polygon, i0, j0, i1, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (world::contains(t.polygon, grid.centre(j * w_ + i))) stairs_[j * w_ + i] = 1;
  }
  floor_.assign(n, 0);
  for (std::size_t c = 0; c < n; ++c) floor_[c] = !solid_[c] && !stairs_[c];

  for (const world::Region& r : world.map().regions) {
    RegionState s;
    s.name = r.name;
    int i0, j0, i1, j1;
    cell_box(r.polygon, i0, j0, i1, j1);
    s.bi0 = w_, s.bj0 = h_, s.bi1 = -1, s.bj1 = -1;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        int c = j * w_ + i;
        if (!floor_[c] || !world.in_region(r, grid.centre(c))) continue;
        s.floor.push_back(c);
        s.bi0 = std::min(s.bi0, i), s.bi1 = std::max(s.bi1, i);
        s.bj0 = std::min(s.bj0, j), s.bj1 = std::max(s.bj1, j);
      }
    regions_.push_back(std::move(s));
  }

  // One ray per half cell of arc at the range.
  const double range_cells = params_.range / res_;
  const int rays = std::max(8, static_cast<int>(std::ceil(4 * M_PI * range_cells)));
  for (int k = 0; k < rays; ++k) {
    double a = 2 * M_PI * (k + 0.5) / rays;
    rays_.push_back({std::cos(a), std::sin(a)});
  }
  set_standing({});
}

void SearchCoverage::set_standing(Standing standing) {
  standing_ = std::move(standing);
  const std::size_t n = static_cast<std::size_t>(w_) * h_;
  block_.assign(n, 0);
  for (std::size_t c = 0; c < n; ++c) block_[c] = solid_[c] || stairs_[c];
  for (const ViewBlocker& b : standing_.blockers) {
    int r = static_cast<int>(std::ceil(b.radius / res_)) + 1;
    int c0 = grid_.cell_of(b.centre), ci = c0 % w_, cj = c0 / w_;
    for (int j = std::max(0, cj - r); j <= std::min(h_ - 1, cj + r); ++j)
      for (int i = std::max(0, ci - r); i <= std::min(w_ - 1, ci + r); ++i)
        if (world::distance(grid_.centre(j * w_ + i), b.centre) <= b.radius) block_[j * w_ + i] = 1;
  }
  stand_.assign(n, 0);
  for (std::size_t c = 0; c < n; ++c) {
    int cell = static_cast<int>(c);
    stand_[c] = grid_.free(cell) && !block_[c] && (!standing_.allowed || standing_.allowed(cell));
  }
  for (RegionState& r : regions_) {
    r.have_observable = r.have_candidates = false;
    r.observable.clear();
    r.candidates.clear();
  }
}

template <class F>
void SearchCoverage::walk(double px, double py, double dx, double dy, double t_max, F&& f) const {
  int i = static_cast<int>(std::floor(px)), j = static_cast<int>(std::floor(py));
  if (i < 0 || j < 0 || i >= w_ || j >= h_) return;
  const int si = dx > 0 ? 1 : -1, sj = dy > 0 ? 1 : -1;
  const double ddx = dx != 0 ? std::abs(1 / dx) : kInf, ddy = dy != 0 ? std::abs(1 / dy) : kInf;
  double tx = dx > 0 ? (i + 1 - px) * ddx : dx < 0 ? (px - i) * ddx : kInf;
  double ty = dy > 0 ? (j + 1 - py) * ddy : dy < 0 ? (py - j) * ddy : kInf;
  double t0 = 0;
  while (true) {
    double t1 = std::min(std::min(tx, ty), t_max);
    if (!f(j * w_ + i, 0.5 * (t0 + t1))) return;
    if (t1 >= t_max) return;
    t0 = t1;
    if (tx < ty) {
      i += si;
      if (i < 0 || i >= w_) return;
      tx += ddx;
    } else {
      j += sj;
      if (j < 0 || j >= h_) return;
      ty += ddy;
    }
  }
}

template <class F>
void SearchCoverage::cast_turn(double px, double py, F&& f, double bx0, double by0, double bx1,
                               double by1) const {
  const double t_max = params_.range / res_, t_near = params_.near / res_;
  const bool boxed = bx0 > -1e17 || by0 > -1e17 || bx1 < 1e17 || by1 < 1e17;
  bool stop = false;
  for (const Point& d : rays_) {
    if (boxed && !segment_meets_box(px, py, d.x, d.y, t_max, bx0, by0, bx1, by1)) continue;
    bool first = true;
    walk(px, py, d.x, d.y, t_max, [&](int c, double t) {
      if (!first && block_[c]) return false;
      first = false;
      if (t >= t_near && !f(c)) {
        stop = true;
        return false;
      }
      return true;
    });
    if (stop) return;
  }
}

int SearchCoverage::observe(const perception::Frame& frame) {
  const perception::CameraIntrinsics& k = frame.intrinsics;
  const int w = k.width, h = k.height;
  if (w <= 0 || h <= 0 || frame.depth.size() != static_cast<std::size_t>(w) * h) return 0;
  const Eigen::Matrix3d& r = frame.world_from_camera.linear();
  const Eigen::Vector3d cam = frame.world_from_camera.translation();
  Point fwd{r(0, 2), r(1, 2)};
  const double fn = world::norm(fwd);
  if (fn < 0.05) return 0;  // looking (nearly) straight up or down
  fwd = (1 / fn) * fwd;
  const Point left{-fwd.y, fwd.x};
  const double floor_z = cam.z() - params_.camera_height;
  const double lim = params_.occluder_height;

  // Per column, the nearest occluder's horizontal distance: returns higher
  // than `lim` above the floor, binned by their azimuth.
  std::vector<double> occ2(static_cast<std::size_t>(w), kInf);  // squared
  std::vector<Eigen::Vector3d> a(static_cast<std::size_t>(w));  // R (xn, 0, 1)
  for (int u = 0; u < w; ++u) a[u] = r * Eigen::Vector3d((u + 0.5 - k.cx) / k.fx, 0, 1);
  std::vector<double> az(static_cast<std::size_t>(w));
  for (int u = 0; u < w; ++u) az[u] = a[u].z();
  const Eigen::Vector3d r1 = r.col(1);
  const double zlim =
      floor_z + lim - cam.z();  // an occluder's height above the camera exceeds this
  const float zmin = static_cast<float>(k.min_range), zmax = static_cast<float>(k.max_range);
  for (int v = 0; v < h; ++v) {
    const Eigen::Vector3d b = r1 * ((v + 0.5 - k.cy) / k.fy);
    const float* row = frame.depth.data() + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      const float z = row[u];
      if (!(z >= zmin && z <= zmax)) continue;
      if (z * (az[u] + b.z()) <= zlim) continue;  // floor, or low
      const double px = z * (a[u].x() + b.x()), py = z * (a[u].y() + b.y());
      const double f = px * fwd.x + py * fwd.y;
      if (f <= 1e-6) continue;
      const double l = px * left.x + py * left.y;
      const double col = std::floor(k.cx - k.fx * l / f);
      if (col < 0 || col >= w) continue;
      double& o = occ2[static_cast<std::size_t>(col)];
      o = std::min(o, px * px + py * py);
    }
  }

  // Per column, the ray on the floor.
  const double delta = floor_z + lim - cam.z();  // the target height relative to the camera
  const double cx = (cam.x() - origin_.x) / res_, cy = (cam.y() - origin_.y) / res_;
  const Eigen::Vector3d b_top = r1 * ((0.5 - k.cy) / k.fy);
  const Eigen::Vector3d b_bottom = r1 * ((h - 0.5 - k.cy) / k.fy);
  int added = 0;
  for (int u = 0; u < w; ++u) {
    // Where the point `lim` above the floor, at horizontal distance d, is
    // between the bottom and the top rows: its elevation atan2(delta, d)
    // moves monotonically toward 0 as d grows.
    auto elevation = [](const Eigen::Vector3d& d) {
      return std::atan2(d.z(), std::hypot(d.x(), d.y()));
    };
    const double e_lo = elevation(a[u] + b_bottom), e_hi = elevation(a[u] + b_top);
    double d_near = 0, d_far = kInf;
    if (delta < 0) {
      if (e_lo >= 0) continue;  // the point is always below the image
      d_near = delta / std::tan(e_lo);
      if (e_hi < 0) d_far = delta / std::tan(e_hi);
    } else {
      if (e_hi <= 0) continue;  // always above the image
      d_near = delta > 0 ? delta / std::tan(e_hi) : 0;
      if (e_lo > 0) d_far = delta / std::tan(e_lo);
    }
    const double d_clear = std::min({std::sqrt(occ2[u]), params_.range, k.max_range, d_far});
    if (d_clear <= d_near) continue;
    const double tn = (k.cx - (u + 0.5)) / k.fx;
    Point dir = fwd + tn * left;
    dir = (1 / world::norm(dir)) * dir;
    const double t_near = d_near / res_, t_clear = d_clear / res_;
    bool first = true;
    walk(cx, cy, dir.x, dir.y, t_clear, [&](int c, double t) {
      if (!first && solid_[c]) return false;
      first = false;
      if (t >= t_near && t <= t_clear && floor_[c] && !seen_[c]) seen_[c] = 1, ++added;
      return true;
    });
  }
  return added;
}

int SearchCoverage::observe_turn(Point at) {
  int added = 0;
  cast_turn((at.x - origin_.x) / res_, (at.y - origin_.y) / res_, [&](int c) {
    if (floor_[c] && !seen_[c]) seen_[c] = 1, ++added;
    return true;
  });
  return added;
}

int SearchCoverage::region_index(const std::string& name) const {
  for (std::size_t i = 0; i < regions_.size(); ++i)
    if (regions_[i].name == name) return static_cast<int>(i);
  throw std::invalid_argument("search coverage: no region '" + name + "' in the map");
}

void SearchCoverage::ensure_observable(RegionState& r) const {
  if (r.have_observable) return;
  r.observable.assign(r.floor.size(), 0);
  r.observable_count = 0;
  for (std::size_t i = 0; i < r.floor.size(); ++i) {
    int c = r.floor[i];
    if (block_[c]) continue;
    Point p = grid_.centre(c);
    bool found = false;
    cast_turn((p.x - origin_.x) / res_, (p.y - origin_.y) / res_, [&](int s) {
      if (!stand_[s]) return true;
      found = true;
      return false;
    });
    if (found) r.observable[i] = 1, ++r.observable_count;
  }
  r.have_observable = true;
}

void SearchCoverage::ensure_candidates(RegionState& r, const std::vector<double>& travel) const {
  if (r.have_candidates) return;
  ensure_observable(r);
  r.candidates.clear();
  r.have_candidates = true;
  if (r.floor.empty() || r.observable_count == 0) return;
  const int k = std::max(1, static_cast<int>(std::lround(params_.candidate_spacing / res_)));
  const int reach = static_cast<int>(std::ceil(params_.range / res_)) + 1;
  const int i0 = std::max(0, r.bi0 - reach), i1 = std::min(w_ - 1, r.bi1 + reach);
  const int j0 = std::max(0, r.bj0 - reach), j1 = std::min(h_ - 1, r.bj1 + reach);
  // The region's box in cell units, and the floor index of each grid cell.
  const double bx0 = r.bi0, by0 = r.bj0, bx1 = r.bi1 + 1, by1 = r.bj1 + 1;
  std::vector<int> local(static_cast<std::size_t>(w_) * h_, -1);
  for (std::size_t i = 0; i < r.floor.size(); ++i)
    if (r.observable[i]) local[r.floor[i]] = static_cast<int>(i);
  std::vector<int> stamp(r.floor.size(), -1);
  for (int bj = j0 / k; bj <= j1 / k; ++bj)
    for (int bi = i0 / k; bi <= i1 / k; ++bi) {
      // The stand cell with a finite travel cost nearest the block's centre.
      const double mi = bi * k + 0.5 * (k - 1), mj = bj * k + 0.5 * (k - 1);
      int best = -1;
      double best_d = kInf;
      for (int j = bj * k; j < std::min(h_, (bj + 1) * k); ++j)
        for (int i = bi * k; i < std::min(w_, (bi + 1) * k); ++i) {
          int c = j * w_ + i;
          if (!stand_[c] || !(static_cast<std::size_t>(c) < travel.size()) ||
              !std::isfinite(travel[c]))
            continue;
          double d = (i - mi) * (i - mi) + (j - mj) * (j - mj);
          if (d < best_d) best_d = d, best = c;
        }
      if (best < 0) continue;
      const double px = best % w_ + 0.5, py = best / w_ + 0.5;
      // Beyond the range from the region's box: it sees nothing of it.
      double ex = std::max({bx0 - px, 0.0, px - bx1}), ey = std::max({by0 - py, 0.0, py - by1});
      if (std::hypot(ex, ey) > params_.range / res_) continue;
      Candidate cand;
      cand.cell = best;
      const int id = static_cast<int>(r.candidates.size());
      cast_turn(
          px, py,
          [&](int c) {
            int li = local[c];
            if (li >= 0 && stamp[li] != id) stamp[li] = id, cand.sees.push_back(li);
            return true;
          },
          bx0, by0, bx1, by1);
      if (!cand.sees.empty()) r.candidates.push_back(std::move(cand));
    }
}

RegionCoverage SearchCoverage::coverage(const std::string& region) const {
  RegionState& r = regions_[region_index(region)];
  ensure_observable(r);
  RegionCoverage out;
  out.cell_area = res_ * res_;
  out.floor_cells = static_cast<int>(r.floor.size());
  out.observable_cells = r.observable_count;
  for (std::size_t i = 0; i < r.floor.size(); ++i)
    if (r.observable[i] && seen_[r.floor[i]]) ++out.seen_cells;
  out.fraction =
      out.observable_cells ? static_cast<double>(out.seen_cells) / out.observable_cells : 1.0;
  return out;
}

std::optional<Viewpoint> SearchCoverage::next_viewpoint(const std::string& region,
                                                        const std::vector<double>& travel) const {
  RegionState& r = regions_[region_index(region)];
  if (coverage(region).fraction >= params_.target_fraction) return std::nullopt;
  ensure_candidates(r, travel);
  const double area = res_ * res_;
  const double exclude = 0.5 * params_.candidate_spacing + 1e-6;
  std::optional<Viewpoint> best;
  for (const Candidate& cand : r.candidates) {
    if (!(static_cast<std::size_t>(cand.cell) < travel.size()) || !std::isfinite(travel[cand.cell]))
      continue;
    const Point p = grid_.centre(cand.cell);
    bool visited = false;
    for (int v : r.visited)
      if (world::distance(grid_.centre(v), p) <= exclude) visited = true;
    if (visited) continue;
    int gain = 0;
    for (int li : cand.sees) gain += seen_[r.floor[li]] ? 0 : 1;
    const double new_area = gain * area;
    if (new_area < params_.min_new_area || gain == 0) continue;
    const double score = new_area / (travel[cand.cell] + params_.viewpoint_cost);
    if (!best || score > best->score)
      best = Viewpoint{cand.cell, p, new_area, travel[cand.cell], score};
  }
  return best;
}

double SearchCoverage::new_area(const std::string& region, int cell) const {
  RegionState& r = regions_[region_index(region)];
  ensure_observable(r);
  if (r.floor.empty() || cell < 0 || cell >= w_ * h_) return 0;
  std::vector<std::uint8_t> counted(r.floor.size(), 0);
  int gain = 0;
  cast_turn(
      cell % w_ + 0.5, cell / w_ + 0.5,
      [&](int c) {
        auto it = std::lower_bound(r.floor.begin(), r.floor.end(), c);
        if (it == r.floor.end() || *it != c) return true;
        const std::size_t li = static_cast<std::size_t>(it - r.floor.begin());
        if (r.observable[li] && !counted[li] && !seen_[c]) counted[li] = 1, ++gain;
        return true;
      },
      r.bi0, r.bj0, r.bi1 + 1, r.bj1 + 1);
  return gain * res_ * res_;
}

void SearchCoverage::mark_visited(const std::string& region, int cell) {
  regions_[region_index(region)].visited.push_back(cell);
}

void SearchCoverage::reset(const std::string& region) {
  RegionState& r = regions_[region_index(region)];
  for (int c : r.floor) seen_[c] = 0;
  r.visited.clear();
}

void SearchCoverage::forget_visited(const std::string& region) {
  regions_[region_index(region)].visited.clear();
}

void SearchCoverage::reset_all() {
  std::fill(seen_.begin(), seen_.end(), 0);
  for (RegionState& r : regions_) r.visited.clear();
}

std::vector<int> SearchCoverage::seen_cells(const std::string& region) const {
  const RegionState& r = regions_[region_index(region)];
  std::vector<int> out;
  for (int c : r.floor)
    if (seen_[c]) out.push_back(c);
  return out;
}

std::vector<int> SearchCoverage::observable_cells(const std::string& region) const {
  RegionState& r = regions_[region_index(region)];
  ensure_observable(r);
  std::vector<int> out;
  for (std::size_t i = 0; i < r.floor.size(); ++i)
    if (r.observable[i]) out.push_back(r.floor[i]);
  return out;
}

bool SearchCoverage::visible(Point from, int cell) const {
  bool found = false;
  const double ci = cell % w_, cj = cell / w_;
  cast_turn((from.x - origin_.x) / res_, (from.y - origin_.y) / res_,
            [&](int c) {
              if (c != cell) return true;
              found = true;
              return false;
            },
            ci, cj, ci + 1, cj + 1);
  return found;
}

}  // namespace vrpc::executive
