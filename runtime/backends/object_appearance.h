// What a task object looks like in the MuJoCo scene: a few primitive geoms per
// class, sized to the object's Shape, in colours a detector can tell apart
// (nurse in light-blue scrubs with a white cap, doctor in a long white coat,
// patient in a pale-green gown, human in a red shirt and jeans, person in a
// yellow shirt and khaki trousers, a lidded trash can, a blue water bottle, a
// school bag with a pocket and straps). The rendered camera (mujoco_camera.h)
// and the data set generator (dataset_generator.h) draw objects only through
// these geoms, so what the detector is trained on is what it sees in a run.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/backends/scenario.h"

namespace vrpc::backends {

/// One primitive of an object's look, in the object's frame (origin on the
/// floor at its centre, x its facing direction, z up).
struct AppearanceGeom {
  /// MuJoCo geom type.
  enum Type { kBox, kCylinder, kCapsule, kSphere, kEllipsoid };
  Type type = kBox;
  std::array<double, 3> size{0.1, 0.1, 0.1};  ///< MuJoCo `size` (half extents / radius, half length)
  std::array<double, 3> pos{0, 0, 0};         ///< centre, m
  std::array<double, 3> euler{0, 0, 0};       ///< rotation (x, y, z Euler angles), rad
  std::array<double, 4> rgba{1, 1, 1, 1};     ///< colour
  /// Which colour slot of the class this part takes ("main", "trim", "skin"...),
  /// so the data set generator can vary one slot's shade for every part at once.
  std::string slot;
};

/// The geoms of an object of class `object_class` with shape `shape`. People
/// (is_person_class) are built to the shape's height; a class without a look
/// of its own is the shape itself in `colour`. Cans take `colour` for their
/// body (the scenario's colour field), other classes their own palette.
std::vector<AppearanceGeom> object_appearance(const std::string& object_class, const Shape& shape,
                                              const std::array<std::uint8_t, 3>& colour);

/// MJCF for a mocap body called `name` at (x, y, z) holding `geoms`, named
/// `name/slot/k` (k counts the body's geoms) so that a slot's parts can be found
/// and recoloured in the compiled model; visual only (no contacts: the executive keeps clear of objects, and a person must
/// not trip the robot's physics), every geom in group `group`.
std::string object_body_mjcf(const std::string& name, const std::vector<AppearanceGeom>& geoms,
                             double x, double y, double z, int group);

}  // namespace vrpc::backends
