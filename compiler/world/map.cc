#include "compiler/world/map.h"

namespace vrpc::world {

const Region* Map::find_region(const std::string& name) const {
  for (const Region& r : regions)
    if (r.name == name) return &r;
  return nullptr;
}

const ObjectInstance* Map::find_object(const std::string& id) const {
  for (const ObjectInstance& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

}  // namespace vrpc::world
