#include "policy/actor_critic.h"

#include <cmath>
#include <stdexcept>

#include "envs/config_error.h"
#include "policy/gaussian.h"
#include "policy/nn/activation.h"
#include "policy/nn/random.h"

namespace hmloco {
namespace {

constexpr double kHalfLog2Pi = 0.91893853320467274178;  // 0.5 * log(2 pi)

void CheckRows(const char* what, const Eigen::MatrixXf& m, int rows) {
  if (m.rows() != rows) {
    throw std::invalid_argument(std::string("ActorCritic: ") + what + " has " +
                                std::to_string(m.rows()) + " rows, expected " +
                                std::to_string(rows));
  }
}

}  // namespace

void ActorCriticConfig::Validate() const {
  auto check_dims = [](const char* path, const std::vector<int>& dims) {
    for (int d : dims) {
      if (d <= 0)
        throw ConfigError(path, "hidden sizes must be positive, got " + std::to_string(d));
    }
  };
  check_dims("policy.actor_hidden_dims", actor_hidden_dims);
  check_dims("policy.critic_hidden_dims", critic_hidden_dims);
  if (!nn::IsActivationName(activation)) {
    throw ConfigError("policy.activation",
                      "unknown activation '" + activation + "' (elu, relu, tanh, identity)");
  }
  if (!(init_noise_std > 0.0) || !std::isfinite(init_noise_std)) {
    throw ConfigError("policy.init_noise_std",
                      "must be positive, got " + std::to_string(init_noise_std));
  }
}

ActorCritic::ActorCritic(int actor_obs_dim, int critic_obs_dim, int action_dim,
                         const ActorCriticConfig& config, uint64_t seed)
    : actor_obs_dim_(actor_obs_dim),
      critic_obs_dim_(critic_obs_dim),
      action_dim_(action_dim),
      config_(config) {
  config_.Validate();
  if (actor_obs_dim <= 0 || critic_obs_dim <= 0 || action_dim <= 0) {
    throw std::invalid_argument("ActorCritic: dimensions must be positive");
  }
  std::mt19937_64 rng(seed);
  actor_ = std::make_unique<nn::Mlp>(actor_obs_dim, config.actor_hidden_dims, action_dim,
                                     config.activation, rng);
  critic_ = std::make_unique<nn::Mlp>(critic_obs_dim, config.critic_hidden_dims, 1,
                                      config.activation, rng);
  if (config.orthogonal_init) {
    actor_->InitOrthogonal(std::sqrt(2.0), 0.01, rng);
    critic_->InitOrthogonal(std::sqrt(2.0), 1.0, rng);
  }
  // Observations need no input gradient: skip the first layer's (in x out x batch) GEMM.
  actor_->linear_layers().front()->set_input_grad_enabled(false);
  critic_->linear_layers().front()->set_input_grad_enabled(false);
  log_std_.setConstant(action_dim, 1, static_cast<float>(std::log(config.init_noise_std)));
  log_std_grad_.setZero(action_dim, 1);
  action_std_.resize(action_dim);
  if (config.actor_obs_normalization) {
    actor_normalizer_ = std::make_unique<ObservationNormalizer>(actor_obs_dim);
  }
  if (config.critic_obs_normalization) {
    critic_normalizer_ = std::make_unique<ObservationNormalizer>(critic_obs_dim);
  }
}

const Eigen::MatrixXf& ActorCritic::PrepareActorInput(const Eigen::MatrixXf& obs, bool update) {
  CheckRows("actor obs", obs, actor_obs_dim_);
  if (!actor_normalizer_) return *(actor_input_ = &obs);
  if (update) actor_normalizer_->Update(obs);
  actor_normalizer_->Normalize(obs, &actor_obs_normalized_);
  return *(actor_input_ = &actor_obs_normalized_);
}

const Eigen::MatrixXf& ActorCritic::PrepareCriticInput(const Eigen::MatrixXf& obs, bool update) {
  CheckRows("critic obs", obs, critic_obs_dim_);
  if (!critic_normalizer_) return *(critic_input_ = &obs);
  if (update) critic_normalizer_->Update(obs);
  critic_normalizer_->Normalize(obs, &critic_obs_normalized_);
  return *(critic_input_ = &critic_obs_normalized_);
}

void ActorCritic::Act(const Eigen::MatrixXf& actor_obs, const Eigen::MatrixXf& critic_obs,
                      std::mt19937_64& rng, bool update_normalizers) {
  noise_.resize(action_dim_, actor_obs.cols());
  for (Eigen::Index b = 0; b < noise_.cols(); ++b) {
    for (int i = 0; i < action_dim_; ++i) noise_(i, b) = static_cast<float>(nn::StandardNormal(rng));
  }
  ActWithNoise(actor_obs, critic_obs, noise_, update_normalizers);
}

void ActorCritic::ActWithNoise(const Eigen::MatrixXf& actor_obs, const Eigen::MatrixXf& critic_obs,
                               const Eigen::MatrixXf& noise, bool update_normalizers) {
  const Eigen::MatrixXf& actor_in = PrepareActorInput(actor_obs, update_normalizers);
  const Eigen::MatrixXf& critic_in = PrepareCriticInput(critic_obs, update_normalizers);
  action_mean_ = &actor_->Forward(actor_in);
  values_ = &critic_->Forward(critic_in);
  if (noise.rows() != action_dim_ || noise.cols() != actor_in.cols()) {
    throw std::invalid_argument("ActorCritic::ActWithNoise: noise is " +
                                std::to_string(noise.rows()) + " x " + std::to_string(noise.cols()) +
                                ", expected " + std::to_string(action_dim_) + " x " +
                                std::to_string(actor_in.cols()));
  }
  SampleActions(noise);
}

void ActorCritic::SampleActions(const Eigen::MatrixXf& noise) {
  const Eigen::Index batch = noise.cols();
  actions_.resize(action_dim_, batch);
  log_prob_.resize(1, batch);
  const float constant =
      static_cast<float>(-log_std_.cast<double>().sum() - kHalfLog2Pi * action_dim_);
  for (int i = 0; i < action_dim_; ++i) action_std_[i] = std::exp(log_std_(i, 0));
  for (Eigen::Index b = 0; b < batch; ++b) {
    float sq = 0.0f;
    for (int i = 0; i < action_dim_; ++i) {
      const float z = noise(i, b);
      actions_(i, b) = (*action_mean_)(i, b) + action_std_[i] * z;
      sq += z * z;
    }
    log_prob_(0, b) = -0.5f * sq + constant;
  }
}

void ActorCritic::SetNormalizerReducer(const MomentsReducer& reducer) {
  if (actor_normalizer_) actor_normalizer_->set_moments_reducer(reducer);
  if (critic_normalizer_) critic_normalizer_->set_moments_reducer(reducer);
}

const Eigen::MatrixXf& ActorCritic::Value(const Eigen::MatrixXf& critic_obs) {
  values_ = &critic_->Forward(PrepareCriticInput(critic_obs, false));
  return *values_;
}

void ActorCritic::Evaluate(const Eigen::MatrixXf& actor_input, const Eigen::MatrixXf& critic_input,
                           const Eigen::MatrixXf& actions) {
  CheckRows("actor input", actor_input, actor_obs_dim_);
  CheckRows("critic input", critic_input, critic_obs_dim_);
  CheckRows("actions", actions, action_dim_);
  action_mean_ = &actor_->Forward(actor_input);
  values_ = &critic_->Forward(critic_input);
  eval_actions_ = &actions;
  GaussianLogProb(actions, *action_mean_, log_std_, &log_prob_);
}

double ActorCritic::Entropy() const { return GaussianEntropy(log_std_); }

void ActorCritic::Backward(const Eigen::MatrixXf& grad_log_prob, const Eigen::MatrixXf& grad_values,
                           double grad_entropy) {
  if (!eval_actions_) throw std::logic_error("ActorCritic::Backward before Evaluate");
  const Eigen::MatrixXf& actions = *eval_actions_;
  const Eigen::Index batch = actions.cols();
  if (grad_log_prob.rows() != 1 || grad_log_prob.cols() != batch || grad_values.rows() != 1 ||
      grad_values.cols() != batch) {
    throw std::invalid_argument("ActorCritic::Backward: gradients must be (1 x batch)");
  }
  GaussianLogProbBackward(actions, *action_mean_, log_std_, grad_log_prob, &grad_mean_,
                          &log_std_grad_);
  log_std_grad_.array() += static_cast<float>(grad_entropy);
  actor_->Backward(grad_mean_);
  critic_->Backward(grad_values);
}

const Eigen::MatrixXf& ActorCritic::ActInference(const Eigen::MatrixXf& actor_obs) {
  action_mean_ = &actor_->Forward(PrepareActorInput(actor_obs, false));
  return *action_mean_;
}

std::vector<nn::Param> ActorCritic::Parameters() {
  std::vector<nn::Param> params;
  for (nn::Param& p : actor_->Parameters()) {
    p.name = "actor." + p.name;
    params.push_back(std::move(p));
  }
  for (nn::Param& p : critic_->Parameters()) {
    p.name = "critic." + p.name;
    params.push_back(std::move(p));
  }
  params.push_back({"log_std", &log_std_, &log_std_grad_});
  return params;
}

void ActorCritic::ZeroGrad() {
  actor_->ZeroGrad();
  critic_->ZeroGrad();
  log_std_grad_.setZero();
}

double ActorCritic::MeanActionStd() const { return log_std_.cast<double>().array().exp().mean(); }

}  // namespace hmloco
