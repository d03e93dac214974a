// Every dimension and observation slice of an environment, built once from the config and the
// loaded model; storage, networks, perception, the CLI's env-info and the tests size themselves
// from it (envpool's EnvSpec).
#pragma once

#include <string>
#include <vector>

#include "envs/heightmap/heightmap_grid.h"
#include "envs/observations/observation_manager.h"

namespace hmloco {

struct TerrainLayout {
  std::string mode;                 // plane | curriculum
  int num_levels = 1;
  std::vector<std::string> types;   // one per tile column
  double tile_size = 0.0, resolution = 0.0;
  int hfield_rows = 0, hfield_cols = 0;
};

struct EnvSpec {
  int num_envs = 0;
  int action_dim = 0;
  std::vector<std::string> joint_names;  // action order
  int policy_obs_dim = 0, critic_obs_dim = 0;
  std::vector<ObservationSlice> policy_slices, critic_slices;
  std::vector<ObservationTermSpec> policy_terms, critic_terms;  // as the groups kept them
  std::vector<double> torque_limits;  // N m per joint (|gear| x the actuator's ctrlrange bound), action order
  std::string model_checksum;         // RobotModelChecksum of the built model
  bool heightmap_enabled = false;
  std::string heightmap_source;
  HeightmapGrid heightmap_grid;
  std::vector<std::string> reward_names;  // active (non-zero weight) terms
  std::vector<double> reward_weights;
  double physics_dt = 0.0, step_dt = 0.0;
  int decimation = 0;
  int max_episode_steps = 0;
  TerrainLayout terrain;
};

}  // namespace hmloco
