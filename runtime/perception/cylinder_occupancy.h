// The cylinder-occupancy rule for person positions (from the paper): the
// person stands where an upright cylinder holds the largest share of the
// box's points.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace vrpc::perception {

/// Parameters of the cylinder search.
struct CylinderConfig {
  double radius = 0.2;  ///< cylinder radius, metres (paper: 0.2)
  double height = 2.0;  ///< cylinder height above the floor, metres (paper: 2)
  /// Depth-noise allowance: a point counts as inside when its floor distance to
  /// the axis is at most radius + margin, metres.
  double margin = 0.02;
  double search_radius = 0.4;  ///< candidate centres lie within this square half-size of the seed
  double coarse_step = 0.04;   ///< grid step of the first search pass, metres
  double fine_step = 0.005;    ///< grid step of the last refinement pass, metres
};

/// The chosen cylinder.
struct CylinderFit {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< floor position, metres
  int inside = 0;                                    ///< n: points inside the cylinder
  int total = 0;                                     ///< N: all points considered
  /// frac = n / N (0 when N = 0).
  double frac() const { return total > 0 ? static_cast<double>(inside) / total : 0.0; }
};

/// Places an upright cylinder (radius, height from z = 0) at the candidate
/// centre that holds the most of `points` (frac = n / N). Candidates: a grid
/// of `coarse_step` over the square of half-size `search_radius` around `seed`
/// (normally the cluster centroid's floor projection), then grids 4× finer
/// over ±(previous step) around the best so far, down to `fine_step`. Each
/// pass counts the points binned at half its step in the floor plane, so the
/// cost is (candidates × occupied bins), nearly independent of N. With no
/// points the result is `seed` with n = N = 0.
///
/// Ties (equal n): without a `viewpoint`, the candidate nearest `seed`. With
/// the camera's floor position as `viewpoint`, the candidate farthest from it
/// (then nearest `seed`): a depth camera sees only the near half of a body, so
/// every centre between the true one and the visible surface holds the same
/// points, and the nearest-to-centroid choice would keep the centroid's bias
/// towards the camera (about 4r/(3π) plus the noise margin). The farthest
/// tied centre is the one that still just holds the visible surface.
CylinderFit fit_cylinder(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector2d& seed,
                         const CylinderConfig& config = {},
                         const std::optional<Eigen::Vector2d>& viewpoint = std::nullopt);

}  // namespace vrpc::perception
