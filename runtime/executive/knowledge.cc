#include "runtime/executive/knowledge.h"

#include <algorithm>

#include "runtime/perception/perception.h"

namespace vrpc::executive {

Knowledge::Knowledge(const MissionModel& mission)
    : person_classes(perception::PerceptionConfig{}.person_classes), mission_(mission) {
  for (const world::ObjectInstance& o : mission.world().map().objects) {
    KnownInstance k;
    k.id = o.id;
    k.object_class = o.object_class;
    k.position = o.position;
    k.radius = o.radius;
    k.prior = true;
    instances_.push_back(std::move(k));
  }
}

KnownInstance* Knowledge::find(const std::string& id) {
  for (KnownInstance& k : instances_)
    if (k.id == id) return &k;
  return nullptr;
}

const KnownInstance* Knowledge::find(const std::string& id) const {
  return const_cast<Knowledge*>(this)->find(id);
}

KnownInstance& Knowledge::add(const std::string& id, const std::string& object_class,
                              world::Point at, double default_radius) {
  KnownInstance k;
  k.id = id;
  k.object_class = object_class;
  k.position = at;
  k.radius = default_radius;
  for (const world::ObjectInstance& o : mission_.world().map().objects)
    if (o.object_class == object_class) {
      k.radius = o.radius;
      break;
    }
  instances_.push_back(std::move(k));
  return instances_.back();
}

bool Knowledge::valid_for(int prop, const KnownInstance& inst) const {
  const PropInfo& p = mission_.props()[prop];
  if (p.is_region || p.object_class != inst.object_class) return false;
  return !p.binding || mission_.world().region_formula_holds(p.binding, inst.position);
}

Letter Knowledge::label_with(world::Point x,
                             const std::function<bool(const KnownInstance&)>& counts) const {
  Letter l = 0;
  const auto& props = mission_.props();
  for (std::size_t i = 0; i < props.size(); ++i) {
    const PropInfo& p = props[i];
    bool holds = false;
    if (p.is_region) {
      const world::Region* r = mission_.world().map().find_region(p.region);
      holds = r && mission_.world().in_region(*r, x);
    } else {
      for (const KnownInstance& k : instances_)
        if (counts(k) && world::distance(k.position, x) <= k.radius &&
            valid_for(static_cast<int>(i), k)) {
          holds = true;
          break;
        }
    }
    if (holds) l |= Letter{1} << i;
  }
  return l;
}

Letter Knowledge::observed_label(world::Point x, double t) const {
  return label_with(x, [&](const KnownInstance& k) { return observed(k, t); });
}


bool Knowledge::searched(const std::string& region) const {
  return std::find(searched_.begin(), searched_.end(), region) != searched_.end();
}

void Knowledge::mark_searched(const std::string& region) {
  if (!searched(region)) searched_.push_back(region);
}

bool Knowledge::exhausted(const std::string& region) const {
  return std::find(exhausted_.begin(), exhausted_.end(), region) != exhausted_.end();
}

void Knowledge::mark_exhausted(const std::string& region) {
  mark_searched(region);
  if (!exhausted(region)) exhausted_.push_back(region);
}

void Knowledge::reopen(const std::string& region) {
  searched_.erase(std::remove(searched_.begin(), searched_.end(), region), searched_.end());
}

}  // namespace vrpc::executive
