#include "app/policy_contract.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <initializer_list>
#include <variant>

#include <mujoco/mujoco.h>

namespace hmloco::app {
namespace {

void AddGroup(const std::string& group, const ObservationGroupConfig& config,
              const std::vector<ObservationTermSpec>& terms,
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
  // Per term the group kept (value = clip(raw + U(-noise, noise), -clip, clip) * scale), with
  // what `raw` is.
  std::vector<std::string> term_names, definitions;
  std::vector<double> scale, noise, clip;
  for (const ObservationTermSpec& t : terms) {
    term_names.push_back(t.config.name);
    definitions.push_back(t.definition);
    scale.push_back(t.config.scale);
    noise.push_back(t.config.noise);
    clip.push_back(t.config.clip);
  }
  contract->SetStrings(prefix + "terms", term_names);
  contract->SetStrings(prefix + "term_definitions", definitions);
  contract->SetVector(prefix + "term_scale", scale);
  contract->SetVector(prefix + "term_noise", noise);
  contract->SetVector(prefix + "term_clip", clip);
  contract->SetString(prefix + "term_formula",
                      "value = clip(raw + U(-term_noise, term_noise) if noise_enabled, -term_clip, "
                      "term_clip) * term_scale");
}

const char* Name(const char* const* names, int count, int value) {
  return value >= 0 && value < count ? names[value] : "unknown";
}

// The physics settings a controller in another simulator has to reproduce: solver, contact model
// and the terrain geom's contact parameters (the robot's own are in its MJCF).
void AddScene(const mjModel* m, rl::CheckpointContract* c) {
  static const char* const kSolvers[] = {"pgs", "cg", "newton"};
  static const char* const kCones[] = {"pyramidal", "elliptic"};
  static const char* const kIntegrators[] = {"euler", "rk4", "implicit"};
  c->SetString("scene.solver", Name(kSolvers, 3, m->opt.solver));
  c->SetDouble("scene.iterations", m->opt.iterations);
  c->SetString("scene.cone", Name(kCones, 2, m->opt.cone));
  c->SetString("scene.integrator", Name(kIntegrators, 3, m->opt.integrator));
  c->SetVector("scene.gravity", {m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]});
  c->SetDouble("scene.tolerance", m->opt.tolerance);
  c->SetDouble("scene.impratio", m->opt.impratio);
  c->SetDouble("scene.noslip_iterations", m->opt.noslip_iterations);
  c->SetDouble("scene.mpr_iterations", m->opt.mpr_iterations);
  c->SetDouble("scene.disableflags", m->opt.disableflags);
  c->SetDouble("scene.enableflags", m->opt.enableflags);
  c->SetString("scene.mujoco_version", mj_versionString());
  const int terrain = mj_name2id(m, mjOBJ_GEOM, "terrain");
  if (terrain < 0) return;
  c->SetString("scene.terrain_geom", m->geom_type[terrain] == mjGEOM_PLANE ? "plane" : "hfield");
  c->SetVector("scene.terrain_friction", {m->geom_friction[3 * terrain],
                                          m->geom_friction[3 * terrain + 1],
                                          m->geom_friction[3 * terrain + 2]});
  c->SetDouble("scene.terrain_condim", m->geom_condim[terrain]);
  c->SetDouble("scene.terrain_margin", m->geom_margin[terrain]);
  c->SetDouble("scene.terrain_gap", m->geom_gap[terrain]);
  c->SetDouble("scene.terrain_solmix", m->geom_solmix[terrain]);
  c->SetDouble("scene.terrain_priority", m->geom_priority[terrain]);
  c->SetVector("scene.terrain_solref", {m->geom_solref[mjNREF * terrain],
                                        m->geom_solref[mjNREF * terrain + 1]});
  std::vector<double> solimp(m->geom_solimp + mjNIMP * terrain,
                             m->geom_solimp + mjNIMP * (terrain + 1));
  c->SetVector("scene.terrain_solimp", solimp);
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
  c.SetVector("torque_limit", spec.torque_limits);
  c.SetString("action",
              "target = default_joint_pos + action_scale * action, the action used unclipped and "
              "unsquashed (the Gaussian's mean when deployed)");
  c.SetString("control_law",
              "torque = clip(kp (target - q) - kd qdot, -torque_limit, torque_limit), recomputed "
              "every physics step with the target held for decimation steps; each joint's motor "
              "actuator (same name) gets ctrl = torque / gear, torque_limit = |gear| x ctrlrange");
  c.SetDouble("action_scale", config.robot.action_scale);
  c.SetString("robot.mjcf", config.robot.mjcf);
  c.SetString("robot.mjcf_relative_to", "the hmloco repository root (when not absolute)");
  c.SetString("robot.base_body", config.robot.base_body);
  c.SetString("model_checksum", spec.model_checksum);
  c.SetString("model_checksum_covers",
              "RobotModelChecksum (envs/model_checksum.h): FNV-1a 64 of the robot bodies' tree, "
              "pose, mass and inertia; joints' type, axis, position, range, stiffness, reference; "
              "dofs' damping, armature, friction loss; actuators' joint, range, gear, dynamics / "
              "gain / bias types and parameters; collision geoms' type, size, pose, friction, "
              "condim, contact filter, priority, solref, solimp, margin, gap (as float32)");
  c.SetDouble("physics_dt", spec.physics_dt);
  c.SetDouble("decimation", spec.decimation);
  c.SetDouble("control_hz", 1.0 / spec.step_dt);
  c.SetDouble("gait_period_s", config.commands.gait_period_s);
  c.SetString("gait_phase",
              "obs gait_phase = [sin, cos](2 pi phase), phase = episode time / gait_period_s mod 1, "
              "0 at reset");
  AddGroup("policy", config.policy_obs, spec.policy_terms, spec.policy_slices,
           spec.policy_obs_dim, &c);
  AddGroup("critic", config.critic_obs, spec.critic_terms, spec.critic_slices,
           spec.critic_obs_dim, &c);
  AddScene(env.model(), &c);
  // hmloco's closed-form sphere-heightfield contacts replace MuJoCo's (envs/
  // sphere_heightfield_collision.h): physics a deployer in plain MuJoCo does not get.
  c.SetDouble("scene.analytic_sphere_hfield_contacts", config.sim.analytic_sphere_hfield ? 1 : 0);
  const CommandConfig& cmd = config.commands;
  c.SetVector("commands.vx_range", {cmd.vx_min, cmd.vx_max});
  c.SetVector("commands.vy_range", {cmd.vy_min, cmd.vy_max});
  c.SetVector("commands.wz_range", {cmd.wz_min, cmd.wz_max});
  c.SetDouble("commands.resample_s", cmd.resample_s);
  c.SetDouble("commands.standing_share", cmd.standing_share);
  c.SetDouble("commands.heading_mode", cmd.heading_mode ? 1 : 0);
  c.SetDouble("commands.heading_stiffness", cmd.heading_stiffness);
  c.SetDouble("episode_length_s", config.episode_length_s);
  c.SetDouble("reset.spawn_height", config.robot.spawn_height);
  c.SetString("reset.state",
              "mj_resetData, then the base at reset.spawn_height above the terrain with a yaw "
              "uniform in [-pi, pi], joints at default_joint_pos, all velocities zero, "
              "last_action zero, the gait phase 0");
  const TerminationConfig& end = config.terminations;
  c.SetStrings("terminations.illegal_contact_bodies", end.illegal_contact_bodies);
  c.SetDouble("terminations.min_base_height", end.min_base_height);
  c.SetDouble("terminations.max_tilt", end.max_tilt);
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

namespace {

std::string Text(const rl::CheckpointContract::Value& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return "'" + *s + "'";
  if (const auto* d = std::get_if<double>(&v)) {
    std::ostringstream o;
    o << *d;
    return o.str();
  }
  std::ostringstream o;
  o << "[";
  if (const auto* vec = std::get_if<std::vector<double>>(&v)) {
    for (size_t i = 0; i < vec->size(); ++i) o << (i ? ", " : "") << (*vec)[i];
  } else {
    const auto& strings = std::get<std::vector<std::string>>(v);
    for (size_t i = 0; i < strings.size(); ++i) o << (i ? ", " : "") << strings[i];
  }
  return o.str() + "]";
}

bool Equal(const rl::CheckpointContract::Value& a, const rl::CheckpointContract::Value& b) {
  if (a.index() != b.index()) return false;
  auto close = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(x)); };
  if (const auto* x = std::get_if<double>(&a)) return close(*x, std::get<double>(b));
  if (const auto* x = std::get_if<std::vector<double>>(&a)) {
    const auto& y = std::get<std::vector<double>>(b);
    if (x->size() != y.size()) return false;
    for (size_t i = 0; i < x->size(); ++i) {
      if (!close((*x)[i], y[i])) return false;
    }
    return true;
  }
  return a == b;
}

}  // namespace

namespace {

// Checksums of another scheme (a file written before the covered arrays changed) hash other
// things: not comparable, so not compared.
bool SameChecksumScheme(const rl::CheckpointContract::Value& a,
                        const rl::CheckpointContract::Value& b) {
  const auto* x = std::get_if<std::string>(&a);
  const auto* y = std::get_if<std::string>(&b);
  return x && y && x->substr(0, x->rfind(':')) == y->substr(0, y->rfind(':'));
}

std::vector<std::string> Mismatches(const rl::CheckpointContract& policy,
                                    const rl::CheckpointContract& env,
                                    std::initializer_list<const char*> keys) {
  std::vector<std::string> mismatches;
  for (const char* key : keys) {
    const auto a = policy.values().find(key), b = env.values().find(key);
    if (a == policy.values().end() || b == env.values().end()) continue;
    if (std::string(key) == "model_checksum" && !SameChecksumScheme(a->second, b->second)) continue;
    if (!Equal(a->second, b->second)) {
      mismatches.push_back(std::string(key) + " is " + Text(a->second) + " in the policy, " +
                           Text(b->second) + " in the env");
    }
  }
  return mismatches;
}

// Files written before the contract listed only the kept terms hold every configured term,
// e.g. a "heightmap" the blind group dropped: their term lists, cut to the terms in their own
// slices, say what those files' policies see.
rl::CheckpointContract KeptTermsOnly(const rl::CheckpointContract& c) {
  const auto& v = c.values();
  if (!v.count("obs.policy.terms") || !v.count("obs.policy.slice_names")) return c;
  const auto& terms = c.GetStrings("obs.policy.terms");
  std::vector<std::string> sliced;
  for (const std::string& s : c.GetStrings("obs.policy.slice_names")) {
    sliced.push_back(s.substr(0, s.find('@')));
  }
  rl::CheckpointContract kept = c;
  std::vector<std::string> names;
  std::vector<double> scale, clip;
  const bool has_scale = v.count("obs.policy.term_scale") &&
                         c.GetVector("obs.policy.term_scale").size() == terms.size();
  const bool has_clip = v.count("obs.policy.term_clip") &&
                        c.GetVector("obs.policy.term_clip").size() == terms.size();
  for (size_t i = 0; i < terms.size(); ++i) {
    if (std::find(sliced.begin(), sliced.end(), terms[i]) == sliced.end()) continue;
    names.push_back(terms[i]);
    if (has_scale) scale.push_back(c.GetVector("obs.policy.term_scale")[i]);
    if (has_clip) clip.push_back(c.GetVector("obs.policy.term_clip")[i]);
  }
  kept.SetStrings("obs.policy.terms", names);
  if (has_scale) kept.SetVector("obs.policy.term_scale", scale);
  if (has_clip) kept.SetVector("obs.policy.term_clip", clip);
  return kept;
}

}  // namespace

std::vector<std::string> ContractMismatches(const rl::CheckpointContract& policy_file,
                                            const rl::CheckpointContract& env) {
  const rl::CheckpointContract policy = KeptTermsOnly(policy_file);
  return Mismatches(policy, env,
                    {"joint_names", "default_joint_pos", "action_scale", "kp", "kd",
                     "torque_limit", "physics_dt", "decimation", "gait_period_s",
                     "model_checksum", "obs.policy.slice_names", "obs.policy.slice_sizes",
                     "obs.policy.history", "obs.policy.terms", "obs.policy.term_scale",
                     "obs.policy.term_clip", "heightmap.grid_nx_ny", "heightmap.resolution",
                     "heightmap.offset_x", "heightmap.base_offset"});
}

std::vector<std::string> ActionMismatches(const rl::CheckpointContract& policy,
                                          const rl::CheckpointContract& env) {
  return Mismatches(policy, env,
                    {"joint_names", "default_joint_pos", "action_scale", "physics_dt",
                     "decimation", "gait_period_s", "model_checksum"});
}

void RequirePolicyFitsEnv(const ActorCritic& policy, const rl::CheckpointContract& contract,
                          const std::string& file, const VecEnv& env) {
  if (policy.actor_obs_dim() != env.policy_obs_dim() || policy.action_dim() != env.action_dim()) {
    throw std::runtime_error(file + ": policy expects " + std::to_string(policy.actor_obs_dim()) +
                             " observations and " + std::to_string(policy.action_dim()) +
                             " actions, the env gives " + std::to_string(env.policy_obs_dim()) +
                             " and " + std::to_string(env.action_dim()) +
                             " (pass the env config the policy was trained with)");
  }
  const std::vector<std::string> mismatches = ContractMismatches(contract, MakePolicyContract(env));
  if (mismatches.empty()) return;
  std::string text;
  for (const std::string& m : mismatches) text += "\n  " + m;
  throw std::runtime_error(file + ": the policy's contract does not match the env (pass the config "
                           "the policy was trained with, or drop the --set that changes it):" +
                           text);
}

}  // namespace hmloco::app
