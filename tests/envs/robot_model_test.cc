// The G1-like robot model (assets/g1/g1.xml) against the documented joint table (docs/design.md,
// docs/robot.md): names and order, ranges, torque limits, masses, default pose, collision
// filter, sensor mounts, and standing under PD control on flat ground.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "envs/pd_controller.h"
#include "tests/test_support.h"

namespace hmloco {
namespace {

using testing::CountWarnings;
using testing::LoadTestModel;
using testing::RepoPath;

constexpr int kNumJoints = 23;
constexpr double kGravity = 9.81;

struct JointSpec {
  const char* name;
  double lower, upper;  // rad
  double torque_limit;  // N m
  double default_pos;   // rad
  double kp, kd;        // training gains (configs/robot/g1.yaml)
};

// Action order. Right roll ranges are the left ones mirrored.
constexpr std::array<JointSpec, kNumJoints> kJoints = {{
    {"left_hip_pitch", -2.53, 2.88, 88, -0.1, 100, 2},
    {"left_hip_roll", -0.52, 2.97, 88, 0.0, 100, 2},
    {"left_hip_yaw", -2.76, 2.76, 88, 0.0, 100, 2},
    {"left_knee", -0.087, 2.88, 139, 0.3, 150, 4},
    {"left_ankle_pitch", -0.87, 0.52, 50, -0.2, 40, 2},
    {"left_ankle_roll", -0.26, 0.26, 50, 0.0, 40, 2},
    {"right_hip_pitch", -2.53, 2.88, 88, -0.1, 100, 2},
    {"right_hip_roll", -2.97, 0.52, 88, 0.0, 100, 2},
    {"right_hip_yaw", -2.76, 2.76, 88, 0.0, 100, 2},
    {"right_knee", -0.087, 2.88, 139, 0.3, 150, 4},
    {"right_ankle_pitch", -0.87, 0.52, 50, -0.2, 40, 2},
    {"right_ankle_roll", -0.26, 0.26, 50, 0.0, 40, 2},
    {"waist_yaw", -2.62, 2.62, 88, 0.0, 200, 5},
    {"left_shoulder_pitch", -3.09, 2.67, 25, 0.3, 40, 1},
    {"left_shoulder_roll", -1.59, 2.25, 25, 0.25, 40, 1},
    {"left_shoulder_yaw", -2.62, 2.62, 25, 0.0, 40, 1},
    {"left_elbow", -1.05, 2.09, 25, 0.97, 40, 1},
    {"left_wrist_roll", -1.97, 1.97, 25, 0.15, 40, 1},
    {"right_shoulder_pitch", -3.09, 2.67, 25, 0.3, 40, 1},
    {"right_shoulder_roll", -2.25, 1.59, 25, -0.25, 40, 1},
    {"right_shoulder_yaw", -2.62, 2.62, 25, 0.0, 40, 1},
    {"right_elbow", -1.05, 2.09, 25, 0.97, 40, 1},
    {"right_wrist_roll", -1.97, 1.97, 25, -0.15, 40, 1},
}};

// Stance-hold gains for standing without a policy: the training gains except knees and ankles.
// With feet flat, the ankles must be stiffer than the gravity stiffness m g h of the whole body
// (~210 N m / rad for two ankles; the training ankles give 2 x 40), and the bent knees carry a
// nearly neutral sagittal mode that the training knees (150) leave undamped (docs/robot.md).
constexpr double kHoldKneeKp = 400, kHoldKneeKd = 10;
constexpr double kHoldAnkleKp = 300, kHoldAnkleKd = 10;

bool IsKnee(const std::string& name) { return name.find("knee") != std::string::npos; }
bool IsAnkle(const std::string& name) { return name.find("ankle") != std::string::npos; }

RobotConfig MakeRobotConfig(bool hold_gains) {
  RobotConfig robot;
  for (const JointSpec& j : kJoints) {
    JointConfig jc{j.name, j.default_pos, j.kp, j.kd};
    if (hold_gains && IsKnee(j.name)) jc.kp = kHoldKneeKp, jc.kd = kHoldKneeKd;
    if (hold_gains && IsAnkle(j.name)) jc.kp = kHoldAnkleKp, jc.kd = kHoldAnkleKd;
    robot.joints.push_back(jc);
  }
  return robot;
}

struct ModelFixture : public ::testing::Test {
  void SetUp() override {
    m = LoadTestModel("assets/g1/g1.xml");
    ASSERT_NE(m, nullptr);
  }
  void TearDown() override {
    if (m) mj_deleteModel(m);
  }
  int Id(mjtObj type, const char* name) const { return mj_name2id(m, type, name); }
  mjModel* m = nullptr;
};

TEST_F(ModelFixture, ActuatorsAreMotorsInActionOrder) {
  ASSERT_EQ(m->nu, kNumJoints);
  ASSERT_EQ(m->njnt, kNumJoints + 1);  // + the free joint
  EXPECT_EQ(m->nq, 7 + kNumJoints);
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_STREQ(mj_id2name(m, mjOBJ_JOINT, 0), "root");
  for (int i = 0; i < kNumJoints; ++i) {
    SCOPED_TRACE(kJoints[i].name);
    ASSERT_STREQ(mj_id2name(m, mjOBJ_ACTUATOR, i), kJoints[i].name);
    ASSERT_EQ(m->actuator_trntype[i], mjTRN_JOINT);
    const int joint_id = m->actuator_trnid[2 * i];
    EXPECT_STREQ(mj_id2name(m, mjOBJ_JOINT, joint_id), kJoints[i].name);
    // Action order is also qpos/qvel order after the free joint.
    EXPECT_EQ(m->jnt_qposadr[joint_id], 7 + i);
    EXPECT_EQ(m->jnt_dofadr[joint_id], 6 + i);
    EXPECT_EQ(m->actuator_gear[6 * i], 1.0);
    EXPECT_EQ(m->actuator_dyntype[i], mjDYN_NONE);
    EXPECT_EQ(m->actuator_gaintype[i], mjGAIN_FIXED);
    EXPECT_EQ(m->actuator_biastype[i], mjBIAS_NONE);
    EXPECT_TRUE(m->actuator_ctrllimited[i]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * i], -kJoints[i].torque_limit);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * i + 1], kJoints[i].torque_limit);
  }
}

TEST_F(ModelFixture, JointRangesAndArmatureAsDocumented) {
  for (const JointSpec& j : kJoints) {
    SCOPED_TRACE(j.name);
    const int id = Id(mjOBJ_JOINT, j.name);
    ASSERT_GE(id, 0);
    EXPECT_EQ(m->jnt_type[id], mjJNT_HINGE);
    EXPECT_TRUE(m->jnt_limited[id]);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * id], j.lower);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * id + 1], j.upper);
    EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[id]], 0.01);
    EXPECT_GT(m->dof_damping[m->jnt_dofadr[id]], 0.0);
    EXPECT_LE(m->dof_damping[m->jnt_dofadr[id]], 0.5);  // small next to the PD kd
    // Bodies are named after their joint.
    EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[id]),
                 (std::string(j.name) == "waist_yaw" ? std::string("torso_link")
                                                     : std::string(j.name) + "_link")
                     .c_str());
  }
  // Mirror symmetry: right roll ranges are the negated left ranges; everything else equal.
  for (int i = 0; i < 6; ++i) {
    const JointSpec& l = kJoints[i];
    const JointSpec& r = kJoints[6 + i];
    const bool roll = std::string(l.name).find("roll") != std::string::npos;
    EXPECT_DOUBLE_EQ(r.lower, roll ? -l.upper : l.lower) << r.name;
    EXPECT_DOUBLE_EQ(r.upper, roll ? -l.lower : l.upper) << r.name;
  }
  for (int i = 0; i < 5; ++i) {
    const JointSpec& l = kJoints[13 + i];
    const JointSpec& r = kJoints[18 + i];
    const bool roll = std::string(l.name).find("roll") != std::string::npos;
    EXPECT_DOUBLE_EQ(r.lower, roll ? -l.upper : l.lower) << r.name;
    EXPECT_DOUBLE_EQ(r.upper, roll ? -l.lower : l.upper) << r.name;
  }
}

TEST_F(ModelFixture, MassesAsPublished) {
  EXPECT_NEAR(mj_getTotalmass(m), 34.0, 2.0);
  const std::vector<std::pair<const char*, double>> links = {{"pelvis", 3.81},
                                                             {"torso_link", 9.84},
                                                             {"left_hip_pitch_link", 1.35},
                                                             {"left_hip_roll_link", 1.52},
                                                             {"left_hip_yaw_link", 1.70},
                                                             {"left_knee_link", 1.93},
                                                             {"left_ankle_pitch_link", 0.07},
                                                             {"left_ankle_roll_link", 0.61}};
  for (const auto& [name, mass] : links) {
    const int id = Id(mjOBJ_BODY, name);
    ASSERT_GE(id, 0) << name;
    EXPECT_NEAR(m->body_mass[id], mass, 1e-9) << name;
  }
  // Each leg ~7.19 kg and each arm ~3.05 kg; left and right equal.
  for (const char* side : {"left", "right"}) {
    const int hip = Id(mjOBJ_BODY, (std::string(side) + "_hip_pitch_link").c_str());
    const int shoulder = Id(mjOBJ_BODY, (std::string(side) + "_shoulder_pitch_link").c_str());
    ASSERT_GE(hip, 0);
    ASSERT_GE(shoulder, 0);
    EXPECT_NEAR(m->body_subtreemass[hip], 7.19, 0.05) << side;
    EXPECT_NEAR(m->body_subtreemass[shoulder], 3.05, 0.05) << side;
  }
}

TEST_F(ModelFixture, HomeKeyframeIsTheDefaultPose) {
  const int key = Id(mjOBJ_KEY, "home");
  ASSERT_GE(key, 0);
  const double* q = m->key_qpos + key * m->nq;
  const double root[7] = {0, 0, 0.79, 1, 0, 0, 0};
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(q[i], root[i]) << "root qpos " << i;
  for (int i = 0; i < kNumJoints; ++i)
    EXPECT_DOUBLE_EQ(q[7 + i], kJoints[i].default_pos) << kJoints[i].name;
  // The free joint's spawn height equals the body's own position.
  EXPECT_DOUBLE_EQ(m->body_pos[3 * Id(mjOBJ_BODY, "pelvis") + 2], 0.79);
}

TEST_F(ModelFixture, CollisionFilterMeansTerrainOnly) {
  // A terrain geom has contype = conaffinity = 1 (scene builder, tests/data/g1_plane.xml).
  auto collide = [](int type_a, int aff_a, int type_b, int aff_b) {
    return (type_a & aff_b) || (type_b & aff_a);
  };
  std::vector<int> collision;
  for (int g = 0; g < m->ngeom; ++g) {
    SCOPED_TRACE(g);
    EXPECT_NE(m->geom_bodyid[g], 0) << "world geom in the robot file";
    EXPECT_NE(m->geom_type[g], mjGEOM_PLANE);
    EXPECT_NE(m->geom_type[g], mjGEOM_HFIELD);
    const bool collides = m->geom_contype[g] || m->geom_conaffinity[g];
    EXPECT_EQ(m->geom_group[g], collides ? 3 : 1);
    if (collides) {
      EXPECT_TRUE(collide(m->geom_contype[g], m->geom_conaffinity[g], 1, 1));
      EXPECT_EQ(m->geom_condim[g], 3);
      collision.push_back(g);
    }
  }
  for (int a : collision) {
    for (int b : collision) {
      EXPECT_FALSE(collide(m->geom_contype[a], m->geom_conaffinity[a], m->geom_contype[b],
                           m->geom_conaffinity[b]))
          << "self-collision between geoms " << a << " and " << b;
    }
  }
  // Feet: 4 spheres each with friction 1 spanning heel 5 cm behind to toe 12 cm ahead of the ankle.
  for (const char* foot : {"left_ankle_roll_link", "right_ankle_roll_link"}) {
    const int body = Id(mjOBJ_BODY, foot);
    ASSERT_GE(body, 0);
    int spheres = 0;
    double x_min = 1, x_max = -1;
    for (int g : collision) {
      if (m->geom_bodyid[g] != body) continue;
      EXPECT_EQ(m->geom_type[g], mjGEOM_SPHERE) << foot;
      EXPECT_DOUBLE_EQ(m->geom_friction[3 * g], 1.0) << foot;
      x_min = std::min(x_min, m->geom_pos[3 * g] - m->geom_size[3 * g]);
      x_max = std::max(x_max, m->geom_pos[3 * g] + m->geom_size[3 * g]);
      ++spheres;
    }
    EXPECT_EQ(spheres, 4) << foot;
    EXPECT_NEAR(x_min, -0.05, 1e-9) << foot;
    EXPECT_NEAR(x_max, 0.12, 1e-9) << foot;
  }
  // Bodies that end an episode on contact must have collision geoms.
  for (const char* name : {"pelvis", "torso_link", "left_knee_link", "right_knee_link"}) {
    const int body = Id(mjOBJ_BODY, name);
    int n = 0;
    for (int g : collision) n += m->geom_bodyid[g] == body;
    EXPECT_GE(n, 1) << name;
  }
}

TEST_F(ModelFixture, SensorMountsOnTheTorsoAndHead) {
  const int torso = Id(mjOBJ_BODY, "torso_link");
  const int imu = Id(mjOBJ_SITE, "imu");
  const int cam_site = Id(mjOBJ_SITE, "depth_camera");
  const int lidar = Id(mjOBJ_SITE, "lidar");
  const int cam = Id(mjOBJ_CAMERA, "depth_camera");
  ASSERT_GE(imu, 0);
  ASSERT_GE(cam_site, 0);
  ASSERT_GE(lidar, 0);
  ASSERT_GE(cam, 0);
  EXPECT_EQ(m->site_bodyid[imu], torso);
  EXPECT_EQ(m->site_bodyid[cam_site], torso);
  EXPECT_EQ(m->site_bodyid[lidar], torso);
  EXPECT_EQ(m->cam_bodyid[cam], torso);
  // Head sensors sit at head height (> 0.35 m above the waist joint).
  EXPECT_GT(m->cam_pos[3 * cam + 2], 0.35);
  EXPECT_GT(m->site_pos[3 * lidar + 2], 0.35);

  // The camera looks along its -z axis: forward (+x) and 45..60 deg down in the torso frame.
  mjtNum rot[9];
  mju_quat2Mat(rot, m->cam_quat + 4 * cam);  // columns are the camera axes in the body frame
  const double view[3] = {-rot[2], -rot[5], -rot[8]};
  const double pitch_down = std::atan2(-view[2], view[0]);
  EXPECT_GT(view[0], 0.0);
  EXPECT_NEAR(view[1], 0.0, 1e-9);
  EXPECT_GE(pitch_down, 45.0 * M_PI / 180);
  EXPECT_LE(pitch_down, 60.0 * M_PI / 180);
  // The site has the camera's pose.
  for (int k = 0; k < 3; ++k)
    EXPECT_DOUBLE_EQ(m->site_pos[3 * cam_site + k], m->cam_pos[3 * cam + k]);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(m->site_quat[4 * cam_site + k], m->cam_quat[4 * cam + k], 1e-12);

  // The LiDAR is mounted upside down: its z axis points down, its x axis forward.
  mju_quat2Mat(rot, m->site_quat + 4 * lidar);
  EXPECT_NEAR(rot[8], -1.0, 1e-9);  // z axis . body z
  EXPECT_NEAR(rot[0], 1.0, 1e-9);   // x axis . body x
}

TEST_F(ModelFixture, YamlJointTableMatches) {
  // configs/robot/g1.yaml is read by app/; here its joint lines are compared with the table.
  std::ifstream in(RepoPath("configs/robot/g1.yaml"));
  ASSERT_TRUE(in.good());
  const std::regex line_re(
      R"(^\s*- \{name: (\w+), default_pos: ([-0-9.]+), kp: ([0-9.]+), kd: ([0-9.]+)\}\s*$)");
  std::string line;
  int i = 0;
  while (std::getline(in, line)) {
    std::smatch match;
    if (!std::regex_match(line, match, line_re)) continue;
    ASSERT_LT(i, kNumJoints);
    EXPECT_EQ(match[1].str(), kJoints[i].name);
    EXPECT_DOUBLE_EQ(std::stod(match[2].str()), kJoints[i].default_pos) << kJoints[i].name;
    EXPECT_DOUBLE_EQ(std::stod(match[3].str()), kJoints[i].kp) << kJoints[i].name;
    EXPECT_DOUBLE_EQ(std::stod(match[4].str()), kJoints[i].kd) << kJoints[i].name;
    ++i;
  }
  EXPECT_EQ(i, kNumJoints);
}

// The robot in tests/data/g1_plane.xml (dt 0.005) under PD control of the default pose.
class StandingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = LoadTestModel("tests/data/g1_plane.xml");
    ASSERT_NE(m_, nullptr);
    ASSERT_DOUBLE_EQ(m_->opt.timestep, 0.005);
    d_ = mj_makeData(m_);
    pelvis_ = mj_name2id(m_, mjOBJ_BODY, "pelvis");
    torso_ = mj_name2id(m_, mjOBJ_BODY, "torso_link");
    ASSERT_GE(pelvis_, 0);
    ASSERT_GE(torso_, 0);
  }
  void TearDown() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
  }

  // Holds the default pose for `seconds`; `push` (N, world frame) acts on the torso during
  // [1.0, 1.2) s. Returns the lowest pelvis height seen.
  double Hold(const PdController& pd, double seconds, const double push[3]) {
    mj_resetDataKeyframe(m_, d_, mj_name2id(m_, mjOBJ_KEY, "home"));
    pd.SetDefaultPose(d_);
    std::vector<double> targets(pd.default_pos().data(),
                                pd.default_pos().data() + pd.num_joints());  // (num_joints)
    double min_height = d_->qpos[2];
    const int steps = static_cast<int>(std::lround(seconds / m_->opt.timestep));
    for (int s = 0; s < steps; ++s) {
      const bool pushing = d_->time >= 1.0 && d_->time < 1.2;
      for (int k = 0; k < 3; ++k) d_->xfrc_applied[6 * torso_ + k] = pushing ? push[k] : 0.0;
      pd.Apply(targets.data(), d_, nullptr);
      mj_step(m_, d_);
      min_height = std::min(min_height, d_->xpos[3 * pelvis_ + 2]);
    }
    return min_height;
  }
  // Cosine of the angle between the pelvis z axis and world z.
  double Uprightness() const { return d_->xmat[9 * pelvis_ + 8]; }

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int pelvis_ = -1, torso_ = -1;
};

TEST_F(StandingTest, HoldGainsExceedTheGravityStiffnessAtTheAnkles) {
  // Analytic stability condition of the whole body rocking on flat feet: the two ankles' stiffness
  // must exceed m g h, h = centre-of-mass height above the ankle pitch axes.
  mj_resetDataKeyframe(m_, d_, mj_name2id(m_, mjOBJ_KEY, "home"));
  mj_forward(m_, d_);
  const int ankle = mj_name2id(m_, mjOBJ_BODY, "left_ankle_pitch_link");
  ASSERT_GE(ankle, 0);
  const double h = d_->subtree_com[3 * pelvis_ + 2] - d_->xpos[3 * ankle + 2];
  const double gravity_stiffness = mj_getTotalmass(m_) * kGravity * h;
  EXPECT_GT(h, 0.5);
  EXPECT_GT(2 * kHoldAnkleKp, 1.5 * gravity_stiffness);
  // The centre of mass lies over the support polygon of the feet (heel -5 cm .. toe +12 cm).
  const double com_x = d_->subtree_com[3 * pelvis_];
  EXPECT_GT(com_x, d_->xpos[3 * ankle] - 0.05);
  EXPECT_LT(com_x, d_->xpos[3 * ankle] + 0.12);
}

TEST_F(StandingTest, StandsFiveSecondsHoldingTheDefaultPose) {
  const PdController pd(m_, MakeRobotConfig(/*hold_gains=*/true));
  const double no_push[3] = {0, 0, 0};
  const double min_height = Hold(pd, 5.0, no_push);
  EXPECT_GT(min_height, 0.7);
  EXPECT_NEAR(d_->xpos[3 * pelvis_ + 2], 0.78, 0.01);  // the base-height target
  EXPECT_GT(Uprightness(), std::cos(0.05));
  EXPECT_EQ(CountWarnings(d_), 0);
  // Standing still: the free joint has come to rest and both feet carry the weight.
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(d_->qvel[k], 0.0, 0.05) << "root dof " << k;
  double normal_force = 0;
  for (int c = 0; c < d_->ncon; ++c) {
    mjtNum force[6];
    mj_contactForce(m_, d_, c, force);
    normal_force += force[0];
  }
  EXPECT_NEAR(normal_force, mj_getTotalmass(m_) * kGravity, 0.05 * mj_getTotalmass(m_) * kGravity);
}

TEST_F(StandingTest, RecoversFromSmallPushes) {
  const PdController pd(m_, MakeRobotConfig(/*hold_gains=*/true));
  // 10 N for 0.2 s on the torso (2 N s) forward, backward and sideways; about half of what
  // topples it (docs/robot.md).
  const double pushes[4][3] = {{10, 0, 0}, {-10, 0, 0}, {0, 10, 0}, {0, -10, 0}};
  for (const auto& push : pushes) {
    SCOPED_TRACE(::testing::Message() << "push " << push[0] << " " << push[1]);
    EXPECT_GT(Hold(pd, 4.0, push), 0.7);
    EXPECT_GT(Uprightness(), std::cos(0.05));
    EXPECT_EQ(CountWarnings(d_), 0);
  }
}

}  // namespace
}  // namespace hmloco
