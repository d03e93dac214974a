#include "rl/symmetry.h"

#include <stdexcept>
#include <string>

#include "envs/config_error.h"

namespace hmloco::rl {
namespace {

void CheckMap(const SignedPermutation& map, int dim, const char* what) {
  if (map.size() != dim) {
    throw std::invalid_argument(std::string("symmetry: the ") + what + " mirror has " +
                                std::to_string(map.size()) + " entries, the policy " +
                                std::to_string(dim));
  }
  if (!map.IsInvolution()) {
    throw std::invalid_argument(std::string("symmetry: the ") + what +
                                " mirror is not an involution");
  }
}

// out = [in, P in] column-wise; `out` resized to (rows x 2 cols).
void AppendMirrored(const Eigen::MatrixXf& in, const SignedPermutation& p, Eigen::MatrixXf* out) {
  out->resize(in.rows(), 2 * in.cols());
  out->leftCols(in.cols()) = in;
  p.Apply(in, out->rightCols(in.cols()));
}

void Repeat(const Eigen::MatrixXf& in, Eigen::MatrixXf* out) {
  out->resize(in.rows(), 2 * in.cols());
  out->leftCols(in.cols()) = in;
  out->rightCols(in.cols()) = in;
}

}  // namespace

void SymmetryConfig::Validate() const {
  if (!(mirror_loss_coef >= 0.0)) {
    throw ConfigError("symmetry.mirror_loss_coef",
                      "must be >= 0, got " + std::to_string(mirror_loss_coef));
  }
}

SymmetryExtension::SymmetryExtension(const SymmetryConfig& config, SignedPermutation actor_obs,
                                     SignedPermutation critic_obs, SignedPermutation actions,
                                     const ActorCritic& actor_critic)
    : config_(config),
      actor_obs_(std::move(actor_obs)),
      critic_obs_(std::move(critic_obs)),
      actions_(std::move(actions)) {
  config_.Validate();
  CheckMap(actor_obs_, actor_critic.actor_obs_dim(), "policy observation");
  CheckMap(critic_obs_, actor_critic.critic_obs_dim(), "critic observation");
  CheckMap(actions_, actor_critic.action_dim(), "action");
  if (actor_critic.actor_normalizer() || actor_critic.critic_normalizer()) {
    throw ConfigError("symmetry", "needs policy.actor_obs_normalization and "
                                  "policy.critic_obs_normalization off (the rollout stores "
                                  "normalized observations, which do not mirror)");
  }
}

const Minibatch& SymmetryExtension::Extend(const Minibatch& batch) {
  if (!config_.data_augmentation) return batch;
  AppendMirrored(batch.actor_obs, actor_obs_, &augmented_.actor_obs);
  AppendMirrored(batch.critic_obs, critic_obs_, &augmented_.critic_obs);
  AppendMirrored(batch.actions, actions_, &augmented_.actions);
  AppendMirrored(batch.old_action_mean, actions_, &augmented_.old_action_mean);
  Repeat(batch.old_log_prob, &augmented_.old_log_prob);
  Repeat(batch.old_values, &augmented_.old_values);
  Repeat(batch.returns, &augmented_.returns);
  Repeat(batch.advantages, &augmented_.advantages);
  return augmented_;
}

double SymmetryExtension::MirrorLoss(const Eigen::MatrixXf& means, const Eigen::MatrixXf& targets,
                                     double coef, Eigen::MatrixXf* grad) {
  const double count = static_cast<double>(means.size());
  const Eigen::MatrixXf diff = means - targets;
  *grad = diff * static_cast<float>(2.0 * coef / count);
  return coef * diff.cwiseAbs2().cast<double>().sum() / count;
}

double SymmetryExtension::AccumulateGradients(ActorCritic& ac, const Minibatch& batch) {
  if (config_.mirror_loss_coef <= 0.0) return 0.0;
  const int n = batch.size();
  // Targets first: the actor's next forward overwrites eval_action_mean.
  targets_.resize(ac.action_dim(), n);
  actions_.Apply(ac.eval_action_mean().leftCols(n), targets_);
  mirrored_obs_.resize(batch.actor_obs.rows(), n);
  actor_obs_.Apply(batch.actor_obs, mirrored_obs_);
  const nn::Matrix& means = ac.actor().Forward(mirrored_obs_);
  const double loss = MirrorLoss(means, targets_, config_.mirror_loss_coef, &grad_);
  ac.actor().Backward(grad_);
  return loss;
}

}  // namespace hmloco::rl
