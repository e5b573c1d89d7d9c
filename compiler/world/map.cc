#include "compiler/world/map.h"

#include <algorithm>

#include "compiler/common/diagnostic.h"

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

MapNames MapNames::of(const Map& map) {
  MapNames names;
  for (const Region& r : map.regions) names.regions.push_back(r.name);
  auto add = [&](const std::string& cls, std::size_t n) {
    for (ObjectClassInfo& c : names.classes)
      if (c.name == cls) {
        c.instances += n;
        return;
      }
    names.classes.push_back({cls, n});
  };
  for (const ObjectInstance& o : map.objects) add(o.object_class, 1);
  for (const std::string& c : map.declared_classes) add(c, 0);
  return names;
}

bool MapNames::is_region(const std::string& name) const {
  return std::find(regions.begin(), regions.end(), name) != regions.end();
}

bool MapNames::is_class(const std::string& name) const {
  return std::any_of(classes.begin(), classes.end(),
                     [&](const ObjectClassInfo& c) { return c.name == name; });
}

std::size_t MapNames::instance_count(const std::string& name) const {
  for (const ObjectClassInfo& c : classes)
    if (c.name == name) return c.instances;
  return 0;
}

namespace {

std::string join(const std::vector<std::string>& xs) {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + xs[i];
  return out;
}

}  // namespace

std::string MapNames::unknown_region_message(const std::string& name) const {
  std::string msg = "no region named '" + name + "'; ";
  msg += regions.empty() ? std::string("the map has no regions") : "regions are " + join(regions);
  std::string close = closest_match(name, regions);
  if (!close.empty()) msg += "; did you mean '" + close + "'?";
  return msg;
}

std::string MapNames::unknown_class_message(const std::string& name) const {
  std::string msg = "no object class named '" + name + "'; ";
  std::vector<std::string> listed, plain;
  for (const ObjectClassInfo& c : classes) {
    listed.push_back(c.name + " (" + std::to_string(c.instances) + ")");
    plain.push_back(c.name);
  }
  msg += classes.empty() ? std::string("the map has no object classes")
                         : "classes are " + join(listed);
  std::string close = closest_match(name, plain);
  if (!close.empty()) msg += "; did you mean '" + close + "'?";
  return msg;
}

}  // namespace vrpc::world
