#include "compiler/world/map_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>

#include "compiler/world/collision.h"

namespace vrpc::world {
namespace {

std::string fmt_point(Point p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%g, %g)", p.x, p.y);
  return buf;
}

std::string fmt_num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

bool box_overlaps(const Box2& a, const Box2& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

bool polygon_inside(const Box2& box, const Polygon& poly) {
  for (Point p : poly)
    if (!box.contains(p)) return false;
  return true;
}

/// Some collision-free footprint position within `radius` of c (a polar grid
/// of candidate positions, centre first).
bool reachable(const Map& map, const CollisionChecker& cc, Point c, double radius) {
  double fr = map.robot.footprint_radius;
  auto free = [&](Point p) { return disk_inside(map.bounds, p, fr) && !cc.disk_collides(p, fr); };
  if (free(c)) return true;
  const int rings = 8, spokes = 32;
  for (int i = 1; i <= rings; ++i) {
    double r = radius * i / rings;
    for (int k = 0; k < spokes; ++k) {
      double a = 2 * M_PI * k / spokes;
      if (free({c.x + r * std::cos(a), c.y + r * std::sin(a)})) return true;
    }
  }
  return false;
}

}  // namespace

void check_map_geometry(const Map& map, Diagnostics& diags) {
  const auto& file = map.source;
  for (const Region& r : map.regions) {
    Box2 bb = bounding_box(r.polygon);
    if (!box_overlaps(bb, map.bounds))
      diags.error(file, r.span, "region '" + r.name + "' lies wholly outside the map bounds");
    else if (!polygon_inside(map.bounds, r.polygon))
      diags.warning(file, r.span, "region-outside-bounds",
                    "region '" + r.name +
                        "' reaches outside the map bounds; the robot cannot "
                        "go there");
  }
  for (const TerrainArea& t : map.terrain)
    if (!polygon_inside(map.bounds, t.polygon))
      diags.warning(file, t.span, "region-outside-bounds",
                    "terrain '" + t.name + "' reaches outside the map bounds");

  CollisionChecker cc(map);
  for (const ObjectInstance& o : map.objects) {
    std::string what = "object '" + o.id + "' at " + fmt_point(o.position);
    if (!map.bounds.contains(o.position)) {
      diags.error(file, o.span, what + " lies outside the map bounds");
      continue;
    }
    bool in_wall = false;
    for (const Wall& w : map.walls)
      if (contains(w.polygon, o.position)) in_wall = true;
    if (in_wall) {
      diags.error(file, o.span, what + " lies inside a wall");
      continue;
    }
    if (map.occupancy && map.occupancy->blocked_at(o.position)) {
      diags.error(file, o.span, what + " lies inside an occupied cell of the occupancy image");
      continue;
    }
    for (const Obstacle& ob : map.obstacles)
      if (contains(ob.polygon, o.position)) {
        Diagnostic& d = diags.warning(
            file, o.span, "object-in-obstacle",
            what + " lies on obstacle" + (ob.name.empty() ? std::string() : " '" + ob.name + "'"));
        d.notes.push_back({Severity::kNote, "obstacle defined here", file, ob.span, {}, {}});
        break;
      }
    if (!reachable(map, cc, o.position, o.radius))
      diags.warning(file, o.span, "object-unreachable",
                    what + ": no collision-free robot position (footprint radius " +
                        fmt_num(map.robot.footprint_radius) +
                        " m) lies within its interaction "
                        "radius " +
                        fmt_num(o.radius) + " m");
  }

  const Robot& rb = map.robot;
  Point s = rb.start.position();
  if (!disk_inside(map.bounds, s, rb.footprint_radius)) {
    diags.error(file, rb.start_span,
                "start pose " + fmt_point(s) + " puts the footprint (radius " +
                    fmt_num(rb.footprint_radius) + " m) outside the map bounds");
  } else if (cc.disk_collides(s, rb.footprint_radius)) {
    diags.error(file, rb.start_span,
                "start pose " + fmt_point(s) + " is in collision: the nearest obstacle is " +
                    fmt_num(cc.clearance(s)) + " m away, the footprint radius is " +
                    fmt_num(rb.footprint_radius) + " m");
  }
}

void check_map_connectivity(const Map& map, Diagnostics& diags, double res) {
  CollisionChecker cc(map);
  const Box2& b = map.bounds;
  const double fr = map.robot.footprint_radius;
  const int w = std::max(1, static_cast<int>(b.width() / res));
  const int h = std::max(1, static_cast<int>(b.height() / res));
  auto centre = [&](int c, int r) {
    return Point{b.min.x + (c + 0.5) * res, b.min.y + (r + 0.5) * res};
  };
  // 0 unknown, 1 free and reached, 2 blocked.
  std::vector<std::uint8_t> cell(static_cast<std::size_t>(w) * h, 0);
  auto free_at = [&](int c, int r) {
    Point p = centre(c, r);
    return disk_inside(b, p, fr) && !cc.disk_collides(p, fr);
  };
  // Seed: the free cell centre nearest to the start whose segment to it is free.
  Point s = map.robot.start.position();
  int sc = std::clamp(static_cast<int>((s.x - b.min.x) / res), 0, w - 1);
  int sr = std::clamp(static_cast<int>((s.y - b.min.y) / res), 0, h - 1);
  std::deque<std::pair<int, int>> queue;
  for (int dr = -1; dr <= 1 && queue.empty(); ++dr)
    for (int dc = -1; dc <= 1 && queue.empty(); ++dc) {
      int c = sc + dc, r = sr + dr;
      if (c < 0 || r < 0 || c >= w || r >= h) continue;
      if (free_at(c, r) && !cc.capsule_collides(s, centre(c, r), fr)) {
        cell[static_cast<std::size_t>(r) * w + c] = 1;
        queue.push_back({c, r});
      }
    }
  while (!queue.empty()) {
    auto [c, r] = queue.front();
    queue.pop_front();
    const int dc[] = {1, -1, 0, 0}, dr[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      int nc = c + dc[k], nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= w || nr >= h) continue;
      std::uint8_t& st = cell[static_cast<std::size_t>(nr) * w + nc];
      if (st != 0) continue;
      st = free_at(nc, nr) ? 1 : 2;
      if (st == 1) queue.push_back({nc, nr});
    }
  }
  auto reached_where = [&](auto pred, Box2 box) {
    int c0 = std::max(0, static_cast<int>((box.min.x - b.min.x) / res) - 1);
    int c1 = std::min(w - 1, static_cast<int>((box.max.x - b.min.x) / res) + 1);
    int r0 = std::max(0, static_cast<int>((box.min.y - b.min.y) / res) - 1);
    int r1 = std::min(h - 1, static_cast<int>((box.max.y - b.min.y) / res) + 1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (cell[static_cast<std::size_t>(r) * w + c] == 1 && pred(centre(c, r))) return true;
    return false;
  };
  const auto& file = map.source;
  for (const Region& reg : map.regions) {
    bool ok =
        reached_where([&](Point p) { return contains(reg.polygon, p); }, bounding_box(reg.polygon));
    if (!ok)
      diags.warning(file, reg.span, "unreachable-from-start",
                    "region '" + reg.name +
                        "' cannot be reached from the start pose (flood fill "
                        "on a " +
                        fmt_num(res) + " m grid)");
  }
  auto already_warned = [&](const ObjectInstance& o) {
    for (const Diagnostic& d : diags)
      if (d.name == "object-unreachable" && d.span.begin == o.span.begin) return true;
    return false;
  };
  for (const ObjectInstance& o : map.objects) {
    if (already_warned(o)) continue;  // no free position near it at all
    Box2 box{{o.position.x - o.radius, o.position.y - o.radius},
             {o.position.x + o.radius, o.position.y + o.radius}};
    bool ok = reached_where([&](Point p) { return distance(p, o.position) <= o.radius; }, box);
    if (!ok)
      diags.warning(file, o.span, "unreachable-from-start",
                    "object '" + o.id +
                        "' cannot be reached from the start pose: no reachable "
                        "position within its interaction radius (flood fill on a " +
                        fmt_num(res) + " m grid)");
  }
}

}  // namespace vrpc::world
