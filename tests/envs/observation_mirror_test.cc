// Left-right mirror maps: the G1's joint mirror derived from its axes (pitch joints keep their
// sign, roll and yaw joints flip it), every catalog term's mirror is an involution, the observation
// of a mirrored MuJoCo state equals the mirrored observation, the heightmap mirror on a symmetric
// stair tile, and refusals (a joint without a partner, a term without a rule).
#include "envs/observations/observation_mirror.h"

#include <gtest/gtest.h>

#include <cmath>

#include "envs/heightmap/heightmap_grid.h"
#include "envs/heightmap/heightmap_source.h"
#include "envs/mdp/robot_state_updater.h"
#include "envs/observations/observation_manager.h"
#include "envs/random.h"
#include "envs/scene.h"
#include "envs/terrain/terrain_map.h"
#include "tests/envs/env_test_config.h"

namespace hmloco {
namespace {

using testing::Obs;
using testing::SmallEnvConfig;

struct Robot {
  explicit Robot(const EnvConfig& c)
      : terrain(c.terrain),
        model(BuildSceneModel(c.robot, c.sim, terrain)),
        pd(model.get(), c.robot),
        updater(model.get(), c.robot, c.terminations, pd) {}
  TerrainMap terrain;
  MjModelPtr model;
  PdController pd;
  RobotStateUpdater updater;
};

TEST(ObservationMirror, G1JointMirrorPairsSidesAndFlipsRollAndYaw) {
  EnvConfig c = SmallEnvConfig();
  c.terrain.mode = "plane";
  Robot robot(c);
  const SignedPermutation m = JointMirror(robot.model.get(), robot.pd);
  const std::vector<std::string>& names = robot.pd.joint_names();
  ASSERT_EQ(m.size(), 23);
  EXPECT_TRUE(m.IsInvolution());
  for (int i = 0; i < m.size(); ++i) {
    std::string partner = names[i];
    if (partner.rfind("left_", 0) == 0) partner = "right_" + partner.substr(5);
    else if (partner.rfind("right_", 0) == 0) partner = "left_" + partner.substr(6);
    EXPECT_EQ(names[m.source[i]], partner);
    const bool flips = names[i].find("roll") != std::string::npos ||
                       names[i].find("yaw") != std::string::npos;
    EXPECT_EQ(m.sign[i], flips ? -1.0f : 1.0f) << names[i];
  }
}

TEST(ObservationMirror, EveryCatalogTermHasAnInvolutiveMirror) {
  EnvConfig c = SmallEnvConfig();
  c.terrain.mode = "plane";
  Robot robot(c);
  const HeightmapGrid grid = HeightmapGrid::FromConfig(c.heightmap);
  const MirrorContext context{JointMirror(robot.model.get(), robot.pd), {grid.nx, grid.ny}};
  for (const auto& [name, def] : ObservationTermCatalog(23, grid.num_points())) {
    SCOPED_TRACE(name);
    ASSERT_NE(def.mirror, MirrorRule::kNone);
    const SignedPermutation m = TermMirror(def.mirror, def.size, context);
    EXPECT_TRUE(m.IsInvolution());
    const Eigen::MatrixXf x = Eigen::MatrixXf::Random(def.size, 3);
    Eigen::MatrixXf once(def.size, 3), twice(def.size, 3);
    m.Apply(x, once);
    m.Apply(once, twice);
    EXPECT_EQ(twice, x);
  }
  EXPECT_THROW(TermMirror(MirrorRule::kNone, 3, context), std::invalid_argument);
  EXPECT_THROW(TermMirror(MirrorRule::kVector, 4, context), std::invalid_argument);
}

// Reflection across the world plane y = y0 (the robot's sagittal plane when it faces +x there):
// positions (x, 2 y0 - y, z), quaternion (w, -x, y, -z), linear velocity (x, -y, z), the free
// joint's local angular velocity (-x, y, -z), joints through the joint mirror.
void MirrorState(const mjModel* m, const mjData* d, const RobotStateUpdater& updater,
                 const SignedPermutation& joints, const PdController& pd, double y0, mjData* out) {
  mj_resetData(m, out);
  const int q = updater.root_qpos_adr(), v = updater.root_dof_adr();
  out->qpos[q + 0] = d->qpos[q + 0];
  out->qpos[q + 1] = 2 * y0 - d->qpos[q + 1];
  out->qpos[q + 2] = d->qpos[q + 2];
  out->qpos[q + 3] = d->qpos[q + 3];
  out->qpos[q + 4] = -d->qpos[q + 4];
  out->qpos[q + 5] = d->qpos[q + 5];
  out->qpos[q + 6] = -d->qpos[q + 6];
  const double lin_sign[3] = {1, -1, 1}, ang_sign[3] = {-1, 1, -1};
  for (int k = 0; k < 3; ++k) {
    out->qvel[v + k] = lin_sign[k] * d->qvel[v + k];
    out->qvel[v + 3 + k] = ang_sign[k] * d->qvel[v + 3 + k];
  }
  for (int i = 0; i < pd.num_joints(); ++i) {
    const int p = joints.source[i];
    out->qpos[pd.qpos_adr()[i]] = joints.sign[i] * d->qpos[pd.qpos_adr()[p]];
    out->qvel[pd.dof_adr()[i]] = joints.sign[i] * d->qvel[pd.dof_adr()[p]];
  }
  mj_forward(m, out);
}

TEST(ObservationMirror, ObservationOfMirroredStateEqualsMirroredObservation) {
  EnvConfig c = SmallEnvConfig();
  c.terrain.mode = "plane";
  Robot robot(c);
  const mjModel* m = robot.model.get();
  const SignedPermutation joints = JointMirror(m, robot.pd);

  // A generic state: tilted, turned, moving, joints away from the default pose.
  MjDataPtr d(mj_makeData(m)), mirrored(mj_makeData(m));
  Rng rng(3);
  const int q = robot.updater.root_qpos_adr();
  d->qpos[q + 0] = 0.4;
  d->qpos[q + 1] = -0.3;
  d->qpos[q + 2] = 0.75;
  Eigen::Quaterniond quat = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX());
  d->qpos[q + 3] = quat.w(), d->qpos[q + 4] = quat.x(), d->qpos[q + 5] = quat.y();
  d->qpos[q + 6] = quat.z();
  for (int k = 0; k < 6; ++k) d->qvel[robot.updater.root_dof_adr() + k] = rng.Uniform(-1, 1);
  for (int i = 0; i < robot.pd.num_joints(); ++i) {
    d->qpos[robot.pd.qpos_adr()[i]] = robot.pd.default_pos()[i] + rng.Uniform(-0.3, 0.3);
    d->qvel[robot.pd.dof_adr()[i]] = rng.Uniform(-2, 2);
  }
  mj_forward(m, d.get());
  MirrorState(m, d.get(), robot.updater, joints, robot.pd, 0.0, mirrored.get());

  RobotState s, t;
  robot.updater.Allocate(&s);
  robot.updater.Allocate(&t);
  robot.updater.Reset(d.get(), robot.terrain, &s);
  robot.updater.Reset(mirrored.get(), robot.terrain, &t);
  s.command = {0.6, 0.2, -0.4, 0.0, false};
  t.command = {0.6, -0.2, 0.4, 0.0, false};
  s.gait_phase = 0.3;
  t.gait_phase = 0.8;  // half a period later
  for (int i = 0; i < robot.pd.num_joints(); ++i) s.action[i] = rng.Uniform(-1, 1);
  for (int i = 0; i < robot.pd.num_joints(); ++i) {
    t.action[i] = joints.sign[i] * s.action[joints.source[i]];
  }

  ObservationGroupConfig group_config;
  group_config.noise = false;
  group_config.history = 2;
  for (const char* term : {"base_lin_vel", "base_ang_vel", "projected_gravity",
                           "velocity_commands", "gait_phase", "joint_pos_rel", "joint_vel",
                           "last_action", "feet_contact", "feet_height", "base_height"}) {
    group_config.terms.push_back(Obs(term, 0.5));
  }
  ObservationGroup group("observations.policy", group_config, 23, 0, false);
  group.Allocate(2);
  Eigen::MatrixXf obs(group.dim(), 2);
  group.Compute(0, {&s, nullptr, nullptr}, true, &rng, obs.col(0).data());
  group.Compute(1, {&t, nullptr, nullptr}, true, &rng, obs.col(1).data());
  const SignedPermutation mirror = group.Mirror({joints, 0, 0});
  Eigen::MatrixXf expected(group.dim(), 1);
  mirror.Apply(obs.col(0), expected);
  EXPECT_LT((expected - obs.col(1)).cwiseAbs().maxCoeff(), 1e-5f)
      << "observation\n" << obs.col(0).transpose() << "\nmirrored state\n"
      << obs.col(1).transpose() << "\nmirrored observation\n" << expected.transpose();
  // The state is generic enough for the test to mean something.
  EXPECT_GT((obs.col(0) - obs.col(1)).cwiseAbs().maxCoeff(), 0.1f);
}

TEST(ObservationMirror, HeightmapOfMirroredPoseOnAStairTileIsTheRowMirror) {
  EnvConfig c = SmallEnvConfig();
  c.terrain.types = {"stairs_up"};
  c.terrain.step_min = c.terrain.step_max = 0.1;
  // Grid points on heightfield node lines in y: MuJoCo's cell triangulation is not mirror
  // symmetric inside a cell, but it is on the cell edges.
  c.heightmap.resolution = 0.1;
  c.heightmap.width = 0.8;
  c.heightmap.length = 1.2;
  TerrainMap terrain(c.terrain);
  const HeightmapGrid grid = HeightmapGrid::FromConfig(c.heightmap);
  const Eigen::Vector2d centre = terrain.TileCenter(1, 0);
  const Eigen::Vector3d pose(centre.x() + 0.63, centre.y() + 0.45, 0.6);
  const Eigen::Vector3d mirrored_pose(pose.x(), 2 * centre.y() - pose.y(), pose.z());
  Eigen::VectorXd h(grid.num_points()), h_mirrored(grid.num_points());
  SampleGroundTruthHeightmap(terrain, grid, c.heightmap, pose, 0.0, h.data());
  SampleGroundTruthHeightmap(terrain, grid, c.heightmap, mirrored_pose, 0.0, h_mirrored.data());
  EXPECT_GT(h.maxCoeff() - h.minCoeff(), 0.05) << "the grid should see steps";
  EXPECT_GT((h - h_mirrored).cwiseAbs().maxCoeff(), 0.05) << "the pose should be off-centre";
  const SignedPermutation rows = TermMirror(MirrorRule::kGridRows, grid.num_points(),
                                            {SignedPermutation(), grid.nx, grid.ny});
  Eigen::MatrixXf expected(grid.num_points(), 1);
  rows.Apply(h.cast<float>(), expected);
  EXPECT_LT((expected - h_mirrored.cast<float>()).cwiseAbs().maxCoeff(), 1e-5f);
}

TEST(ObservationMirror, JointWithoutPartnerIsAConfigError) {
  EnvConfig c = SmallEnvConfig();
  c.terrain.mode = "plane";
  // Leave out right_knee: left_knee has no partner.
  std::vector<JointConfig> joints;
  for (const JointConfig& j : c.robot.joints) {
    if (j.name != "right_knee") joints.push_back(j);
  }
  c.robot.joints = joints;
  Robot robot(c);
  try {
    JointMirror(robot.model.get(), robot.pd);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "robot.joints");
    EXPECT_NE(std::string(e.what()).find("left_knee"), std::string::npos) << e.what();
  }
}

TEST(ObservationMirror, AsymmetricDefaultPoseIsAConfigError) {
  EnvConfig c = SmallEnvConfig();
  c.terrain.mode = "plane";
  for (JointConfig& j : c.robot.joints) {
    if (j.name == "right_shoulder_roll") j.default_pos = 0.25;  // the left one's, unmirrored
  }
  Robot robot(c);
  EXPECT_THROW(JointMirror(robot.model.get(), robot.pd), ConfigError);
}

}  // namespace
}  // namespace hmloco
