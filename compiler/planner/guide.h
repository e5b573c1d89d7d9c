// Geodesic guidance for TL-RRT*'s biased sampling: per proposition, a grid
// distance field over free space (Dijkstra from the cells where the
// proposition holds). Biased samples walk down the field from a tree vertex,
// so growth goes around walls and through doors instead of into them. This
// only shapes sampling; correctness never depends on the grid.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "compiler/planner/workspace.h"

namespace vrpc::planner {

/// Distance fields over a uniform grid covering the workspace bounds.
class Guide {
 public:
  /// Builds the grid (cell `cell` metres; free = the footprint fits at the
  /// cell centre) and one field per proposition of `ws`.
  Guide(const Workspace& ws, double cell);

  /// Grid distance (metres) from p to where proposition i holds (infinity
  /// when unreachable on the grid or outside it).
  double distance_to(std::size_t prop, Point p) const;
  /// The point reached by walking `metres` down the field of `prop` from p
  /// (p itself when it is not on a free cell or already at the target).
  Point descend(std::size_t prop, Point p, double metres) const;
  /// Cell size in metres.
  double cell() const { return cell_; }

 private:
  int index(Point p) const;
  Point center(int idx) const;

  Box bounds_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> free_;
  std::vector<std::vector<float>> dist_;  // per proposition
};

}  // namespace vrpc::planner
