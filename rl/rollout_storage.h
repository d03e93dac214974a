// The on-policy rollout buffer of one PPO iteration: flat (steps x envs x dim) buffers stored as
// column-major (dim x num_steps * num_envs) matrices, sample column t * num_envs + e holding
// step t of env e, so recording a step copies one contiguous (dim x num_envs) block.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

namespace hmloco::rl {

// One PPO minibatch, gathered from the storage's shuffled sample columns.
struct Minibatch {
  Eigen::MatrixXf actor_obs;        // (actor_obs_dim x size)
  Eigen::MatrixXf critic_obs;       // (critic_obs_dim x size)
  Eigen::MatrixXf actions;          // (action_dim x size)
  Eigen::MatrixXf old_action_mean;  // (action_dim x size)
  Eigen::MatrixXf old_log_prob;     // (1 x size)
  Eigen::MatrixXf old_values;       // (1 x size)
  Eigen::MatrixXf returns;          // (1 x size)
  Eigen::MatrixXf advantages;       // (1 x size)
  int size() const { return static_cast<int>(actions.cols()); }
};

class RolloutStorage {
 public:
  RolloutStorage(int num_envs, int num_steps, int actor_obs_dim, int critic_obs_dim,
                 int action_dim);

  int num_envs() const { return num_envs_; }
  int num_steps() const { return num_steps_; }
  int num_samples() const { return num_envs_ * num_steps_; }
  int step() const { return step_; }
  bool full() const { return step_ == num_steps_; }
  // Starts a new rollout (overwrites the buffers).
  void Clear() { step_ = 0; }

  // Records the policy's side of the current step: the observations it saw (as fed to the
  // networks, i.e. normalized), the sampled actions, their mean, log-prob and the value.
  void RecordPolicyStep(const Eigen::MatrixXf& actor_obs,    // (actor_obs_dim x num_envs)
                        const Eigen::MatrixXf& critic_obs,   // (critic_obs_dim x num_envs)
                        const Eigen::MatrixXf& actions,      // (action_dim x num_envs)
                        const Eigen::MatrixXf& action_mean,  // (action_dim x num_envs)
                        const Eigen::MatrixXf& log_prob,     // (1 x num_envs)
                        const Eigen::MatrixXf& values);      // (1 x num_envs)
  // Records the env's answer to the current step and advances to the next one.
  void RecordEnvStep(const Eigen::VectorXf& rewards,     // (num_envs)
                     const Eigen::VectorXf& dones,       // (num_envs)
                     const Eigen::VectorXf& time_outs);  // (num_envs)

  // GAE over the full rollout (see rl/gae.h), then optional advantage normalization.
  void ComputeReturns(const Eigen::MatrixXf& last_values,  // (1 x num_envs)
                      float gamma, float lambda, bool normalize_advantages);
  // (a - mean) / (std + 1e-8) with moments measured elsewhere (over a data-parallel job).
  void NormalizeAdvantages(double mean, double std);

  // A fresh permutation of all sample indices for one epoch; minibatch k is
  // perm[k * size, (k + 1) * size). `perm` is resized to num_samples().
  void ShuffledIndices(std::mt19937_64& rng, std::vector<int>* perm) const;
  // Gathers the samples indices[0, count) into `out` (resized; no allocation when the size
  // repeats).
  void Gather(const int* indices, int count, Minibatch* out) const;

  // Buffers, for inspection and tests.
  const Eigen::MatrixXf& actor_obs() const { return actor_obs_; }
  const Eigen::MatrixXf& critic_obs() const { return critic_obs_; }
  const Eigen::MatrixXf& actions() const { return actions_; }
  const Eigen::MatrixXf& rewards() const { return rewards_; }
  const Eigen::MatrixXf& dones() const { return dones_; }
  const Eigen::MatrixXf& time_outs() const { return time_outs_; }
  const Eigen::MatrixXf& values() const { return values_; }
  const Eigen::MatrixXf& log_prob() const { return log_prob_; }
  const Eigen::MatrixXf& advantages() const { return advantages_; }
  const Eigen::MatrixXf& returns() const { return returns_; }

 private:
  int num_envs_, num_steps_;
  int step_ = 0;
  Eigen::MatrixXf actor_obs_;    // (actor_obs_dim x num_steps * num_envs)
  Eigen::MatrixXf critic_obs_;   // (critic_obs_dim x num_steps * num_envs)
  Eigen::MatrixXf actions_;      // (action_dim x num_steps * num_envs)
  Eigen::MatrixXf action_mean_;  // (action_dim x num_steps * num_envs)
  // Scalars per sample: (num_envs x num_steps), column t = step t (same flat index as above).
  Eigen::MatrixXf log_prob_, values_, rewards_, dones_, time_outs_, advantages_, returns_;
};

}  // namespace hmloco::rl
