// Plane geometry of the workspace: points, boxes and simple polygons, with
// the polygon predicates (CGAL behind this header, in polygon.cc) that the
// map loader, the labeling function and the collision model share.
#pragma once

#include <cmath>
#include <vector>

namespace vrpc::world {

/// A point (or vector) of the workspace plane, in metres.
struct Point {
  double x = 0;  ///< metres
  double y = 0;  ///< metres
  /// Vector sum, difference, scaling and exact equality.
  friend Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
  friend Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
  friend Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
  friend bool operator==(Point a, Point b) { return a.x == b.x && a.y == b.y; }
};

/// Dot product.
inline double dot(Point a, Point b) {
  return a.x * b.x + a.y * b.y;
}
/// z component of the cross product (positive when b is left of a).
inline double cross(Point a, Point b) {
  return a.x * b.y - a.y * b.x;
}
/// Euclidean length.
inline double norm(Point a) {
  return std::sqrt(a.x * a.x + a.y * a.y);  // not hypot: this is on the planner's hot path
}
/// Euclidean distance.
inline double distance(Point a, Point b) {
  return norm(a - b);
}
/// The point a + t (b - a) of segment ab.
inline Point lerp(Point a, Point b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

/// A planar pose: position and heading (yaw, radians, counterclockwise from +x).
struct Pose2 {
  double x = 0;    ///< metres
  double y = 0;    ///< metres
  double yaw = 0;  ///< radians
  /// The position part.
  Point position() const { return {x, y}; }
};

/// An axis-aligned box [min, max] (closed).
struct Box2 {
  Point min;  ///< lower-left corner
  Point max;  ///< upper-right corner
  /// Whether p lies in the closed box.
  bool contains(Point p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
  /// Extent along x.
  double width() const { return max.x - min.x; }
  /// Extent along y.
  double height() const { return max.y - min.y; }
};

/// A polygon as its vertex ring (the closing edge back to the first vertex is
/// implied). Polygons in a loaded Map are simple and counterclockwise.
using Polygon = std::vector<Point>;

/// The bounding box of a non-empty polygon.
Box2 bounding_box(const Polygon& poly);

/// The signed area (positive for counterclockwise rings), in m².
double signed_area(const Polygon& poly);

/// True when the ring has at least 3 vertices, no repeated vertex and no two
/// edges that meet except consecutive ones at their shared vertex
/// (CGAL::is_simple_2).
bool is_simple(const Polygon& poly);

/// Where a ring first fails to be simple: indices of two offending edges
/// (edge i joins vertex i and i+1), or {-1, -1} when it is simple.
struct SelfIntersection {
  int edge_a = -1;  ///< first edge index
  int edge_b = -1;  ///< second edge index
  Point where;      ///< a point shared by both edges
};
/// Finds a pair of non-adjacent edges that touch (O(n²), maps are small).
SelfIntersection find_self_intersection(const Polygon& poly);

/// True when p lies inside the simple polygon or on its boundary
/// (CGAL::bounded_side_2 with exact predicates).
bool contains(const Polygon& poly, Point p);

/// Splits a simple counterclockwise polygon into convex counterclockwise
/// pieces (CGAL::approx_convex_partition_2, Hertel–Mehlhorn).
std::vector<Polygon> convex_partition(const Polygon& poly);

/// The parameters t in (0, 1), ascending, where segment a→b crosses or
/// touches an edge of the polygon's ring. Collinear overlaps report their end
/// points. Used to split segments at region boundaries.
std::vector<double> segment_polygon_crossings(Point a, Point b, const Polygon& poly);

/// The parameters t in (0, 1), ascending, where segment a→b meets the circle
/// of centre c and radius r (0, 1 or 2 values; a tangent point counts once).
std::vector<double> segment_circle_crossings(Point a, Point b, Point c, double r);

/// Sorts segment parameters in place and merges the ones closer than
/// `tolerance` metres apart on a segment of length `length` (keeping the
/// first of each run): crossings of two regions that share an edge, computed
/// separately, differ in their last bits, and the sliver between them is no
/// place the robot can be (boundaries have measure zero).
void merge_parameters(std::vector<double>& ts, double length, double tolerance = 1e-9);

/// Distance from p to segment ab.
double point_segment_distance(Point p, Point a, Point b);

/// The rectangle around segment ab with half-width `half_width`, extended by
/// `half_width` past both ends (so walls drawn as polylines close at corners),
/// counterclockwise. Precondition: a != b.
Polygon thick_segment(Point a, Point b, double half_width);

}  // namespace vrpc::world
