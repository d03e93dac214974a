// hmloco eval: the deterministic policy (action mean) on N envs, one episode each, so short
// (failed) episodes are not over-counted. Reports mean return, episode length, fall rate, mean
// linear and angular velocity tracking errors and the terrain level reached.
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/checkpoint_config.h"
#include "app/commands/command.h"
#include "app/env_factory.h"
#include "app/run_directory.h"
#include "rl/checkpoint.h"

namespace hmloco::app {
namespace {

struct EvalOptions {
  std::string checkpoint;
  std::string config;
  std::vector<std::string> overrides;
  int episodes = 20;
  bool json = false;
};

void RunEval(const EvalOptions& o) {
  AppConfig config = LoadCheckpointConfig(o.checkpoint, o.config, o.overrides);
  config.env.num_envs = o.episodes;
  const RunDirectory run = RunDirectory::Create("eval", config.doc);
  rl::CheckpointInfo info;
  auto policy = rl::LoadPolicy(o.checkpoint, &info);
  auto env = MakeVecEnv(config);
  if (policy->actor_obs_dim() != env->policy_obs_dim() ||
      policy->action_dim() != env->action_dim()) {
    throw std::runtime_error(o.checkpoint + ": policy expects " +
                             std::to_string(policy->actor_obs_dim()) + " observations and " +
                             std::to_string(policy->action_dim()) + " actions, the env gives " +
                             std::to_string(env->policy_obs_dim()) + " and " +
                             std::to_string(env->action_dim()));
  }
  const int n = env->num_envs();
  env->Reset();
  std::vector<char> finished(n, 0);
  std::vector<double> ret(n, 0.0), length_s(n, 0.0), lin_err(n, 0.0), ang_err(n, 0.0);
  std::vector<int> fell(n, 0), level(n, 0);
  // The policy's heightmap against the ground truth, cell by cell, on every live step: what a
  // noisy or EDS source costs in the closed loop (0 for the ground-truth source).
  const bool has_heightmap = env->spec().heightmap_enabled;
  double heightmap_abs_sum = 0.0, heightmap_sum = 0.0;
  int64_t heightmap_cells = 0;
  int remaining = n;
  for (int step = 0; remaining > 0 && step <= env->max_episode_steps() + 1; ++step) {
    // Errors of the step about to be taken are measured on the state it produces; the terminal
    // step's state is replaced by the reset, so it is measured on the step before.
    env->Step(policy->ActInference(env->policy_obs()));
    for (int i = 0; i < n; ++i) {
      if (finished[i]) continue;
      ret[i] += env->rewards()[i];
      length_s[i] += env->step_dt();
      if (env->dones()[i] > 0) {
        finished[i] = 1;
        --remaining;
        fell[i] = env->time_outs()[i] > 0 ? 0 : 1;
        level[i] = env->curriculum().level(i);
        continue;
      }
      if (has_heightmap) {
        const auto diff = env->heightmap().col(i) - env->heightmap_ground_truth().col(i);
        heightmap_abs_sum += diff.cwiseAbs().sum();
        heightmap_sum += diff.sum();
        heightmap_cells += diff.size();
      }
      const RobotState& s = env->state(i);
      lin_err[i] += env->step_dt() * std::hypot(s.command.vx - s.base_lin_vel_b.x(),
                                                s.command.vy - s.base_lin_vel_b.y());
      ang_err[i] += env->step_dt() * std::abs(s.command.wz - s.base_ang_vel_b.z());
    }
  }
  double sum_ret = 0, sum_len = 0, sum_lin = 0, sum_ang = 0, falls = 0, sum_level = 0;
  for (int i = 0; i < n; ++i) {
    sum_ret += ret[i];
    sum_len += length_s[i];
    sum_lin += lin_err[i] / std::max(length_s[i] - env->step_dt(), env->step_dt());
    sum_ang += ang_err[i] / std::max(length_s[i] - env->step_dt(), env->step_dt());
    falls += fell[i];
    sum_level += level[i];
  }
  nlohmann::json result = {
      {"checkpoint", o.checkpoint},
      {"iteration", info.iteration},
      {"env_steps_trained", info.total_env_steps},
      {"episodes", n},
      {"episode_length_s_max", env->max_episode_steps() * env->step_dt()},
      {"mean_return", sum_ret / n},
      {"mean_episode_length_s", sum_len / n},
      {"fall_rate", falls / n},
      {"lin_vel_error", sum_lin / n},
      {"ang_vel_error", sum_ang / n},
      {"terrain_level", sum_level / n},
      {"terrain", config.env.terrain.mode},
      {"heightmap_source", env->spec().heightmap_source},
  };
  if (has_heightmap && heightmap_cells > 0) {
    result["heightmap_mae_cm"] = 100.0 * heightmap_abs_sum / heightmap_cells;
    result["heightmap_bias_cm"] = 100.0 * heightmap_sum / heightmap_cells;
  }
  std::ofstream(run.File("eval.json")) << result.dump(2) << "\n";
  if (o.json) {
    std::cout << result.dump(2) << std::endl;
  } else {
    spdlog::info("{} episodes: return {:.2f}, length {:.1f} s, fall rate {:.1f}%, lin vel error "
                 "{:.3f} m/s, ang vel error {:.3f} rad/s, terrain level {:.2f}",
                 n, sum_ret / n, sum_len / n, 100 * falls / n, sum_lin / n, sum_ang / n,
                 sum_level / n);
  }
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "evaluate a policy checkpoint");
  auto o = std::make_shared<EvalOptions>();
  cmd->add_option("--checkpoint", o->checkpoint, "policy checkpoint (.h5)")->required();
  cmd->add_option("--config", o->config, "config file (default: the checkpoint's own)");
  cmd->add_option("--set", o->overrides, "override a config value: dotted.key=value")->take_all();
  cmd->add_option("--episodes", o->episodes, "episodes (one per env)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o]() { RunEval(*o); });
}

}  // namespace hmloco::app
