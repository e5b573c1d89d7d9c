// URDF generator for the A1 (the controller reads it with urdfdom).
#pragma once

#include <string>

#include "runtime/model/a1_description.h"

namespace vrpc::model {

/// The URDF of `d`: root link "trunk" (floating base: no world link), per leg the revolute
/// joints `<leg>_hip_joint` (axis x), `<leg>_thigh_joint`, `<leg>_calf_joint` (axis y) with
/// position, effort and velocity limits, and a massless `<leg>_foot` link fixed at the foot
/// sphere's centre. Collision shapes are primitives only (box, cylinders, spheres); no meshes.
std::string to_urdf(const A1Description& d);

}  // namespace vrpc::model
