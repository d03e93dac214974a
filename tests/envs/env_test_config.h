// An EnvConfig equal to the essentials of configs/env/default.yaml (+ configs/robot/g1.yaml):
// the G1's joints with their PD gains, the reward terms and the observation groups, on a small
// terrain so that tests build the env in milliseconds. tests/envs link only hmloco_envs (no
// YAML), hence the C++ copy; tests/app/env_info_test.cc checks the YAML against the same values.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "envs/env_config.h"

namespace hmloco::testing {

inline std::vector<JointConfig> G1Joints() {
  struct Gains {
    const char* suffix;
    double default_pos, kp, kd;
  };
  // One side; roll defaults are mirrored on the right.
  const Gains leg[] = {{"hip_pitch", -0.1, 100, 2}, {"hip_roll", 0.0, 100, 2},
                       {"hip_yaw", 0.0, 100, 2},    {"knee", 0.3, 150, 4},
                       {"ankle_pitch", -0.2, 40, 2}, {"ankle_roll", 0.0, 40, 2}};
  const Gains arm[] = {{"shoulder_pitch", 0.3, 40, 1}, {"shoulder_roll", 0.25, 40, 1},
                       {"shoulder_yaw", 0.0, 40, 1},   {"elbow", 0.97, 40, 1},
                       {"wrist_roll", 0.15, 40, 1}};
  std::vector<JointConfig> joints;
  for (const char* side : {"left_", "right_"}) {
    for (const Gains& g : leg) joints.push_back({side + std::string(g.suffix), g.default_pos, g.kp, g.kd});
  }
  joints.push_back({"waist_yaw", 0.0, 200, 5});
  for (const char* side : {"left_", "right_"}) {
    const double sign = std::string(side) == "left_" ? 1.0 : -1.0;
    for (const Gains& g : arm) {
      const std::string suffix = g.suffix;
      const bool mirrored = suffix == "shoulder_roll" || suffix == "wrist_roll";
      joints.push_back({side + suffix, mirrored ? sign * g.default_pos : g.default_pos, g.kp, g.kd});
    }
  }
  return joints;
}

inline RewardTermConfig Reward(const std::string& name, double weight,
                               std::map<std::string, double> params = {},
                               const std::string& term = "",
                               std::map<std::string, std::string> string_params = {}) {
  RewardTermConfig c;
  c.name = name;
  c.term = term;
  c.weight = weight;
  c.params = std::move(params);
  c.string_params = std::move(string_params);
  return c;
}

// The reward terms of configs/env/default.yaml, in file order.
inline std::vector<RewardTermConfig> DefaultRewards() {
  return {
      Reward("track_lin_vel_xy_exp", 1.0, {{"std", 0.5}}),
      Reward("track_ang_vel_z_exp", 2.0, {{"std", 0.5}}),
      Reward("lin_vel_z_l2", 0.0),
      Reward("ang_vel_xy_l2", -0.05),
      Reward("flat_orientation_l2", -1.0),
      Reward("dof_torques_l2", -1.5e-7),
      Reward("dof_acc_l2", -1.25e-7),
      Reward("action_rate_l2", -0.005),
      Reward("dof_pos_limits", -1.0),
      Reward("termination", -200.0),
      Reward("feet_air_time", 0.25, {{"threshold", 0.4}}),
      Reward("feet_air_time_symmetry", -0.5),
      Reward("feet_slide", -0.1),
      Reward("joint_deviation_hip", -0.1, {}, "joint_deviation", {{"joints", "hip_yaw,hip_roll"}}),
      Reward("joint_deviation_arms", -0.1, {}, "joint_deviation",
             {{"joints", "shoulder,elbow,wrist"}}),
      Reward("joint_deviation_torso", -0.1, {}, "joint_deviation", {{"joints", "waist"}}),
  };
}

inline ObservationTermConfig Obs(const std::string& name, double scale = 1.0, double noise = 0.0,
                                 double clip = 100.0) {
  return {name, scale, noise, clip};
}

// The default config's essentials on a small curriculum terrain (2 levels of 4 m tiles, all
// types), 4 envs, 2 threads.
inline EnvConfig SmallEnvConfig() {
  EnvConfig c;
  c.num_envs = 4;
  c.seed = 0;
  c.threads = 2;
  c.robot.joints = G1Joints();
  c.terrain.num_levels = 2;
  c.terrain.tile_size = 4.0;
  c.terrain.border = 1.0;
  c.terrain.platform = 1.5;
  c.terrain.max_init_level = 1;
  c.commands.vx_min = 0.0;
  c.rewards = DefaultRewards();
  c.policy_obs.noise = true;
  c.policy_obs.terms = {Obs("base_ang_vel", 0.25, 0.2), Obs("projected_gravity", 1.0, 0.05),
                        Obs("velocity_commands"),       Obs("joint_pos_rel", 1.0, 0.01),
                        Obs("joint_vel", 0.05, 1.5),    Obs("last_action"),
                        Obs("heightmap")};
  c.critic_obs.noise = false;
  c.critic_obs.terms = {Obs("base_lin_vel"),     Obs("base_ang_vel", 0.25), Obs("projected_gravity"),
                        Obs("velocity_commands"), Obs("joint_pos_rel"),     Obs("joint_vel", 0.05),
                        Obs("last_action"),       Obs("heightmap_gt")};
  return c;
}

// A small curriculum map of the step-like types (stairs both ways, rough, boxes) for the sensor
// and heightmap agreement tests: `levels` rows of 4 types, square tiles, a 1 m platform.
inline TerrainConfig MixedTerrainConfig(int levels, double tile_size, unsigned seed) {
  TerrainConfig tc;
  tc.types = {"stairs_up", "rough", "boxes", "stairs_down"};
  tc.num_levels = levels;
  tc.tile_size = tile_size;
  tc.platform = 1.0;
  tc.border = 0.5;
  tc.seed = seed;
  return tc;
}

}  // namespace hmloco::testing
