#include "tests/support/placement.h"

#include <algorithm>
#include <cmath>

namespace vrpc::gen {

world::Box2 door_keepout(const MapSummary::Door& d, double t, double fr) {
  double along = 0.5 * (d.clear_width + t) + 0.3;
  double across = passage_width(fr) + 0.3;
  world::Point c = d.centre;
  if (d.vertical_wall) return {{c.x - across, c.y - along}, {c.x + across, c.y + along}};
  return {{c.x - along, c.y - across}, {c.x + along, c.y + across}};
}

double distance_to_polygon(world::Point p, const world::Polygon& poly) {
  if (world::contains(poly, p)) return 0;
  double best = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i)
    best = std::min(best, world::point_segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

namespace {

double box_distance(world::Point p, const world::Box2& b) {
  double dx = std::max({b.min.x - p.x, 0.0, p.x - b.max.x});
  double dy = std::max({b.min.y - p.y, 0.0, p.y - b.max.y});
  return std::hypot(dx, dy);
}

}  // namespace

world::Point round_cm(world::Point p) {
  return {std::round(p.x * 100) / 100, std::round(p.y * 100) / 100};
}

Placer::Placer(const MapSummary& map, const ReachGrid& grid) : map_(map), grid_(grid) {
  for (const MapSummary::Door& d : map.doors)
    keepouts_.push_back(door_keepout(d, map.wall_thickness, map.footprint_radius));
}

world::Box2 Placer::interior(int room) const {
  const world::Box2& b = map_.rooms[room].box;
  double h = 0.5 * map_.wall_thickness;
  return {{b.min.x + h, b.min.y + h}, {b.max.x - h, b.max.y - h}};
}

world::Point Placer::door_point(int door, int room, double depth) const {
  const MapSummary::Door& d = map_.doors[door];
  const world::Box2& b = map_.rooms[room].box;
  world::Point c = d.centre;
  if (d.vertical_wall) return {b.min.x < c.x - 1e-9 ? c.x - depth : c.x + depth, c.y};
  return {c.x, b.min.y < c.y - 1e-9 ? c.y - depth : c.y + depth};
}

bool Placer::fits(int room, world::Point p, double r, double interaction_r,
                  const std::vector<Disc>& others) const {
  const double fr = map_.footprint_radius, pass = passage_width(fr);
  const world::Box2 in = interior(room);
  const double sides[4] = {p.y - in.min.y, in.max.x - p.x, in.max.y - p.y, p.x - in.min.x};
  for (double d : sides) {
    if (d < r + 0.05) return false;                 // in or against the wall
    if (d > r + 0.3 && d < r + pass) return false;  // neither leaning nor leaving a passage
  }
  for (const MapSummary::Furniture& f : map_.furniture)
    if (f.room == room && distance_to_polygon(p, f.polygon) < r + pass) return false;
  for (const Disc& o : others)
    if (world::distance(p, o.centre) < r + o.radius + pass) return false;
  if (world::distance(p, map_.start.position()) < 1.5 + r) return false;
  for (const world::Box2& k : keepouts_)
    if (box_distance(p, k) < r + fr) return false;
  if (grid_.world().collision().disk_collides(p, r + 0.05)) return false;
  double s = std::min(r + fr + 0.05, interaction_r);
  for (int k = 0; k < 16; ++k) {
    double a = 2 * M_PI * k / 16;
    world::Point q{p.x + s * std::cos(a), p.y + s * std::sin(a)};
    bool clear = std::all_of(others.begin(), others.end(), [&](const Disc& o) {
      return world::distance(q, o.centre) >= fr + o.radius + 0.02;
    });
    if (clear && grid_.reachable(q)) return true;
  }
  return false;
}

std::optional<world::Point> Placer::sample(int room, double r, double interaction_r,
                                           const std::vector<Disc>& others, Rng& rng,
                                           int tries) const {
  world::Box2 in = interior(room);
  for (int t = 0; t < tries; ++t) {
    world::Point p = round_cm(
        {rng.uniform(in.min.x + r, in.max.x - r), rng.uniform(in.min.y + r, in.max.y - r)});
    if (fits(room, p, r, interaction_r, others)) return p;
  }
  return std::nullopt;
}

}  // namespace vrpc::gen
