// The names a map gives a mission (regions, object classes with their
// prior instance counts) and the messages for names it does not know: the
// data the spec layer resolves a mission's propositions against.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "compiler/ltl/formula.h"
#include "compiler/world/map.h"

namespace vrpc::world {

/// One object class the map knows, with its number of prior instances.
struct ObjectClassInfo {
  std::string name;           ///< class name
  std::size_t instances = 0;  ///< prior instances in the map (0 for a declared-only class)
};

/// The names a mission may use with this map, for the spec layer's name
/// resolution and its "unknown name" messages.
struct MapNames {
  std::vector<std::string> regions;      ///< region names, file order
  std::vector<ObjectClassInfo> classes;  ///< object classes, first-mention order

  /// Collects the names of `map`.
  static MapNames of(const Map& map);
  /// Whether `name` is a region of the map.
  bool is_region(const std::string& name) const;
  /// Whether `name` is an object class of the map (with or without prior instances).
  bool is_class(const std::string& name) const;
  /// Prior instances of a class (0 when unknown or declared only).
  std::size_t instance_count(const std::string& name) const;
  /// "no region named 'room_d'; regions are A, B, C, D" (+ "; did you mean
  /// 'D'?" when one is close).
  std::string unknown_region_message(const std::string& name) const;
  /// "no object class named 'docter'; classes are nurse (1), doctor (1),
  /// can (1); did you mean 'doctor'?".
  std::string unknown_class_message(const std::string& name) const;
  /// For a plain name that is neither: "no region or object class named
  /// 'x'; regions are A, B; classes are nurse (1)" (+ "did you mean").
  std::string unknown_name_message(const std::string& name) const;
  /// Checks a proposition of a mission against the map: a plain name must
  /// be a region or a class; a bound object `cls^{B}` needs a known class
  /// and a binding that is a Boolean formula over region names. Returns the
  /// message for the first problem, or "" when the proposition resolves.
  std::string check_proposition(const ltl::Proposition& p) const;
};

}  // namespace vrpc::world
