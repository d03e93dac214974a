// RobotModelChecksum: the same robot gives the same checksum on any terrain, and each physical
// property it covers changes it.
#include "envs/model_checksum.h"

#include <gtest/gtest.h>

#include <regex>

#include "envs/scene.h"
#include "envs/terrain/terrain_map.h"
#include "envs/vec_env.h"
#include "tests/envs/env_test_config.h"

namespace hmloco {
namespace {

MjModelPtr G1Scene(const std::string& terrain_mode) {
  EnvConfig c = testing::SmallEnvConfig();
  c.terrain.mode = terrain_mode;
  TerrainMap terrain(c.terrain);
  return BuildSceneModel(c.robot, c.sim, terrain);
}

TEST(RobotModelChecksum, IsTheSameRobotOnAnyTerrain) {
  const MjModelPtr plane = G1Scene("plane"), tiles = G1Scene("curriculum");
  const std::string checksum = RobotModelChecksum(plane.get());
  EXPECT_TRUE(std::regex_match(checksum, std::regex(std::string(kRobotModelChecksumScheme) +
                                                    ":[0-9a-f]{16}")))
      << checksum;
  EXPECT_EQ(RobotModelChecksum(tiles.get()), checksum);
  // A rebuilt model hashes the same (no pointers, no uninitialised bytes).
  EXPECT_EQ(RobotModelChecksum(G1Scene("plane").get()), checksum);
}

TEST(RobotModelChecksum, ChangesWithEachCoveredProperty) {
  const MjModelPtr base = G1Scene("plane");
  const std::string original = RobotModelChecksum(base.get());
  using Edit = void (*)(mjModel*);
  const std::pair<const char*, Edit> edits[] = {
      {"a body's mass", [](mjModel* m) { m->body_mass[3] *= 1.01; }},
      {"a joint's axis", [](mjModel* m) { m->jnt_axis[3 * 4] += 0.1; }},
      {"a dof's damping", [](mjModel* m) { m->dof_damping[8] += 0.1; }},
      {"a dof's armature", [](mjModel* m) { m->dof_armature[8] += 0.01; }},
      {"an actuator's range", [](mjModel* m) { m->actuator_ctrlrange[1] *= 0.9; }},
      {"a motor turned position servo", [](mjModel* m) {
         m->actuator_gaintype[2] = mjGAIN_FIXED;
         m->actuator_biastype[2] = mjBIAS_AFFINE;
         m->actuator_biasprm[mjNBIAS * 2 + 1] = -50.0;
       }},
      {"a joint's stiffness", [](mjModel* m) { m->jnt_stiffness[5] += 1.0; }},
      {"a collision geom's friction", [](mjModel* m) {
         for (int g = 0; g < m->ngeom; ++g) {
           if (m->geom_bodyid[g] > 0 && m->geom_contype[g] != 0) {
             m->geom_friction[3 * g] *= 0.5;
             return;
           }
         }
       }},
  };
  for (const auto& [what, edit] : edits) {
    MjModelPtr copy(mj_copyModel(nullptr, base.get()));
    edit(copy.get());
    EXPECT_NE(RobotModelChecksum(copy.get()), original) << what;
  }
  // The terrain geom (world body) is not the robot.
  MjModelPtr floor(mj_copyModel(nullptr, base.get()));
  floor->geom_friction[3 * mj_name2id(floor.get(), mjOBJ_GEOM, "terrain")] = 0.3;
  EXPECT_EQ(RobotModelChecksum(floor.get()), original);
}

TEST(RobotModelChecksum, IsPublishedInTheEnvSpecWithTheKeptTermsAndTorqueLimits) {
  EnvConfig c = testing::SmallEnvConfig();
  c.num_envs = 1;
  c.heightmap.enabled = false;  // drops the policy's "heightmap" term
  for (auto* group : {&c.policy_obs, &c.critic_obs}) {
    std::erase_if(group->terms, [](const ObservationTermConfig& t) { return t.name == "heightmap_gt"; });
  }
  VecEnv env(c);
  const EnvSpec& spec = env.spec();
  EXPECT_EQ(spec.model_checksum, RobotModelChecksum(env.model()));
  ASSERT_EQ(spec.torque_limits.size(), 23u);
  for (double limit : spec.torque_limits) EXPECT_GT(limit, 0.0);
  ASSERT_EQ(spec.policy_terms.size(), c.policy_obs.terms.size() - 1);
  int size = 0;
  for (const ObservationTermSpec& t : spec.policy_terms) {
    EXPECT_NE(t.config.name, "heightmap");
    EXPECT_FALSE(t.definition.empty()) << t.config.name << " has no definition";
    size += t.size;
  }
  EXPECT_EQ(size, spec.policy_obs_dim);
}

}  // namespace
}  // namespace hmloco
