#include "runtime/perception/convex_hull.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>
// PCL's ConvexHull (a wrapper of qhull) instantiated here from its template
// rather than taken from libpcl_surface, which would bring 17 VTK libraries
// into every vrpc process (~30 ms of start-up) for this one class.
#include <pcl/surface/impl/convex_hull.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace vrpc::perception {
namespace {

double diameter_of(const std::vector<Eigen::Vector2d>& v) {
  double best = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j) best = std::max(best, (v[i] - v[j]).norm());
  return best;
}

}  // namespace

double polygon_area(const std::vector<Eigen::Vector2d>& vertices) {
  double twice = 0;
  for (std::size_t i = 0, n = vertices.size(); i < n; ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % n];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return std::abs(twice) / 2;
}

Hull2d convex_hull_2d(const std::vector<Eigen::Vector2d>& points) {
  Hull2d out;
  if (points.empty()) return out;
  // Principal axes: a (near-)zero minor extent means collinear points.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1), minor = eig.eigenvectors().col(0);
  double lo = 0, hi = 0, minor_extent = 0;
  std::size_t lo_i = 0, hi_i = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double s = (points[i] - mean).dot(major);
    if (s < lo) lo = s, lo_i = i;
    if (s > hi) hi = s, hi_i = i;
    minor_extent = std::max(minor_extent, std::abs((points[i] - mean).dot(minor)));
  }
  if (points.size() < 3 || minor_extent < 1e-9) {
    out.vertices.push_back(points[lo_i]);
    if (hi_i != lo_i) out.vertices.push_back(points[hi_i]);
    out.diameter = diameter_of(out.vertices);
    return out;
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  // Centre the points: qhull is more robust near the origin.
  for (const auto& p : points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x() - mean.x()),
                                   static_cast<float>(p.y() - mean.y()), 0.0f));
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setInputCloud(cloud);
  hull.setDimension(2);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  hull.reconstruct(vertices);
  out.vertices.reserve(vertices.size());
  for (const auto& v : vertices) out.vertices.emplace_back(v.x + mean.x(), v.y + mean.y());
  out.area = polygon_area(out.vertices);
  out.diameter = diameter_of(out.vertices);
  return out;
}

}  // namespace vrpc::perception
