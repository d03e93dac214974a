#include "app/config/rl_config_loader.h"

#include <string>
#include <vector>

namespace hmloco::app {

namespace {

// Layer widths that fit in memory: a 100000000-unit layer is a typo, not a network.
void CheckHiddenDims(const ConfigReader& r, const std::string& key, const std::vector<int>& dims) {
  constexpr int kMaxLayers = 16, kMaxWidth = 16384;
  if (dims.size() > kMaxLayers) {
    r.Fail(key, std::to_string(dims.size()) + " layers, at most " + std::to_string(kMaxLayers));
  }
  for (size_t i = 0; i < dims.size(); ++i) {
    if (dims[i] < 1 || dims[i] > kMaxWidth) {
      r.Fail(key, "layer " + std::to_string(i) + " has " + std::to_string(dims[i]) +
                      " units; each layer needs 1 to " + std::to_string(kMaxWidth));
    }
  }
}

}  // namespace

void ReadPolicyConfig(ConfigReader r, ActorCriticConfig* c) {
  r.Get("actor_hidden_dims", &c->actor_hidden_dims);
  r.Get("critic_hidden_dims", &c->critic_hidden_dims);
  CheckHiddenDims(r, "actor_hidden_dims", c->actor_hidden_dims);
  CheckHiddenDims(r, "critic_hidden_dims", c->critic_hidden_dims);
  r.GetChoice("activation", &c->activation, {"elu", "relu", "tanh"});
  r.Get("init_noise_std", &c->init_noise_std, 1e-6, 100.0);
  r.Get("orthogonal_init", &c->orthogonal_init);
  r.Get("actor_obs_normalization", &c->actor_obs_normalization);
  r.Get("critic_obs_normalization", &c->critic_obs_normalization);
  r.Finish();
}

void ReadPpoConfig(ConfigReader r, rl::PpoConfig* c) {
  r.Get("clip_param", &c->clip_param, 0.0, 10.0);
  r.Get("num_learning_epochs", &c->num_learning_epochs, 1, 1000);
  r.Get("num_mini_batches", &c->num_mini_batches, 1, 100000);
  r.Get("learning_rate", &c->learning_rate, 0.0, 1.0);
  r.GetChoice("schedule", &c->schedule, {"adaptive", "fixed"});
  r.Get("desired_kl", &c->desired_kl, 0.0, 10.0);
  r.Get("lr_factor", &c->lr_factor, 1.0, 100.0);
  r.Get("min_lr", &c->min_lr, 0.0, 1.0);
  r.Get("max_lr", &c->max_lr, 0.0, 1.0);
  r.Get("gamma", &c->gamma, 0.0, 1.0);
  r.Get("lam", &c->lam, 0.0, 1.0);
  r.Get("value_loss_coef", &c->value_loss_coef, 0.0, 1e6);
  r.Get("use_clipped_value_loss", &c->use_clipped_value_loss);
  r.Get("entropy_coef", &c->entropy_coef, 0.0, 10.0);
  r.Get("max_grad_norm", &c->max_grad_norm, 0.0, 1e6);
  r.Get("normalize_advantage", &c->normalize_advantage);
  r.Get("num_steps_per_env", &c->num_steps_per_env, 1, 100000);
  r.Get("max_iterations", &c->max_iterations, 0, 100000000);
  r.Finish();
}

void ReadRunnerConfig(ConfigReader r, RunnerConfig* c) {
  r.Get("name", &c->name);
  // The name becomes runs/<name>-<timestamp>: a path separator would put the run elsewhere.
  if (c->name.empty() || c->name.find('/') != std::string::npos || c->name == "." ||
      c->name == "..") {
    r.Fail("name", "'" + c->name + "' must be a non-empty file name without '/' (it names "
                   "runs/<name>-<timestamp>)");
  }
  r.Get("save_interval", &c->save_interval, 1, 1000000);
  r.Get("seed", &c->seed, 0);
  r.Get("max_wall_clock_s", &c->max_wall_clock_s, 0.0, 1e9);
  r.Finish();
}

void ReadSymmetryConfig(ConfigReader r, rl::SymmetryConfig* c) {
  r.Get("data_augmentation", &c->data_augmentation);
  r.Get("mirror_loss_coef", &c->mirror_loss_coef, 0.0, 1e6);
  r.Finish();
}

}  // namespace hmloco::app
