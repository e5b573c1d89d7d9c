#include "compiler/world/map_check.h"

#include <cmath>
#include <cstdio>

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

}  // namespace vrpc::world
