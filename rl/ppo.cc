#include "rl/ppo.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "envs/config_error.h"
#include "policy/gaussian.h"
#include "policy/nn/grad_clip.h"
#include "rl/distributed.h"
#include "rl/gae.h"
#include "rl/ppo_losses.h"

namespace hmloco::rl {
namespace {

void RequirePositive(const char* path, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw ConfigError(path, "must be positive, got " + std::to_string(value));
  }
}

void RequireNonNegative(const char* path, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw ConfigError(path, "must be >= 0, got " + std::to_string(value));
  }
}

void RequireUnitInterval(const char* path, double value) {
  if (!(value >= 0.0 && value <= 1.0)) {
    throw ConfigError(path, "must be in [0, 1], got " + std::to_string(value));
  }
}

}  // namespace

void PpoConfig::Validate() const {
  RequirePositive("ppo.clip_param", clip_param);
  if (num_learning_epochs <= 0) {
    throw ConfigError("ppo.num_learning_epochs",
                      "must be >= 1, got " + std::to_string(num_learning_epochs));
  }
  if (num_mini_batches <= 0) {
    throw ConfigError("ppo.num_mini_batches",
                      "must be >= 1, got " + std::to_string(num_mini_batches));
  }
  RequirePositive("ppo.learning_rate", learning_rate);
  if (schedule != "adaptive" && schedule != "fixed") {
    throw ConfigError("ppo.schedule", "must be 'adaptive' or 'fixed', got '" + schedule + "'");
  }
  RequirePositive("ppo.desired_kl", desired_kl);
  if (!(lr_factor > 1.0)) {
    throw ConfigError("ppo.lr_factor", "must be > 1, got " + std::to_string(lr_factor));
  }
  RequirePositive("ppo.min_lr", min_lr);
  if (!(max_lr >= min_lr)) {
    throw ConfigError("ppo.max_lr", "must be >= ppo.min_lr, got " + std::to_string(max_lr));
  }
  RequireUnitInterval("ppo.gamma", gamma);
  RequireUnitInterval("ppo.lam", lam);
  RequireNonNegative("ppo.value_loss_coef", value_loss_coef);
  RequireNonNegative("ppo.entropy_coef", entropy_coef);
  RequirePositive("ppo.max_grad_norm", max_grad_norm);
  if (num_steps_per_env <= 0) {
    throw ConfigError("ppo.num_steps_per_env",
                      "must be >= 1, got " + std::to_string(num_steps_per_env));
  }
  if (max_iterations < 0) {
    throw ConfigError("ppo.max_iterations", "must be >= 0, got " + std::to_string(max_iterations));
  }
}

Ppo::Ppo(ActorCritic* actor_critic, const PpoConfig& config)
    : actor_critic_(actor_critic), config_(config), comm_(&SingleProcessCommunicator()) {
  config_.Validate();
  if (!actor_critic_) throw std::invalid_argument("Ppo: null actor-critic");
  params_ = actor_critic_->Parameters();
  nn::AdamOptions options;
  options.lr = config_.learning_rate;
  optimizer_ = std::make_unique<nn::Adam>(params_, options);
}

void Ppo::ComputeReturns(const Eigen::MatrixXf& last_critic_obs, RolloutStorage* storage) {
  const Eigen::MatrixXf& last_values = actor_critic_->Value(last_critic_obs);
  storage->ComputeReturns(last_values, static_cast<float>(config_.gamma),
                          static_cast<float>(config_.lam), /*normalize_advantages=*/false);
  if (!config_.normalize_advantage) return;
  const MeanStd moments = ReduceMeanStd(*comm_, storage->advantages().data(),
                                        storage->advantages().size());
  storage->NormalizeAdvantages(moments.mean, moments.std);
}

PpoStats Ppo::Update(const RolloutStorage& storage, std::mt19937_64& rng) {
  ActorCritic& ac = *actor_critic_;
  const int num_samples = storage.num_samples();
  const int minibatch_size = num_samples / config_.num_mini_batches;
  if (minibatch_size == 0) {
    throw std::invalid_argument("Ppo::Update: " + std::to_string(num_samples) +
                                " samples cannot fill " + std::to_string(config_.num_mini_batches) +
                                " minibatches");
  }
  // The std is state-independent and unchanged since collection: snapshot it as "old".
  old_log_std_ = ac.log_std();

  PpoStats stats;
  for (int epoch = 0; epoch < config_.num_learning_epochs; ++epoch) {
    storage.ShuffledIndices(rng, &permutation_);
    for (int k = 0; k < config_.num_mini_batches; ++k) {
      storage.Gather(permutation_.data() + static_cast<size_t>(k) * minibatch_size, minibatch_size,
                     &batch_);
      const MinibatchStats step = UpdateMinibatch(batch_, old_log_std_);
      stats.surrogate_loss += step.surrogate_loss;
      stats.value_loss += step.value_loss;
      stats.entropy += step.entropy;
      stats.kl += step.kl;
      stats.clip_fraction += step.clip_fraction;
      stats.grad_norm += step.grad_norm;
      stats.extension_loss += step.extension_loss;
      ++stats.num_minibatch_updates;
    }
  }
  // Means over the steps and, for the rank-local losses, over the ranks (KL and gradient norm
  // are already the job's).
  const double n = stats.num_minibatch_updates * static_cast<double>(comm_->size());
  double local[5] = {stats.surrogate_loss, stats.value_loss, stats.entropy, stats.clip_fraction,
                     stats.extension_loss};
  comm_->Sum(local, 5);
  stats.surrogate_loss = local[0] / n;
  stats.value_loss = local[1] / n;
  stats.entropy = local[2] / n;
  stats.clip_fraction = local[3] / n;
  stats.extension_loss = local[4] / n;
  stats.kl /= stats.num_minibatch_updates;
  stats.grad_norm /= stats.num_minibatch_updates;
  stats.learning_rate = optimizer_->learning_rate();
  stats.action_std = ac.MeanActionStd();
  return stats;
}

void RequireFiniteLosses(const MinibatchStats& stats) {
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"surrogate loss", stats.surrogate_loss},
        {"value loss", stats.value_loss},
        {"entropy", stats.entropy},
        {"KL", stats.kl},
        {"extension loss", stats.extension_loss},
        {"gradient norm", stats.grad_norm}}) {
    if (std::isfinite(value)) continue;
    throw std::runtime_error(
        std::string("PPO update: the ") + name + " is " + std::to_string(value) +
        " (non-finite); the parameters were left as they were. Look for non-finite observations "
        "or rewards in the rollout (a diverging simulation, a reward term's parameter) or a "
        "learning rate too large for the loaded policy");
  }
}

MinibatchStats Ppo::UpdateMinibatch(const Minibatch& original, const Eigen::MatrixXf& old_log_std) {
  ActorCritic& ac = *actor_critic_;
  const float clip = static_cast<float>(config_.clip_param);
  MinibatchStats stats;
  const Minibatch& batch = extension_ ? extension_->Extend(original) : original;
  ac.Evaluate(batch.actor_obs, batch.critic_obs, batch.actions);
  // The KL of the lr schedule is measured on the collected samples only.
  if (batch.size() == original.size()) {
    stats.kl =
        GaussianKlMean(batch.old_action_mean, old_log_std, ac.eval_action_mean(), ac.log_std());
  } else {
    kl_old_mean_ = original.old_action_mean;
    kl_mean_ = ac.eval_action_mean().leftCols(original.size());
    stats.kl = GaussianKlMean(kl_old_mean_, old_log_std, kl_mean_, ac.log_std());
  }
  stats.kl = comm_->Mean(stats.kl);  // the job's KL, so every rank adapts the lr alike
  if (config_.adaptive()) {
    optimizer_->set_learning_rate(
        AdaptLearningRate(optimizer_->learning_rate(), stats.kl, config_.AdaptiveLr()));
  }
  const SurrogateStats surrogate = ClippedSurrogate(ac.eval_log_prob(), batch.old_log_prob,
                                                    batch.advantages, clip, &grad_log_prob_);
  stats.surrogate_loss = surrogate.loss;
  stats.clip_fraction = surrogate.clip_fraction;
  stats.value_loss = ValueLoss(ac.eval_values(), batch.old_values, batch.returns, clip,
                               config_.use_clipped_value_loss, &grad_values_);
  grad_values_ *= static_cast<float>(config_.value_loss_coef);
  stats.entropy = ac.Entropy();

  // loss = surrogate + c_v value_loss - c_e entropy (+ the extension's loss)
  ac.ZeroGrad();
  ac.Backward(grad_log_prob_, grad_values_, -config_.entropy_coef);
  if (extension_) stats.extension_loss = extension_->AccumulateGradients(ac, original);
  AverageGradients(*comm_, params_, &grad_scratch_);
  stats.grad_norm = nn::ClipGradNorm(params_, config_.max_grad_norm);
  // Stop before a non-finite step reaches the parameters (and every later checkpoint).
  RequireFiniteLosses(stats);
  optimizer_->Step();
  return stats;
}

}  // namespace hmloco::rl
