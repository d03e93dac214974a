#include "rl/runner.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "envs/config_error.h"
#include "envs/terrain/uniform_rng.h"
#include "policy/nn/random.h"
#include "rl/distributed.h"

namespace hmloco::rl {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

OnPolicyRunner::OnPolicyRunner(VecEnvInterface* env, const ActorCriticConfig& policy_config,
                               const PpoConfig& ppo_config, uint64_t seed, Communicator* comm)
    : env_(env),
      comm_(comm ? comm : &SingleProcessCommunicator()),
      rng_(seed ^ 0x9E3779B97F4A7C15ULL),
      max_iterations_(ppo_config.max_iterations) {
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
  ppo_->set_communicator(comm_);
  if (comm_->distributed()) actor_critic_->SetNormalizerReducer(MakeMomentsReducer(*comm_));
  BroadcastParameters(*comm_, actor_critic_.get());
  const int first = FirstEnvIndex(*comm_, env_->num_envs());
  noise_rngs_.reserve(env_->num_envs());
  for (int e = 0; e < env_->num_envs(); ++e) {
    noise_rngs_.emplace_back(MixSeed(seed, kActionNoiseStream + static_cast<uint64_t>(first + e)));
  }
  noise_.resize(env_->action_dim(), env_->num_envs());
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
    for (int e = 0; e < env_->num_envs(); ++e) {
      for (int i = 0; i < env_->action_dim(); ++i) {
        noise_(i, e) = static_cast<float>(nn::StandardNormal(noise_rngs_[e]));
      }
    }
    ac.ActWithNoise(env_->policy_obs(), env_->critic_obs(), noise_, /*update_normalizers=*/true);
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
  ReduceEpisodeStats(*comm_, &stats);
  log->episodes = stats.episodes;
  // Every rank holds as many envs, so the job's mean level is the mean of the ranks'. A level per
  // terrain type is the mean of the ranks' means: exact when each rank holds as many envs of
  // each type (num_envs a multiple of the type count), else within one env's weight.
  log->terrain_level = comm_->Mean(env_->mean_terrain_level());
  log->gauge_names = env_->gauge_names();
  env_->ReadGauges(&log->gauge_values);
  comm_->Sum(log->gauge_values.data(), static_cast<int>(log->gauge_values.size()));
  for (double& v : log->gauge_values) v /= comm_->size();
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

std::vector<int> OnPolicyRunner::JobCurriculumLevels() {
  return comm_->AllGatherInts(env_->CurriculumLevels());
}

void OnPolicyRunner::SetJobCurriculumLevels(const std::vector<int>& levels) {
  if (levels.empty()) return env_->SetCurriculumLevels(levels);
  const int first = FirstEnvIndex(*comm_, env_->num_envs());
  std::vector<int> mine(env_->num_envs());
  for (int e = 0; e < env_->num_envs(); ++e) mine[e] = levels[(first + e) % levels.size()];
  env_->SetCurriculumLevels(mine);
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
  log.iteration_env_steps = static_cast<int64_t>(storage_->num_samples()) * comm_->size();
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
  // A stop on any rank stops every rank after the same iteration.
  while (iteration_ < max_iterations_ && comm_->AllTrue(!stop_requested())) {
    IterationLog log = RunIteration();
    ++iterations_this_call;
    log.elapsed_s = SecondsSince(start);
    log.eta_s = log.elapsed_s / iterations_this_call * (max_iterations_ - iteration_);
    const bool go_on = !on_iteration || on_iteration(log);
    if (!comm_->AllTrue(go_on)) break;
  }
}

}  // namespace hmloco::rl
