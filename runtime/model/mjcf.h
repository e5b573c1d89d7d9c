// MJCF generator for the A1 (the MuJoCo model the simulator backend loads).
#pragma once

#include <string>

#include "runtime/model/a1_description.h"

namespace vrpc::model {

/// The MuJoCo MJCF of `d`: a floor plane "floor", body "trunk" with a freejoint "root" placed at
/// the standing height, per leg bodies `<leg>_hip`, `<leg>_thigh`, `<leg>_calf` with hinge joints
/// named as in the URDF (same axes and ranges, damping and armature), a foot sphere geom and a
/// site both named `<leg>_foot` on the calf, and 12 torque motors named after the joint without
/// "_joint" with ctrlrange = ±torque limit, in leg order LF, LH, RH, RF, joints hip, thigh, calf.
/// Robot geoms touch the floor only, never each other. Keyframe "stand" holds `d.stand_q` with
/// the feet on the floor. Masses come from the explicit inertials only (geoms add none), so the
/// total mass equals the URDF's.
std::string to_mjcf(const A1Description& d);

}  // namespace vrpc::model
