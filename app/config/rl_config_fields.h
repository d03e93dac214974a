// The learning sections' field tables (app/config/field_table.h): policy, ppo, runner, symmetry.
// Defaults are the member initializers (policy/actor_critic.h, rl/ppo.h, rl/symmetry.h,
// app/config/rl_config_loader.h); the structs' own Validate() adds the rules between fields.
#pragma once

#include <string>
#include <vector>

#include "app/config/field_table.h"
#include "app/config/rl_config_loader.h"

namespace hmloco::app {

// Layer widths that fit in memory: a 100000000-unit layer is a typo, not a network.
inline std::string HiddenDimsError(const std::vector<int>& dims) {
  constexpr int kMaxLayers = 16, kMaxWidth = 16384;
  if (dims.size() > kMaxLayers) {
    return std::to_string(dims.size()) + " layers, at most " + std::to_string(kMaxLayers);
  }
  for (size_t i = 0; i < dims.size(); ++i) {
    if (dims[i] < 1 || dims[i] > kMaxWidth) {
      return "layer " + std::to_string(i) + " has " + std::to_string(dims[i]) +
             " units; each layer needs 1 to " + std::to_string(kMaxWidth);
    }
  }
  return "";
}

template <typename V>
void Fields(V& v, ActorCriticConfig& c) {
  v.Field("actor_hidden_dims", &c.actor_hidden_dims, Any{}, "actor MLP hidden widths");
  v.Field("critic_hidden_dims", &c.critic_hidden_dims, Any{}, "critic MLP hidden widths");
  v.Check("actor_hidden_dims", [&c] { return HiddenDimsError(c.actor_hidden_dims); });
  v.Check("critic_hidden_dims", [&c] { return HiddenDimsError(c.critic_hidden_dims); });
  v.Field("activation", &c.activation, OneOf{{"elu", "relu", "tanh"}}, "hidden activation");
  v.Field("init_noise_std", &c.init_noise_std, Range{1e-6, 100.0}, "initial action std");
  v.Field("orthogonal_init", &c.orthogonal_init, Any{},
          "orthogonal init (false: PyTorch's default uniform)");
  v.Field("actor_obs_normalization", &c.actor_obs_normalization, Any{},
          "running mean / std normalizer on the actor's input");
  v.Field("critic_obs_normalization", &c.critic_obs_normalization, Any{},
          "the same for the critic");
}

template <typename V>
void Fields(V& v, rl::PpoConfig& c) {
  v.Field("clip_param", &c.clip_param, Range{0.0, 10.0}, "ratio clip, also the value clip");
  v.Field("num_learning_epochs", &c.num_learning_epochs, Range{1, 1000}, "epochs per update");
  v.Field("num_mini_batches", &c.num_mini_batches, Range{1, 100000}, "minibatches per epoch");
  v.Field("learning_rate", &c.learning_rate, Range{0.0, 1.0}, "initial learning rate");
  v.Field("schedule", &c.schedule, OneOf{{"adaptive", "fixed"}}, "adaptive: lr follows the KL");
  v.Field("desired_kl", &c.desired_kl, Range{0.0, 10.0}, "KL the adaptive lr aims at");
  v.Field("lr_factor", &c.lr_factor, Range{1.0, 100.0}, "adaptive lr step factor");
  v.Field("min_lr", &c.min_lr, Range{0.0, 1.0}, "adaptive lr floor");
  v.Field("max_lr", &c.max_lr, Range{0.0, 1.0}, "adaptive lr ceiling");
  v.Field("gamma", &c.gamma, Range{0.0, 1.0}, "discount");
  v.Field("lam", &c.lam, Range{0.0, 1.0}, "GAE lambda");
  v.Field("value_loss_coef", &c.value_loss_coef, Range{0.0, 1e6}, "value loss weight");
  v.Field("use_clipped_value_loss", &c.use_clipped_value_loss, Any{}, "clip the value update");
  v.Field("entropy_coef", &c.entropy_coef, Range{0.0, 10.0}, "entropy bonus weight");
  v.Field("max_grad_norm", &c.max_grad_norm, Range{0.0, 1e6}, "global gradient norm clip");
  v.Field("normalize_advantage", &c.normalize_advantage, Any{},
          "normalize advantages over the rollout");
  v.Field("num_steps_per_env", &c.num_steps_per_env, Range{1, 100000}, "rollout length per env");
  v.Field("max_iterations", &c.max_iterations, Range{0, 100000000},
          "iteration budget, counted from the start of the run");
}

template <typename V>
void Fields(V& v, RunnerConfig& c) {
  v.Field("name", &c.name, Any{}, "run directory prefix: runs/<name>-<timestamp>");
  // A path separator would put the run elsewhere.
  v.Check("name", [&c]() -> std::string {
    if (!c.name.empty() && c.name.find('/') == std::string::npos && c.name != "." &&
        c.name != "..") {
      return "";
    }
    return "'" + c.name + "' must be a non-empty file name without '/' (it names "
           "runs/<name>-<timestamp>)";
  });
  v.Field("save_interval", &c.save_interval, Range{1, 1000000}, "iterations between checkpoints");
  v.Field("seed", &c.seed, Range{0, 2147483647}, "network init, action noise, minibatch shuffles");
  v.Field("max_wall_clock_s", &c.max_wall_clock_s, Range{0.0, 1e9},
          "stop (and save) after this much training time; 0 = no limit");
}

template <typename V>
void Fields(V& v, rl::SymmetryConfig& c) {
  v.Field("data_augmentation", &c.data_augmentation, Any{}, "mirrored samples in the PPO batch");
  v.Field("mirror_loss_coef", &c.mirror_loss_coef, Range{0.0, 1e6}, "weight of the mirror loss");
}

}  // namespace hmloco::app
