// The Gaussian actor-critic of PPO (rsl_rl's ActorCritic): separate actor and critic MLPs, the
// critic fed the critic observation group (asymmetric), a learned state-independent log-std
// (action_dim), and optional empirical normalizers of each observation group.
//
// Three entry points, as in rsl_rl:
//   Act           collection: normalize raw obs (updating the normalizers), sample actions.
//   Evaluate      update: log-prob of stored actions, entropy and value on stored (already
//                 normalized) network inputs; Backward then chains the PPO loss gradients.
//   ActInference  deployment: the deterministic mean on raw obs, normalizers frozen.
// All outputs live in member buffers that are reused while the batch size repeats, so the
// per-step path does not allocate.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "policy/nn/mlp.h"
#include "policy/nn/tensor.h"
#include "policy/observation_normalizer.h"

namespace hmloco {

struct ActorCriticConfig {
  std::vector<int> actor_hidden_dims = {256, 128, 128};
  std::vector<int> critic_hidden_dims = {256, 128, 128};
  std::string activation = "elu";
  double init_noise_std = 1.0;
  // Orthogonal init (gains sqrt(2) hidden, 0.01 actor output, 1.0 critic output, zero biases);
  // false keeps PyTorch's default uniform init.
  bool orthogonal_init = true;
  bool actor_obs_normalization = false;
  bool critic_obs_normalization = false;

  // Throws ConfigError("policy.<field>", ...) on an invalid value.
  void Validate() const;
};

class ActorCritic {
 public:
  // Weights are drawn from a generator seeded with `seed` (actor first, then critic).
  ActorCritic(int actor_obs_dim, int critic_obs_dim, int action_dim,
              const ActorCriticConfig& config, uint64_t seed);

  int actor_obs_dim() const { return actor_obs_dim_; }
  int critic_obs_dim() const { return critic_obs_dim_; }
  int action_dim() const { return action_dim_; }
  const ActorCriticConfig& config() const { return config_; }

  // --- Collection ---
  // actor_obs (actor_obs_dim x batch), critic_obs (critic_obs_dim x batch), raw. Normalizes
  // (merging the batch into the statistics first when update_normalizers), then samples
  // actions = mean + std * N(0, 1) with draws from rng in column-major order.
  void Act(const Eigen::MatrixXf& actor_obs, const Eigen::MatrixXf& critic_obs,
           std::mt19937_64& rng, bool update_normalizers = true);
  // The same with the standard-normal draws given: noise (action_dim x batch), so that each env
  // can draw from its own stream (a data-parallel job reproduces a single process's samples).
  void ActWithNoise(const Eigen::MatrixXf& actor_obs, const Eigen::MatrixXf& critic_obs,
                    const Eigen::MatrixXf& noise, bool update_normalizers = true);
  const Eigen::MatrixXf& actions() const { return actions_; }            // (action_dim x batch)
  const Eigen::MatrixXf& action_mean() const { return *action_mean_; }   // (action_dim x batch)
  const Eigen::MatrixXf& actions_log_prob() const { return log_prob_; }  // (1 x batch)
  const Eigen::MatrixXf& values() const { return *values_; }             // (1 x batch)
  // The network inputs of the last Act / Value / ActInference: the normalized observations, or
  // the raw ones when normalization is off. Valid while those inputs are alive.
  const Eigen::MatrixXf& actor_input() const { return *actor_input_; }    // (actor_obs_dim x b)
  const Eigen::MatrixXf& critic_input() const { return *critic_input_; }  // (critic_obs_dim x b)

  // V of raw critic observations, normalizer frozen (the bootstrap value after a rollout).
  const Eigen::MatrixXf& Value(const Eigen::MatrixXf& critic_obs);  // -> (1 x batch)

  // --- Update ---
  // Inputs as stored by the rollout (network inputs, already normalized); `actions` must stay
  // alive until Backward.
  void Evaluate(const Eigen::MatrixXf& actor_input, const Eigen::MatrixXf& critic_input,
                const Eigen::MatrixXf& actions);
  const Eigen::MatrixXf& eval_log_prob() const { return log_prob_; }         // (1 x batch)
  const Eigen::MatrixXf& eval_action_mean() const { return *action_mean_; }  // (action_dim x b)
  const Eigen::MatrixXf& eval_values() const { return *values_; }            // (1 x batch)
  // Per-sample entropy of the current distribution (state-independent std).
  double Entropy() const;
  // Accumulates into the parameter gradients the chain of dL/dlog_prob (1 x batch),
  // dL/dvalue (1 x batch) and dL/dentropy (a scalar: the loss uses the batch-mean entropy)
  // through the last Evaluate.
  void Backward(const Eigen::MatrixXf& grad_log_prob, const Eigen::MatrixXf& grad_values,
                double grad_entropy);

  // --- Inference ---
  // The deterministic action (the mean) for raw actor obs; normalizer frozen.
  const Eigen::MatrixXf& ActInference(const Eigen::MatrixXf& actor_obs);  // (action_dim x b)

  // --- Parameters ---
  // "actor.<i>.weight", ..., "critic.<i>.weight", ..., "log_std" (action_dim x 1).
  std::vector<nn::Param> Parameters();
  void ZeroGrad();
  nn::Mlp& actor() { return *actor_; }
  nn::Mlp& critic() { return *critic_; }
  const nn::Mlp& actor() const { return *actor_; }
  const nn::Mlp& critic() const { return *critic_; }
  Eigen::MatrixXf& log_std() { return log_std_; }  // (action_dim x 1)
  const Eigen::MatrixXf& log_std() const { return log_std_; }
  Eigen::MatrixXf& log_std_grad() { return log_std_grad_; }
  double MeanActionStd() const;
  // Null when that group is not normalized.
  ObservationNormalizer* actor_normalizer() { return actor_normalizer_.get(); }
  ObservationNormalizer* critic_normalizer() { return critic_normalizer_.get(); }
  const ObservationNormalizer* actor_normalizer() const { return actor_normalizer_.get(); }
  const ObservationNormalizer* critic_normalizer() const { return critic_normalizer_.get(); }
  // Installs `reducer` on both normalizers (a data-parallel job's sum over ranks).
  void SetNormalizerReducer(const MomentsReducer& reducer);

 private:
  const Eigen::MatrixXf& PrepareActorInput(const Eigen::MatrixXf& obs, bool update);
  const Eigen::MatrixXf& PrepareCriticInput(const Eigen::MatrixXf& obs, bool update);
  // actions = mean + std * noise_ and their log-prob, after the forward passes of Act.
  void SampleActions(const Eigen::MatrixXf& noise);

  int actor_obs_dim_, critic_obs_dim_, action_dim_;
  ActorCriticConfig config_;
  std::unique_ptr<nn::Mlp> actor_, critic_;
  Eigen::MatrixXf log_std_;       // (action_dim x 1)
  Eigen::MatrixXf log_std_grad_;  // (action_dim x 1)
  std::unique_ptr<ObservationNormalizer> actor_normalizer_, critic_normalizer_;

  Eigen::MatrixXf actor_obs_normalized_;   // (actor_obs_dim x batch)
  Eigen::MatrixXf critic_obs_normalized_;  // (critic_obs_dim x batch)
  const Eigen::MatrixXf* actor_input_ = &actor_obs_normalized_;
  const Eigen::MatrixXf* critic_input_ = &critic_obs_normalized_;
  Eigen::MatrixXf actions_;   // (action_dim x batch) sampled by Act
  Eigen::MatrixXf log_prob_;  // (1 x batch) of Act's samples or Evaluate's actions
  const Eigen::MatrixXf* action_mean_ = &empty_;  // actor output of the last forward
  const Eigen::MatrixXf* values_ = &empty_;       // critic output of the last forward
  const Eigen::MatrixXf* eval_actions_ = nullptr;
  Eigen::VectorXf action_std_;  // (action_dim) exp(log_std) for sampling
  Eigen::MatrixXf noise_;       // (action_dim x batch) Act's standard-normal draws
  Eigen::MatrixXf grad_mean_;   // (action_dim x batch) Backward scratch
  Eigen::MatrixXf empty_;
};

}  // namespace hmloco
