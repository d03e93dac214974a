// Plain configuration structs of the environment. Their member initializers are the defaults;
// app/config/env_config_fields.h lists each field's YAML key, range and meaning once, for reading,
// writing and `hmloco env-info --fields`, and a test holds configs/env/default.yaml to these
// defaults field by field. Constructors validate what they use (ConfigError naming the field).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "envs/config_error.h"

namespace hmloco {

struct SimConfig {
  double dt = 0.005;   // physics step (s)
  int decimation = 4;  // physics steps per control step (50 Hz control)
  int iterations = 10;          // MuJoCo solver iterations (mjOption.iterations)
  std::string solver = "newton";  // newton | cg | pgs
  std::string cone = "pyramidal";  // pyramidal | elliptic
  // Sphere-heightfield contacts in closed form instead of MuJoCo's prism + MPR
  // (envs/sphere_heightfield_collision.h). Process-wide; off until measured in training.
  bool analytic_sphere_hfield = false;
};

struct JointConfig {
  std::string name;          // MJCF joint name (the actuator has the same name)
  double default_pos = 0.0;  // rad
  double kp = 0.0;           // N m / rad
  double kd = 0.0;           // N m s / rad
};

struct RobotConfig {
  std::string mjcf = "assets/g1/g1.xml";  // relative to the repository root, or absolute
  std::vector<JointConfig> joints;        // action order
  double action_scale = 0.25;             // target = default + action_scale * action
  double spawn_height = 0.79;             // pelvis height above the terrain at reset (m)
  std::string base_body = "pelvis";
  std::string torso_body = "torso_link";
  std::vector<std::string> foot_bodies = {"left_ankle_roll_link", "right_ankle_roll_link"};
};

// Terrain types, one column each in the tile grid.
struct TerrainConfig {
  std::string mode = "curriculum";  // plane | curriculum (heightfield tile grid)
  std::vector<std::string> types = {"flat",       "slope_up",   "slope_down", "rough",
                                    "stairs_up", "stairs_down", "boxes"};
  int num_levels = 10;            // rows: difficulty 0 .. 1
  double tile_size = 8.0;         // m, square tiles
  double resolution = 0.05;       // heightfield cell (m)
  double border = 2.0;            // flat border around the grid (m)
  unsigned seed = 1;
  // Difficulty-scaled parameters: value = min + difficulty * (max - min).
  double slope_rise_min = 0.0, slope_rise_max = 0.4;     // rise over run of the pyramid slopes
  double rough_min = 0.02, rough_max = 0.10;             // peak-to-peak height noise (m)
  double rough_cell = 0.10;                              // correlation size of the noise (m)
  double step_min = 0.05, step_max = 0.23;               // stair riser (m)
  double tread = 0.30;                                   // stair tread (m)
  double box_min = 0.05, box_max = 0.20;                 // box height (m)
  double box_size_min = 0.4, box_size_max = 1.0;         // box footprint edge (m)
  double platform = 2.0;          // flat spawn platform in the tile centre (m)
  // Curriculum.
  bool curriculum = true;
  int max_init_level = 2;          // initial levels drawn from 0..max_init_level
  // Demoted when an episode covered less than this share of |command| x episode length (Isaac
  // Lab's 0.5); lower keeps a robot that is slow but safe on its level.
  double demote_fraction = 0.5;
  // Envs per type in these integer ratios, one entry per type (Isaac Lab's sub-terrain
  // proportions); empty: every type the same share.
  std::vector<int> type_shares;
};

struct HeightmapNoiseConfig {
  double std = 0.0;            // per-cell Gaussian std (m)
  double offset_std = 0.0;     // per-episode constant offset std (m)
  double outlier_prob = 0.0;   // per-cell probability of an outlier
  double outlier_scale = 0.2;  // outlier magnitude (uniform in +-scale, m)
  double dropout_prob = 0.0;   // per-cell probability that a cell is missing
  double drift_std = 0.0;      // random-walk drift of the offset per control step (m)
  // The grid sampled displaced in the robot's plane, per axis: a per-episode constant and a
  // per-step jitter (m). Edges then sit a few cm off where they are, as a learned map's do.
  double shift_std = 0.0;
  double shift_jitter_std = 0.0;
};

struct HeightmapConfig {
  bool enabled = true;
  std::string source = "ground_truth";  // registry name: ground_truth | noisy | eds
  double length = 0.98;                 // extent along the robot's x (m)
  double width = 0.70;                  // extent along the robot's y (m)
  double resolution = 0.07;             // m
  double offset_x = 0.20;               // grid centre shifted forward (m)
  double missing_value = 0.0;           // value of a missing cell (before clipping)
  double clip = 1.0;                    // values clipped to +-clip (m)
  // Values are (terrain height at the cell) - (base height) + base_offset: with the default
  // base_offset 0.78 (the base-height target) a robot standing on flat ground reads ~0.
  double base_offset = 0.78;
  HeightmapNoiseConfig noise;
  // EDS model file for source: eds (written by hmloco train-eds; relative to the working
  // directory). Its grid must be this grid, its image sizes the sensors' (perception/eds/source).
  std::string eds_model;
  // Source eds: the share of the envs whose heightmap is the EDS's (the first
  // round(share * num_envs)); the others read the ground truth. Below 1 for closed-loop training
  // that keeps the exact heights in view; evaluations use 1.
  double eds_env_share = 1.0;
};

struct CommandConfig {
  double vx_min = 0.0, vx_max = 1.0;    // m/s (forward; configs/env/default.yaml)
  double vy_min = -0.5, vy_max = 0.5;   // m/s
  double wz_min = -1.0, wz_max = 1.0;   // rad/s
  double resample_s = 10.0;             // resampling period
  double standing_share = 0.02;         // share of envs commanded to stand still
  bool heading_mode = false;            // wz from a heading target
  double heading_stiffness = 0.5;       // wz = stiffness * heading error (clipped to range)
  // Period of the gait clock that the gait_phase observation and the feet_gait reward share:
  // a fixed rhythm to step to makes stepping far quicker to discover than air-time alone.
  double gait_period_s = 0.8;
};

struct RewardTermConfig {
  std::string name;   // unique name in the config (logging key)
  std::string term;   // registry entry; empty = same as name (lets one term appear twice)
  double weight = 0.0;
  std::map<std::string, double> params;            // numeric parameters
  std::map<std::string, std::string> string_params;  // e.g. joint-name patterns
};

struct ObservationTermConfig {
  std::string name;
  double scale = 1.0;
  double noise = 0.0;  // uniform noise half-width in the term's own units (added before clip
                       // and scale, as in Isaac Lab)
  double clip = 100.0;
};

struct ObservationGroupConfig {
  std::vector<ObservationTermConfig> terms;
  int history = 1;  // number of stacked frames (1 = no history)
  bool noise = true;
};

struct TerminationConfig {
  std::vector<std::string> illegal_contact_bodies = {"pelvis", "torso_link"};
  double min_base_height = 0.3;   // above the terrain (m)
  double max_tilt = 1.0;          // rad between the base z axis and world z
};

struct EnvConfig {
  int num_envs = 64;
  int seed = 0;
  int threads = 0;                // 0 = OpenMP default
  double episode_length_s = 20.0;
  SimConfig sim;
  RobotConfig robot;
  TerrainConfig terrain;
  HeightmapConfig heightmap;
  CommandConfig commands;
  std::vector<RewardTermConfig> rewards;
  ObservationGroupConfig policy_obs;
  ObservationGroupConfig critic_obs = {{}, 1, /*noise=*/false};  // the critic sees clean values
  TerminationConfig terminations;
};

}  // namespace hmloco
