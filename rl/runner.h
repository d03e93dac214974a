// The on-policy training loop (rsl_rl's OnPolicyRunner): per iteration, collect
// num_steps_per_env steps from every env with the stochastic actor, compute GAE returns, run the
// PPO update, and report an IterationLog to a callback (the app prints, logs and checkpoints).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/vec_env_interface.h"
#include "policy/actor_critic.h"
#include "policy/communicator.h"
#include "rl/ppo.h"
#include "rl/rollout_storage.h"

namespace hmloco::rl {

struct IterationLog {
  int iteration = 0;            // completed iterations including this one (1-based)
  int max_iterations = 0;       // the run's budget
  int64_t total_env_steps = 0;  // over the whole run (also across resumes)
  int64_t iteration_env_steps = 0;
  double steps_per_s = 0.0;   // this iteration's env steps / (collection + update time)
  double collection_s = 0.0;  // env steps + policy inference + returns
  double update_s = 0.0;
  double elapsed_s = 0.0;  // since this Learn() started
  double eta_s = 0.0;      // remaining iterations x mean iteration time of this Learn()
  // Episodes that ended during this iteration; when none did, the episode means below keep
  // the values of the last iteration that had some (as rsl_rl's rolling buffers do).
  int episodes = 0;
  double mean_reward = 0.0;            // mean episode return
  double mean_episode_length = 0.0;    // steps
  double mean_episode_length_s = 0.0;  // seconds
  double termination_rate = 0.0;       // share of ended episodes that terminated (fell)
  double terrain_level = 0.0;
  std::vector<std::string> episode_names;  // EpisodeStats names ("reward/...", "error/...")
  std::vector<double> episode_means;       // per ended episode, same order
  std::vector<std::string> gauge_names;    // the env's gauges ("level/<type>"), read at the end
  std::vector<double> gauge_values;        // of the iteration, same order
  PpoStats ppo;
};

class OnPolicyRunner {
 public:
  // Returns false to stop after this iteration.
  using IterationCallback = std::function<bool(const IterationLog&)>;

  // The env must outlive the runner. `seed` seeds the network init, the runner's rng (minibatch
  // shuffles) and one action-noise stream per env, keyed by the env's index in the job. In a
  // data-parallel job (`comm` of several ranks, not owned; null = one process) this rank's envs
  // are the job's envs [FirstEnvIndex(comm, num_envs), + num_envs), rank 0's parameters are
  // broadcast, and episode statistics, steps and levels are reported for the whole job.
  OnPolicyRunner(VecEnvInterface* env, const ActorCriticConfig& policy_config,
                 const PpoConfig& ppo_config, uint64_t seed, Communicator* comm = nullptr);

  // Runs iterations until iteration() reaches max_iterations(), the callback returns false or
  // RequestStop() was called (on any rank: the ranks decide together). Resets the env on the
  // first call.
  void Learn(const IterationCallback& on_iteration = {});
  // One iteration: collection then update. Resets the env first if it never was.
  IterationLog RunIteration();

  // Completed iterations; max_iterations counts from the start of the run, so a resumed run
  // restores iteration and keeps the same budget (the app may raise it).
  int iteration() const { return iteration_; }
  void set_iteration(int iteration) { iteration_ = iteration; }
  int max_iterations() const { return max_iterations_; }
  void set_max_iterations(int max_iterations) { max_iterations_ = max_iterations; }
  int64_t total_env_steps() const { return total_env_steps_; }
  void set_total_env_steps(int64_t steps) { total_env_steps_ = steps; }
  // Async-signal-safe: Learn returns after the current iteration.
  void RequestStop() { stop_requested_.store(true); }
  bool stop_requested() const { return stop_requested_.load(); }

  VecEnvInterface& env() { return *env_; }
  ActorCritic& actor_critic() { return *actor_critic_; }
  Ppo& ppo() { return *ppo_; }
  RolloutStorage& storage() { return *storage_; }
  std::mt19937_64& rng() { return rng_; }
  Communicator& communicator() { return *comm_; }
  // Every rank's curriculum levels in job env order (collective: every rank calls it).
  std::vector<int> JobCurriculumLevels();
  // Sets this rank's levels from a job's (e.g. a checkpoint's): job env g takes
  // levels[g mod levels.size()], so a job resumed on another number of ranks keeps the
  // distribution of levels; exact when the env count is the same.
  void SetJobCurriculumLevels(const std::vector<int>& levels);

 private:
  // Returns collection seconds.
  double Collect();
  void FillEpisodeStats(IterationLog* log);

  VecEnvInterface* env_;
  std::unique_ptr<ActorCritic> actor_critic_;
  std::unique_ptr<Ppo> ppo_;
  std::unique_ptr<RolloutStorage> storage_;
  Communicator* comm_;
  std::mt19937_64 rng_;
  std::vector<std::mt19937_64> noise_rngs_;  // (num_envs) action noise, one stream per job env
  Eigen::MatrixXf noise_;                    // (action_dim x num_envs) this step's draws
  int iteration_ = 0;
  int max_iterations_ = 0;
  int64_t total_env_steps_ = 0;
  bool env_reset_ = false;
  std::atomic<bool> stop_requested_{false};
  IterationLog last_log_;  // carries the episode means over iterations without ended episodes
};

}  // namespace hmloco::rl
