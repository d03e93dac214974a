// The environment's field tables (app/config/field_table.h): every YAML key of the env config with
// its constraint and meaning. Defaults are the member initializers in envs/env_config.h; the
// documented defaults in configs/env/default.yaml are tested against them field by field
// (tests/app/config_fields_test.cc). Rewards are a free-form map read by the reward registry's
// terms (app/config/env_config_loader.cc), not a table.
#pragma once

#include <cmath>
#include <string>

#include "app/config/field_table.h"
#include "envs/env_config.h"

namespace hmloco::app {

template <typename V>
void Fields(V& v, SimConfig& c) {
  v.Field("dt", &c.dt, Range{1e-5, 0.1}, "physics step (s)");
  v.Field("decimation", &c.decimation, Range{1, 100}, "physics steps per control step");
  v.Field("iterations", &c.iterations, Range{1, 1000}, "MuJoCo solver iterations");
  v.Retired("ls_iterations", "MuJoCo 2.2.2 has no line-search iteration option");
  v.Field("solver", &c.solver, OneOf{{"newton", "cg", "pgs"}}, "MuJoCo solver");
  v.Field("cone", &c.cone, OneOf{{"pyramidal", "elliptic"}}, "friction cone");
  v.Field("analytic_sphere_hfield", &c.analytic_sphere_hfield, Any{},
          "sphere-heightfield contacts in closed form instead of MuJoCo's prism + MPR");
}

template <typename V>
void Fields(V& v, JointConfig& c) {
  v.Field("name", &c.name, Any{}, "MJCF joint name (its actuator has the same name)");
  v.Check("name", [&c] { return c.name.empty() ? "every joint needs a name" : ""; });
  v.Field("default_pos", &c.default_pos, Range{-10.0, 10.0}, "default position (rad)");
  v.Field("kp", &c.kp, Range{0.0, 1e6}, "PD stiffness (N m / rad)");
  v.Field("kd", &c.kd, Range{0.0, 1e6}, "PD damping (N m s / rad)");
}

template <typename V>
void Fields(V& v, RobotConfig& c) {
  v.Field("mjcf", &c.mjcf, Any{}, "robot MJCF, relative to the repository root or absolute");
  v.Field("action_scale", &c.action_scale, Range{1e-6, 100.0},
          "target = default_pos + action_scale * action");
  v.Field("spawn_height", &c.spawn_height, Range{0.0, 10.0},
          "pelvis height above the terrain at reset (m)");
  v.Field("base_body", &c.base_body, Any{}, "body whose free joint gives the base state");
  v.Field("torso_body", &c.torso_body, Any{}, "torso body");
  v.Field("foot_bodies", &c.foot_bodies, Any{}, "left and right foot bodies");
  v.Retired("imu_site", "the base velocities are the pelvis free joint's; no observation reads "
                        "the torso IMU (docs/policy-format.md)");
  v.List("joints", &c.joints, [](auto& e, JointConfig& j) { Fields(e, j); },
         "actuated joints in action order (one action each)", UniqueBy<JointConfig>{"name", &JointConfig::name});
}

template <typename V>
void Fields(V& v, TerrainConfig& c) {
  v.Field("mode", &c.mode, OneOf{{"plane", "curriculum"}}, "plane, or a heightfield tile grid");
  v.Field("types", &c.types, Any{}, "terrain types, one column of tiles each");
  v.Field("num_levels", &c.num_levels, Range{1, 100}, "tile rows: difficulty 0 .. 1");
  v.Field("tile_size", &c.tile_size, Range{0.5, 100.0}, "square tile edge (m)");
  v.Field("resolution", &c.resolution, Range{0.005, 1.0}, "heightfield cell (m)");
  v.Field("border", &c.border, Range{0.0, 100.0}, "flat border around the grid (m)");
  v.Field("seed", &c.seed, Any{}, "terrain generator seed");
  v.Field("slope_rise_min", &c.slope_rise_min, Range{0.0, 2.0}, "pyramid slope rise over run at difficulty 0");
  v.Field("slope_rise_max", &c.slope_rise_max, Range{0.0, 2.0}, "... at difficulty 1");
  v.Field("rough_min", &c.rough_min, Range{0.0, 1.0}, "rough ground peak-to-peak noise at difficulty 0 (m)");
  v.Field("rough_max", &c.rough_max, Range{0.0, 1.0}, "... at difficulty 1 (m)");
  v.Field("rough_cell", &c.rough_cell, Range{0.005, 10.0}, "correlation size of the noise (m)");
  v.Field("step_min", &c.step_min, Range{0.0, 1.0}, "stair riser at difficulty 0 (m)");
  v.Field("step_max", &c.step_max, Range{0.0, 1.0}, "... at difficulty 1 (m)");
  v.Field("tread", &c.tread, Range{0.01, 10.0}, "stair tread (m)");
  v.Field("box_min", &c.box_min, Range{0.0, 2.0}, "box height at difficulty 0 (m)");
  v.Field("box_max", &c.box_max, Range{0.0, 2.0}, "... at difficulty 1 (m)");
  v.Field("box_size_min", &c.box_size_min, Range{0.01, 10.0}, "smallest box footprint edge (m)");
  v.Field("box_size_max", &c.box_size_max, Range{0.01, 10.0}, "largest box footprint edge (m)");
  v.Field("platform", &c.platform, Range{0.0, 100.0}, "flat spawn platform in each tile's centre (m)");
  v.Field("curriculum", &c.curriculum, Any{}, "promote / demote each env's level after its episodes");
  v.Field("max_init_level", &c.max_init_level, Range{0, 100}, "start levels drawn from 0 .. this");
  v.Field("demote_fraction", &c.demote_fraction, Range{0.0, 1.0},
          "demoted below this share of |command| x episode length walked");
  v.Field("type_shares", &c.type_shares, Any{},
          "envs per type in these integer ratios (one per type); empty: equal shares");
}

template <typename V>
void Fields(V& v, HeightmapNoiseConfig& c) {
  v.Field("std", &c.std, Range{0.0, 10.0}, "per-cell Gaussian std (m)");
  v.Field("offset_std", &c.offset_std, Range{0.0, 10.0}, "per-episode constant offset std (m)");
  v.Field("outlier_prob", &c.outlier_prob, Range{0.0, 1.0}, "per-cell probability of an outlier");
  v.Field("outlier_scale", &c.outlier_scale, Range{0.0, 10.0}, "outlier magnitude, uniform in +-scale (m)");
  v.Field("dropout_prob", &c.dropout_prob, Range{0.0, 1.0}, "per-cell probability of a missing cell");
  v.Field("drift_std", &c.drift_std, Range{0.0, 10.0}, "random-walk drift of the offset per control step (m)");
  v.Field("shift_std", &c.shift_std, Range{0.0, 1.0},
          "per-episode displacement of the sampled grid in the robot's plane, per axis (m)");
  v.Field("shift_jitter_std", &c.shift_jitter_std, Range{0.0, 1.0},
          "per-step displacement of the sampled grid on top of shift_std, per axis (m)");
}

template <typename V>
void Fields(V& v, HeightmapConfig& c) {
  v.Field("enabled", &c.enabled, Any{}, "false: a blind policy");
  v.Field("source", &c.source, Any{}, "heightmap source registry name: ground_truth | noisy | eds");
  v.Field("length", &c.length, Range{0.0, 20.0}, "grid extent along the robot's x (m)");
  v.Field("width", &c.width, Range{0.0, 20.0}, "grid extent along the robot's y (m)");
  v.Field("resolution", &c.resolution, Range{1e-3, 5.0}, "grid spacing (m)");
  v.Field("offset_x", &c.offset_x, Range{-10.0, 10.0}, "grid centre shifted forward (m)");
  v.Field("missing_value", &c.missing_value, Any{}, "value of a missing cell, before clipping (m)");
  v.Field("clip", &c.clip, Range{0.0, 100.0}, "values clipped to +-clip (m)");
  v.Field("base_offset", &c.base_offset, Range{-10.0, 10.0},
          "value = terrain height - base height + base_offset (m)");
  v.Field("eds_model", &c.eds_model, Any{},
          "EDS model file for source eds (hmloco train-eds), or 'random'");
  v.Field("eds_env_share", &c.eds_env_share, Range{0.0, 1.0},
          "source eds: share of the envs (the first ones) on the EDS, the rest on the ground truth");
  v.Check("eds_model", [&c]() -> std::string {
    if (!c.enabled || c.source != "eds" || !c.eds_model.empty()) return "";
    return "source 'eds' needs a model file (written by hmloco train-eds), or 'random' to time an "
           "untrained one";
  });
  v.Section("noise", [&c](auto& n) { Fields(n, c.noise); });
}

template <typename V>
void Fields(V& v, CommandConfig& c) {
  v.Field("vx_min", &c.vx_min, Range{-10.0, 10.0}, "forward velocity command range (m/s)");
  v.Field("vx_max", &c.vx_max, Range{-10.0, 10.0}, "");
  v.Field("vy_min", &c.vy_min, Range{-10.0, 10.0}, "lateral velocity command range (m/s)");
  v.Field("vy_max", &c.vy_max, Range{-10.0, 10.0}, "");
  v.Field("wz_min", &c.wz_min, Range{-10.0, 10.0}, "yaw rate command range (rad/s)");
  v.Field("wz_max", &c.wz_max, Range{-10.0, 10.0}, "");
  v.Field("resample_s", &c.resample_s, Range{1e-3, 1e6}, "command resampling period (s)");
  v.Field("standing_share", &c.standing_share, Range{0.0, 1.0}, "share of envs commanded to stand");
  v.Field("heading_mode", &c.heading_mode, Any{}, "yaw rate from a sampled heading target");
  v.Field("heading_stiffness", &c.heading_stiffness, Range{0.0, 100.0},
          "wz = stiffness * heading error, clipped to the wz range");
  v.Field("gait_period_s", &c.gait_period_s, Range{0.1, 10.0},
          "period of the gait clock (gait_phase observation, feet_gait reward) (s)");
}

template <typename V>
void Fields(V& v, ObservationTermConfig& c) {
  v.Field("name", &c.name, Any{}, "observation term registry name");
  v.Field("scale", &c.scale, Any{}, "multiplies the term after noise and clip");
  v.Field("noise", &c.noise, Range{0.0, 100.0}, "uniform noise half-width in the term's units");
  v.Field("clip", &c.clip, Range{0.0, 1e9}, "clip to +-clip before scaling");
}

template <typename V>
void Fields(V& v, ObservationGroupConfig& c) {
  v.Field("history", &c.history, Range{1, 100}, "stacked frames (1 = no history)");
  v.Field("noise", &c.noise, Any{}, "apply the terms' noise");
  v.List("terms", &c.terms, [](auto& e, ObservationTermConfig& t) { Fields(e, t); },
         "terms in observation order");
}

template <typename V>
void Fields(V& v, TerminationConfig& c) {
  v.Field("illegal_contact_bodies", &c.illegal_contact_bodies, Any{},
          "bodies whose contact with anything ends the episode");
  v.Field("min_base_height", &c.min_base_height, Range{-10.0, 10.0},
          "episode ends below this base height above the terrain (m)");
  v.Field("max_tilt", &c.max_tilt, Range{0.0, 3.2},
          "episode ends beyond this angle between base z and world z (rad)");
}

// The whole env config except `rewards` (see the top of this file).
template <typename V>
void Fields(V& v, EnvConfig& c) {
  v.Section("env", [&c](auto& e) {
    e.Field("num_envs", &c.num_envs, Range{1, 1 << 20}, "parallel environments");
    e.Field("seed", &c.seed, Range{0, 2147483647}, "env seed (resets, commands, noise)");
    e.Field("threads", &c.threads, Range{0, 1024}, "OpenMP threads, 0 = the OpenMP default");
    e.Field("episode_length_s", &c.episode_length_s, Range{0.01, 1e5}, "episode length (s)");
  });
  v.Section("sim", [&c](auto& s) { Fields(s, c.sim); });
  v.Section("robot", [&c](auto& r) { Fields(r, c.robot); });
  v.Section("terrain", [&c](auto& t) { Fields(t, c.terrain); });
  v.Section("heightmap", [&c](auto& h) { Fields(h, c.heightmap); });
  v.Section("commands", [&c](auto& m) { Fields(m, c.commands); });
  v.Section("observations", [&c](auto& o) {
    o.Section("policy", [&c](auto& g) { Fields(g, c.policy_obs); });
    o.Section("critic", [&c](auto& g) { Fields(g, c.critic_obs); });
  });
  v.Section("terminations", [&c](auto& t) { Fields(t, c.terminations); });
}

}  // namespace hmloco::app
