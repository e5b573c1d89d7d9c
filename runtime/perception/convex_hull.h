// The convex hull of planar points (PCL ConvexHull, i.e. qhull), the only
// file of the module that includes PCL.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace vrpc::perception {

/// A convex polygon in the floor plane.
struct Hull2d {
  std::vector<Eigen::Vector2d> vertices;  ///< in boundary order (PCL's angular order)
  double area = 0;                        ///< square metres (shoelace over `vertices`)
  double diameter = 0;                    ///< the largest distance between two vertices, metres
};

/// The convex hull of `points` by PCL ConvexHull (dimension 2). Degenerate
/// inputs do not reach qhull: no points gives an empty hull; one point, or
/// collinear points (within 1e-9 m), give the extreme points and area 0.
Hull2d convex_hull_2d(const std::vector<Eigen::Vector2d>& points);

/// The area of a simple polygon given by its vertices in boundary order
/// (absolute value of the shoelace sum), square metres.
double polygon_area(const std::vector<Eigen::Vector2d>& vertices);

}  // namespace vrpc::perception
