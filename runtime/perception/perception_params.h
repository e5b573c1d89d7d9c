// The perception parameters, declared once (name, range, help) so that the
// command line, the benchmark and the logs list the same set (as
// planner/params.h does for TL-RRT*).
#pragma once

#include <string>
#include <vector>

#include "runtime/perception/perception.h"

namespace vrpc::perception {

/// One declared parameter of PerceptionConfig.
struct PerceptionParamSpec {
  const char* name;                        ///< dotted name (`dbscan.eps`, `world.missing_after`)
  double min;                              ///< smallest accepted value
  double max;                              ///< largest accepted value
  bool integer;                            ///< must be a whole number
  const char* help;                        ///< one line, with the unit
  double (*get)(const PerceptionConfig&);  ///< reads the field
  void (*set)(PerceptionConfig&, double);  ///< writes the field
};

/// Every parameter except the person class list, in a fixed order.
const std::vector<PerceptionParamSpec>& perception_param_specs();

/// Sets parameter `name` to `value`; throws std::invalid_argument naming the
/// valid names, or the range, when either is wrong.
void set_param(PerceptionConfig& config, const std::string& name, double value);

/// Parses "name=value" and sets it (same errors as above, plus a malformed
/// assignment or number).
void set_param(PerceptionConfig& config, const std::string& assignment);

/// Checks every declared parameter against its range (and that fine_step
/// <= coarse_step); throws std::invalid_argument naming the first bad one.
void validate(const PerceptionConfig& config);

}  // namespace vrpc::perception
