#include "rl/runner.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "envs/env_config.h"

namespace hmloco::rl {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

OnPolicyRunner::OnPolicyRunner(VecEnvInterface* env, const ActorCriticConfig& policy_config,
                               const PpoConfig& ppo_config, uint64_t seed)
    : env_(env), rng_(seed ^ 0x9E3779B97F4A7C15ULL), max_iterations_(ppo_config.max_iterations) {
  if (!env_) throw std::invalid_argument("OnPolicyRunner: null env");
  ppo_config.Validate();
  if (static_cast<int64_t>(env_->num_envs()) * ppo_config.num_steps_per_env <
      ppo_config.num_mini_batches) {
    throw ConfigError("ppo.num_mini_batches",
                      std::to_string(ppo_config.num_mini_batches) + " minibatches exceed the " +
                          std::to_string(env_->num_envs() * ppo_config.num_steps_per_env) +
                          " samples of a rollout");
  }
  actor_critic_ = std::make_unique<ActorCritic>(env_->policy_obs_dim(), env_->critic_obs_dim(),
                                                env_->action_dim(), policy_config, seed);
  ppo_ = std::make_unique<Ppo>(actor_critic_.get(), ppo_config);
  storage_ = std::make_unique<RolloutStorage>(env_->num_envs(), ppo_config.num_steps_per_env,
                                              env_->policy_obs_dim(), env_->critic_obs_dim(),
                                              env_->action_dim());
}

double OnPolicyRunner::Collect() {
  const auto start = std::chrono::steady_clock::now();
  if (!env_reset_) {
    env_->Reset();
    env_->episode_stats().Clear();
    env_reset_ = true;
  }
  ActorCritic& ac = *actor_critic_;
  storage_->Clear();
  while (!storage_->full()) {
    ac.Act(env_->policy_obs(), env_->critic_obs(), rng_, /*update_normalizers=*/true);
    storage_->RecordPolicyStep(ac.actor_input(), ac.critic_input(), ac.actions(), ac.action_mean(),
                               ac.actions_log_prob(), ac.values());
    env_->Step(ac.actions());
    storage_->RecordEnvStep(env_->rewards(), env_->dones(), env_->time_outs());
  }
  ppo_->ComputeReturns(env_->critic_obs(), storage_.get());
  return SecondsSince(start);
}

void OnPolicyRunner::FillEpisodeStats(IterationLog* log) {
  EpisodeStats& stats = env_->episode_stats();
  log->episodes = stats.episodes;
  log->terrain_level = env_->mean_terrain_level();
  log->gauge_names = env_->gauge_names();
  env_->ReadGauges(&log->gauge_values);
  if (stats.episodes > 0) {
    const double n = stats.episodes;
    log->mean_reward = stats.return_sum / n;
    log->mean_episode_length_s = stats.length_s_sum / n;
    log->mean_episode_length = log->mean_episode_length_s / env_->step_dt();
    log->termination_rate = stats.terminations / n;
    log->episode_names = stats.names;
    log->episode_means.resize(stats.sums.size());
    for (size_t i = 0; i < stats.sums.size(); ++i) log->episode_means[i] = stats.sums[i] / n;
  } else {
    log->mean_reward = last_log_.mean_reward;
    log->mean_episode_length_s = last_log_.mean_episode_length_s;
    log->mean_episode_length = last_log_.mean_episode_length;
    log->termination_rate = last_log_.termination_rate;
    log->episode_names = stats.names;
    log->episode_means = last_log_.episode_means;
    log->episode_means.resize(stats.names.size(), 0.0);
  }
  stats.Clear();
}

IterationLog OnPolicyRunner::RunIteration() {
  IterationLog log;
  log.collection_s = Collect();
  const auto update_start = std::chrono::steady_clock::now();
  log.ppo = ppo_->Update(*storage_, rng_);
  log.update_s = SecondsSince(update_start);

  ++iteration_;
  log.iteration = iteration_;
  log.max_iterations = max_iterations_;
  log.iteration_env_steps = static_cast<int64_t>(storage_->num_samples());
  total_env_steps_ += log.iteration_env_steps;
  log.total_env_steps = total_env_steps_;
  log.steps_per_s = log.iteration_env_steps / (log.collection_s + log.update_s);
  FillEpisodeStats(&log);
  last_log_ = log;
  return log;
}

void OnPolicyRunner::Learn(const IterationCallback& on_iteration) {
  const auto start = std::chrono::steady_clock::now();
  int iterations_this_call = 0;
  while (iteration_ < max_iterations_ && !stop_requested()) {
    IterationLog log = RunIteration();
    ++iterations_this_call;
    log.elapsed_s = SecondsSince(start);
    log.eta_s = log.elapsed_s / iterations_this_call * (max_iterations_ - iteration_);
    if (on_iteration && !on_iteration(log)) break;
  }
}

}  // namespace hmloco::rl
