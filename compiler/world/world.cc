#include "compiler/world/world.h"

#include <functional>
#include <stdexcept>

#include "compiler/ltl/print.h"
#include "compiler/world/map_check.h"

namespace vrpc::world {

World::World(Map map) : map_(std::move(map)), names_(MapNames::of(map_)), collision_(map_) {
  for (const Region& r : map_.regions) region_boxes_.push_back(bounding_box(r.polygon));
}

bool World::is_free(Point p) const {
  double r = footprint_radius();
  return disk_inside(map_.bounds, p, r) && !collision_.disk_collides(p, r);
}

bool World::is_motion_free(Point a, Point b) const {
  double r = footprint_radius();
  return disk_inside(map_.bounds, a, r) && disk_inside(map_.bounds, b, r) &&
         !collision_.capsule_collides(a, b, r);
}

bool World::in_region(const Region& r, Point p) const {
  // A region of this map has a cached box; any other region is tested directly.
  const Region* base = map_.regions.data();
  if (std::less_equal<>()(base, &r) && std::less<>()(&r, base + map_.regions.size()) &&
      !region_boxes_[&r - base].contains(p))
    return false;
  return contains(r.polygon, p);
}

std::vector<const Region*> World::regions_at(Point p) const {
  std::vector<const Region*> out;
  for (const Region& r : map_.regions)
    if (in_region(r, p)) out.push_back(&r);
  return out;
}

const TerrainArea* World::terrain_at(Point p) const {
  for (const TerrainArea& t : map_.terrain)
    if (contains(t.polygon, p)) return &t;
  return nullptr;
}

void World::check_region_formula(ltl::Formula b) const {
  if (!b) return;
  if (!b.is_boolean())
    throw std::invalid_argument("binding '" + ltl::to_string(b) +
                                "' is not a Boolean formula over regions");
  for (ltl::Formula ap : ltl::atomic_propositions(b)) {
    const ltl::Proposition& p = ap.prop();
    if (!p.object_class.empty() || !names_.is_region(p.name))
      throw std::invalid_argument("in binding '" + ltl::to_string(b) +
                                  "': " + names_.unknown_region_message(p.name));
  }
}

bool World::region_formula_holds(ltl::Formula b, Point p) const {
  using ltl::Op;
  if (!b) return true;
  switch (b.kind()) {
    case Op::kTrue:
      return true;
    case Op::kFalse:
      return false;
    case Op::kAp: {
      const Region* r = map_.find_region(b.ap_name());
      return r && in_region(*r, p);
    }
    case Op::kNot:
      return !region_formula_holds(b[0], p);
    case Op::kAnd:
      for (ltl::Formula c : b.children())
        if (!region_formula_holds(c, p)) return false;
      return true;
    case Op::kOr:
      for (ltl::Formula c : b.children())
        if (region_formula_holds(c, p)) return true;
      return false;
    case Op::kXor:
      return region_formula_holds(b[0], p) != region_formula_holds(b[1], p);
    case Op::kImplies:
      return !region_formula_holds(b[0], p) || region_formula_holds(b[1], p);
    case Op::kEquiv:
      return region_formula_holds(b[0], p) == region_formula_holds(b[1], p);
    default:
      throw std::invalid_argument("binding '" + ltl::to_string(b) +
                                  "' is not a Boolean formula over regions");
  }
}

std::vector<const ObjectInstance*> World::instances(const std::string& object_class,
                                                    ltl::Formula binding) const {
  if (!names_.is_class(object_class))
    throw std::invalid_argument(names_.unknown_class_message(object_class));
  check_region_formula(binding);
  std::vector<const ObjectInstance*> out;
  for (const ObjectInstance& o : map_.objects)
    if (o.object_class == object_class && region_formula_holds(binding, o.position))
      out.push_back(&o);
  return out;
}

}  // namespace vrpc::world
