#include "runtime/perception/perception_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vrpc::perception {
namespace {

#define VRPC_PARAM(NAME, FIELD, LO, HI, INTEGER, HELP)                                     \
  PerceptionParamSpec {                                                                    \
    NAME, LO, HI, INTEGER, HELP,                                                           \
        [](const PerceptionConfig& c) { return static_cast<double>(c.FIELD); },            \
        [](PerceptionConfig& c, double v) { c.FIELD = static_cast<decltype(c.FIELD)>(v); } \
  }

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string names() {
  std::string out;
  for (const PerceptionParamSpec& s : perception_param_specs())
    out += (out.empty() ? "" : ", ") + std::string(s.name);
  return out;
}

void check(const PerceptionParamSpec& s, double value) {
  if (!std::isfinite(value) || value < s.min || value > s.max ||
      (s.integer && value != std::floor(value)))
    throw std::invalid_argument("perception parameter " + std::string(s.name) + " = " +
                                number(value) +
                                " is out of range: " + (s.integer ? "a whole number " : "") +
                                "in [" + number(s.min) + ", " + number(s.max) + "]");
}

}  // namespace

const std::vector<PerceptionParamSpec>& perception_param_specs() {
  static const std::vector<PerceptionParamSpec> specs = {
      VRPC_PARAM("lifting.floor_z", lifting.floor_z, -1, 1, false,
                 "points below this world z are floor, m"),
      VRPC_PARAM("lifting.max_z", lifting.max_z, 0, 20, false,
                 "points above this world z are dropped, m"),
      VRPC_PARAM("lifting.max_samples", lifting.max_samples, 0, 1e7, true,
                 "most pixels sampled per box (0: all)"),
      VRPC_PARAM("lifting.target_spacing", lifting.target_spacing, 0, 1, false,
                 "sample spacing at the box's median depth, m (0: off)"),
      VRPC_PARAM("lifting.min_samples", lifting.min_samples, 1, 1e7, true,
                 "the target spacing keeps at least this many pixels"),
      VRPC_PARAM("dbscan.eps", dbscan.eps, 1e-4, 5, false, "DBSCAN neighbourhood radius, m"),
      VRPC_PARAM("dbscan.min_pts", dbscan.min_pts, 1, 1e5, true,
                 "DBSCAN core-point neighbours, the point included"),
      VRPC_PARAM("eps_pixel_spacings", eps_pixel_spacings, 0, 100, false,
                 "eps grows to this many sample spacings"),
      VRPC_PARAM("cylinder.radius", cylinder.radius, 0.01, 5, false, "person cylinder radius, m"),
      VRPC_PARAM("cylinder.height", cylinder.height, 0.1, 10, false, "person cylinder height, m"),
      VRPC_PARAM("cylinder.margin", cylinder.margin, 0, 1, false, "depth-noise allowance, m"),
      VRPC_PARAM("cylinder.search_radius", cylinder.search_radius, 0, 5, false,
                 "half-size of the candidate square, m"),
      VRPC_PARAM("cylinder.coarse_step", cylinder.coarse_step, 1e-3, 1, false,
                 "first grid step of the cylinder search, m"),
      VRPC_PARAM("cylinder.fine_step", cylinder.fine_step, 1e-4, 1, false,
                 "last grid step of the cylinder search, m"),
      VRPC_PARAM("tracker.gate", tracker.gate, 0.01, 20, false,
                 "largest measurement-to-prediction distance, m"),
      VRPC_PARAM("tracker.max_unseen", tracker.max_unseen, 0, 3600, false,
                 "a track unseen longer is dropped, s"),
      VRPC_PARAM("drift.window", tracker.drift.window, 0.05, 600, false, "speed window, s"),
      VRPC_PARAM("drift.speed_threshold", tracker.drift.speed_threshold, 0, 20, false,
                 "faster is moving, m/s"),
      VRPC_PARAM("drift.min_span", tracker.drift.min_span, 0, 600, false,
                 "shorter histories are never moving, s"),
      VRPC_PARAM("drift.min_samples", tracker.drift.min_samples, 2, 1e5, true,
                 "fewer samples are never moving"),
      VRPC_PARAM("world.missing_after", world.missing_after, 1, 1e5, true,
                 "frames in view and unseen before missing"),
      VRPC_PARAM("world.max_check_range", world.max_check_range, 0.1, 100, false,
                 "farther instances are not expected to be seen, m"),
      VRPC_PARAM("world.image_margin", world.image_margin, 0, 1000, false,
                 "projection must be this far inside the image, px"),
      VRPC_PARAM("world.occlusion_margin", world.occlusion_margin, 0, 20, false,
                 "a depth this much nearer occludes, m"),
      VRPC_PARAM("world.confirm_hits", world.confirm_hits, 1, 1e5, true,
                 "track hits before a new instance"),
      VRPC_PARAM("world.move_threshold", world.move_threshold, 0, 100, false,
                 "displacement before a moved report, m"),
      VRPC_PARAM("world.binding_timeout", world.binding_timeout, 0, 3600, false,
                 "an instance seen more recently keeps its track, s"),
      VRPC_PARAM("world.new_radius", world.new_radius, 0.01, 100, false,
                 "interaction radius of new instances, m"),
      VRPC_PARAM("world.relocate_movables", world.relocate_movables, 0, 1, true,
                 "1: a movable instance seen elsewhere has moved, 0: a new one"),
      VRPC_PARAM("min_score", min_score, 0, 1, false, "lower detector scores are ignored"),
      VRPC_PARAM("min_points", min_points, 1, 1e7, true, "smaller object clusters are ignored"),
      VRPC_PARAM("merge_distance", merge_distance, 0, 20, false,
                 "same-class observations closer are one object, m"),
  };
  return specs;
}

#undef VRPC_PARAM

void set_param(PerceptionConfig& config, const std::string& name, double value) {
  for (const PerceptionParamSpec& s : perception_param_specs()) {
    if (name != s.name) continue;
    check(s, value);
    s.set(config, value);
    return;
  }
  throw std::invalid_argument("no perception parameter named '" + name + "'; parameters are " +
                              names());
}

void set_param(PerceptionConfig& config, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("perception parameter '" + assignment +
                                "' is not of the form name=value");
  const std::string name = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw std::invalid_argument("perception parameter " + name + ": '" + text +
                                "' is not a number");
  set_param(config, name, value);
}

void validate(const PerceptionConfig& config) {
  for (const PerceptionParamSpec& s : perception_param_specs()) check(s, s.get(config));
  if (config.cylinder.fine_step > config.cylinder.coarse_step)
    throw std::invalid_argument(
        "perception parameter cylinder.fine_step = " + number(config.cylinder.fine_step) +
        " is larger than cylinder.coarse_step = " + number(config.cylinder.coarse_step));
}

}  // namespace vrpc::perception
