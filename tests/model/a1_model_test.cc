// Differential tests of the A1 model: the URDF (read by urdfdom) and the MJCF (loaded by MuJoCo)
// generated from one A1Description must agree on mass, joints and foot kinematics; the MJCF
// must also simulate sensibly (a drop onto the floor under joint PD control).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "runtime/model/a1_description.h"
#include "runtime/model/mjcf.h"
#include "runtime/model/urdf.h"

namespace vrpc::model {
namespace {

constexpr LegJoint kJoints[] = {LegJoint::kHip, LegJoint::kThigh, LegJoint::kCalf};

/// A MuJoCo model and data loaded from the generated MJCF (through a temporary file).
struct Sim {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::string error;

  explicit Sim(const std::string& xml) {
    const auto path =
        std::filesystem::temp_directory_path() / ("vrpc_a1_" + std::to_string(::getpid()) + ".xml");
    std::ofstream(path) << xml;
    char err[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
    std::filesystem::remove(path);
    error = err;
    if (m) d = mj_makeData(m);
  }
  ~Sim() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  Sim(const Sim&) = delete;
  Sim& operator=(const Sim&) = delete;

  int id(mjtObj type, const std::string& name) const { return mj_name2id(m, type, name.c_str()); }

  /// Sets the trunk at (0, 0, z), level, and every leg's joints to `q`.
  void set_pose(double z, const Vec3& q) {
    mj_resetData(m, d);
    d->qpos[2] = z;
    d->qpos[3] = 1;
    for (Leg leg : kLegs)
      for (LegJoint j : kJoints)
        d->qpos[m->jnt_qposadr[id(mjOBJ_JOINT, joint_name(leg, j))]] = q[static_cast<int>(j)];
  }
};

/// A rigid transform with urdfdom's types.
struct Frame {
  urdf::Rotation r;  ///< identity by default
  urdf::Vector3 p;   ///< zero by default
};

Frame compose(const Frame& a, const Frame& b) {
  return {a.r * b.r, a.r * b.p + a.p};
}

/// Pose of `link` in the root link's frame, with revolute joints at the angles in `q`
/// (by joint name; absent joints at 0): our own forward kinematics over the urdfdom tree.
Frame link_pose(const urdf::ModelInterface& model, const std::string& link,
                const std::map<std::string, double>& q) {
  auto l = model.getLink(link);
  EXPECT_TRUE(l) << link;
  Frame f;
  while (l && l->parent_joint) {
    const urdf::Joint& j = *l->parent_joint;
    Frame origin{j.parent_to_joint_origin_transform.rotation,
                 j.parent_to_joint_origin_transform.position};
    Frame motion;
    if (j.type == urdf::Joint::REVOLUTE) {
      const auto it = q.find(j.name);
      const double a = it == q.end() ? 0.0 : it->second;
      const double s = std::sin(a / 2);
      motion.r.setFromQuaternion(j.axis.x * s, j.axis.y * s, j.axis.z * s, std::cos(a / 2));
    }
    f = compose(compose(origin, motion), f);
    l = model.getLink(j.parent_link_name);
  }
  return f;
}

class A1ModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    urdf_ = urdf::parseURDF(to_urdf(desc_));
    ASSERT_TRUE(urdf_) << "urdfdom rejected the generated URDF";
    ASSERT_TRUE(sim_.m) << "MuJoCo rejected the generated MJCF: " << sim_.error;
  }

  A1Description desc_;
  urdf::ModelInterfaceSharedPtr urdf_;
  Sim sim_{to_mjcf(desc_)};
};

TEST(A1Description, LegOrderAndUnitreeMapping) {
  EXPECT_STREQ(leg_name(kLegs[0]), "LF");
  EXPECT_STREQ(leg_name(kLegs[1]), "LH");
  EXPECT_STREQ(leg_name(kLegs[2]), "RH");
  EXPECT_STREQ(leg_name(kLegs[3]), "RF");
  // Unitree: FR=0, FL=1, RR=2, RL=3.
  EXPECT_EQ(unitree_index(Leg::kRF), 0);
  EXPECT_EQ(unitree_index(Leg::kLF), 1);
  EXPECT_EQ(unitree_index(Leg::kRH), 2);
  EXPECT_EQ(unitree_index(Leg::kLH), 3);
  const A1Description d;
  for (Leg leg : kLegs) {
    const Vec3 o = hip_origin(d, leg);
    EXPECT_EQ(o[0] > 0, leg == Leg::kLF || leg == Leg::kRF) << leg_name(leg);
    EXPECT_EQ(o[1] > 0, leg == Leg::kLF || leg == Leg::kLH) << leg_name(leg);
  }
}

TEST_F(A1ModelTest, TotalMassAgreesAndIsAboutTwelveAndAHalfKg) {
  double urdf_mass = 0;
  std::vector<urdf::LinkSharedPtr> links;
  urdf_->getLinks(links);
  for (const auto& l : links)
    if (l->inertial) urdf_mass += l->inertial->mass;
  const double mj_mass = mj_getTotalmass(sim_.m);
  EXPECT_NEAR(urdf_mass, mj_mass, 1e-9);
  EXPECT_NEAR(urdf_mass, total_mass(desc_), 1e-9);
  EXPECT_NEAR(urdf_mass, 12.5, 0.25);
}

TEST_F(A1ModelTest, EveryLinkMassAndComAgree) {
  std::vector<urdf::LinkSharedPtr> links;
  urdf_->getLinks(links);
  int with_mass = 0;
  for (const auto& l : links) {
    if (!l->inertial) continue;
    ++with_mass;
    const int b = sim_.id(mjOBJ_BODY, l->name);
    ASSERT_GE(b, 0) << "no MuJoCo body " << l->name;
    EXPECT_NEAR(sim_.m->body_mass[b], l->inertial->mass, 1e-12) << l->name;
    const urdf::Vector3& c = l->inertial->origin.position;
    EXPECT_NEAR(sim_.m->body_ipos[3 * b + 0], c.x, 1e-12) << l->name;
    EXPECT_NEAR(sim_.m->body_ipos[3 * b + 1], c.y, 1e-12) << l->name;
    EXPECT_NEAR(sim_.m->body_ipos[3 * b + 2], c.z, 1e-12) << l->name;
  }
  EXPECT_EQ(with_mass, 13);  // trunk + 4 × (hip, thigh, calf); feet are massless frames
}

TEST_F(A1ModelTest, JointsAxesLimitsAndActuatorsAgree) {
  int revolute = 0;
  for (const auto& [name, j] : urdf_->joints_)
    if (j->type == urdf::Joint::REVOLUTE) ++revolute;
  EXPECT_EQ(revolute, 12);
  EXPECT_EQ(sim_.m->njnt, 13);  // freejoint + 12 hinges
  EXPECT_EQ(sim_.m->nu, 12);
  for (Leg leg : kLegs) {
    for (LegJoint jt : kJoints) {
      const std::string name = joint_name(leg, jt);
      SCOPED_TRACE(name);
      const int index = 3 * static_cast<int>(leg) + static_cast<int>(jt);  // documented layout
      const auto uj = urdf_->getJoint(name);
      ASSERT_TRUE(uj);
      ASSERT_TRUE(uj->limits);
      const int mj = sim_.id(mjOBJ_JOINT, name);
      ASSERT_GE(mj, 0);
      EXPECT_EQ(sim_.m->jnt_type[mj], mjJNT_HINGE);
      EXPECT_TRUE(sim_.m->jnt_limited[mj]);
      EXPECT_EQ(sim_.m->jnt_axis[3 * mj + 0], uj->axis.x);
      EXPECT_EQ(sim_.m->jnt_axis[3 * mj + 1], uj->axis.y);
      EXPECT_EQ(sim_.m->jnt_axis[3 * mj + 2], uj->axis.z);
      EXPECT_EQ(sim_.m->jnt_range[2 * mj + 0], uj->limits->lower);
      EXPECT_EQ(sim_.m->jnt_range[2 * mj + 1], uj->limits->upper);
      const JointRange r = joint_range(desc_, jt);
      EXPECT_EQ(uj->limits->lower, r.lower);
      EXPECT_EQ(uj->limits->upper, r.upper);
      EXPECT_EQ(uj->limits->effort, 33.5);
      EXPECT_EQ(uj->limits->velocity, 21.0);
      // The motor driving this joint: ctrlrange = ±torque limit.
      int motor = -1;
      for (int u = 0; u < sim_.m->nu; ++u)
        if (sim_.m->actuator_trnid[2 * u] == mj) motor = u;
      ASSERT_GE(motor, 0);
      EXPECT_EQ(motor, index);
      EXPECT_EQ(sim_.m->jnt_qposadr[mj], 7 + index);
      EXPECT_TRUE(sim_.m->actuator_ctrllimited[motor]);
      EXPECT_EQ(sim_.m->actuator_ctrlrange[2 * motor + 0], -33.5);
      EXPECT_EQ(sim_.m->actuator_ctrlrange[2 * motor + 1], 33.5);
    }
  }
}

TEST_F(A1ModelTest, StandingFootPositionsAgreeAndHeightIsAbout027) {
  std::map<std::string, double> q;
  for (Leg leg : kLegs)
    for (LegJoint j : kJoints) q[joint_name(leg, j)] = desc_.stand_q[static_cast<int>(j)];
  const double z0 = 1.0;
  sim_.set_pose(z0, desc_.stand_q);
  mj_kinematics(sim_.m, sim_.d);
  double lowest = 0;
  for (Leg leg : kLegs) {
    const std::string foot = link_name(leg, "foot");
    SCOPED_TRACE(foot);
    const Frame f = link_pose(*urdf_, foot, q);
    const int site = sim_.id(mjOBJ_SITE, foot);
    const int geom = sim_.id(mjOBJ_GEOM, foot);
    ASSERT_GE(site, 0);
    ASSERT_GE(geom, 0);
    const double* s = sim_.d->site_xpos + 3 * site;
    const double* g = sim_.d->geom_xpos + 3 * geom;
    EXPECT_NEAR(s[0], f.p.x, 1e-6);
    EXPECT_NEAR(s[1], f.p.y, 1e-6);
    EXPECT_NEAR(s[2] - z0, f.p.z, 1e-6);
    EXPECT_NEAR(g[0], s[0], 1e-12);
    EXPECT_NEAR(g[1], s[1], 1e-12);
    EXPECT_NEAR(g[2], s[2], 1e-12);
    // The foot is below its hip, not beside it.
    const Vec3 hip = hip_origin(desc_, leg);
    EXPECT_NEAR(f.p.x, hip[0], 1e-9);
    EXPECT_NEAR(f.p.y, hip[1] + left_sign(leg) * desc_.thigh_offset, 1e-9);
    lowest = std::min(lowest, f.p.z);
  }
  const double height = -lowest + desc_.foot_radius;
  EXPECT_NEAR(height, 0.27, 0.02);
  EXPECT_NEAR(height, standing_height(desc_), 1e-9);
}

TEST_F(A1ModelTest, StandKeyframeRestsOnTheFloor) {
  ASSERT_EQ(sim_.m->nkey, 1);
  mj_resetDataKeyframe(sim_.m, sim_.d, 0);
  mj_forward(sim_.m, sim_.d);
  for (Leg leg : kLegs) {
    const int site = sim_.id(mjOBJ_SITE, link_name(leg, "foot"));
    EXPECT_NEAR(sim_.d->site_xpos[3 * site + 2], desc_.foot_radius, 1e-9) << leg_name(leg);
  }
}

TEST_F(A1ModelTest, DropOntoTheFloorUnderJointPdNeitherCollapsesNorExplodes) {
  const auto start = std::chrono::steady_clock::now();
  mjModel* m = sim_.m;
  mjData* d = sim_.d;
  sim_.set_pose(0.35, desc_.stand_q);
  const double kp = 80, kd = 2;
  const int steps = static_cast<int>(std::lround(0.5 / m->opt.timestep));
  double max_tau = 0;
  for (int step = 0; step < steps; ++step) {
    for (int u = 0; u < m->nu; ++u) {
      const int j = m->actuator_trnid[2 * u];
      const int jt = u % 3;  // actuators are in leg order, joints hip, thigh, calf
      const double err = desc_.stand_q[jt] - d->qpos[m->jnt_qposadr[j]];
      const double tau = kp * err - kd * d->qvel[m->jnt_dofadr[j]];
      d->ctrl[u] = std::clamp(tau, -desc_.torque_limit, desc_.torque_limit);
      max_tau = std::max(max_tau, std::abs(d->ctrl[u]));
    }
    mj_step(m, d);
  }
  const double z = d->qpos[2];
  EXPECT_TRUE(std::isfinite(z));
  EXPECT_GT(z, 0.15) << "the trunk collapsed";
  EXPECT_LT(z, 0.40) << "the trunk flew off";
  // Level and at rest near the stance: no explosion.
  EXPECT_NEAR(d->qpos[3], 1.0, 0.05) << "the trunk tipped over";
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(d->qvel[i]), 1.0) << "trunk velocity " << i;
  EXPECT_LE(max_tau, desc_.torque_limit);
  for (int i = 0; i < 4; ++i) {
    const int site = sim_.id(mjOBJ_SITE, link_name(kLegs[i], "foot"));
    EXPECT_LT(d->site_xpos[3 * site + 2], 0.03) << "foot off the floor: " << leg_name(kLegs[i]);
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(secs, 2.0);
  RecordProperty("final_trunk_height", std::to_string(z));
}

}  // namespace
}  // namespace vrpc::model
