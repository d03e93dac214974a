// The PPO algorithm (rsl_rl's PPO): clipped surrogate, clipped value loss, entropy bonus,
// epochs x shuffled minibatches, KL-adaptive learning rate, global gradient clipping, Adam.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "policy/actor_critic.h"
#include "policy/nn/adam.h"
#include "rl/adaptive_lr.h"
#include "policy/communicator.h"
#include "rl/ppo_extension.h"
#include "rl/rollout_storage.h"

namespace hmloco::rl {

// Defaults of docs/design.md (rsl_rl). YAML keys are `ppo.<field>`.
struct PpoConfig {
  double clip_param = 0.2;  // ratio clip, also the value clip
  int num_learning_epochs = 5;
  int num_mini_batches = 4;
  double learning_rate = 1e-3;        // initial; adapted when schedule == "adaptive"
  std::string schedule = "adaptive";  // "adaptive" | "fixed"
  double desired_kl = 0.01;
  double lr_factor = 1.5;  // adaptive step: lr / factor above 2 x desired_kl, ...
  double min_lr = 1e-5;
  double max_lr = 1e-2;
  double gamma = 0.99;
  double lam = 0.95;
  double value_loss_coef = 1.0;
  bool use_clipped_value_loss = true;
  double entropy_coef = 0.005;
  double max_grad_norm = 1.0;
  bool normalize_advantage = true;  // over the whole rollout, once per iteration
  int num_steps_per_env = 24;
  int max_iterations = 1500;  // total budget, counted from the start of the run

  // Throws ConfigError("ppo.<field>", ...) on an invalid value.
  void Validate() const;
  AdaptiveLrConfig AdaptiveLr() const { return {desired_kl, lr_factor, min_lr, max_lr}; }
  bool adaptive() const { return schedule == "adaptive"; }
};

// Means over every minibatch step of one Update.
struct PpoStats {
  double surrogate_loss = 0.0;
  double value_loss = 0.0;
  double entropy = 0.0;        // per sample
  double kl = 0.0;             // mean KL(old || new) before each step
  double clip_fraction = 0.0;  // share of samples with |ratio - 1| > clip
  double grad_norm = 0.0;      // global gradient norm before clipping
  double extension_loss = 0.0;  // the extension's own loss (e.g. the mirror loss), 0 without
  double learning_rate = 0.0;  // after the update
  double action_std = 0.0;     // mean over action dims, after the update
  int num_minibatch_updates = 0;
};

// One minibatch step's figures.
struct MinibatchStats {
  double surrogate_loss = 0.0;
  double value_loss = 0.0;
  double entropy = 0.0;
  double kl = 0.0;
  double clip_fraction = 0.0;
  double grad_norm = 0.0;  // before clipping
  double extension_loss = 0.0;
};

// Throws std::runtime_error naming the first non-finite loss, KL or gradient norm of a step.
void RequireFiniteLosses(const MinibatchStats& stats);

class Ppo {
 public:
  // The actor-critic must outlive the Ppo; the optimizer holds its parameters.
  Ppo(ActorCritic* actor_critic, const PpoConfig& config);

  // GAE over the full storage, bootstrapped with V(last_critic_obs) (critic_obs_dim x num_envs,
  // raw); normalizes advantages when configured (with the moments of every rank's rollout).
  void ComputeReturns(const Eigen::MatrixXf& last_critic_obs, RolloutStorage* storage);
  // num_learning_epochs x num_mini_batches steps over the storage's samples, shuffled with rng.
  PpoStats Update(const RolloutStorage& storage, std::mt19937_64& rng);
  // One gradient step on a gathered minibatch: KL-adapt the lr (adaptive schedule), loss,
  // backward, gradient clipping, Adam. old_log_std (action_dim x 1) is the policy's log-std at
  // collection. Update calls this for every minibatch; public for benchmarks.
  MinibatchStats UpdateMinibatch(const Minibatch& batch, const Eigen::MatrixXf& old_log_std);

  double learning_rate() const { return optimizer_->learning_rate(); }
  void set_learning_rate(double lr) { optimizer_->set_learning_rate(lr); }
  nn::Adam& optimizer() { return *optimizer_; }
  const nn::Adam& optimizer() const { return *optimizer_; }
  ActorCritic& actor_critic() { return *actor_critic_; }
  const PpoConfig& config() const { return config_; }
  // An add-on to every minibatch step (not owned; null = none). See rl/ppo_extension.h.
  void set_extension(PpoExtension* extension) { extension_ = extension; }
  // The ranks of a data-parallel job (not owned; default: one process). Every rank must run the
  // same number of minibatch steps of equal size: KL, gradients and the logged losses are
  // averaged over the ranks, so all ranks take the same step (rl/distributed.h).
  void set_communicator(Communicator* comm) { comm_ = comm; }
  Communicator& communicator() { return *comm_; }

 private:
  ActorCritic* actor_critic_;
  PpoConfig config_;
  std::vector<nn::Param> params_;
  std::unique_ptr<nn::Adam> optimizer_;
  PpoExtension* extension_ = nullptr;
  Communicator* comm_;
  std::vector<float> grad_scratch_;  // (number of parameters) packed gradients for the reduction
  // Update scratch, reused across minibatches.
  std::vector<int> permutation_;  // (num_samples)
  Minibatch batch_;
  Eigen::MatrixXf old_log_std_;    // (action_dim x 1) the policy's log-std at collection
  Eigen::MatrixXf grad_log_prob_;  // (1 x minibatch)
  Eigen::MatrixXf grad_values_;    // (1 x minibatch)
  Eigen::MatrixXf kl_old_mean_, kl_mean_;  // (action_dim x minibatch) KL inputs of an extended batch
};

}  // namespace hmloco::rl
