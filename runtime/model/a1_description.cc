#include "runtime/model/a1_description.h"

#include <cassert>
#include <cmath>

namespace vrpc::model {

const char* leg_name(Leg leg) {
  switch (leg) {
    case Leg::kLF:
      return "LF";
    case Leg::kLH:
      return "LH";
    case Leg::kRH:
      return "RH";
    case Leg::kRF:
      return "RF";
  }
  assert(false && "unknown leg");
  return "";
}

int unitree_index(Leg leg) {
  switch (leg) {
    case Leg::kLF:
      return 1;  // FL
    case Leg::kLH:
      return 3;  // RL
    case Leg::kRH:
      return 2;  // RR
    case Leg::kRF:
      return 0;  // FR
  }
  assert(false && "unknown leg");
  return -1;
}

double front_sign(Leg leg) {
  return leg == Leg::kLF || leg == Leg::kRF ? 1.0 : -1.0;
}

double left_sign(Leg leg) {
  return leg == Leg::kLF || leg == Leg::kLH ? 1.0 : -1.0;
}

std::string joint_name(Leg leg, LegJoint joint) {
  static constexpr const char* kParts[] = {"hip", "thigh", "calf"};
  return std::string(leg_name(leg)) + "_" + kParts[static_cast<int>(joint)] + "_joint";
}

std::string link_name(Leg leg, const char* part) {
  return std::string(leg_name(leg)) + "_" + part;
}

JointRange joint_range(const A1Description& d, LegJoint joint) {
  switch (joint) {
    case LegJoint::kHip:
      return d.hip_range;
    case LegJoint::kThigh:
      return d.thigh_range;
    case LegJoint::kCalf:
      return d.calf_range;
  }
  assert(false && "unknown joint");
  return {};
}

Vec3 joint_axis(LegJoint joint) {
  return joint == LegJoint::kHip ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
}

Vec3 hip_origin(const A1Description& d, Leg leg) {
  return {front_sign(leg) * d.hip_x, left_sign(leg) * d.hip_y, 0.0};
}

Inertial leg_inertial(const A1Description& d, Leg leg, LegJoint part) {
  Inertial in;
  switch (part) {
    case LegJoint::kHip:
      in = d.hip;
      in.com[0] *= front_sign(leg);
      in.com[1] *= left_sign(leg);
      break;
    case LegJoint::kThigh:
      in = d.thigh;
      in.com[1] *= left_sign(leg);
      break;
    case LegJoint::kCalf:
      in = d.calf;
      break;
  }
  return in;
}

double total_mass(const A1Description& d) {
  return d.trunk.mass + 4 * (d.hip.mass + d.thigh.mass + d.calf.mass);
}

double standing_height(const A1Description& d) {
  const double q_thigh = d.stand_q[1];
  const double q_calf = d.stand_q[2];
  // Planar two-link chain hanging along −z; the abduction angle tilts it about x.
  const double depth =
      d.thigh_length * std::cos(q_thigh) + d.calf_length * std::cos(q_thigh + q_calf);
  return depth * std::cos(d.stand_q[0]) + d.foot_radius;
}

}  // namespace vrpc::model
