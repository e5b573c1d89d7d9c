#include "runtime/backends/scenario_variation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "compiler/world/world.h"

namespace vrpc::backends {
namespace {

constexpr int kTries = 200;

/// Placement checks over one world.
class Placer {
 public:
  Placer(const Scenario& s, const VariationOptions& o) : s_(s), o_(o), world_(s.map) {}

  /// Whether a footprint of radius r at p is free of solids, inside the
  /// bounds, clear of the start, and of the instances other than `self`.
  bool free(world::Point p, double r, const std::vector<SimInstance>& placed,
            std::size_t self) const {
    const world::Box2& b = s_.map.bounds;
    if (p.x - r < b.min.x || p.x + r > b.max.x || p.y - r < b.min.y || p.y + r > b.max.y)
      return false;
    if (world_.collision().disk_collides(p, r + 0.05)) return false;
    if (world::distance(p, s_.start.position()) < o_.start_clearance + r) return false;
    for (std::size_t i = 0; i < placed.size(); ++i) {
      if (i == self || placed[i].absent || placed[i].route) continue;
      if (world::distance(p, placed[i].position) < r + placed[i].shape.bounding_radius() + 0.1)
        return false;
    }
    return true;
  }

  /// The names of the regions containing p.
  std::vector<std::string> regions(world::Point p) const {
    std::vector<std::string> out;
    for (const world::Region* r : world_.regions_at(p)) out.push_back(r->name);
    return out;
  }

  /// Whether a person of radius r walks a→b without touching a solid.
  bool walkable(world::Point a, world::Point b, double r) const {
    return !world_.collision().capsule_collides(a, b, r + 0.05);
  }

 private:
  const Scenario& s_;
  const VariationOptions& o_;
  world::World world_;
};

}  // namespace

Scenario vary_scenario(const Scenario& base, std::uint64_t seed, const VariationOptions& o) {
  Scenario s = base;
  s.seed = seed;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Placer placer(base, o);
  const world::Box2& bounds = base.map.bounds;
  auto uniform_point = [&] {
    return world::Point{bounds.min.x + unit(rng) * bounds.width(),
                        bounds.min.y + unit(rng) * bounds.height()};
  };

  // Existing instances: missing, displaced, or walking differently.
  for (std::size_t i = 0; i < s.instances.size(); ++i) {
    SimInstance& si = s.instances[i];
    if (si.absent) continue;
    if (si.from_map && !is_person_class(si.object_class) && unit(rng) < o.missing_probability) {
      si.absent = true;
      continue;
    }
    if (si.route) {
      si.route->speed *= 1 + o.speed_jitter * (2 * unit(rng) - 1);
      si.route->start_time += o.max_start_delay * unit(rng);
      continue;
    }
    std::vector<std::string> home = placer.regions(si.position);
    double r = si.shape.bounding_radius();
    for (int t = 0; t < kTries; ++t) {
      world::Point p{si.position.x + o.position_sigma * gauss(rng),
                     si.position.y + o.position_sigma * gauss(rng)};
      if (placer.regions(p) == home && placer.free(p, r, s.instances, i)) {
        si.moved = si.moved || si.from_map;
        si.position = p;
        break;
      }
    }
  }

  // Extra instances, one per class with the given probability.
  std::vector<std::string> classes = base.classes();
  for (const std::string& cls : classes) {
    if (unit(rng) >= o.extra_probability) continue;
    SimInstance si;
    si.object_class = cls;
    si.id = cls + "_extra";
    while (s.find(si.id)) si.id += "_";
    si.shape = default_shape(cls);
    for (int t = 0; t < kTries; ++t) {
      world::Point p = uniform_point();
      if (placer.free(p, si.shape.bounding_radius(), s.instances, s.instances.size())) {
        si.position = p;
        s.instances.push_back(si);
        break;
      }
    }
  }

  // Walkers: 2 or 3 stops joined by free straight segments, then back.
  int walkers = static_cast<int>(unit(rng) * (o.max_walkers + 1));
  walkers = std::min(walkers, o.max_walkers);
  Shape person = default_shape("person");
  for (int w = 0; w < walkers; ++w) {
    SimInstance si;
    si.object_class = "person";
    si.id = "walker_" + std::to_string(w + 1);
    while (s.find(si.id)) si.id += "_";
    si.shape = person;
    int stops = 2 + static_cast<int>(unit(rng) * 2);
    std::vector<world::Point> pts;
    for (int t = 0; t < kTries && static_cast<int>(pts.size()) <= stops; ++t) {
      world::Point p = uniform_point();
      if (!placer.free(p, person.radius, s.instances, s.instances.size())) continue;
      if (!pts.empty() && !placer.walkable(pts.back(), p, person.radius)) continue;
      if (static_cast<int>(pts.size()) == stops && !placer.walkable(p, pts.front(), person.radius))
        continue;
      pts.push_back(p);
    }
    if (static_cast<int>(pts.size()) <= stops) continue;  // no route found
    si.position = pts.front();
    Route r;
    for (std::size_t k = 1; k < pts.size(); ++k) r.waypoints.push_back({pts[k], 3 * unit(rng)});
    r.speed = 0.5 + 0.7 * unit(rng);
    r.loop = true;
    r.start_time = o.max_start_delay * unit(rng);
    si.route = r;
    s.instances.push_back(std::move(si));
  }

  // The detector.
  s.detector.miss_rate = o.max_miss_rate * unit(rng);
  s.detector.false_positive_rate = o.max_false_positive_rate * unit(rng);
  s.detector.box_jitter = o.max_box_jitter * unit(rng);
  return s;
}

}  // namespace vrpc::backends
