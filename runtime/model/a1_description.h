// The Unitree A1 quadruped: one plain struct that every generated model (URDF, MJCF) reads.
#pragma once

#include <array>
#include <string>

namespace vrpc::model {

/// A vector or point in metres (or a diagonal of an inertia tensor in kg·m²).
using Vec3 = std::array<double, 3>;

/// The four legs in the paper's gait-table order. Unitree's own order is FR, FL, RR, RL;
/// `unitree_index` maps between the two.
enum class Leg { kLF = 0, kLH = 1, kRH = 2, kRF = 3 };

/// All legs, in order (LF, LH, RH, RF).
inline constexpr std::array<Leg, 4> kLegs = {Leg::kLF, Leg::kLH, Leg::kRH, Leg::kRF};

/// The three joints of one leg, from the trunk outwards.
enum class LegJoint { kHip = 0, kThigh = 1, kCalf = 2 };

/// "LF", "LH", "RH" or "RF".
const char* leg_name(Leg leg);

/// The leg's index in Unitree's order FR=0, FL=1, RR=2, RL=3 (so LF→1, LH→3, RH→2, RF→0).
int unitree_index(Leg leg);

/// +1 for a front leg (LF, RF), −1 for a hind leg.
double front_sign(Leg leg);

/// +1 for a left leg (LF, LH), −1 for a right leg.
double left_sign(Leg leg);

/// Joint name used in both generated models, e.g. "LF_thigh_joint".
std::string joint_name(Leg leg, LegJoint joint);

/// Link (URDF) or body (MJCF) name: "trunk", or e.g. "RH_calf"; the foot is "RH_foot"
/// (a fixed link in the URDF, a sphere geom and a site on the calf body in the MJCF).
std::string link_name(Leg leg, const char* part);

/// Mass, centre of mass (in the link frame) and principal moments of one rigid link.
/// The principal axes are taken aligned with the link frame (a simplification: the
/// Unitree/Menagerie inertias are slightly rotated).
struct Inertial {
  double mass = 0;  ///< kg
  Vec3 com{};       ///< centre of mass in the link frame, m
  Vec3 diagonal{};  ///< Ixx, Iyy, Izz about the centre of mass, kg·m²
};

/// Position range of one joint, rad.
struct JointRange {
  double lower = 0;  ///< rad
  double upper = 0;  ///< rad
};

/// The A1 as the generators see it. Default values are the A1; see runtime/model/README.md for
/// where each figure comes from. Leg-dependent figures are given for the left front leg (LF)
/// and mirrored: x by `front_sign`, y by `left_sign`, as stated per field.
struct A1Description {
  std::string name = "a1";  ///< model name in the URDF and MJCF

  /// Trunk (body) link.
  Inertial trunk{4.713, {0.0, 0.0041, -0.0005}, {0.0158533, 0.0377999, 0.0456542}};
  Vec3 trunk_box{0.267, 0.194, 0.114};  ///< full extents of the trunk collision box, m

  // Kinematics.
  double hip_x = 0.1805;         ///< |x| of the hip (abduction) joints in the trunk frame, m
  double hip_y = 0.047;          ///< |y| of the hip joints in the trunk frame, m
  double thigh_offset = 0.0838;  ///< |y| of the thigh joint in the hip frame (outwards), m
  double thigh_length = 0.2;     ///< thigh joint to calf joint, along −z, m
  double calf_length = 0.2;      ///< calf joint to foot centre, along −z, m
  double foot_radius = 0.02;     ///< foot sphere radius, m

  // Dynamics of the leg links (LF values; hip com x mirrors with front_sign, hip and thigh com
  // y with left_sign). The calf mass includes the foot.
  /// Hip link (moved by the abduction joint).
  Inertial hip{0.696, {-0.003311, 0.000635, 3.1e-05}, {0.000469246, 0.00080749, 0.000552929}};
  /// Thigh link.
  Inertial thigh{1.013, {-0.003237, -0.022327, -0.027326}, {0.00555739, 0.00513936, 0.00133944}};
  /// Calf link, foot included.
  Inertial calf{0.226, {0.00472659, 0.0, -0.131975}, {0.00340344, 0.00339393, 3.54834e-05}};

  // Collision shapes other than the trunk box and the feet.
  double hip_radius = 0.04;       ///< hip collision cylinder radius (axis along y), m
  double hip_width = 0.04;        ///< hip collision cylinder length, m
  double hip_cylinder_y = 0.055;  ///< |y| of the hip cylinder's centre in the hip frame, m
  double thigh_radius = 0.015;    ///< thigh collision cylinder radius, m
  double calf_radius = 0.01;      ///< calf collision cylinder radius, m

  // Joints.
  JointRange hip_range{-0.802851, 0.802851};   ///< abduction, rad (axis +x)
  JointRange thigh_range{-1.0472, 4.18879};    ///< thigh, rad (axis +y)
  JointRange calf_range{-2.69653, -0.916298};  ///< calf (knee), rad (axis +y)
  double torque_limit = 33.5;                  ///< per joint, N·m
  double speed_limit = 21.0;                   ///< per joint, rad/s (URDF only; MJCF has none)
  double joint_damping = 1.0;                  ///< viscous damping, N·m·s/rad
  double armature = 0.01;                      ///< rotor inertia seen at the joint, kg·m²

  // Nominal stance.
  Vec3 stand_q{0.0, 0.9, -1.8};  ///< (hip, thigh, calf) of every leg when standing, rad
  double foot_friction = 0.8;    ///< sliding friction of the feet against the floor
};

/// Range of one joint of `d`.
JointRange joint_range(const A1Description& d, LegJoint joint);

/// Unit axis of one joint in its link frame: +x for the hip, +y for thigh and calf.
Vec3 joint_axis(LegJoint joint);

/// Origin of a leg's hip joint in the trunk frame.
Vec3 hip_origin(const A1Description& d, Leg leg);

/// Inertial of the link moved by joint `part` of `leg`, mirrored from the
/// LF figures of `d`.
Inertial leg_inertial(const A1Description& d, Leg leg, LegJoint part);

/// Sum of all link masses, kg.
double total_mass(const A1Description& d);

/// Trunk height above a flat floor at the stance `d.stand_q` (trunk level): the foot centre's
/// depth below the trunk origin plus the foot radius, m. Exact for zero abduction (the A1's
/// stance); with abduction the lateral thigh offset's small vertical share is ignored.
double standing_height(const A1Description& d);

}  // namespace vrpc::model
