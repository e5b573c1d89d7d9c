// TL-RRT* parameters, declared once (name, default, range, help) so that the
// CLI, the benchmarks and the bundle list the same set (OMPL's declareParam).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vrpc::planner {

/// The tunable parameters of TL-RRT*, with their defaults.
struct PlannerParams {
  double step_size = 0.75;        ///< steering step (m)
  double near_radius = 2.0;       ///< upper bound of the RRT* near radius (m)
  double gamma = 6.0;             ///< RRT* radius constant: r = min(near_radius, gamma·sqrt(log n / n))
  double goal_bias = 0.3;         ///< probability of sampling toward the next guard's target
  double beta = 1.0;              ///< weight of the suffix in cost = prefix + beta·suffix
  double suffix_candidates = 4;   ///< accepting prefix nodes that get a suffix tree
  double seed = 1;                ///< random seed (the plan is a function of seed and iterations)
};

/// One declared parameter.
struct ParamSpec {
  const char* name;               ///< name on the command line and in the bundle
  double PlannerParams::*field;   ///< where it lives
  double min;                     ///< smallest accepted value
  double max;                     ///< largest accepted value
  bool integer;                   ///< must be a whole number
  const char* help;               ///< one line
};

/// Every parameter, in a fixed order.
const std::vector<ParamSpec>& planner_param_specs();

/// Sets parameter `name` to `value`; throws std::invalid_argument naming the
/// valid names or the range when either is wrong.
void set_param(PlannerParams& p, const std::string& name, double value);

/// Parses "name=value" and sets it (same errors as set_param).
void set_param(PlannerParams& p, const std::string& assignment);

}  // namespace vrpc::planner
