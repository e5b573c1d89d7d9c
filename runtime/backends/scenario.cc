#include "runtime/backends/scenario.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace vrpc::backends {
namespace {

/// One piece of a route's timeline: walking from a to b, or standing at a (a == b).
struct Leg {
  world::Point a, b;
  double duration = 0;
  bool walking = false;
};

std::vector<Leg> legs_of(const world::Point& start, const Route& r) {
  std::vector<Leg> legs;
  world::Point at = start;
  auto walk_to = [&](world::Point p, double pause) {
    double d = world::distance(at, p);
    if (d > 0) legs.push_back({at, p, d / r.speed, true});
    if (pause > 0) legs.push_back({p, p, pause, false});
    at = p;
  };
  for (const Waypoint& w : r.waypoints) walk_to(w.position, w.pause);
  if (r.loop) walk_to(start, 0);
  return legs;
}

/// Where on its timeline the route is at time t: the leg and the time into it,
/// or nullptr when it rests (before the start, or after a one-way route).
const Leg* leg_at(const std::vector<Leg>& legs, const Route& r, double t, double* into) {
  double total = 0;
  for (const Leg& l : legs) total += l.duration;
  double s = t - r.start_time;
  if (s < 0 || total <= 0) return nullptr;
  if (r.loop) {
    s = std::fmod(s, total);
  } else if (s >= total) {
    return nullptr;
  }
  for (const Leg& l : legs) {
    if (s < l.duration) {
      *into = s;
      return &l;
    }
    s -= l.duration;
  }
  return nullptr;
}

}  // namespace

double Shape::bounding_radius() const {
  if (kind == kCylinder) return radius;
  return 0.5 * std::hypot(size_x, size_y);
}

bool is_person_class(const std::string& c) {
  static const std::set<std::string> people = {"doctor",  "nurse",   "human", "person",
                                               "patient", "visitor", "staff", "people"};
  return people.count(c) > 0;
}

Shape default_shape(const std::string& c) {
  if (is_person_class(c)) return Shape::cylinder(0.22, 1.7);
  if (c == "can" || c == "trash_can") return Shape::cylinder(0.2, 0.6);
  if (c == "water" || c == "bottle") return Shape::cylinder(0.04, 0.25);
  if (c == "bag") return Shape::box(0.35, 0.2, 0.45);
  if (c == "chair") return Shape::box(0.45, 0.45, 0.9);
  return Shape::cylinder(0.2, 0.5);
}

bool SimInstance::present_at(double t) const {
  return !absent && t >= appear_time && t < vanish_time;
}

world::Point SimInstance::position_at(double t) const {
  if (!route || route->waypoints.empty()) return position;
  std::vector<Leg> legs = legs_of(position, *route);
  double into = 0;
  const Leg* l = leg_at(legs, *route, t, &into);
  if (!l) {
    if (t < route->start_time || route->loop) return position;
    return route->waypoints.back().position;
  }
  if (!l->walking) return l->a;
  return world::lerp(l->a, l->b, into / l->duration);
}

bool SimInstance::moving_at(double t) const {
  if (!route || route->waypoints.empty()) return false;
  std::vector<Leg> legs = legs_of(position, *route);
  double into = 0;
  const Leg* l = leg_at(legs, *route, t, &into);
  return l && l->walking;
}

const SimInstance* Scenario::find(const std::string& id) const {
  for (const SimInstance& s : instances)
    if (s.id == id) return &s;
  return nullptr;
}

std::vector<std::string> Scenario::classes() const {
  std::set<std::string> out(map.declared_classes.begin(), map.declared_classes.end());
  for (const world::ObjectInstance& o : map.objects) out.insert(o.object_class);
  for (const SimInstance& s : instances) out.insert(s.object_class);
  return {out.begin(), out.end()};
}

Scenario scenario_from_map(world::Map map) {
  Scenario s;
  s.name = map.name;
  s.start = map.robot.start;
  for (const world::ObjectInstance& o : map.objects) {
    SimInstance si;
    si.id = o.id;
    si.object_class = o.object_class;
    si.position = o.position;
    si.shape = default_shape(o.object_class);
    si.from_map = true;
    s.instances.push_back(std::move(si));
  }
  s.map = std::move(map);
  return s;
}

}  // namespace vrpc::backends
