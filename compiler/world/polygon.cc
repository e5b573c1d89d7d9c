// Polygon predicates over CGAL. This is one of the two translation units of
// vrpc that include CGAL (the other heavy one, FCL, is in collision.cc).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <cassert>
#include <iterator>
#include <list>

#include "compiler/world/geometry.h"

namespace vrpc::world {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = K::Point_2;

std::vector<KPoint> to_cgal(const Polygon& poly) {
  std::vector<KPoint> out;
  out.reserve(poly.size());
  for (Point p : poly) out.emplace_back(p.x, p.y);
  return out;
}

/// Orientation of (a, b, c) with CGAL's exact predicate: >0 left turn.
int orient(Point a, Point b, Point c) {
  switch (CGAL::orientation(KPoint(a.x, a.y), KPoint(b.x, b.y), KPoint(c.x, c.y))) {
    case CGAL::LEFT_TURN:
      return 1;
    case CGAL::RIGHT_TURN:
      return -1;
    default:
      return 0;
  }
}

bool on_segment(Point a, Point b, Point p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// Exact test whether closed segments ab and cd share a point.
bool segments_touch(Point a, Point b, Point c, Point d) {
  int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // a proper crossing
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

/// A point common to two touching segments (approximate, for messages).
Point touch_point(Point a, Point b, Point c, Point d) {
  Point r = b - a, s = d - c;
  double den = cross(r, s);
  if (den != 0) {
    double t = std::clamp(cross(c - a, s) / den, 0.0, 1.0);
    return lerp(a, b, t);
  }
  for (Point p : {c, d})
    if (on_segment(a, b, p) && orient(a, b, p) == 0) return p;
  return a;
}

}  // namespace

Box2 bounding_box(const Polygon& poly) {
  assert(!poly.empty());
  Box2 box{poly[0], poly[0]};
  for (Point p : poly) {
    box.min.x = std::min(box.min.x, p.x);
    box.min.y = std::min(box.min.y, p.y);
    box.max.x = std::max(box.max.x, p.x);
    box.max.y = std::max(box.max.y, p.y);
  }
  return box;
}

double signed_area(const Polygon& poly) {
  double a = 0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return a / 2;
}

bool is_simple(const Polygon& poly) {
  if (poly.size() < 3) return false;
  std::vector<KPoint> pts = to_cgal(poly);
  return CGAL::is_simple_2(pts.begin(), pts.end(), K());
}

SelfIntersection find_self_intersection(const Polygon& poly) {
  const int n = static_cast<int>(poly.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      Point a = poly[i], b = poly[(i + 1) % n], c = poly[j], d = poly[(j + 1) % n];
      bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) {
        // Consecutive edges may only share their common vertex: folding back
        // on each other (collinear overlap) is a self-intersection too.
        Point shared = (j == i + 1) ? b : a;
        Point other_i = (j == i + 1) ? a : b, other_j = (j == i + 1) ? d : c;
        if (orient(other_i, shared, other_j) == 0 && dot(other_i - shared, other_j - shared) > 0)
          return {i, j, shared};
        if (a == b) return {i, i, a};
        continue;
      }
      if (segments_touch(a, b, c, d)) return {i, j, touch_point(a, b, c, d)};
    }
  }
  return {};
}

bool contains(const Polygon& poly, Point p) {
  if (poly.size() < 3) return false;
  std::vector<KPoint> pts = to_cgal(poly);
  return CGAL::bounded_side_2(pts.begin(), pts.end(), KPoint(p.x, p.y), K()) !=
         CGAL::ON_UNBOUNDED_SIDE;
}

std::vector<Polygon> convex_partition(const Polygon& poly) {
  using Traits = CGAL::Partition_traits_2<K>;
  using CPolygon = Traits::Polygon_2;
  std::vector<KPoint> pts = to_cgal(poly);
  CPolygon input(pts.begin(), pts.end());
  if (input.is_convex()) return {poly};
  std::list<CPolygon> parts;
  CGAL::approx_convex_partition_2(input.vertices_begin(), input.vertices_end(),
                                  std::back_inserter(parts), Traits());
  std::vector<Polygon> out;
  for (const CPolygon& part : parts) {
    Polygon q;
    for (auto v = part.vertices_begin(); v != part.vertices_end(); ++v)
      q.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
    out.push_back(std::move(q));
  }
  return out;
}

std::vector<double> segment_polygon_crossings(Point a, Point b, const Polygon& poly) {
  std::vector<double> ts;
  Point d = b - a;
  double dd = dot(d, d);
  if (dd == 0) return ts;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    Point p = poly[i], q = poly[(i + 1) % n], e = q - p;
    double den = cross(d, e);
    if (den != 0) {
      double t = cross(p - a, e) / den, u = cross(p - a, d) / den;
      if (u >= 0 && u <= 1 && t > 0 && t < 1) ts.push_back(t);
    } else if (cross(p - a, d) == 0) {
      for (Point v : {p, q}) {
        double t = dot(v - a, d) / dd;
        if (t > 0 && t < 1) ts.push_back(t);
      }
    }
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

std::vector<double> segment_circle_crossings(Point a, Point b, Point c, double r) {
  std::vector<double> ts;
  Point d = b - a, f = a - c;
  double A = dot(d, d), B = 2 * dot(f, d), C = dot(f, f) - r * r;
  if (A == 0) return ts;
  double disc = B * B - 4 * A * C;
  if (disc < 0) return ts;
  double s = std::sqrt(disc);
  // Numerically stable roots.
  double q = -0.5 * (B + (B >= 0 ? s : -s));
  double t1 = q / A, t2 = (q != 0) ? C / q : t1;
  if (t1 > t2) std::swap(t1, t2);
  for (double t : {t1, t2})
    if (t > 0 && t < 1 && (ts.empty() || ts.back() != t)) ts.push_back(t);
  return ts;
}

double point_segment_distance(Point p, Point a, Point b) {
  Point d = b - a;
  double dd = dot(d, d);
  double t = dd == 0 ? 0 : std::clamp(dot(p - a, d) / dd, 0.0, 1.0);
  return distance(p, lerp(a, b, t));
}

Polygon thick_segment(Point a, Point b, double half_width) {
  Point d = b - a;
  double len = norm(d);
  assert(len > 0);
  Point u = (1 / len) * d, n{-u.y, u.x};
  Point a2 = a - half_width * u, b2 = b + half_width * u;
  return {a2 - half_width * n, b2 - half_width * n, b2 + half_width * n, a2 + half_width * n};
}

void merge_parameters(std::vector<double>& ts, double length, double tolerance) {
  std::sort(ts.begin(), ts.end());
  const double eps = length > 0 ? tolerance / length : 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (n == 0 || ts[i] - ts[n - 1] > eps) ts[n++] = ts[i];
  ts.resize(n);
}

}  // namespace vrpc::world
