// A reference optimum computed independently of TL-RRT*: Dijkstra over the
// product of the NBA with a dense grid roadmap of free space (16-connected),
// using the same word definition (segment_word), so benchmarks can report
// how close TL-RRT* gets.
#pragma once

#include <cstddef>

#include "compiler/automata/nba.h"
#include "compiler/planner/workspace.h"

namespace vrpc::planner {

/// Grid and search options.
struct ReferenceOptions {
  double cell = 0.2;                  ///< grid spacing, metres
  std::size_t max_cycle_sources = 400;  ///< accepting product nodes whose cycle is searched
};

/// The best lasso on the roadmap.
struct ReferenceResult {
  bool found = false;        ///< some lasso exists on the roadmap
  double prefix_cost = 0;    ///< metres
  double suffix_cost = 0;    ///< metres
  double cost = 0;           ///< prefix + beta·suffix
  std::size_t vertices = 0;  ///< roadmap vertices
  std::size_t cycle_sources = 0;  ///< accepting product nodes whose cycle was searched
  double seconds = 0;        ///< time taken
};

/// The optimum over lassos whose waypoints are roadmap vertices. Cycles are
/// searched from the accepting product nodes where the NBA enters its
/// accepting state (and from the cheapest-prefix ones, up to the limit), so
/// the result is the roadmap optimum up to that restriction.
ReferenceResult reference_optimum(const automata::Nba& nba, const Workspace& ws, Point start,
                                  double beta, const ReferenceOptions& opts = {});

}  // namespace vrpc::planner
