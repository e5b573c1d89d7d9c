#include "compiler/planner/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vrpc::planner {

const std::vector<ParamSpec>& planner_param_specs() {
  static const std::vector<ParamSpec> specs = {
      {"step_size", &PlannerParams::step_size, 0.05, 10, false, "steering step (m)"},
      {"near_radius", &PlannerParams::near_radius, 0.1, 50, false,
       "upper bound of the RRT* near radius (m)"},
      {"gamma", &PlannerParams::gamma, 0.1, 100, false,
       "RRT* radius constant: r = min(near_radius, gamma*sqrt(log n/n))"},
      {"goal_bias", &PlannerParams::goal_bias, 0, 1, false,
       "probability of sampling toward the next guard's target"},
      {"beta", &PlannerParams::beta, 0, 100, false, "suffix weight: cost = prefix + beta*suffix"},
      {"suffix_candidates", &PlannerParams::suffix_candidates, 1, 64, true,
       "accepting prefix nodes that get a suffix tree"},
      {"seed", &PlannerParams::seed, 0, 4294967295.0, true, "random seed"},
  };
  return specs;
}

void set_param(PlannerParams& p, const std::string& name, double value) {
  std::string names;
  for (const ParamSpec& s : planner_param_specs()) {
    if (name == s.name) {
      if (!(value >= s.min && value <= s.max) || (s.integer && std::floor(value) != value)) {
        std::ostringstream ss;
        ss << "planner parameter '" << name << "' = " << value << " is out of range; valid: "
           << (s.integer ? "integers " : "") << "in [" << s.min << ", " << s.max << "]";
        throw std::invalid_argument(ss.str());
      }
      p.*s.field = value;
      return;
    }
    names += names.empty() ? "" : ", ";
    names += s.name;
  }
  throw std::invalid_argument("no planner parameter named '" + name + "'; parameters are " + names);
}

void set_param(PlannerParams& p, const std::string& assignment) {
  std::size_t eq = assignment.find('=');
  if (eq == std::string::npos)
    throw std::invalid_argument("planner parameter '" + assignment + "' must be NAME=VALUE");
  std::string value = assignment.substr(eq + 1);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size())
    throw std::invalid_argument("planner parameter '" + assignment.substr(0, eq) +
                                "': '" + value + "' is not a number");
  set_param(p, assignment.substr(0, eq), v);
}

}  // namespace vrpc::planner
