#include "app/policy_contract.h"

namespace hmloco::app {
namespace {

void AddGroup(const std::string& group, const ObservationGroupConfig& config,
              const std::vector<ObservationSlice>& slices, int dim,
              rl::CheckpointContract* contract) {
  const std::string prefix = "obs." + group + ".";
  contract->SetDouble(prefix + "dim", dim);
  contract->SetDouble(prefix + "history", config.history);
  contract->SetDouble(prefix + "noise_enabled", config.noise ? 1.0 : 0.0);
  std::vector<std::string> names;
  std::vector<double> offsets, sizes;
  for (const ObservationSlice& s : slices) {
    names.push_back(s.name);
    offsets.push_back(s.offset);
    sizes.push_back(s.size);
  }
  contract->SetStrings(prefix + "slice_names", names);
  contract->SetVector(prefix + "slice_offsets", offsets);
  contract->SetVector(prefix + "slice_sizes", sizes);
  // Per configured term (value = clip(raw + U(-noise, noise), -clip, clip) * scale).
  std::vector<std::string> terms;
  std::vector<double> scale, noise, clip;
  for (const ObservationTermConfig& t : config.terms) {
    terms.push_back(t.name);
    scale.push_back(t.scale);
    noise.push_back(t.noise);
    clip.push_back(t.clip);
  }
  contract->SetStrings(prefix + "terms", terms);
  contract->SetVector(prefix + "term_scale", scale);
  contract->SetVector(prefix + "term_noise", noise);
  contract->SetVector(prefix + "term_clip", clip);
}

}  // namespace

rl::CheckpointContract MakePolicyContract(const VecEnv& env) {
  const EnvSpec& spec = env.spec();
  const EnvConfig& config = env.config();
  rl::CheckpointContract c;
  c.SetStrings("joint_names", spec.joint_names);
  std::vector<double> default_pos, kp, kd;
  for (const JointConfig& j : config.robot.joints) {
    default_pos.push_back(j.default_pos);
    kp.push_back(j.kp);
    kd.push_back(j.kd);
  }
  c.SetVector("default_joint_pos", default_pos);
  c.SetVector("kp", kp);
  c.SetVector("kd", kd);
  c.SetString("action", "target = default_joint_pos + action_scale * action (PD, torque-clipped)");
  c.SetDouble("action_scale", config.robot.action_scale);
  c.SetDouble("physics_dt", spec.physics_dt);
  c.SetDouble("decimation", spec.decimation);
  c.SetDouble("control_hz", 1.0 / spec.step_dt);
  c.SetDouble("gait_period_s", config.commands.gait_period_s);
  c.SetString("gait_phase",
              "obs gait_phase = [sin, cos](2 pi phase), phase = episode time / gait_period_s mod 1, "
              "0 at reset");
  AddGroup("policy", config.policy_obs, spec.policy_slices, spec.policy_obs_dim, &c);
  AddGroup("critic", config.critic_obs, spec.critic_slices, spec.critic_obs_dim, &c);
  const HeightmapGrid& g = spec.heightmap_grid;
  c.SetDouble("heightmap.enabled", spec.heightmap_enabled ? 1.0 : 0.0);
  c.SetString("heightmap.source", spec.heightmap_source);
  c.SetVector("heightmap.grid_nx_ny", {static_cast<double>(g.nx), static_cast<double>(g.ny)});
  c.SetDouble("heightmap.resolution", g.resolution);
  c.SetDouble("heightmap.offset_x", g.offset_x);
  c.SetDouble("heightmap.base_offset", config.heightmap.base_offset);
  c.SetString("heightmap.convention",
              "yaw-aligned grid, index = iy * nx + ix (ix forward from the rear edge, iy from the "
              "right edge); value = terrain height - base height + base_offset, clipped");
  return c;
}

}  // namespace hmloco::app
