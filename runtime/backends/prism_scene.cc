#include "runtime/backends/prism_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vrpc::backends {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Clips the ray o + s d to the slab lo <= x <= hi (one axis); false when it misses.
bool clip_slab(double o, double d, double lo, double hi, double& s0, double& s1) {
  if (d == 0) return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  s0 = std::max(s0, a);
  s1 = std::min(s1, b);
  return s0 <= s1;
}

}  // namespace

PrismScene::PrismScene(const world::Map& map, const SolidHeights& heights,
                       std::size_t max_grid_rectangles)
    : grid_height_(heights.grid) {
  for (const world::Wall& w : map.walls) add_polygon(w.polygon, heights.walls, Surface::kWall);
  for (const world::Obstacle& o : map.obstacles)
    add_polygon(o.polygon, heights.obstacle(o.name), Surface::kObstacle);
  if (map.occupancy) {
    const world::OccupancyGrid& g = *map.occupancy;
    // Few rectangles (drawn or cleaned maps) become prisms like walls; many
    // (raw SLAM speckle) are walked cell by cell instead.
    const std::vector<world::Box2> rects = g.blocked_rectangles();
    if (rects.size() <= max_grid_rectangles) {
      for (const world::Box2& q : rects)
        add_polygon({q.min, {q.max.x, q.min.y}, q.max, {q.min.x, q.max.y}}, heights.grid,
                    Surface::kGrid);
    } else {
      has_grid_ = true;
      grid_width_ = g.width;
      grid_rows_ = g.height;
      grid_resolution_ = g.resolution;
      grid_origin_ = g.origin;
      blocked_.resize(static_cast<std::size_t>(g.width) * g.height);
      for (int r = 0; r < g.height; ++r)
        for (int c = 0; c < g.width; ++c) blocked_[r * g.width + c] = g.blocked(c, r);
    }
  }
}

void PrismScene::add_polygon(const world::Polygon& poly, double height, Surface surface) {
  std::vector<world::Polygon> parts;
  bool convex = true;
  for (std::size_t i = 0; i < poly.size() && convex; ++i) {
    world::Point a = poly[i], b = poly[(i + 1) % poly.size()], c = poly[(i + 2) % poly.size()];
    if (world::cross(b - a, c - b) < 0) convex = false;
  }
  if (convex)
    parts.push_back(poly);
  else
    parts = world::convex_partition(poly);
  for (world::Polygon& p : parts) {
    Piece piece;
    piece.height = height;
    piece.surface = surface;
    world::Point c;
    for (world::Point v : p) c = c + v;
    piece.centre = (1.0 / static_cast<double>(p.size())) * c;
    for (std::size_t i = 0; i < p.size(); ++i) {
      world::Point e = p[(i + 1) % p.size()] - p[i];
      double len = world::norm(e);
      piece.normals.push_back({e.y / len, -e.x / len});  // right of a ccw edge: outward
      piece.radius = std::max(piece.radius, world::distance(p[i], piece.centre));
    }
    piece.vertices = std::move(p);
    pieces_.push_back(std::move(piece));
  }
}

bool PrismScene::cast_piece(const Piece& p, world::Point o, world::Point d, double s_max,
                            PrismInterval& out) const {
  world::Point oc = p.centre - o;
  double along = world::dot(oc, d);
  double perp = world::cross(d, oc);
  if (std::abs(perp) > p.radius || along + p.radius < 0 || along - p.radius > s_max) return false;
  double s0 = -kInf, s1 = kInf;
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    const world::Point n = p.normals[i];
    double denom = world::dot(n, d);
    double num = world::dot(n, p.vertices[i] - o);  // inside: dot(n, x - v) <= 0
    if (denom == 0) {
      if (num < 0) return false;
    } else if (denom < 0) {
      s0 = std::max(s0, num / denom);
    } else {
      s1 = std::min(s1, num / denom);
    }
    if (s0 > s1) return false;
  }
  if (s1 <= 0 || s0 > s_max) return false;
  out = {std::max(s0, 0.0), s1, p.height, -1, p.surface};
  return true;
}

bool PrismScene::cast_object(const PlacedObject& ob, world::Point o, world::Point d,
                             PrismInterval& out) const {
  const Shape& sh = ob.shape;
  double s0, s1;
  if (sh.kind == Shape::kCylinder) {
    world::Point oc = ob.position - o;
    double b = world::dot(oc, d);
    double perp = world::cross(d, oc);
    double disc = sh.radius * sh.radius - perp * perp;
    if (disc < 0) return false;
    double h = std::sqrt(disc);
    s0 = b - h, s1 = b + h;
  } else {
    // The box's own frame: rotate the ray by -yaw about its centre.
    double c = std::cos(sh.yaw), s = std::sin(sh.yaw);
    world::Point rel = o - ob.position;
    world::Point lo{c * rel.x + s * rel.y, -s * rel.x + c * rel.y};
    world::Point ld{c * d.x + s * d.y, -s * d.x + c * d.y};
    s0 = -kInf, s1 = kInf;
    if (!clip_slab(lo.x, ld.x, -0.5 * sh.size_x, 0.5 * sh.size_x, s0, s1)) return false;
    if (!clip_slab(lo.y, ld.y, -0.5 * sh.size_y, 0.5 * sh.size_y, s0, s1)) return false;
  }
  if (s1 <= 0) return false;
  out = {std::max(s0, 0.0), s1, sh.height, ob.index, Surface::kObject};
  return true;
}

void PrismScene::cast(world::Point o, world::Point d, double s_max,
                      std::vector<PrismInterval>& out) const {
  PrismInterval iv;
  for (const Piece& p : pieces_)
    if (cast_piece(p, o, d, s_max, iv)) out.push_back(iv);
  if (has_grid_) cast_grid(o, d, s_max, out);
  for (const PlacedObject& ob : objects_)
    if (cast_object(ob, o, d, iv)) out.push_back(iv);
}

void PrismScene::cast(world::Point o, world::Point d, double s_max, const Candidates& only,
                      std::vector<PrismInterval>& out) const {
  PrismInterval iv;
  for (int i : only.pieces)
    if (cast_piece(pieces_[i], o, d, s_max, iv)) out.push_back(iv);
  if (has_grid_) cast_grid(o, d, s_max, out);
  for (int j : only.objects)
    if (cast_object(objects_[j], o, d, iv)) out.push_back(iv);
}

void PrismScene::candidates(world::Point o, double theta0, double theta1, double s_max,
                            Candidates& out) const {
  out.pieces.clear();
  out.objects.clear();
  double mid = theta0 + 0.5 * std::remainder(theta1 - theta0, 2 * M_PI);
  double half = 0.5 * std::abs(std::remainder(theta1 - theta0, 2 * M_PI));
  auto in_wedge = [&](world::Point c, double r, double reach) {
    world::Point oc = c - o;
    double dist = world::norm(oc);
    if (dist <= r) return true;
    if (dist - r > reach) return false;
    double off = std::abs(std::remainder(std::atan2(oc.y, oc.x) - mid, 2 * M_PI));
    return off <= half + std::asin(r / dist) + 1e-9;
  };
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    if (in_wedge(pieces_[i].centre, pieces_[i].radius, s_max))
      out.pieces.push_back(static_cast<int>(i));
  for (std::size_t j = 0; j < objects_.size(); ++j)
    if (in_wedge(objects_[j].position, objects_[j].shape.bounding_radius(), kInf))
      out.objects.push_back(static_cast<int>(j));
}

void PrismScene::cast_grid(world::Point o, world::Point d, double s_max,
                           std::vector<PrismInterval>& out) const {
  const int width = grid_width_, rows = grid_rows_;
  const double res = grid_resolution_;
  // The ray in cell units, clipped to the grid rectangle.
  double gx = (o.x - grid_origin_.x) / res, gy = (o.y - grid_origin_.y) / res;
  double s0 = 0, s1 = s_max / res;
  if (!clip_slab(gx, d.x, 0, width, s0, s1) || !clip_slab(gy, d.y, 0, rows, s0, s1)) return;
  double px = gx + s0 * d.x, py = gy + s0 * d.y;
  int col = std::clamp(static_cast<int>(std::floor(px)), 0, width - 1);
  int row = std::clamp(static_cast<int>(std::floor(py)), 0, rows - 1);
  int step_c = d.x > 0 ? 1 : -1, step_r = d.y > 0 ? 1 : -1;
  double t_dc = d.x != 0 ? std::abs(1.0 / d.x) : kInf;
  double t_dr = d.y != 0 ? std::abs(1.0 / d.y) : kInf;
  double next_c = d.x > 0 ? s0 + (col + 1 - px) * t_dc : (d.x < 0 ? s0 + (px - col) * t_dc : kInf);
  double next_r = d.y > 0 ? s0 + (row + 1 - py) * t_dr : (d.y < 0 ? s0 + (py - row) * t_dr : kInf);
  double s = s0;
  double run_start = -1;
  while (s <= s1) {
    double exit = std::min(next_c, next_r);
    bool b = blocked_[static_cast<std::size_t>(row) * width + col] != 0;
    if (b && run_start < 0) run_start = s;
    if (!b && run_start >= 0) {
      out.push_back({run_start * res, s * res, grid_height_, -1, Surface::kGrid});
      run_start = -1;
    }
    s = exit;
    if (next_c < next_r) {
      col += step_c;
      next_c += t_dc;
      if (col < 0 || col >= width) break;
    } else {
      row += step_r;
      next_r += t_dr;
      if (row < 0 || row >= rows) break;
    }
  }
  if (run_start >= 0)
    out.push_back({run_start * res, std::min(s, s1) * res, grid_height_, -1, Surface::kGrid});
}

}  // namespace vrpc::backends
