#include "compiler/world/names.h"

#include <algorithm>

#include "compiler/common/diagnostic.h"
#include "compiler/ltl/print.h"

namespace vrpc::world {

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

std::string MapNames::unknown_name_message(const std::string& name) const {
  std::vector<std::string> all = regions, listed;
  for (const ObjectClassInfo& c : classes) {
    all.push_back(c.name);
    listed.push_back(c.name + " (" + std::to_string(c.instances) + ")");
  }
  std::string msg = "no region or object class named '" + name + "'; ";
  msg += regions.empty() ? std::string("the map has no regions") : "regions are " + join(regions);
  msg += classes.empty() ? std::string("; the map has no object classes")
                         : "; classes are " + join(listed);
  std::string close = closest_match(name, all);
  if (!close.empty()) msg += "; did you mean '" + close + "'?";
  return msg;
}

std::string MapNames::check_proposition(const ltl::Proposition& p) const {
  if (!p.is_bound_object()) {
    if (!p.object_class.empty())
      return is_class(p.object_class) ? "" : unknown_class_message(p.object_class);
    return is_region(p.name) || is_class(p.name) ? "" : unknown_name_message(p.name);
  }
  if (!is_class(p.object_class)) return unknown_class_message(p.object_class);
  if (!p.binding.is_boolean())
    return "binding '" + ltl::binding_to_string(p.binding) + "' is not a Boolean formula over regions";
  for (ltl::Formula ap : ltl::atomic_propositions(p.binding)) {
    const ltl::Proposition& q = ap.prop();
    if (!q.object_class.empty() || !is_region(q.name))
      return "in binding '" + ltl::binding_to_string(p.binding) + "': " + unknown_region_message(q.name);
  }
  return "";
}

}  // namespace vrpc::world
